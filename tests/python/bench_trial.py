"""The binding's overhead: seareq.trial against the same trial in C++ (BM_Trial_WorkedExampleWithSea of
bench/trial_bench.cpp: io::run_trial then io::trial_json). Not a test (pytest collects test_*.py only):

    build/release/bench/seareq_bench --benchmark_filter=BM_Trial_ --benchmark_repetitions=5
    PYTHONPATH=build/release/python /usr/bin/python3 tests/python/bench_trial.py

Prints the median over repetitions of the time per call [µs], for seareq.trial alone and with the report and
trajectories converted (trial.json, ideal_trajectory, sea_trajectory), and the CPU time per call.
"""

import statistics
import time

import seareq

ARGS = dict(l0_m=0.363, u_m_s=1.95, v_m_s=0.08, theta0_deg=35.9, sea={"wn_hz": 35, "xi": 0.65, "ks": 100, "rho": 5})


def per_call_us(work, calls=200, repetitions=7):
    wall, cpu = [], []
    for _ in range(repetitions):
        w0, c0 = time.perf_counter(), time.process_time()
        for _ in range(calls):
            work()
        wall.append((time.perf_counter() - w0) / calls * 1e6)
        cpu.append((time.process_time() - c0) / calls * 1e6)
    return statistics.median(wall), statistics.median(cpu)


def main():
    config = seareq.Config.default()
    per_call_us(lambda: seareq.trial(config, **ARGS), calls=20, repetitions=1)  # warm
    only = per_call_us(lambda: seareq.trial(config, **ARGS))

    def converted():
        t = seareq.trial(config, **ARGS)
        return t.json, t.ideal_trajectory, t.sea_trajectory

    full = per_call_us(converted)
    print(f"seareq.trial                    {only[0]:9.1f} us wall  {only[1]:9.1f} us CPU")
    print(f"  with .json and trajectories   {full[0]:9.1f} us wall  {full[1]:9.1f} us CPU")


if __name__ == "__main__":
    main()
