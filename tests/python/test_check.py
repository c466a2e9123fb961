"""seareq.check: the files of `seareq check`, bit for bit, its verdict and its messages."""

import json
import pathlib

import pandas as pd
import pytest

import seareq
from conftest import small_config

ACTUATORS = pathlib.Path(__file__).resolve().parents[2] / "examples" / "actuators"
PAPER_POINT = ACTUATORS / "paper-point.toml"
# Far too slow a SEA for the task: the check fails (exit status 1 of the command line).
SLOW = {"all": {"model": "parametric", "omega_n_hz": 3.0, "xi": 0.65, "ks_nm_per_rad": 100.0, "rho_per_s": 5.0}}


@pytest.fixture(scope="module")
def study_toml(tmp_path_factory):
    path = tmp_path_factory.mktemp("check") / "study.toml"
    path.write_text(small_config().to_toml())
    return path


def cli_check(cli, tmp_path, actuator, study_toml, *extra):
    out = cli("check", actuator, study_toml, "-o", tmp_path / "cli", *extra)
    assert out.returncode in (0, 1), out.stderr
    return out, tmp_path / "cli"


def assert_same_files(check, cli_dir, tmp_path):
    ours = check.write(tmp_path / "py")
    # The CLI writes its directory as a transaction, with seareq's marker.
    assert sorted(p.name for p in cli_dir.iterdir()) == [".seareq-results", "check.csv", "check.html", "check.json"]
    for name in ("check.json", "check.csv"):
        assert (pathlib.Path(ours) / name).read_bytes() == (cli_dir / name).read_bytes(), name
    # check.html names the inputs as each was given (Python has no config file name): the rest is the same page.
    page = (pathlib.Path(ours) / "check.html").read_text(encoding="utf-8")
    cli_page = (cli_dir / "check.html").read_text(encoding="utf-8")
    assert page[page.index('<p id="verdict"'):] == cli_page[cli_page.index('<p id="verdict"'):]


def test_the_files_are_the_command_lines(cli, tmp_path, study_toml):
    out, cli_dir = cli_check(cli, tmp_path, PAPER_POINT, study_toml)
    check = seareq.check(PAPER_POINT, config=seareq.Config.load(study_toml))
    assert_same_files(check, cli_dir, tmp_path)
    assert check.passed == (out.returncode == 0)
    assert check.verdict in out.stdout.splitlines()
    assert f"threshold: {check.threshold_source}" in out.stdout.splitlines()


def test_what_it_says_is_what_the_files_say(cli, tmp_path, study_toml):
    _, cli_dir = cli_check(cli, tmp_path, PAPER_POINT, study_toml)
    check = seareq.check(str(PAPER_POINT), config=seareq.Config.load(study_toml), threads=1)
    on_disk = json.loads((cli_dir / "check.json").read_text())
    assert check.json == on_disk
    assert (check.passed, check.verdict, check.threshold_m, check.pooled_rmse_m) == (
        on_disk["pass"], on_disk["verdict"], on_disk["threshold_m"], on_disk["pooled_rmse_m"])
    csv = pd.read_csv(cli_dir / "check.csv", float_precision="round_trip", keep_default_na=False, na_values=[""])
    pd.testing.assert_frame_equal(check.gaits, csv, check_exact=True)
    assert len(check.gaits) == on_disk["gaits"]["checked"] > 0


def test_a_failing_actuator_given_as_a_dict(cli, tmp_path, study_toml):
    (tmp_path / "slow.toml").write_text(seareq._check._actuator_toml(SLOW))
    out, cli_dir = cli_check(cli, tmp_path, tmp_path / "slow.toml", study_toml)
    assert out.returncode == 1  # the actuator does not do the task
    check = seareq.check(SLOW, config=seareq.Config.load(study_toml))
    assert not check.passed
    assert_same_files(check, cli_dir, tmp_path)


def test_with_a_finished_study(cli, tmp_path, study_toml):
    run = tmp_path / "run"
    assert cli("run", study_toml, "-o", run, "--quiet").returncode in (0, 4)
    _, cli_dir = cli_check(cli, tmp_path, PAPER_POINT, study_toml, "--study", run)
    check = seareq.check(PAPER_POINT, config=seareq.Config.load(study_toml), study=run)
    assert_same_files(check, cli_dir, tmp_path)
    assert "margins" in check.json and check.threshold_source.startswith(f"study {run}")


def test_the_paper_study_by_default():
    # Config None is the paper's study: the same as passing it (compared on the threshold, which the paper's
    # first round sets; the whole check of the paper study takes a few tenths of a second).
    assert seareq.check(PAPER_POINT).json == seareq.check(PAPER_POINT, config=seareq.Config.default()).json


def cli_error(cli, tmp_path, *args):
    out = cli("check", *args, "-o", tmp_path / "never")
    assert out.returncode == 2 and not (tmp_path / "never").exists()
    return [line.removeprefix("seareq: ") for line in out.stderr.splitlines()]


