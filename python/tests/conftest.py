"""Shared by the laylearn package's tests (run by CTest: python/CMakeLists.txt)."""
import os
import subprocess
from pathlib import Path

import pytest

import laylearn

SOURCE = Path(os.environ.get("LAYLEARN_SOURCE", Path(__file__).resolve().parents[2]))


@pytest.fixture
def source():
    return SOURCE


def run_program(*args, cwd=None):
    """The laylearn program built with this package, checked for success."""
    p = subprocess.run([laylearn.program(), *map(str, args)], cwd=cwd, capture_output=True,
                       text=True)
    assert p.returncode == 0, f"laylearn {' '.join(map(str, args))}: {p.stderr}"
    return p
