"""Shared fixtures of the Python tests: the packaged FMU.

scripts/test.sh builds it (scripts/build-fmu.sh -> dist/railtwin.fmu) before pytest runs;
RAILTWIN_FMU points the tests at another file."""

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def fmu_path() -> str:
    p = Path(os.environ.get("RAILTWIN_FMU", REPO / "dist" / "railtwin.fmu"))
    if not p.is_file():
        pytest.fail(f"{p} is missing: build it with scripts/build-fmu.sh (scripts/test.sh does)")
    return str(p)
