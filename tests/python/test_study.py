"""seareq.run: the files and tables of `seareq run`, bit for bit, for a small study."""

import json
import os
import subprocess
import sys
import threading

import numpy as np
import pandas as pd
import pytest

import seareq
from seareq import _tables
from conftest import small_config

# Files that record when and how long a run took: compared by their content without the times.
TIMED = {"manifest.json"}


@pytest.fixture(scope="module")
def small(tmp_path_factory, cli):
    """(config, the Study from Python, the directory `seareq run -o DIR` wrote for the same config file, DIR).

    The command line's directory is moved away from DIR, so that Python can write to the same DIR (config.toml
    and the manifest name the directory a run wrote to)."""
    root = tmp_path_factory.mktemp("small")
    config = small_config()
    (root / "study.toml").write_text(config.to_toml())
    out = cli("run", root / "study.toml", "-o", root / "run", "--quiet")
    assert out.returncode == 0, out.stderr
    (root / "run").rename(root / "cli")
    return config, seareq.run(seareq.Config.load(root / "study.toml")), root / "cli", root / "run"


def without_times(manifest):
    for key in ("start_utc", "end_utc", "threads"):
        manifest.pop(key)
    manifest["stages"] = [s["stage"] for s in manifest["stages"]]
    return manifest


def test_write_gives_the_command_lines_files(small):
    _, study, cli_dir, run_dir = small
    assert study.write(run_dir) == run_dir
    cli_files = sorted(p.name for p in cli_dir.iterdir())
    assert sorted(p.name for p in run_dir.iterdir()) == cli_files
    assert {"samples.csv", "round-I.csv", "requirements.json", "report.html", "config.toml"} <= set(cli_files)
    for name in cli_files:
        ours, theirs = (run_dir / name).read_bytes(), (cli_dir / name).read_bytes()
        if name in TIMED:
            assert without_times(json.loads(ours)) == without_times(json.loads(theirs))
        else:
            assert ours == theirs, name


def test_tables_are_the_files(small):
    _, study, cli_dir, _ = small
    samples = pd.read_csv(cli_dir / "samples.csv", float_precision="round_trip", keep_default_na=False, na_values=[""])
    pd.testing.assert_frame_equal(study.samples, samples, check_exact=True)
    assert list(study.rounds) == [r["name"] for r in study.requirements["rounds"] if r["ran"]]
    for name, frame in study.rounds.items():
        on_disk = pd.read_csv(cli_dir / f"round-{name}.csv", float_precision="round_trip")
        pd.testing.assert_frame_equal(frame, on_disk, check_exact=True)
    assert study.requirements == json.loads((cli_dir / "requirements.json").read_text())
    assert study.statement == study.requirements["statement"]
    assert study.config == small[0]


def test_without_pandas_tables_are_dicts_of_numpy_arrays(small, monkeypatch):
    study = small[1]
    monkeypatch.setattr(_tables, "_pd", None)
    samples = _tables.table(study._result.samples_csv())
    frame = study.samples
    assert list(samples) == list(frame.columns)
    assert samples["id"].dtype == np.int64 and np.array_equal(samples["id"], frame["id"].to_numpy())
    assert np.array_equal(samples["k_opt_n_per_m"], frame["k_opt_n_per_m"].to_numpy(), equal_nan=True)
    assert list(samples["slip_status"]) == list(frame["slip_status"])
    grid = _tables.table(study._result.round_csv("I"))
    assert np.array_equal(grid["rmse_m"], study.rounds["I"]["rmse_m"].to_numpy())


def test_progress_is_reported_from_the_calling_thread():
    calls = []
    seareq.run(small_config(), progress=lambda *a: calls.append((threading.get_ident(), *a)))
    assert {c[0] for c in calls} == {threading.get_ident()}
    stages = [c[1] for c in calls]
    assert stages[0] == "slip+ideal_leg" and "round I" in stages
    for stage in set(stages):
        last = [c for c in calls if c[1] == stage][-1]
        assert last[2] == last[3] > 0  # each stage ends with done == total


def test_an_exception_in_progress_stops_the_run():
    def fail(stage, done, total):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        seareq.run(small_config(), progress=fail)


def test_threads_are_checked():
    with pytest.raises(seareq.InputError, match="threads: 0 is not allowed"):
        seareq.run(small_config(), threads=0)
    one = seareq.run(small_config(), threads=1)
    assert one.requirements["requirements"]  # the small study sets requirements


def test_the_default_study_from_a_fresh_python_is_the_command_lines(cli, tmp_path):
    # The "done means": import seareq; seareq.run(seareq.Config.default()).requirements in a fresh
    # interpreter gives what `seareq run` (no config: the paper's study) writes to requirements.json.
    out = cli("run", "-o", tmp_path / "cli", "--quiet")
    assert out.returncode == 0, out.stderr
    script = "import json, seareq; print(json.dumps(seareq.run(seareq.Config.default()).requirements))"
    fresh = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=os.environ)
    assert fresh.returncode == 0, fresh.stderr
    requirements = json.loads(fresh.stdout)
    assert requirements == json.loads((tmp_path / "cli" / "requirements.json").read_text())
    assert requirements["requirements"]["omega_n_hz"]["min"] > 0  # the study found its bound
