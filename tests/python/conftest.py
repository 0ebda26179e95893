import os
import shutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def uavnav_bin() -> str:
    """The `uavnav` binary (scripts/test-binary builds it; override with UAVNAV_BIN)."""
    path = os.environ.get("UAVNAV_BIN") or str(ROOT / "target" / "debug" / "uavnav")
    if not Path(path).exists() and shutil.which("uavnav") is None:
        pytest.fail(f"the uavnav binary is needed at {path} (scripts/test-binary, or set UAVNAV_BIN)")
    return path if Path(path).exists() else shutil.which("uavnav")
