#!/usr/bin/env bash
# `seareq run CONFIG -o DIR --resume` (issue 16 item 2), run by ctest (tests/CMakeLists.txt).
# Usage: resume_test.sh SEAREQ EXAMPLES_DIR WORK_DIR CASE
#   kill9    SIGKILL at random moments, each run resumed, until one finishes: the files are an uninterrupted run's
#   signals  SIGINT and SIGTERM stop at a chunk (exit 130, 143) and say how to resume; the resume finishes the same
#   refused  a resume with another config, or with no journal, exits 2, names the reason and writes nothing; the
#            same config with its directory spelled another way (-o ./out/) resumes
#   replaced a run without --resume over a killed run's journal starts over and warns in one line naming it
#   keys     a study whose rounds sweep an actuator and a controller key (tests/data/runs/key-axis.toml), killed
#            inside its first round's frontier, resumed: the files are an uninterrupted run's
#   resumed  SIGINT and SIGTERM during a resumed run (--resume of a killed run) stop it within a second (exit 130,
#            143); an earlier run's results in out stay as they were, the journal keeps what it held, and the
#            last resume ends with an uninterrupted run's files
#   full     a journal that cannot be written (RLIMIT_FSIZE: the WAL outgrows it): exit 3 with one line naming the
#            journal, an earlier run's results in out as they were, no staging directory left; what the journal
#            holds resumes (without the limit) to an uninterrupted run's files
#   legs     a leg-design study (tests/data/runs/leg-design.toml) killed inside its design round, once the journal
#            holds the inner runs of leg 1 (stages "round legs leg 1: …"), resumed: the files are an uninterrupted
#            run's
set -uo pipefail
seareq=$1 examples=$2 work=$3 case=$4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
# N = 300 with a 21 × 15 round I: ~3 s of CPU on one thread, 30 chunks. A sanitized build (the asan preset) runs
# the code ~20 times slower and takes the paper's study instead (5 × 5 rounds, ~1 s of CPU in release).
config=$examples/fine-round-I.toml
[ -z "${SEAREQ_TEST_SANITIZED:-}" ] || config=$examples/paper.toml
run=("$seareq" run "$config" --quiet --threads 1 -o out)
source "$here/same_files.sh"

# The uninterrupted run, into the same path (config.toml names it).
reference() {
  "${run[@]}" >/dev/null 2>&1 || fail "the uninterrupted run"
  mv out reference
  [ ! -e out.journal.sqlite ] || fail "a finished run left its journal"
}

# Starts a run in the background and waits until its journal holds a chunk beyond the design (its WAL has
# grown past 100 kB) or it ends, at most 60 s.
start_and_wait() {
  "$@" >stdout.txt 2>stderr.txt &
  pid=$!
  for _ in $(seq 600); do
    kill -0 $pid 2>/dev/null || return 0
    [ "$(stat -c %s out.journal.sqlite-wal 2>/dev/null || echo 0)" -gt 100000 ] && return 0
    sleep 0.1
  done
}

# Another study: the config with seed 2, in other.toml.
other_config() {
  if grep -q '^\[sampling\]' "$config"; then
    sed 's/^seed = 1 /seed = 2 /' "$config" > other.toml
    ! cmp -s "$config" other.toml || fail "another config: no 'seed = 1' in $config to change"
  else
    { cat "$config"; printf '\n[sampling]\nseed = 2\n'; } > other.toml
  fi
}
# An earlier, other study's results in out (12 gaits: a fraction of a second), kept in earlier/ to compare.
earlier_results() {
  printf '[sampling]\nn = 12\nseed = 2\n[sea]\nrmse_points = 20\n' > earlier.toml
  "$seareq" run earlier.toml --quiet --threads 1 -o out >/dev/null 2>&1 || fail "the earlier run"
  cp -a out earlier
}
unchanged() { diff -r earlier out >/dev/null || fail "$1: the earlier results in out changed"; }
chunks() { sqlite3 "file:out.journal.sqlite?mode=ro" "SELECT count(*) FROM chunks" 2>/dev/null || echo 0; }
no_staging() { ! ls -a | grep -q 'seareq-staging' || fail "$1: a staging directory is left: $(ls -a | tr '\n' ' ')"; }

