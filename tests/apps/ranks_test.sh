#!/usr/bin/env bash
# `mpirun -n K seareq ...` (issue 16 item 1), run by ctest (tests/CMakeLists.txt) with the ranks oversubscribed
# on any machine. Usage: ranks_test.sh SEAREQ EXAMPLES_DIR WORK_DIR CASE
#   files    run with 1, 2 (× 2 threads) and 3 ranks, check with 3 (its stages computed, then taken from the
#            stage cache rank 0 reads) and converge with 2 give every result file byte for byte as one process
#   error    a config error: every rank exits 2, the message is printed once, nothing is written; --help and
#            --version are printed once
#   dies     a rank killed mid-run: the run fails, says which rank, and leaves no results directory
#   resume   the ranks of a 2-rank run killed (SIGKILL) mid-run; --resume with 3 ranks ends with the files of
#            one uninterrupted process (the journal is rank 0's, the others get its chunks)
#   keys     a study whose rounds sweep an actuator and a controller key (tests/data/runs/key-axis.toml) and
#   legs     a leg-design study (tests/data/runs/leg-design.toml; its inner runs journal their stages as
#            "round legs leg P: …"): with 2 ranks, and with 2 ranks killed (SIGKILL) mid-run and resumed with 2,
#            every file is one process's
#   signal   SIGTERM sent to rank 0 alone: every rank stops at the same chunk and exits 143 (the others received
#            no signal), rank 0 alone says so; --resume then finishes with one process's files
#   alone    rank 0 alone fails mid-run (its journal outgrows a file-size limit) while rank 1 waits for the next
#            chunk: the run ends promptly, with rank 0's message and a non-zero status, and writes nothing
set -uo pipefail
seareq=$1 examples=$2 work=$3 case=$4
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
mpi=(mpirun --oversubscribe --bind-to none)
export SEAREQ_CACHE_DIR="$work/cache"  # check's stage cache: this test's own
source "$here/same_files.sh"

case $case in
files)
  # The paper study (N = 300: two chunks of stages 2-3, two of round I, frontier lines).
  "$seareq" run --quiet --threads 1 -o out >/dev/null || fail "run alone"
  mv out alone
  "$seareq" check "$examples/actuators/physical-paper-point.toml" --threads 1 --no-cache -o check >/dev/null
  [ -f check/check.json ] || fail "check alone wrote no check.json"
  mv check check-alone
  "$seareq" converge --n 16,24 --replicates 2 --threads 1 -o conv >/dev/null || fail "converge alone"
  mv conv conv-alone
  for k in 1 2 3; do
    threads=$(( k == 2 ? 2 : 1 ))
    "${mpi[@]}" -n $k "$seareq" run --quiet --threads $threads -o out >stdout.txt 2>stderr.txt || fail "run with $k ranks: $(cat stderr.txt)"
    [ "$(grep -c '^results: ' stdout.txt)" = 1 ] || fail "$k ranks: the summary is not printed once: $(cat stdout.txt)"
    grep -q "\"ranks\": $k" out/manifest.json || fail "$k ranks: the manifest does not say ranks $k"
    same_files alone out && mv out ranks-$k
  done
  # check with 3 ranks (81 gaits: an uneven split), converge with 2 (four small studies, one after the other).
  # The first fills the stage cache (rank 0's), the second takes stages 1-3 and the threshold from it.
  for pass in computed cached; do
    "${mpi[@]}" -n 3 "$seareq" check "$examples/actuators/physical-paper-point.toml" --threads 1 --timings -o check >stdout.txt 2>&1
    [ "$(grep -c '^threshold: ' stdout.txt)" = 1 ] || fail "check with 3 ranks: the verdict is not printed once: $(cat stdout.txt)"
    if [ $pass = cached ]; then
      grep -q '^stage cache: 4 chunks found, 0 stored' stdout.txt || fail "check with 3 ranks: the cache was not read: $(cat stdout.txt)"
    fi
    same_files check-alone check && rm -rf check
  done
  "${mpi[@]}" -n 2 "$seareq" converge --n 16,24 --replicates 2 --threads 1 -o conv >/dev/null 2>stderr.txt || fail "converge with 2 ranks: $(cat stderr.txt)"
  same_files conv-alone conv
  ;;
