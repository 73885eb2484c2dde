"""Shared by the Python tests (run by ctest: tests/python/CMakeLists.txt sets PYTHONPATH to the
build tree's package and PHONG_BINARY to the `phong` program)."""

import os
import subprocess

import pytest

import phong

PHONG = os.environ.get("PHONG_BINARY", "phong")
SOURCE_DIR = os.environ.get("PHONG_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def run_phong(*args):
    """Runs the phong program; returns its stdout, failing the test with its stderr on error."""
    done = subprocess.run([PHONG, *args], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, f"phong {' '.join(args)}: exit {done.returncode}: {done.stderr}"
    return done.stdout


def gl_available():
    try:
        phong.Renderer("gl").close()
        return True
    except phong.BackendError:
        return False


# Every back end this machine has: soft always, gl where EGL gives a context.
BACKENDS = ["soft"] + (["gl"] if gl_available() else [])


@pytest.fixture(params=BACKENDS)
def backend(request):
    return request.param
