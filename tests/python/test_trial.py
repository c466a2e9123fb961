"""seareq.trial: the JSON and trajectory of `seareq trial`, bit for bit, and its checks and messages."""

import gc
import json

import numpy as np
import pytest

import seareq

# The worked examples of docs/method.md §3-5 (as tests/apps/trial_cli_test.cpp runs them).
CASES = {
    "unreachable": dict(l0_m=0.375, u_m_s=2.25, v_m_s=-0.6, theta0_deg=40),
    "leg_ok": dict(l0_m=0.363, u_m_s=1.95, v_m_s=0.08, theta0_deg=35.9),
    "no_symmetric_k": dict(l0_m=0.375, u_m_s=1.5, v_m_s=-1.75, theta0_deg=45),
}
SEA = {"wn_hz": 35, "xi": 0.65, "ks": 100, "rho": 5}
SEA_SPEC = "wn_hz=35,xi=0.65,ks=100,rho=5"


def cli_args(case):
    return ["--l0", case["l0_m"], "--u", case["u_m_s"], "--v", case["v_m_s"], "--theta0-deg", case["theta0_deg"]]


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("with_sea", [False, True])
def test_report_and_trajectory_are_the_command_lines(cli, tmp_path, name, with_sea):
    case = CASES[name]
    csv_path = tmp_path / "trajectory.csv"
    out = cli("trial", *cli_args(case), *(["--sea", SEA_SPEC] if with_sea else []), "--trajectory", csv_path)
    assert out.returncode == 0, out.stderr
    trial = seareq.trial(seareq.Config.default(), **case, sea=SEA if with_sea else None)
    assert trial.to_json() + "\n" == out.stdout
    assert trial.json == json.loads(out.stdout)
    assert trial.slip == trial.json["slip"] and trial.leg == trial.json["leg"]
    assert trial.sea == (trial.json["sea"] if with_sea else None)
    cli_csv = csv_path.read_text()
    assert trial.trajectory_csv() == cli_csv

    # The numpy views hold the numbers of the CSV (each written in its shortest round-trip form).
    header, *rows = cli_csv.splitlines()
    columns = dict(zip(header.split(","), np.array([r.split(",") for r in rows], dtype=float).T)) if rows else {}
    ideal, sea = trial.ideal_trajectory, trial.sea_trajectory
    if trial.slip["status"] != "ok":
        assert ideal is None and sea is None and not rows
        return
    assert len(ideal["t_s"]) == len(rows)
    if rows:
        assert np.array_equal(ideal["t_s"], columns["t_s"])
        assert np.array_equal(ideal["hip_y_m"], columns["hip_y_m"])
        assert np.array_equal(ideal["phi_rad"][:, 2], columns["phi_thigh_rad"])
        assert np.array_equal(ideal["joint_rate_rad_s"][:, 0], columns["rate_ankle_rad_s"])
        assert np.array_equal(ideal["torque_nm"], np.stack([columns[f"tau_{j}_nm"] for j in ("ankle", "knee", "hip")], 1))
        assert np.allclose(ideal["power_w"], ideal["torque_nm"] * ideal["joint_rate_rad_s"], rtol=1e-12, atol=0)
    if with_sea and trial.sea["status"] != "not_run":
        assert np.array_equal(sea["t_s"], ideal["t_s"])
        assert np.array_equal(sea["hip_x_m"], columns["sea_hip_x_m"])
        assert np.array_equal(sea["tau_knee_nm"], columns["sea_tau_knee_nm"])
    else:
        assert sea is None


def test_omega_n_hz_is_the_sea_key_and_wn_hz_its_alias(cli):
    out = cli("trial", *cli_args(CASES["leg_ok"]), "--sea", "omega_n_hz=35,xi=0.65,ks=100,rho=5")
    spelled = dict(SEA, omega_n_hz=SEA["wn_hz"])
    del spelled["wn_hz"]
    assert seareq.trial(seareq.Config.default(), **CASES["leg_ok"], sea=spelled).to_json() + "\n" == out.stdout


