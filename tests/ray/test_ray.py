"""Studies on a Ray cluster of two one-CPU nodes on this machine (loopback
only, usage statistics off): a node killed while its task trains, and the
study still ends with exactly the runs `uavnav experiment` makes."""

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
import zipfile

os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
# Ray's files in a directory of this run, removed at its end: each session
# keeps the job's runtime environment (about 400 MB) and Ray never removes
# /tmp/ray's sessions. Short, under /tmp: Ray's socket paths must stay
# under 108 bytes. Read at each call by Ray and inherited by the nodes.
RAY_TMP = tempfile.mkdtemp(prefix="uavnav-ray-", dir="/tmp")
os.environ["RAY_TMPDIR"] = RAY_TMP

import pytest
import ray
from ray.cluster_utils import Cluster

import uavnav.ray as uray

STUDY = """name = "tiny"
scenario = "simple-avoid"
methods = ["sac", "per-sac"]
proposed = "per-sac"
seeds = 2
steps = 6000
set = ["train.learning_starts=400", "eval.every=500", "eval.episodes=1", "eval.test_episodes=4", "train.batch_size=64"]
"""
RUNS = [(m, s) for m in ("sac", "per-sac") for s in range(2)]
FILES = ["model.safetensors", "test.json", "test_episodes.jsonl"]


@pytest.fixture(scope="module", autouse=True)
def ray_files_removed():
    yield
    shutil.rmtree(RAY_TMP, ignore_errors=True)


@pytest.fixture
def cluster():
    c = Cluster(
        initialize_head=True,
        head_node_args={"num_cpus": 1, "node_ip_address": "127.0.0.1", "include_dashboard": False},
    )
    # A temp directory of its own, as a second machine has: the nodes'
    # runtime-env agents each build the job's environment in theirs.
    own = tempfile.mkdtemp(prefix="node-", dir=RAY_TMP)
    worker = c.add_node(num_cpus=1, node_ip_address="127.0.0.1", temp_dir=own)
    c.wait_for_nodes()
    yield c, worker
    ray.shutdown()
    c.shutdown()
    shutil.rmtree(own, ignore_errors=True)


@pytest.fixture
def local(tmp_path_factory, uavnav_bin):
    """The same study run by `uavnav experiment` on this machine."""
    d = tmp_path_factory.mktemp("local")
    (d / "tiny.toml").write_text(STUDY)
    subprocess.run([uavnav_bin, "experiment", str(d / "tiny.toml"), "--out", str(d / "exp"), "--jobs", "2"],
                   check=True, capture_output=True)
    return d / "exp"


def same_runs(a, b):
    for m, s in RUNS:
        for f in FILES:
            assert (a / m / f"seed{s}" / f).read_bytes() == (b / m / f"seed{s}" / f).read_bytes(), f"{m}/seed{s}/{f}"


def test_a_dead_node_is_retried_and_the_study_equals_the_local_one(tmp_path, cluster, local, wheel):
    c, worker = cluster
    (tmp_path / "tiny.toml").write_text(STUDY)
    out = tmp_path / "ray"
    killed = []

    def kill_once_training():
        deadline = time.time() + 120
        while time.time() < deadline and not killed:
            logs = [out / m / f"seed{s}" / "evals.jsonl" for m, s in RUNS]
            if sum(1 for p in logs if p.exists() and p.read_text()) >= 1:
                c.remove_node(worker)
                killed.append(time.time())
            time.sleep(0.02)

    t = threading.Thread(target=kill_once_training)
    t.start()
    r = uray.run(str(tmp_path / "tiny.toml"), out, address=c.address, max_retries=3, wheel=wheel, progress=False)
    t.join()
    assert killed, "the worker node was never killed"
    assert r["failed"] == [] and r["finished"] == 4 and r["report"], r
    same_runs(out, local)
    # A driver started again finds every job done.
    again = uray.run(str(tmp_path / "tiny.toml"), out, address=c.address, wheel=wheel, progress=False)
    assert (again["finished"], again["skipped"]) == (0, 4)


def test_without_a_shared_file_system_the_driver_writes_the_runs(tmp_path, cluster, local, wheel):
    c, _ = cluster
    (tmp_path / "tiny.toml").write_text(STUDY)
    out = tmp_path / "ray"
    r = uray.run(str(tmp_path / "tiny.toml"), out, address=c.address, shared_fs=False, wheel=wheel, progress=False)
    assert r["failed"] == [] and r["finished"] == 4, r
    same_runs(out, local)
    assert (out / "report.md").exists() and not list(out.rglob("*.incoming"))


def test_a_driver_stopped_and_started_again_resumes(tmp_path, cluster, local, wheel):
    c, _ = cluster
    (tmp_path / "tiny.toml").write_text(STUDY)
    out = tmp_path / "ray"
    cmd = [sys.executable, "-m", "uavnav.ray", str(tmp_path / "tiny.toml"), "--out", str(out),
           "--address", c.address, "--wheel", wheel]
    env = {**os.environ, "PYTHONPATH": os.environ.get("UAVNAV_DRIVER_PATH", "")}
    first = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while time.time() < deadline and not list(out.glob("*/seed*/checkpoint/COMPLETE")):
        time.sleep(0.05)
    # SIGTERM, as a scheduler preempts: handled as Ctrl-C is (SIGINT itself
    # may be ignored in a process started in the background).
    first.send_signal(signal.SIGTERM)
    _, err = first.communicate(timeout=120)
    assert first.returncode == 130, err
    assert "run the same command again" in err
    assert not (out / "report.md").exists()
    assert len(list(out.glob("*/seed*/test.json"))) < len(RUNS), "the first driver was stopped too late"
    again = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr
    assert "report:" in again.stdout
    same_runs(out, local)


@pytest.mark.parametrize(
    "args, says",
    [
        (["nosuch", "--out", "OUT"], "unknown study `nosuch`"),
        (["missing.toml", "--out", "OUT"], "missing.toml"),
        (["main-3d", "--out", "OUT", "--wheel", "nosuch.whl"], "not a wheel file"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(tmp_path, capsys, args, says):
    args = [str(tmp_path / "out") if a == "OUT" else a for a in args]
    assert uray.main(args) == 2
    err = capsys.readouterr().err.strip()
    assert says in err and len(err.splitlines()) == 1, err
    assert not (tmp_path / "out").exists()


def test_ray_is_an_extra_of_the_wheel(wheel):
    """`pip install "uavnav[ray]"` brings what the driver imports."""
    with zipfile.ZipFile(wheel) as z:
        meta = next(n for n in z.namelist() if n.endswith(".dist-info/METADATA"))
        lines = z.read(meta).decode().splitlines()
    assert "Provides-Extra: ray" in lines
    extra = {l.split(";")[0].split(">=")[0].removeprefix("Requires-Dist: ").strip() for l in lines
             if l.startswith("Requires-Dist:") and l.replace('"', "'").endswith("extra == 'ray'")}
    assert extra == {"ray[default]", "tqdm"}, extra
