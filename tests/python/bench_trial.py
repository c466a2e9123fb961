"""The binding's overhead: seareq.trial against the same trial in C++ (BM_Trial_WorkedExampleWithSea of
bench/trial_bench.cpp: io::run_trial then io::trial_json, the paper's config, the detailed SEA leg with its
trajectory, exactly what seareq.trial runs). Not a test (pytest collects test_*.py only).

    PYTHONPATH=build/release/python /usr/bin/python3 tests/python/bench_trial.py \
        --bench build/release/bench/seareq_bench [--rounds 15]

Alternates the two, round by round (one C++ benchmark run, then 200 Python calls), so that both see the same
load, and prints per call [µs of CPU time] the minimum and the median over the rounds of each, and their
ratio: on a shared machine the minimum is the figure least disturbed by other work.

Both processes run with glibc's malloc thresholds fixed (GLIBC_TUNABLES below; --allocator default leaves
them): with its defaults, the C++ benchmark's otherwise empty heap is trimmed back to the kernel after every
trial and faulted in again on the next (about 35 page faults per trial, +60 % CPU time at load 17), which the
Python process, whose heap holds its objects above the trial's memory, never does. The figure is then glibc's
trimming, not the binding; with the thresholds fixed neither process faults and both run the same
instructions (callgrind: io::run_trial 5.607 M in C++, 5.617 M per call from Python). Without --bench it times
Python only. `--calls N --rounds 1` (without --bench) makes N calls and nothing else, for an instruction count
under valgrind --tool=callgrind (the method of bench/README.md).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import seareq

# Heap memory kept by the process (no trim below 256 MiB of free top) and no mmap for blocks below 32 MiB.
TUNABLES = "glibc.malloc.trim_threshold=268435456:glibc.malloc.mmap_threshold=33554432"
ARGS = dict(l0_m=0.363, u_m_s=1.95, v_m_s=0.08, theta0_deg=35.9, sea={"wn_hz": 35, "xi": 0.65, "ks": 100, "rho": 5})


def python_us(work, calls):
    """CPU time of this thread per call [µs] of `calls` calls of work() (Google Benchmark's CPU time is also
    the benchmark thread's)."""
    c0 = time.thread_time()
    for _ in range(calls):
        work()
    return (time.thread_time() - c0) / max(calls, 1) * 1e6


def cpp_us(bench):
    """CPU time per iteration [µs] of one run of the C++ benchmark (Google Benchmark's own count, ~0.2 s)."""
    out = subprocess.run([bench, "--benchmark_filter=^BM_Trial_WorkedExampleWithSea$", "--benchmark_format=json",
                          "--benchmark_min_time=0.2"], capture_output=True, text=True, check=True)
    (run,) = json.loads(out.stdout)["benchmarks"]
    assert run["time_unit"] == "us"
    return run["cpu_time"]


def summary(name, values):
    return f"{name:34s} min {min(values):8.1f} us   median {statistics.median(values):8.1f} us CPU per call"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench", help="the seareq_bench binary (build/release/bench/seareq_bench)")
    parser.add_argument("--rounds", type=int, default=15, help="alternations of the two")
    parser.add_argument("--calls", type=int, default=200, help="Python calls per round")
    parser.add_argument("--allocator", choices=["fixed", "default"], default="fixed",
                        help="glibc malloc thresholds: fixed (GLIBC_TUNABLES, for both processes) or glibc's")
    args = parser.parse_args()
    if args.allocator == "fixed" and os.environ.get("GLIBC_TUNABLES") != TUNABLES:
        # glibc reads its tunables at start-up: run again with them (the C++ benchmark inherits them).
        os.execve(sys.executable, [sys.executable, *sys.argv], dict(os.environ, GLIBC_TUNABLES=TUNABLES))

    config = seareq.Config.default()

    def converted():
        t = seareq.trial(config, **ARGS)
        return t.json, t.ideal_trajectory, t.sea_trajectory

    if args.rounds > 1:
        python_us(lambda: seareq.trial(config, **ARGS), 20)  # warm
    cpp, only, full = [], [], []
    for _ in range(args.rounds):
        if args.bench:
            cpp.append(cpp_us(args.bench))
        only.append(python_us(lambda: seareq.trial(config, **ARGS), args.calls))
        if args.rounds > 1:
            full.append(python_us(converted, args.calls))
    if args.rounds == 1:
        return
    if cpp:
        print(summary("C++ io::run_trial + trial_json", cpp))
    print(summary("seareq.trial", only))
    print(summary("  with .json and trajectories", full))
    if cpp:
        print(f"overhead of seareq.trial: {100 * (min(only) / min(cpp) - 1):+.1f} % (minima), "
              f"{100 * (statistics.median(only) / statistics.median(cpp) - 1):+.1f} % (medians)")


if __name__ == "__main__":
    main()
