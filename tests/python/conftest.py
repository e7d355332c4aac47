"""Shared fixtures of the Python module's tests: the shipped designs and
pools, and the built CLI (EIGENHAND_BINARY, set by ctest) to compare with."""
import json
import os
import pathlib
import subprocess

import pytest

import eigenhand

ROOT = pathlib.Path(__file__).resolve().parents[2]
BINARY = os.environ.get("EIGENHAND_BINARY", str(ROOT / "build" / "eigenhand"))
GRIPPER = ROOT / "designs" / "gripper2f"
BASICS = ROOT / "pools" / "gripper2f-basics.yaml"
HOUSEHOLD = ROOT / "pools" / "household-2f.yaml"


def run_cli(*args, expect=0):
    """Runs the CLI; returns the completed process (asserting its exit code)."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, timeout=120)
    assert p.returncode == expect, p.stderr
    return p


def cli_json(tmp_path, *args):
    """Runs a CLI command that writes --json FILE and returns (parsed, text)."""
    out = tmp_path / "out.json"
    run_cli(*args, "--json", out)
    text = out.read_text()
    return json.loads(text), text


@pytest.fixture(scope="module")
def gripper():
    return eigenhand.load_design(GRIPPER)


@pytest.fixture(scope="module")
def basics(gripper):
    return eigenhand.load_pool(BASICS, gripper)


@pytest.fixture(scope="module")
def household(gripper):
    return eigenhand.load_pool(HOUSEHOLD, gripper)
