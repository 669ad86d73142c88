"""Shared fixtures of the Python package's tests (run by ctest: `ctest -L python`).

ctest sets PYTHONPATH to the build tree's package, UNDERACT_SOURCE_DIR and UNDERACT_PROGRAM (the
build's `underact`). Kernels generated at run time go to a private cache, never the user's.
"""

import atexit
import os
import pathlib
import shutil
import subprocess
import tempfile

import numpy
import pytest

_cache = tempfile.mkdtemp(prefix="underact-python-test-cache-")
atexit.register(shutil.rmtree, _cache, ignore_errors=True)
os.environ["UNDERACT_CACHE_DIR"] = _cache

SOURCE_DIR = pathlib.Path(os.environ.get("UNDERACT_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
PROGRAM = os.environ.get("UNDERACT_PROGRAM", str(SOURCE_DIR / "build/runtime/underact"))


@pytest.fixture
def source_dir() -> pathlib.Path:
    return SOURCE_DIR


@pytest.fixture
def rng() -> numpy.random.Generator:
    return numpy.random.default_rng(20261214)


def run_underact(*args, cwd=None) -> subprocess.CompletedProcess:
    """The command line `underact ARGS...`, its output captured."""
    return subprocess.run([PROGRAM, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          env=dict(os.environ), check=False)