case $case in
resumed)
  reference
  earlier_results
  start_and_wait "${run[@]}"
  kill -9 $pid
  wait $pid 2>/dev/null
  [ -e out.journal.sqlite ] || fail "the killed run left no journal"
  unchanged "the killed run"
  for signal in INT TERM; do
    held=$(chunks)
    "${run[@]}" --resume >stdout.txt 2>stderr.txt &
    pid=$!
    # Until the resume has added a chunk of its own: it is past the journal's chunks, running trials.
    for _ in $(seq 3000); do
      kill -0 $pid 2>/dev/null || break
      [ "$(chunks)" -gt "$held" ] && break
      sleep 0.02
    done
    kill -0 $pid 2>/dev/null || fail "SIG$signal: the resume ended before it was signalled"
    sent=$(date +%s%N)
    kill -$signal $pid
    wait $pid
    status=$?
    waited_ms=$((($(date +%s%N) - sent) / 1000000))
    expected=$([ $signal = INT ] && echo 130 || echo 143)
    [ $status = $expected ] || fail "SIG$signal during a resume: exit $status, not $expected: $(cat stderr.txt)"
    [ $waited_ms -lt 1500 ] || fail "SIG$signal during a resume: it took $waited_ms ms to stop"
    grep -q "stopped by SIG$signal" stderr.txt || fail "SIG$signal during a resume: not said: $(cat stderr.txt)"
    grep -q -- "--resume" stderr.txt || fail "SIG$signal during a resume: no word of --resume: $(cat stderr.txt)"
    unchanged "SIG$signal during a resume"
    no_staging "SIG$signal during a resume"
    [ "$(chunks)" -gt "$held" ] || fail "SIG$signal during a resume: the journal lost chunks ($(chunks), held $held)"
  done
  "${run[@]}" --resume >/dev/null 2>stderr.txt || fail "the last resume failed: $(cat stderr.txt)"
  same_files reference out
  [ ! -e out.journal.sqlite ] || fail "the finished resume left its journal"
  ;;
full)
  reference
  earlier_results
  # 256 KiB (bash counts -f in 1024-byte blocks): the journal's first chunks fit, later ones not.
  (ulimit -f 256 && exec "${run[@]}") >stdout.txt 2>stderr.txt
  status=$?
  [ $status = 3 ] || fail "an unwritable journal: exit $status, not 3: $(cat stderr.txt)"
  [ "$(wc -l < stderr.txt)" = 1 ] || fail "an unwritable journal: not one line: $(cat stderr.txt)"
  grep -q "^seareq: cannot write the journal $work/out.journal.sqlite" stderr.txt ||
    fail "an unwritable journal: the message does not name it: $(cat stderr.txt)"
  unchanged "an unwritable journal"
  no_staging "an unwritable journal"
  [ "$(chunks)" -gt 0 ] || fail "an unwritable journal: it holds no chunk (the limit tests nothing)"
  "${run[@]}" --resume >/dev/null 2>stderr.txt || fail "the resume of the full journal failed: $(cat stderr.txt)"
  same_files reference out
  [ ! -e out.journal.sqlite ] || fail "the finished resume left its journal"
  ;;
kill9)
  reference
  seed=${SEAREQ_TEST_SEED:-$RANDOM}
  echo "seed $seed (SEAREQ_TEST_SEED replays it)"
  RANDOM=$seed
  flag=()
  for attempt in $(seq 12); do
    start_and_wait "${run[@]}" "${flag[@]}"
    sleep "0.$((RANDOM % 10))"
    kill -9 $pid 2>/dev/null
    wait $pid
    status=$?
    if [ $status = 0 ]; then break; fi
    [ $status = 137 ] || fail "attempt $attempt: exit $status, not 137 (killed): $(cat stderr.txt)"
    [ ! -e out ] || fail "attempt $attempt: a killed run left results in out"
    [ -e out.journal.sqlite ] || fail "attempt $attempt: a killed run left no journal"
    flag=(--resume)
  done
  echo "$attempt runs, the last one resumed"
  [ "$attempt" -gt 1 ] || fail "the first run finished before the kill: nothing was resumed"
  "${run[@]}" --resume >/dev/null 2>stderr.txt
  status=$?
  if [ -e out.journal.sqlite ]; then [ $status = 0 ] || fail "the last resume: exit $status: $(cat stderr.txt)"; fi
  [ -d out ] || fail "no results after $attempt attempts"
  same_files reference out
  [ ! -e out.journal.sqlite ] || fail "the finished resume left its journal"
  ;;
