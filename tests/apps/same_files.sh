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

# Waits until the journal JOURNAL holds a chunk of a stage LIKE the SQL pattern (e.g. 'round legs leg 1: %') while
# the process PID runs, polling every 20 ms for at most 60 s; returns 1 when PID ended first. The journal is read
# only (mode=ro: never created by the poll).
until_journal_holds() {
  local journal=$1 pattern=$2 pid=$3 count
  command -v sqlite3 >/dev/null || { fail "no sqlite3 shell to read the journal (scripts/setup.sh installs it)"; return 1; }
  for _ in $(seq 3000); do
    kill -0 "$pid" 2>/dev/null || return 1
    if [ -e "$journal" ]; then
      count=$(sqlite3 "file:$journal?mode=ro" "SELECT count(*) FROM chunks WHERE stage LIKE '$pattern'" 2>/dev/null)
      [ "${count:-0}" -gt 0 ] 2>/dev/null && return 0
    fi
    sleep 0.02
  done
  return 1
}

# Runs COMMAND (a `seareq run … -o out`, under its launcher if any) in the background and kills it with SIGKILL
# (its ranks, under mpirun) once the journal holds a chunk of a stage LIKE PATTERN, then runs COMMAND --resume.
# A run that finishes before the poll sees the chunk is started again (at most 5 times). Leaves the resumed
# results in out; the journal's stages at the kill in killed-stages.txt.
kill_at_stage_and_resume() {
  local pattern=$1 attempt pid ranks
  shift
  for attempt in 1 2 3 4 5; do
    rm -rf out out.journal.sqlite*
    "$@" >/dev/null 2>stderr.txt &
    pid=$!
    if until_journal_holds out.journal.sqlite "$pattern" $pid; then
      ranks=$(pgrep -P $pid -x seareq)
      kill -9 ${ranks:-$pid}
      wait $pid 2>/dev/null
      break
    fi
    wait $pid
    [ $attempt = 5 ] && { fail "$pattern: 5 runs finished before their journal held the stage"; return; }
  done
  [ ! -e out ] || fail "$pattern: a killed run wrote out"
  sqlite3 "file:out.journal.sqlite?mode=ro" "SELECT stage FROM chunks ORDER BY rowid" > killed-stages.txt ||
    fail "$pattern: no readable journal after the kill"
  "$@" --resume >/dev/null 2>stderr.txt || fail "$pattern: the resume failed: $(cat stderr.txt)"
}
