#!/bin/bash
# A seareq study on a Slurm cluster: 4 nodes × 1 rank, each rank running oneTBB threads on its node's cores.
# Submit from the directory that holds the config:  sbatch examples/slurm/study.sbatch examples/paper.toml
# Every stage's trials are split across the ranks by index and gathered in index order, so the results are
# byte for byte those of `seareq run` on one machine; rank 0 alone prints and writes them (into -o below).
# If the job is killed (time limit, pre-emption), submit it again: --resume takes the finished chunks from
# the journal beside the results (results/<job name>.journal.sqlite) and the files end as an uninterrupted
# run's. A resume with another config is refused.
#SBATCH --job-name=seareq-study
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=1          # one rank per node ...
#SBATCH --cpus-per-task=32           # ... with this many threads (set to the nodes' cores)
#SBATCH --time=02:00:00
#SBATCH --signal=B:TERM@120          # SIGTERM two minutes before the limit: the run stops at a chunk
#SBATCH --output=%x-%j.log
set -euo pipefail
config=${1:?usage: sbatch study.sbatch CONFIG.toml}
out=results/${SLURM_JOB_NAME}
# A results directory's journal means an earlier job on it stopped: continue it, else start afresh.
resume=()
[ -e "${out}.journal.sqlite" ] && resume=(--resume)
# srun starts the ranks (seareq is built with SEAREQ_MPI against the cluster's MPI); `mpirun -n 4` in a
# salloc shell does the same. --threads 0 would take all the cores oneTBB sees; the allocation's are exact.
# srun must hand the ranks an MPI process manager (PMIx or PMI-2: add --mpi=pmix where the cluster's default is
# none): without one, every task is refused at once (exit 2, "MPI did not join them") instead of each running
# the whole study.
srun --cpu-bind=none seareq run "$config" -o "$out" --threads "${SLURM_CPUS_PER_TASK}" "${resume[@]}" &
pid=$!
trap 'kill -TERM $pid' TERM  # --signal's SIGTERM to srun, which passes it to every rank
wait $pid || wait $pid       # the first wait returns when the trap runs
