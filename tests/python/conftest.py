"""Shared fixtures of the Python package's tests: the command line to compare with and
the bundled cases and scenes. ctest sets PUSHCERT_CLI, PUSHCERT_SOURCE_DIR,
PUSHCERT_BUILD_DIR and PYTHONPATH=build/python (tests/CMakeLists.txt)."""

import glob
import json
import os
import subprocess

import pytest

SOURCE_DIR = os.environ.get("PUSHCERT_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD_DIR = os.environ.get("PUSHCERT_BUILD_DIR", os.path.join(SOURCE_DIR, "build"))
CLI = os.environ.get("PUSHCERT_CLI", os.path.join(BUILD_DIR, "pushcert"))
CASES_DIR = os.path.join(SOURCE_DIR, "cases")

# Every bundled case: the cases of cases/ and the part library cases/library/.
CASES = sorted(glob.glob(os.path.join(CASES_DIR, "*.json"))) + sorted(
    glob.glob(os.path.join(CASES_DIR, "library", "*.json")))
SCENES = sorted(glob.glob(os.path.join(CASES_DIR, "scenes", "*.json")))


def case_id(path):
    return os.path.relpath(path, CASES_DIR)


def run_cli(*args):
    """The command line's exit code, standard output and standard error."""
    p = subprocess.run([CLI, *args], capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    """The JSON document a command prints with --json (exit code 0 required)."""
    code, out, err = run_cli(*args)
    assert code == 0, f"pushcert {' '.join(args)}: exit {code}: {err}"
    return json.loads(out)


def cli_error(*args):
    """The message after 'pushcert: error: FILE: ' of a command that fails with bad input."""
    code, out, err = run_cli(*args)
    assert code == 2, f"pushcert {' '.join(args)}: exit {code}, expected 2: {err}"
    return err


@pytest.fixture(scope="session")
def square():
    import pushcert
    return pushcert.load_case(os.path.join(CASES_DIR, "square.json"))
