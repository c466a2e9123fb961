# Sourced by ranks_test.sh and resume_test.sh: fail (count a failure) and same_files (two results directories).
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# Every file of two results directories, byte for byte; the manifest (times, threads, ranks) aside.
same_files() {
  local a=$1 b=$2 name
  [ "$(ls "$a")" = "$(ls "$b")" ] || fail "$b holds other files than $a: $(ls "$b" | tr '\n' ' ')"
  for f in "$a"/*; do
    name=$(basename "$f")
    [ "$name" = manifest.json ] && continue
    cmp -s "$f" "$b/$name" || fail "$name differs between $a and $b"
  done
}
