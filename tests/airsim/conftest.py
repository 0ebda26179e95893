import os
import socket
import subprocess
import tempfile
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


def start_server(*flags: str) -> tuple[subprocess.Popen, int]:
    """Starts `uavnav airsim-server` on nh-center with `flags`; returns the
    process and its port once it accepts connections. Its log goes to a
    file (`proc.log`), which a full pipe cannot stop."""
    binary = uavnav_binary()
    port = free_port()
    log = tempfile.TemporaryFile(mode="w+")
    proc = subprocess.Popen([binary, "airsim-server", "--scenario", "nh-center", "--port", str(port), *flags],
                            stderr=log, text=True)
    proc.log = log
    deadline = time.time() + 20
    while time.time() < deadline:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=0.2).close()
            break
        except OSError:
            time.sleep(0.05)
    return proc, port


@pytest.fixture
def server():
    """A fresh `uavnav airsim-server` on nh-center; yields its port."""
    proc, port = start_server()
    yield port
    proc.terminate()
    proc.wait(timeout=10)


def client(port):
    """The official client, connected."""
    import airsim

    c = airsim.MultirotorClient(port=port)
    c.confirmConnection()
    return c


def ned(p):
    """An AirSim Vector3r as a NumPy array (NED)."""
    import numpy as np

    return np.array([p.x_val, p.y_val, p.z_val])
