"""`cmake --install` installs a package that imports and runs without the build tree."""

import os
import pathlib
import subprocess
import sys

import pytest


def test_cmake_install_installs_the_module(tmp_path):
    build, cmake = os.environ.get("SEAREQ_BUILD_DIR"), os.environ.get("SEAREQ_CMAKE")
    if not build or not cmake:
        pytest.skip("SEAREQ_BUILD_DIR and SEAREQ_CMAKE are not set (ctest sets them)")
    out = subprocess.run([cmake, "--install", build, "--prefix", tmp_path, "--component", "python"],
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    (package,) = [p.parent for p in tmp_path.rglob("__init__.py") if p.parent.name == "seareq"]
    assert {"__init__.pyi", "py.typed", "_config.py", "_check.py", "_study.py", "_tables.py"} <= {
        p.name for p in package.iterdir()}
    assert any(p.name.startswith("_seareq") and p.suffix == ".so" for p in package.iterdir())
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(package.parent)
    script = ("import seareq; c = seareq.Config.default(); "
              "t = seareq.trial(c, l0_m=0.363, u_m_s=1.95, v_m_s=0.08, theta0_deg=35.9); "
              "print(seareq.__file__); print(t.leg['status'])")
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    where, status = out.stdout.splitlines()
    assert pathlib.Path(where).is_relative_to(tmp_path) and status == "ok"
