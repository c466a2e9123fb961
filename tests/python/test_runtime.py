"""How the binding behaves as a Python citizen: the GIL is released while C++ runs (run, trial, check), Ctrl-C interrupts a run
or a check within a second, and repeated trials do not leak."""

import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import threading
import time

import seareq
from conftest import small_config

PAPER_POINT = pathlib.Path(__file__).resolve().parents[2] / "examples" / "actuators" / "paper-point.toml"
LEG_OK = dict(l0_m=0.363, u_m_s=1.95, v_m_s=0.08, theta0_deg=35.9)


def count_while(work):
    """How often a Python thread looped while work() ran in this one, and how long work() took [s].

    The switch interval is made long (0.1 s): a call that held the GIL would then starve the other thread for
    its whole length, so the count tells whether the C++ work released the GIL."""
    count, stop = [0], threading.Event()

    def spin():
        while not stop.is_set():
            count[0] += 1

    interval = sys.getswitchinterval()
    sys.setswitchinterval(0.1)
    thread = threading.Thread(target=spin)
    try:
        thread.start()
        time.sleep(0.05)
        before = count[0]
        start = time.perf_counter()
        work()
        elapsed = time.perf_counter() - start
        during = count[0] - before
    finally:
        stop.set()
        thread.join()
        sys.setswitchinterval(interval)
    return during, elapsed


def repeat_for(seconds, work):
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        work()


def test_run_and_trial_release_the_gil():
    baseline, spin_s = count_while(lambda: time.sleep(0.3))  # sleep releases the GIL: the free-running rate
    rate = baseline / spin_s
    during, elapsed = count_while(lambda: seareq.run(small_config(n=60)))
    assert during > 0.2 * rate * elapsed, (during, rate, elapsed)
    config = seareq.Config.default()
    # Ten trials take ~8 ms, too short for the spinning thread to be scheduled on a loaded machine: repeat them
    # for a third of a second.
    during, elapsed = count_while(lambda: repeat_for(0.3, lambda: seareq.trial(config, **LEG_OK)))
    assert during > 0.2 * rate * elapsed, (during, rate, elapsed)
    during, elapsed = count_while(lambda: seareq.check(PAPER_POINT, config=small_config(n=60)))
    assert during > 0.2 * rate * elapsed, (during, rate, elapsed)


def assert_ctrl_c_interrupts_within_a_second(call, wait_s):
    """Runs `call` (Python source using `config`, a 5000-gait study: tens of seconds) in a fresh interpreter,
    sends SIGINT `wait_s` after it prints "started", and checks KeyboardInterrupt arrived within a second."""
    script = textwrap.dedent("""
        import sys, time, seareq
        config = seareq.Config.default()
        config["sampling.method"] = "lhs"
        config["sampling.n"] = 5000
        started = []
        def progress(stage, done, total):
            if not started:  # once: the next line the test reads must be the interruption's
                started.append(True)
                print("started", flush=True)
        try:
            CALL
        except KeyboardInterrupt:
            print("interrupted", time.monotonic(), flush=True)
            sys.exit(0)
        print("finished", flush=True)
        sys.exit(1)
    """).replace("CALL", call)
    process = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=os.environ)
    assert process.stdout.readline().strip() == "started"
    time.sleep(wait_s)
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    line = process.stdout.readline().split()
    process.wait(timeout=10)
    assert line[0] == "interrupted" and process.returncode == 0
    assert float(line[1]) - sent < 1.0


def test_ctrl_c_interrupts_a_run_within_a_second():
    assert_ctrl_c_interrupts_within_a_second("seareq.run(config, progress=progress)", 0.2)


def test_ctrl_c_interrupts_a_check_within_a_second():
    # check has no progress: "started" is printed just before it; 1 s later it is inside stages 1-3 or the gaits,
    # all of which poll the cancel flag.
    assert_ctrl_c_interrupts_within_a_second(
        f"progress(0, 0, 0); seareq.check({str(PAPER_POINT)!r}, config=config)", 1.0)


def rss_kb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def test_no_leak_over_1000_trials():
    config = seareq.Config.default()

    def trials(n):
        for _ in range(n):
            t = seareq.trial(config, **LEG_OK, sea={"wn_hz": 35, "xi": 0.65, "ks": 100, "rho": 5})
            t.json, t.ideal_trajectory["torque_nm"], t.sea_trajectory["hip_y_m"]  # every conversion, dropped

    trials(100)  # allocator and caches warm
    before = rss_kb()
    trials(1000)
    grown = rss_kb() - before
    # One Trial holds about 40 kB (200 instants of the ideal and the SEA leg): a leak would grow ~40 MB.
    assert grown < 2000, f"RSS grew {grown} kB over 1000 trials"