error)
  printf '[sampling]\nn = 1\n' > bad.toml
  "$seareq" run bad.toml -o out >/dev/null 2>alone.txt
  [ $? = 2 ] || fail "alone: a bad config does not exit 2"
  "${mpi[@]}" -n 3 "$seareq" run bad.toml -o out >stdout.txt 2>stderr.txt
  status=$?
  [ $status = 2 ] || fail "3 ranks: a bad config exits $status, not 2"
  message=$(head -1 alone.txt)
  [ -n "$message" ] || fail "alone: no message"
  [ "$(grep -cF -- "$message" stderr.txt)" = 1 ] || fail "3 ranks: the message is not printed once: $(cat stderr.txt)"
  [ ! -s stdout.txt ] || fail "3 ranks: a bad config printed on stdout: $(cat stdout.txt)"
  [ ! -e out ] || fail "3 ranks: a bad config wrote $work/out"
  for words in "--help" "run --help" "--version"; do
    "${mpi[@]}" -n 3 "$seareq" $words >stdout.txt 2>stderr.txt || fail "3 ranks: $words exits non-zero"
    "$seareq" $words >alone.txt
    cmp -s alone.txt stdout.txt || fail "3 ranks: $words is not printed once as alone: $(cat stdout.txt)"
  done
  ;;
dies)
  # Rank 1 is killed (SIGKILL) two seconds in, while the fine round I keeps both ranks busy for longer.
  cat > rank.sh <<SCRIPT
#!/usr/bin/env bash
if [ "\$OMPI_COMM_WORLD_RANK" = 1 ]; then exec timeout -s KILL 2 "$seareq" run "$examples/fine-round-I.toml" --quiet --threads 1 -o out; fi
exec "$seareq" run "$examples/fine-round-I.toml" --quiet --threads 1 -o out
SCRIPT
  chmod +x rank.sh
  "${mpi[@]}" -n 2 ./rank.sh >stdout.txt 2>stderr.txt
  status=$?
  [ $status != 0 ] || fail "a killed rank: the run exits 0"
  grep -qi "rank 1" stderr.txt || fail "a killed rank: no message names rank 1: $(cat stderr.txt)"
  [ ! -e out ] || fail "a killed rank: $work/out was written"
  # mpirun kills rank 0 too, so its staging directory (.out.seareq-staging-*) may stay behind: the next run on
  # out removes it (io/transaction.cpp, tested in tests/apps/transaction_cli_test.cpp).
  ;;
resume)
  config=$examples/fine-round-I.toml
  "$seareq" run "$config" --quiet --threads 1 -o out >/dev/null || fail "run alone"
  mv out alone
  "${mpi[@]}" -n 2 "$seareq" run "$config" --quiet --threads 1 -o out >/dev/null 2>stderr.txt &
  pid=$!
  for _ in $(seq 600); do  # until the journal holds more than the design, at most 60 s
    [ "$(stat -c %s out.journal.sqlite-wal 2>/dev/null || echo 0)" -gt 100000 ] && break
    sleep 0.1
  done
  ranks=$(pgrep -P $pid)
  [ -n "$ranks" ] || fail "no rank processes under mpirun $pid"
  kill -9 $ranks  # as a node failure would
  wait $pid
  [ ! -e out ] || fail "a killed run wrote out"
  [ -e out.journal.sqlite ] || fail "a killed run left no journal"
  "${mpi[@]}" -n 3 "$seareq" run "$config" --quiet --threads 1 -o out --resume >/dev/null 2>stderr.txt ||
    fail "the resume with 3 ranks: $(cat stderr.txt)"
  same_files alone out
  [ ! -e out.journal.sqlite ] || fail "the finished resume left its journal"
  ;;