signals)
  reference
  for signal in INT TERM; do
    start_and_wait "${run[@]}"
    kill -$signal $pid
    wait $pid
    status=$?
    expected=$([ $signal = INT ] && echo 130 || echo 143)
    [ $status = $expected ] || fail "SIG$signal: exit $status, not $expected: $(cat stderr.txt)"
    grep -q -- "--resume" stderr.txt || fail "SIG$signal: no word of --resume: $(cat stderr.txt)"
    grep -q "stopped by SIG$signal" stderr.txt || fail "SIG$signal: not said: $(cat stderr.txt)"
    [ ! -e out ] || fail "SIG$signal: results were written"
    "${run[@]}" --resume >/dev/null 2>stderr.txt || fail "SIG$signal: the resume failed: $(cat stderr.txt)"
    same_files reference out
    rm -rf out
  done
  ;;
refused)
  "$seareq" run --quiet -o out --resume >stdout.txt 2>stderr.txt
  status=$?
  [ $status = 2 ] || fail "no journal: exit $status, not 2"
  grep -q '^seareq: --resume: ' stderr.txt || fail "no journal: the message does not name --resume: $(cat stderr.txt)"
  [ ! -e out ] || fail "no journal: results were written"
  start_and_wait "${run[@]}"
  kill -9 $pid
  wait $pid
  other_config  # another design, another study: seed 2
  "$seareq" run other.toml --quiet --threads 1 -o out --resume >stdout.txt 2>stderr.txt
  status=$?
  [ $status = 2 ] || fail "another config: exit $status, not 2"
  [ "$(wc -l < stderr.txt)" = 1 ] || fail "another config: not one line: $(cat stderr.txt)"
  grep -q "written for config" stderr.txt || fail "another config: the message does not say why: $(cat stderr.txt)"
  [ ! -s stdout.txt ] || fail "another config: printed on stdout"
  [ ! -e out ] || fail "another config: results were written"
  [ -e out.journal.sqlite ] || fail "another config: the refusal removed the journal"
  # The same study with its directory spelled another way is the same run.
  "$seareq" run "$config" --quiet --threads 1 -o ./out/ --resume >stdout.txt 2>stderr.txt ||
    fail "the same config with -o ./out/: refused: $(cat stderr.txt)"
  [ -d out ] || fail "the same config with -o ./out/: no results"
  ;;
replaced)
  small=$here/../data/runs/key-axis.toml
  "$seareq" run "$small" --quiet --threads 1 -o out >/dev/null 2>stderr.txt || fail "the first run"
  [ ! -s stderr.txt ] || fail "a run with no journal before it warns: $(cat stderr.txt)"
  mv out reference
  "$seareq" run "$small" --quiet --threads 1 -o out >/dev/null 2>&1 &
  pid=$!
  until_journal_holds out.journal.sqlite 'slip+ideal_leg' $pid || fail "the run ended before its journal held stage 2"
  kill -9 $pid
  wait $pid 2>/dev/null
  "$seareq" run "$small" --quiet --threads 1 -o out >/dev/null 2>stderr.txt || fail "the run over the journal failed"
  [ "$(wc -l < stderr.txt)" = 1 ] || fail "not one line: $(cat stderr.txt)"
  grep -q "^seareq: warning: removed $work/out.journal.sqlite, .*--resume" stderr.txt ||
    fail "the warning does not name the journal and --resume: $(cat stderr.txt)"
  same_files reference out
  [ ! -e out.journal.sqlite ] || fail "the finished run left its journal"
  ;;
keys | legs)
  small=$here/../data/runs/$([ $case = keys ] && echo key-axis || echo leg-design).toml
  pattern=$([ $case = keys ] && echo 'round T frontier%' || echo 'round legs leg 1: %')
  "$seareq" run "$small" --quiet --threads 1 -o out >/dev/null 2>&1 || fail "the uninterrupted run"
  mv out reference
  kill_at_stage_and_resume "$pattern" "$seareq" run "$small" --quiet --threads 1 -o out
  same_files reference out
  [ ! -e out.journal.sqlite ] || fail "the finished resume left its journal"
  if [ $case = legs ]; then  # the design points' inner stages, each under its own leg's name
    grep -q '^round legs leg 0: round I$' killed-stages.txt || fail "no inner round I of leg 0 in the journal: $(cat killed-stages.txt)"
    grep -q '^round legs leg 1: ' killed-stages.txt || fail "no stage of leg 1 in the journal: $(cat killed-stages.txt)"
    ! grep -q '^round legs leg 8: ' killed-stages.txt || fail "the kill came after the last leg: $(cat killed-stages.txt)"
  fi
  ;;
*) fail "unknown case $case" ;;
esac
[ $failures = 0 ] && echo "ok: $case"
exit $((failures > 0))
