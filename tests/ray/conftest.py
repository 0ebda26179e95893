import os
import shutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

# The driver's uavnav: on sys.path of this process only (not PYTHONPATH,
# which the Ray nodes started from here would inherit), so the workers get
# the package from the wheel through runtime_env or not at all.
if os.environ.get("UAVNAV_DRIVER_PATH"):
    sys.path.insert(0, os.environ["UAVNAV_DRIVER_PATH"])


@pytest.fixture(scope="session")
def wheel() -> str:
    """The wheel the workers receive (scripts/test-ray sets UAVNAV_WHEEL)."""
    path = os.environ.get("UAVNAV_WHEEL")
    if not path or not Path(path).exists():
        pytest.fail("UAVNAV_WHEEL must name the built wheel (scripts/test-ray sets it)")
    return path


@pytest.fixture(scope="session")
def uavnav_bin() -> str:
    """The `uavnav` binary (scripts/test-binary builds it; override with UAVNAV_BIN)."""
    path = os.environ.get("UAVNAV_BIN") or str(ROOT / "target" / "debug" / "uavnav")
    if not Path(path).exists() and shutil.which("uavnav") is None:
        pytest.fail(f"the uavnav binary is needed at {path} (scripts/test-binary, or set UAVNAV_BIN)")
    return path if Path(path).exists() else shutil.which("uavnav")