alone)
  cat > rank.sh <<SCRIPT
#!/usr/bin/env bash
if [ "\$OMPI_COMM_WORLD_RANK" = 0 ]; then ulimit -f 256; fi  # 256 KiB: the journal's first chunks fit, later ones not
exec "$seareq" run "$examples/fine-round-I.toml" --quiet --threads 1 -o out
SCRIPT
  chmod +x rank.sh
  timeout 120 "${mpi[@]}" -n 2 ./rank.sh >stdout.txt 2>stderr.txt
  status=$?
  [ $status != 124 ] || fail "a failure on rank 0 alone: the other rank hangs (killed after 120 s)"
  [ $status != 0 ] || fail "a failure on rank 0 alone: the run exits 0"
  grep -q "^seareq: rank 0 of 2: cannot write the journal" stderr.txt ||
    fail "a failure on rank 0 alone: no message names rank 0 and the journal: $(cat stderr.txt)"
  [ ! -e out ] || fail "a failure on rank 0 alone: $work/out was written"
  ;;
keys | legs)
  small=$here/../data/runs/$([ $case = keys ] && echo key-axis || echo leg-design).toml
  pattern=$([ $case = keys ] && echo 'round T frontier%' || echo 'round legs leg 1: %')
  "$seareq" run "$small" --quiet --threads 1 -o out >/dev/null 2>&1 || fail "run alone"
  mv out alone
  "${mpi[@]}" -n 2 "$seareq" run "$small" --quiet --threads 1 -o out >/dev/null 2>stderr.txt ||
    fail "run with 2 ranks: $(cat stderr.txt)"
  same_files alone out
  kill_at_stage_and_resume "$pattern" "${mpi[@]}" -n 2 "$seareq" run "$small" --quiet --threads 1 -o out
  same_files alone out
  [ ! -e out.journal.sqlite ] || fail "the finished resume left its journal"
  ;;
signal)
  config=$examples/fine-round-I.toml
  "$seareq" run "$config" --quiet --threads 1 -o out >/dev/null || fail "run alone"
  mv out alone
  # Each rank notes its seareq's pid and exit status; mpirun must not end the ranks when the first one exits.
  cat > rank.sh <<SCRIPT
#!/usr/bin/env bash
"$seareq" run "$config" --quiet --threads 1 -o out &
echo \$! > pid-\$OMPI_COMM_WORLD_RANK
wait \$!
status=\$?
echo \$status > status-\$OMPI_COMM_WORLD_RANK
exit \$status
SCRIPT
  chmod +x rank.sh
  "${mpi[@]}" --mca orte_abort_on_non_zero_status 0 -n 2 ./rank.sh >stdout.txt 2>stderr.txt &
  pid=$!
  until_journal_holds out.journal.sqlite 'round I' $pid || fail "the run ended before round I was journalled"
  kill -TERM "$(cat pid-0)"
  wait $pid
  for r in 0 1; do
    [ "$(cat status-$r 2>/dev/null)" = 143 ] || fail "SIGTERM to rank 0: rank $r exits $(cat status-$r 2>/dev/null), not 143"
  done
  [ "$(grep -c 'stopped by SIGTERM' stderr.txt)" = 1 ] || fail "SIGTERM to rank 0: not said once: $(cat stderr.txt)"
  [ ! -e out ] || fail "SIGTERM to rank 0: results were written"
  "${mpi[@]}" -n 2 "$seareq" run "$config" --quiet --threads 1 -o out --resume >/dev/null 2>stderr.txt ||
    fail "the resume: $(cat stderr.txt)"
  same_files alone out
  ;;
*) fail "unknown case $case" ;;
esac
[ $failures = 0 ] && echo "ok: $case"
exit $((failures > 0))