def test_bad_input_raises_the_command_lines_messages(cli, tmp_path, study_toml):
    bad = tmp_path / "bad.toml"
    bad.write_text('[all]\nmodel = "parametric"\nomega_n_hz = -1.0\nxi = 0.65\nks_nm_per_rad = 100.0\n')
    for args, call in [
        ((bad,), lambda: seareq.check(bad)),
        ((tmp_path / "missing.toml",), lambda: seareq.check(tmp_path / "missing.toml")),
        ((PAPER_POINT, study_toml, "--study", tmp_path), lambda: seareq.check(PAPER_POINT, study=tmp_path)),
    ]:
        expected = cli_error(cli, tmp_path, *args)
        with pytest.raises(seareq.InputError) as error:
            call()
        assert str(error.value).splitlines() == [line.replace("--study", "study") for line in expected]
    with pytest.raises(seareq.InputError, match="threads: 0 is not allowed"):
        seareq.check(PAPER_POINT, threads=0)
    with pytest.raises(TypeError):
        seareq.check({"all": {"model": None}})


def test_the_stage_cache_gives_the_same_check(tmp_path, monkeypatch, study_toml):
    config = seareq.Config.load(study_toml)
    uncached = seareq.check(PAPER_POINT, config=config, cache=False)
    monkeypatch.setenv("SEAREQ_CACHE_DIR", str(tmp_path / "cache"))
    assert not (tmp_path / "cache").exists()
    seareq.check(PAPER_POINT, config=config, cache=False)
    assert not (tmp_path / "cache").exists(), "cache=False wrote a cache"
    first = seareq.check(PAPER_POINT, config=config)
    files = sorted(p.name for p in (tmp_path / "cache").iterdir() if p.suffix == ".sqlite")
    assert len(files) == 1 and files[0].startswith("check-"), files
    second = seareq.check(PAPER_POINT, config=config)  # its stages from the cache
    for check in (first, second):
        assert check.json == uncached.json
        pd.testing.assert_frame_equal(check.gaits, uncached.gaits, check_exact=True)


def test_write_is_a_transaction(cli, tmp_path, study_toml):
    """Check.write(dir) is `seareq check -o dir`'s transaction (the C++ ResultsTransaction): it replaces its own
    earlier files whole, refuses a directory that is not its own before writing anything, refuses one another
    seareq command holds, and a write that fails leaves dir as it was (it wrote the files one by one into dir)."""
    import fcntl
    import resource
    import signal

    config = seareq.Config.load(study_toml)
    passing, failing = seareq.check(PAPER_POINT, config=config), seareq.check(SLOW, config=config)
    out = tmp_path / "out"
    names = [".seareq-results", "check.csv", "check.html", "check.json"]

    def snapshot():
        return {p.name: p.read_bytes() for p in out.iterdir()}

    def leftovers():
        return [p.name for p in tmp_path.iterdir() if "seareq-staging" in p.name or "seareq-old" in p.name]

    assert passing.write(out) == out
    assert sorted(snapshot()) == names
    (out / "notes.txt").write_text("mine")  # a user's file beside seareq's: kept
    failing.write(out)
    assert sorted(snapshot()) == sorted(names + ["notes.txt"])
    assert (out / "check.json").read_text() == failing._result.json_text
    before = snapshot()

    # A full disk: RLIMIT_FSIZE below check.html's size (SIGXFSZ ignored: write() fails with EFBIG instead).
    old_handler = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    soft, hard = resource.getrlimit(resource.RLIMIT_FSIZE)
    resource.setrlimit(resource.RLIMIT_FSIZE, (len(passing._result.csv_text) + 1, hard))
    try:
        with pytest.raises(RuntimeError, match="cannot write"):
            passing.write(out)
    finally:
        resource.setrlimit(resource.RLIMIT_FSIZE, (soft, hard))
        signal.signal(signal.SIGXFSZ, old_handler)
    assert snapshot() == before, "a failed write changed the directory"
    assert leftovers() == []

    # Another seareq command writing dir (it holds the lock beside it): refused at once, dir as it was.
    with open(tmp_path / ".out.seareq-lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        with pytest.raises(RuntimeError, match="another seareq command"):
            passing.write(out)
    assert snapshot() == before

    # Not check's directory: other programs' files, a file, a run's results. InputError, nothing written.
    theirs = tmp_path / "theirs"
    theirs.mkdir()
    (theirs / "thesis.tex").write_text("precious")
    with pytest.raises(seareq.InputError, match="seareq does not touch other programs' files"):
        passing.write(theirs)
    assert [p.name for p in theirs.iterdir()] == ["thesis.tex"]
    (tmp_path / "a-file").write_text("x")
    with pytest.raises(seareq.InputError, match="not a directory"):
        passing.write(tmp_path / "a-file")
    run = tmp_path / "run"
    assert cli("run", study_toml, "-o", run, "--quiet").returncode in (0, 4)
    run_files = {p.name: p.read_bytes() for p in run.iterdir()}
    with pytest.raises(seareq.InputError, match="another seareq command's results"):
        passing.write(run)
    assert {p.name: p.read_bytes() for p in run.iterdir()} == run_files
    assert leftovers() == []
