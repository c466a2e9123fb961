"""seareq.Config: the same TOML, the same checks and the same messages as `seareq config`."""

import copy
import pickle
import tomllib

import numpy as np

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
    assert config.to_python() == written  # every key, table and table array, as the TOML writer writes them
    assert config["sampling.n"] == written["sampling"]["n"]
    assert config["robot.links"][0]["mass_kg"] == written["robot"]["links"][0]["mass_kg"]
    assert config["robot.links[2].length_m"] == written["robot"]["links"][2]["length_m"]
    assert config["robot.links"][-1]["length_m"] == written["robot"]["links"][2]["length_m"]
    assert config["rounds"] == written["rounds"] and len(config["rounds"]) == len(written["rounds"])
    assert config["slip.box.l0_m"] == written["slip"]["box"]["l0_m"]
    assert config["slip"]["box"] == written["slip"]["box"] and dict(config["slip.box"]) == written["slip"]["box"]
    assert list(config["sampling"]) == list(written["sampling"])  # in file order
    assert config["rounds[0].fixed.xi"] is None  # swept in round I: no fixed value
    assert "sampling.n" in config and "robot.links[2]" in config
    assert "sampling.nope" not in config and "robot.links[3]" not in config


def test_a_path_that_names_nothing_is_a_key_error_with_the_loaders_message(cli, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("[sampling]\nnope = 1\n")
    (line,) = cli_lines(cli("config", path).stderr)
    config = seareq.Config.default()
    for action in (lambda: config["sampling.nope"], lambda: config.__setitem__("sampling.nope", 1),
                   lambda: config["sampling"]["nope"]):
        with pytest.raises(seareq.ConfigKeyError) as error:
            action()
        assert str(error.value) == line[line.index("key '"):]
        assert isinstance(error.value, KeyError) and isinstance(error.value, seareq.InputError)
    with pytest.raises(seareq.ConfigKeyError, match=r"^key 'robot.links\[3\]': no such element; expected an index below 3"):
        config["robot.links[3].mass_kg"]
    with pytest.raises(IndexError):
        config["robot.links"][3]


def test_item_assignment_changes_the_config():
    config = seareq.Config.default()
    config["sampling.n"] = 500
    config["robot.links"][0]["mass_kg"] = 2.0  # through the views: a nested element
    config["robot.links[1].length_m"] = 0.26
    config["sampling.method"] = "lhs"
    config["slip.box.u_m_s"] = (1.0, 2.0)
    config["slip"]["box"]["v_m_s"] = [-0.5, 0.5]
    config["robot.body_mass_kg"] = np.float64(4.5)  # numpy scalars are their Python values
    config["sampling.seed"] = np.int64(7)
    written = tomllib.loads(config.to_toml())
    assert written["sampling"]["n"] == 500 and written["sampling"]["seed"] == 7
    assert written["robot"]["links"][0]["mass_kg"] == 2.0
    assert written["robot"]["links"][1]["length_m"] == 0.26
    assert written["robot"]["body_mass_kg"] == 4.5
    assert written["sampling"]["method"] == "lhs"
    assert written["slip"]["box"]["u_m_s"] == [1.0, 2.0] and written["slip"]["box"]["v_m_s"] == [-0.5, 0.5]
    # The link's derived inertia follows its new mass, as when a file sets it.
    from_file = seareq.Config.from_toml(config.to_toml())
    assert from_file == config and config["robot.links[0].inertia_kg_m2"] == from_file["robot.links[0].inertia_kg_m2"]


def test_views_are_live_and_snapshots_are_not():
    config = seareq.Config.default()
    links, snapshot = config["robot.links"], config["robot.links"].to_python()
    config["robot.links[1].mass_kg"] = 0.55
    assert links[1]["mass_kg"] == 0.55 and snapshot[1]["mass_kg"] != 0.55
    snapshot[1]["mass_kg"] = 0.75  # a plain dict: nothing changes until it is assigned
    assert config["robot.links[1].mass_kg"] == 0.55
    config["robot.links"] = snapshot
    assert config["robot.links[1].mass_kg"] == 0.75


def test_tables_and_arrays_take_dicts_and_lists():
    config = seareq.Config.default()
    config["slip.box"] = {"u_m_s": [1.0, 2.0], "theta0_deg": [20.0, 30.0]}  # the keys it names; others stay
    assert config["slip.box.u_m_s"] == [1.0, 2.0] and config["slip.box.theta0_deg"] == [20.0, 30.0]
    assert config["slip.box.l0_m"] == seareq.Config.default()["slip.box.l0_m"]
    first = config["rounds"][0].to_python()
    config["rounds"] = [first]  # a new number of entries, as a file with one [[rounds]]
    assert len(config["rounds"]) == 1 and config["rounds"][0] == first
    assert seareq.Config.from_toml(config.to_toml()) == config


# Each bad value, and the file that gives the command line the same value.
BAD = [
    ("sampling.n", 0, "[sampling]\nn = 0\n"),
    ("sampling.n", 2.5, "[sampling]\nn = 2.5\n"),
    ("sampling.n", "many", '[sampling]\nn = "many"\n'),
    ("sampling.method", "halton", '[sampling]\nmethod = "halton"\n'),
    ("robot.links[0].mass_kg", -1.0, "[[robot.links]]\nlength_m = 0.1\nmass_kg = -1.0\n"
                                     "[[robot.links]]\nlength_m = 0.25\nmass_kg = 0.5\n"
                                     "[[robot.links]]\nlength_m = 0.25\nmass_kg = 0.5\n"),
    ("slip.box.u_m_s", [2.0, 1.0], "[slip.box]\nu_m_s = [2.0, 1.0]\n"),
    ("slip.box.u_m_s", [1.0, 2.0, 3.0], "[slip.box]\nu_m_s = [1.0, 2.0, 3.0]\n"),
    ("slip.box.u_m_s", [1.0, "fast"], '[slip.box]\nu_m_s = [1.0, "fast"]\n'),
    ("slip.box.u_m_s", 1.0, "[slip.box]\nu_m_s = 1.0\n"),
    ("slip.box.u_m_s", {"min": 1.0}, "[slip.box]\nu_m_s = { min = 1.0 }\n"),
    ("sampling.n", {"a": 1}, "[sampling]\nn = { a = 1 }\n"),
    ("sampling.n", [1, 2], "[sampling]\nn = [1, 2]\n"),
    ("slip.box", 3, "[slip]\nbox = 3\n"),
    ("robot.links", [{"length_m": 0.1, "mass_kg": 0.5}] * 4,  # two or three links make a leg (issue 14)
     "[[robot.links]]\nlength_m = 0.1\nmass_kg = 0.5\n" * 4),
    ("integration.initial_step_s", 0.05, "[integration]\ninitial_step_s = 0.05\n"),
]


@pytest.mark.parametrize("key, value, toml", BAD, ids=[f"{k}={v!r}" for k, v, _ in BAD])
def test_a_bad_assignment_raises_the_loaders_message_and_changes_nothing(cli, tmp_path, key, value, toml):
    path = tmp_path / "bad.toml"
    path.write_text(toml)
    out = cli("config", path)
    assert out.returncode == 2
    expected = [line[line.index("key '"):] for line in cli_lines(out.stderr)]  # without the position in a file
    config = seareq.Config.default()
    with pytest.raises(seareq.InputError) as error:
        config[key] = value
    assert str(error.value).splitlines() == expected
    assert isinstance(error.value, ValueError) and not isinstance(error.value, KeyError)
    assert config == seareq.Config.default()


def test_values_python_cannot_put_in_a_config():
    config = seareq.Config.default()
    with pytest.raises(TypeError):
        config["sampling.n"] = object()
    with pytest.raises(seareq.InputError, match=r"^key 'robot.links\[0\]': an integer is not a table; expected a table"):
        config["robot.links"] = [1, 2, 3]
    assert config == seareq.Config.default()


def test_copies_are_independent():
    config = seareq.Config.default()
    for other in (config.copy(), copy.copy(config), copy.deepcopy(config), pickle.loads(pickle.dumps(config))):
        assert other == config
        other["sampling.n"] = 50
        assert config["sampling.n"] == 300
