"""The examples of examples/python run and draw their figures (small studies, so that the suite stays fast)."""

import pathlib
import subprocess
import sys

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"
PNG = b"\x89PNG\r\n\x1a\n"


def run(script, *args):
    out = subprocess.run([sys.executable, EXAMPLES / script, *map(str, args)], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return out.stdout.splitlines()


def test_fig5_draws_round_one(tmp_path):
    image = tmp_path / "fig5.png"
    run("fig5.py", "--n", 30, "-o", image)
    assert image.read_bytes().startswith(PNG)


def test_body_mass_sweep_prints_a_bound_per_mass(tmp_path):
    image = tmp_path / "sweep.png"
    lines = run("body_mass_sweep.py", "--masses", "3,4", "--n", 30, "-o", image)
    assert lines[0].split() == ["body_mass_kg", "omega_n_min_hz", "bandwidth_min_hz", "leg_ok_fraction"]
    rows = [line.split() for line in lines[1:3]]
    assert [float(r[0]) for r in rows] == [3.0, 4.0]
    assert all(float(r[1]) > 0 for r in rows)  # a bound was found for each mass
    assert image.read_bytes().startswith(PNG)
