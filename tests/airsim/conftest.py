import os
import socket
import subprocess
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def uavnav_binary() -> str:
    """The `uavnav` binary under test: `scripts/test-binary`'s, passed in
    UAVNAV_BIN, else the debug build."""
    return os.environ.get("UAVNAV_BIN") or str(ROOT / "target" / "debug" / "uavnav")


@pytest.fixture
def server():
    """A fresh `uavnav airsim-server` on nh-center; yields its port."""
    binary = uavnav_binary()
    port = free_port()
    proc = subprocess.Popen([binary, "airsim-server", "--scenario", "nh-center", "--port", str(port)],
                            stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 20
    while time.time() < deadline:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            break
        except OSError:
            time.sleep(0.05)
    yield port
    proc.terminate()
    proc.wait(timeout=10)
