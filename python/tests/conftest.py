"""Shared fixtures. Run with `python3 -m pytest python/tests` from the source tree after the
README's build (build/python and build/app/ankle), or through CTest, which sets
PYTHONPATH and ANKLE_EXECUTABLE; ANKLE_BUILD_DIR names another build directory."""
import os
import pathlib
import sys

import pytest

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]
BUILD_DIR = pathlib.Path(os.environ.get("ANKLE_BUILD_DIR", SOURCE_DIR / "build"))
os.environ.setdefault("MPLBACKEND", "Agg")  # the examples draw without a display
try:
    import ankle_prestrain  # noqa: F401
except ImportError:
    sys.path.insert(0, str(BUILD_DIR / "python"))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE_DIR


@pytest.fixture(scope="session")
def ankle_executable():
    path = pathlib.Path(os.environ.get("ANKLE_EXECUTABLE", BUILD_DIR / "app" / "ankle"))
    if not path.exists():
        pytest.fail(f"the ankle program is not built at {path} (set ANKLE_EXECUTABLE)")
    return path


@pytest.fixture(scope="session")
def planar_xml(source_dir):
    return source_dir / "xml" / "planar_ankle.xml"