def test_trajectories_are_read_only_views_that_keep_the_trial_alive():
    trajectory = seareq.trial(seareq.Config.default(), **CASES["leg_ok"], sea=SEA).ideal_trajectory
    gc.collect()  # the Trial has no other reference now: the arrays must keep it alive
    t = trajectory["t_s"]
    assert t.base is not None and not t.flags.writeable and not t.flags.owndata
    assert t[0] == 0.0 and np.all(np.diff(t) > 0)
    with pytest.raises(ValueError):
        t[0] = 1.0


def test_the_config_is_the_robot():
    light, heavy = seareq.Config.default(), seareq.Config.default()
    heavy["robot.body_mass_kg"] = 2 * light["robot.body_mass_kg"]
    a = seareq.trial(light, **CASES["leg_ok"])
    b = seareq.trial(heavy, **CASES["leg_ok"])
    assert b.slip["k_opt"] == pytest.approx(2 * a.slip["k_opt"], rel=1e-6)  # SLIP: k scales with m at fixed gait


def test_a_nested_element_set_through_the_views_is_what_runs():
    config = seareq.Config.default()
    before = seareq.trial(config, **CASES["leg_ok"]).leg["peak_torque_nm"]["knee"]
    config["robot.links"][0]["mass_kg"] = 2.0  # the foot, 0.5 kg in the paper
    after = seareq.trial(config, **CASES["leg_ok"])
    assert after.leg["peak_torque_nm"]["knee"] > before  # a heavier foot takes more knee torque
    # The same as the config a file with that value gives (the command line's path).
    assert after.json == seareq.trial(seareq.Config.from_toml(config.to_toml()), **CASES["leg_ok"]).json


def cli_error(cli, *args):
    out = cli("trial", *args)
    assert out.returncode == 2 and out.stdout == ""
    (line,) = out.stderr.splitlines()
    return line.removeprefix("seareq: ")


@pytest.mark.parametrize("sea_spec, sea", [
    ("wn_hz=35,xi=0.65,ks=100", {"wn_hz": 35, "xi": 0.65, "ks": 100}),
    ("wn_hz=0,xi=0.65,ks=100,rho=5", {"wn_hz": 0, "xi": 0.65, "ks": 100, "rho": 5}),
    ("wn_hz=35,xi=0.65,ks=-1,rho=5", {"wn_hz": 35, "xi": 0.65, "ks": -1, "rho": 5}),
])
def test_sea_errors_are_the_command_lines(cli, sea_spec, sea):
    expected = cli_error(cli, *cli_args(CASES["leg_ok"]), "--sea", sea_spec)
    with pytest.raises(seareq.InputError) as error:
        seareq.trial(seareq.Config.default(), **CASES["leg_ok"], sea=sea)
    assert str(error.value) == expected.replace("--sea", "sea")


def test_touchdown_errors_are_the_command_lines(cli):
    for key, flag, value in [("l0_m", "--l0", -1.0), ("theta0_deg", "--theta0-deg", 95.0)]:
        args = dict(CASES["leg_ok"])
        cli_case = dict(args, **{key: value})
        expected = cli_error(cli, *cli_args(cli_case))
        with pytest.raises(seareq.InputError) as error:
            seareq.trial(seareq.Config.default(), **dict(args, **{key: float(value)}))
        assert str(error.value) == expected.replace(flag, key)


def test_bad_sea_keys():
    with pytest.raises(seareq.InputError, match="sea key 'wn'"):
        seareq.trial(seareq.Config.default(), **CASES["leg_ok"], sea=dict(SEA, wn=3))
    with pytest.raises(seareq.InputError, match="sea xi: 'high' is not allowed; expected a number"):
        seareq.trial(seareq.Config.default(), **CASES["leg_ok"], sea=dict(SEA, xi="high"))
