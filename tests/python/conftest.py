"""Shared fixtures: the built command line (SEAREQ_BINARY, set by ctest) the binding is compared with, and a
small study (20 samples, 3 x 3 rounds) that runs in well under a second."""

import os
import subprocess

import pytest

import seareq


def small_config(n=20, points=3):
    """The paper's study made small, as tests/support/small_study.hpp makes it for the C++ tests."""
    config = seareq.Config.default()
    config["sampling.n"] = n
    rounds = config["rounds"]
    for r in rounds:
        r["x"]["points"] = r["y"]["points"] = points
    config["rounds"] = rounds
    return config


@pytest.fixture(scope="session")
def binary():
    path = os.environ.get("SEAREQ_BINARY")
    if not path:
        pytest.skip("SEAREQ_BINARY is not set (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def cli(binary):
    """cli(*args) -> CompletedProcess of `seareq args...` (text, not checked)."""

    def run(*args, cwd=None):
        return subprocess.run([binary, *map(str, args)], capture_output=True, text=True, cwd=cwd)

    return run
