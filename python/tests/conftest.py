"""Shared fixtures: the repository root, the `predik` tool, robots."""
import os
import pathlib
import shutil

import pytest

ROOT = pathlib.Path(os.environ.get("PREDIK_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
ROBOTS = ROOT / "data" / "robots"


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    """Path of the `predik` tool (meson passes it as PREDIK_CLI); the test is skipped without it."""
    path = os.environ.get("PREDIK_CLI") or shutil.which("predik")
    if not path or not os.path.exists(path):
        pytest.skip("the predik tool is not built (PREDIK_CLI)")
    return path


@pytest.fixture(scope="session")
def panda():
    import predik

    return predik.Robot.from_urdf(str(ROBOTS / "panda.urdf"))
