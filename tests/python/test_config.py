"""seareq.Config: the same TOML, the same checks and the same messages as `seareq config`."""

import copy
import pickle
import tomllib

import pytest

import seareq


def without_comments(toml_text):
    """The TOML's lines that are not comments (`seareq config` may annotate its output with comments)."""
    lines = [line for line in toml_text.splitlines() if not line.lstrip().startswith("#")]
    while lines and not lines[-1].strip():  # the blank line before the annotation
        lines.pop()
    return lines


def cli_lines(stderr):
    """The command line's error lines without their "seareq: " prefix."""
    return [line.removeprefix("seareq: ") for line in stderr.splitlines()]


def test_default_is_the_command_lines_default(cli):
    out = cli("config", "--defaults")
    assert out.returncode == 0
    assert without_comments(seareq.Config.default().to_toml()) == without_comments(out.stdout)
    assert seareq.Config() == seareq.Config.default()


def test_load_resolves_a_file_as_the_command_line_does(cli, tmp_path):
    path = tmp_path / "study.toml"
    path.write_text('[sampling]\nn = 40\nseed = 7\n\n[robot]\nbody_mass_kg = 4.5\n')
    out = cli("config", path)
    assert out.returncode == 0
    assert without_comments(seareq.Config.load(path).to_toml()) == without_comments(out.stdout)
    assert seareq.Config.load(str(path)) == seareq.Config.from_toml(path.read_text())


def test_to_toml_round_trips():
    config = seareq.Config.default()
    config["robot.body_mass_kg"] = 0.1 + 0.2  # not a short decimal
    assert seareq.Config.from_toml(config.to_toml()) == config
    assert seareq.Config.from_toml(config.to_toml())["robot.body_mass_kg"] == 0.1 + 0.2


def test_a_bad_file_raises_the_command_lines_messages(cli, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('[sampling]\nn = 0\nmethod = "halton"\n\n[robot]\nmass = 3\n')
    out = cli("config", path)
    assert out.returncode == 2
    with pytest.raises(seareq.InputError) as error:
        seareq.Config.load(path)
    assert str(error.value).splitlines() == cli_lines(out.stderr)
    assert len(str(error.value).splitlines()) == 3  # every problem, one line each
    assert isinstance(error.value, ValueError)


def test_from_toml_names_its_source():
    with pytest.raises(seareq.InputError, match=r"^notebook:2:5: key 'sampling.n'"):
        seareq.Config.from_toml("[sampling]\nn = -3\n", source="notebook")


def test_unreadable_file(cli, tmp_path):
    missing = tmp_path / "missing.toml"
    with pytest.raises(seareq.InputError) as error:
        seareq.Config.load(missing)
    assert str(error.value).splitlines() == cli_lines(cli("config", missing).stderr)


def test_item_access_reads_the_written_toml():
    config = seareq.Config.default()
    written = tomllib.loads(config.to_toml())
    assert config["sampling.n"] == written["sampling"]["n"]
    assert config["robot.links"][0]["mass_kg"] == written["robot"]["links"][0]["mass_kg"]
    assert config["robot.links[2].length_m"] == written["robot"]["links"][2]["length_m"]
    assert config["rounds"] == written["rounds"]
    assert config["slip.box.l0_m"] == written["slip"]["box"]["l0_m"]
    assert "sampling.n" in config and "sampling.nope" not in config
    with pytest.raises(KeyError):
        config["sampling.nope"]
    with pytest.raises(KeyError):
        config["robot.links[3].mass_kg"]


def test_item_assignment_changes_what_runs():
    config = seareq.Config.default()
    config["sampling.n"] = 500
    config["robot.links[0].mass_kg"] = 0.25
    config["sampling.method"] = "lhs"
    config["slip.box.u_m_s"] = [1.0, 2.0]
    written = tomllib.loads(config.to_toml())
    assert written["sampling"]["n"] == 500
    assert written["robot"]["links"][0]["mass_kg"] == 0.25
    assert written["sampling"]["method"] == "lhs"
    assert written["slip"]["box"]["u_m_s"] == [1.0, 2.0]
    links = config["robot.links"]
    links[1]["mass_kg"] = 0.5
    config["robot.links"] = links
    assert config["robot.links"][1]["mass_kg"] == 0.5


def test_a_bad_assignment_raises_the_loaders_message_and_changes_nothing(cli, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[sampling]\nn = 0\n")
    (line,) = cli_lines(cli("config", path).stderr)
    config = seareq.Config.default()
    with pytest.raises(seareq.InputError) as error:
        config["sampling.n"] = 0
    assert str(error.value) == line[line.index("key '"):]  # the same message, without a position in a file
    assert config == seareq.Config.default()
    with pytest.raises(seareq.InputError, match="key 'sampling.nope': unknown key"):
        config["sampling.nope"] = 1
    with pytest.raises(TypeError):
        config["sampling.n"] = object()


def test_copies_are_independent():
    config = seareq.Config.default()
    for other in (config.copy(), copy.copy(config), copy.deepcopy(config), pickle.loads(pickle.dumps(config))):
        assert other == config
        other["sampling.n"] = 50
        assert config["sampling.n"] == 300
