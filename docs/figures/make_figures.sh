#!/bin/sh
# Regenerates the figures of docs/method.md from a run of the default study: runs `seareq run`, then copies
# figures of its report.html into standalone SVG files here, each with the report's style sheet inside it.
#   docs/figures/make_figures.sh [path/to/seareq]        (default: build/release/seareq; needs python3)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
seareq=${1:-build/release/seareq}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$seareq" run -o "$out/paper" --quiet > /dev/null
python3 - "$out/paper/report.html" "$here" heatmap-I lookup frequency trajectories tracking-error <<'PY'
import re, sys
html = open(sys.argv[1], encoding="utf-8").read()
css = re.search(r"<style>(.*?)</style>", html, re.S).group(1)
for name in sys.argv[3:]:
    svg = re.search(r'<svg [^>]*id="%s".*?</svg>' % re.escape(name), html, re.S).group(0)
    head = svg.index(">") + 1
    svg = svg[:head] + "<style>svg { font-family: 'DejaVu Sans', Arial, sans-serif; background: #fff; }" + css + "</style>" + svg[head:]
    open("%s/%s.svg" % (sys.argv[2], name), "w", encoding="utf-8").write(svg + "\n")
PY
