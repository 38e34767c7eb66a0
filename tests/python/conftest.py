"""Shared fixtures of the Python API tests: the checkout, the CLI of the same build, worlds.

ctest runs these with PYTHONPATH at the build's python/ folder (tests/CMakeLists.txt); by hand:
PYTHONPATH=build/python python3 -m pytest -q tests/python"""
import os
import pathlib
import subprocess

import pytest

import auvsim

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
BUILD = pathlib.Path(os.environ.get("AUVSIM_BINARY_DIR", ROOT / "build"))
CLI = pathlib.Path(os.environ.get("AUVSIM_CLI", BUILD / "auvsim"))
STATIC_C = ROOT / "worlds/paper/static_c.yaml"
# Tests that must run for the session to count: a session that silently lost a file or a
# parametrised table (an import error, a typo in a glob) fails instead of passing short.
MIN_TESTS = 40


def pytest_sessionfinish(session, exitstatus):
    whole_folder = [pathlib.Path(a).resolve() for a in session.config.args] == [HERE]
    if whole_folder and exitstatus == 0 and session.testscollected < MIN_TESTS:
        print(f"\nconftest: {session.testscollected} tests collected, expected >= {MIN_TESTS}")
        session.exitstatus = 1


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    assert CLI.exists(), f"{CLI} is not built (ninja -C build auvsim)"
    return CLI


def run_cli(cli, world, out, *overrides):
    args = [str(cli), "run", str(world), "--out", str(out), "--no-render", "--quiet"]
    for o in overrides:
        args += ["--set", o]
    return subprocess.run(args, capture_output=True, text=True, cwd=ROOT)


@pytest.fixture
def obstacle_free_world():
    """static_c without obstacles and without a built-in MPC: the vehicle 5 m deep at 1.5 m/s,
    the goal at (49, 40, 5)."""
    return auvsim.load_world(STATIC_C, {"obstacles": [], "controller.kind": "open_loop",
                                        "controller.schedule": [], "expect": {}})
