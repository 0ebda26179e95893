import os
import subprocess
import tempfile
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RUN = ROOT / "docs" / "results" / "main-3d-40" / "sac" / "seed0"


def uavnav_binary() -> str:
    return os.environ.get("UAVNAV_BIN") or str(ROOT / "target" / "debug" / "uavnav")


class Uavnav:
    """`uavnav ros2 COMMAND` as a process, its log (stderr) and output in files."""

    def __init__(self, command: str, *args: str):
        self.log = tempfile.NamedTemporaryFile(mode="w+", suffix=".log", delete=False)
        self.out = tempfile.NamedTemporaryFile(mode="w+", suffix=".out", delete=False)
        self.proc = subprocess.Popen([uavnav_binary(), "ros2", command, *map(str, args)],
                                     stdout=self.out, stderr=self.log, text=True)

    def text(self) -> str:
        self.log.flush()
        return Path(self.log.name).read_text()

    def wait_for(self, needle: str, timeout: float = 20.0) -> str:
        deadline = time.time() + timeout
        while time.time() < deadline:
            if needle in self.text():
                return self.text()
            if self.proc.poll() is not None:
                break
            time.sleep(0.05)
        raise AssertionError(f"`uavnav ros2` never said {needle!r}: {self.text()}")

    def stop(self) -> int:
        self.proc.terminate()
        return self.proc.wait(timeout=20)


class Node(Uavnav):
    """`uavnav ros2 node`."""

    def __init__(self, *args: str):
        super().__init__("node", *args)


@pytest.fixture
def node_factory():
    started = []

    def start(*args):
        n = Node(*args)
        started.append(n)
        return n

    yield start
    for n in started:
        if n.proc.poll() is None:
            n.proc.kill()
            n.proc.wait()
