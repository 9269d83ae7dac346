"""Fixtures of the Python module's tests. ctest runs each test_*.py (tests/CMakeLists.txt) with
PYTHONPATH at build/python and these variables set: SOMBRA_CLI (the built sombra executable),
SOMBRA_SCENES_DIR, SOMBRA_BUILD_DIR, SOMBRA_SOURCE_DIR and SOMBRA_PYTHON_INSTALL_DIR."""

import subprocess

import pytest

import sombra
from helpers import environment


@pytest.fixture(scope="session")
def cli():
    """Runs the sombra CLI; returns the completed process (check=False: the caller looks)."""
    executable = environment("SOMBRA_CLI")

    def run(*args, check=True):
        process = subprocess.run([executable, *map(str, args)], capture_output=True, text=True)
        if check and process.returncode != 0:
            pytest.fail(f"sombra {' '.join(map(str, args))} failed ({process.returncode}): {process.stderr}")
        return process

    return run


@pytest.fixture(scope="session")
def scenes_dir():
    return environment("SOMBRA_SCENES_DIR")


@pytest.fixture(scope="session")
def renderer():
    """One validated device for a whole test file: every call fails on a validation error."""
    r = sombra.Renderer(validation=True)
    yield r
    assert r.validation_errors == 0

