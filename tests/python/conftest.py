"""Shared pieces of the Python module's tests (pytest, run by CTest through the .venv's
interpreter: tests/CMakeLists.txt). CLAY names the clay binary built from the same sources,
the reference every in-process result is compared with; CLAY_SOURCE_DIR the checkout."""

import json
import os
import subprocess

import pytest

SRC = os.environ.get("CLAY_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SRC, "examples")
CLAY = os.environ.get("CLAY", os.path.join(SRC, "build", "cli", "clay"))


def example(name):
    return os.path.join(EXAMPLES, name)


def cli(*args, check=True, cwd=None, env=None, timeout=600):
    """Runs the clay binary; returns the CompletedProcess (text)."""
    done = subprocess.run([CLAY, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          env=env, timeout=timeout)
    if check and done.returncode != 0:
        raise AssertionError(f"clay {' '.join(map(str, args))} exited {done.returncode}:\n"
                             f"{done.stderr}")
    return done


def cli_json(*args):
    return json.loads(cli(*args).stdout)


@pytest.fixture
def workdir(tmp_path):
    return tmp_path
