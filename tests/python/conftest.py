"""Shared by the tests of the Python module: where the sources and the ocmb
executable are, and the CLI's JSON output to compare the module against.

ctest sets OCMB_SOURCE_DIR, OCMB_EXE and PYTHONPATH (tests/CMakeLists.txt);
run by hand: scripts/python -m pytest tests/python
"""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("OCMB_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
OCMB_EXE = pathlib.Path(os.environ.get("OCMB_EXE", SOURCE_DIR / "build" / "ocmb"))
UW = "mechanisms/uw_hexapod.yaml"

# Relative file names, as the CLI tests use them: reports and messages name the file.
os.chdir(SOURCE_DIR)


def run_cli(*args, check=True):
    """Runs the ocmb executable; returns (exit code, stdout, stderr)."""
    r = subprocess.run([str(OCMB_EXE), *args], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"ocmb {' '.join(args)} exited {r.returncode}: {r.stderr}")
    return r.returncode, r.stdout, r.stderr


def cli_json(*args):
    """The JSON the CLI writes for `ocmb ARGS --format json`, parsed."""
    return json.loads(run_cli(*args, "--format", "json")[1])


@pytest.fixture(scope="session")
def ocmb():
    import ocmb as module
    return module


@pytest.fixture(scope="session")
def uw(ocmb):
    return ocmb.load(UW)
