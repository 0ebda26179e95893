"""A study on a Ray cluster: one Ray task per job (arm and seed), each
calling the Rust trainer through the binding with the GIL released.

    python -m uavnav.ray STUDY --out DIR [--address ADDR] [--seeds N] [--steps N]
        [--cpus-per-job 1] [--max-retries 3] [--no-shared-fs] [--wheel PATH] [--set KEY=VALUE ...]

Ray does the scheduling, placement and retries; this module only hands it
the study's jobs (``uavnav experiment --list-jobs``) and writes nothing of
its own. Two set-ups (docs/cluster.md):

- ``DIR`` on a file system every node mounts (the default): each task
  trains in ``DIR/ARM/seedS``. A task whose worker or node dies is retried
  by Ray (``max_retries``) and resumes from the run's last checkpoint there.
- ``--no-shared-fs``: each task trains in a scratch directory on its node
  and returns the run directory's files when it finishes; the driver
  writes them into ``DIR``. A retried task starts again from step 0, which
  gives the same run (a run follows from its config and seed alone).

A driver stopped and started again skips the finished jobs and resumes
(or, without a shared file system, restarts) the others. The package
reaches the workers with ``--wheel PATH``, through Ray's ``pip``
``runtime_env``; without it, every node must have ``uavnav`` installed.
"""

from __future__ import annotations

import _thread
import argparse
import json
import os
import shutil
import sys
import tempfile
import threading
import time
from pathlib import Path


def _missing_extra(e: ImportError) -> ImportError:
    """The one line that says which extra to install."""
    return ImportError(f"uavnav.ray needs the [ray] extra ({e.name or e} is not installed): pip install 'uavnav[ray]'")


try:
    import ray
except ImportError as _e:
    if __name__ == "__main__":
        print(f"error: {_missing_extra(_e)}", file=sys.stderr)
        sys.exit(2)
    raise _missing_extra(_e) from None

from uavnav import _native, _stops_on_termination


def _study_spec(study: str):
    """What a task needs to find the study on any node: a built-in name, or
    a study file's name and text (its path may not exist there)."""
    if study in _native.studies():
        return study
    with open(study, encoding="utf-8") as f:
        return (os.path.basename(study), f.read())


def _study_here(spec, scratch: str) -> str:
    """The study as ``_native`` takes it, on this node."""
    if isinstance(spec, str):
        return spec
    name, text = spec
    path = os.path.join(scratch, name)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


class _Stop:
    """The driver's stop, as a Ray actor the tasks poll. A stopped driver
    sets it and waits for its tasks to checkpoint and return "interrupted";
    ``ray.cancel`` would do the same through a KeyboardInterrupt, but a task
    that answers at once races with the cancellation in Ray's core worker,
    which then aborts the driver (ray-project/ray#54798)."""

    def __init__(self):
        self._set = False

    def set(self):
        self._set = True

    def is_set(self) -> bool:
        return self._set


def _run_job_until_stopped(stop, *args):
    """``_native.run_job(*args)``, stopped as Ctrl-C stops it (the binding
    checks signals from this thread) once the driver sets ``stop``."""
    try:
        if ray.get(stop.is_set.remote(), timeout=60):
            return "interrupted"
    except ray.exceptions.RayError:
        pass  # no stop to read: the job runs as it would without one
    finished = threading.Event()

    def watch():
        while not finished.wait(0.5):
            try:
                if ray.get(stop.is_set.remote(), timeout=10):
                    if not finished.is_set():
                        _thread.interrupt_main()
                    return
            except Exception:  # the driver is gone: Ray ends this task itself
                return

    threading.Thread(target=watch, daemon=True).start()
    try:
        return _native.run_job(*args)
    finally:
        finished.set()


def _job_shared(stop, spec, out, index, seeds, steps, sets):
    with tempfile.TemporaryDirectory(prefix="uavnav-ray-") as scratch:
        return _run_job_until_stopped(stop, _study_here(spec, scratch), out, index, seeds, steps, sets)


def _job_scratch(stop, spec, index, seeds, steps, sets):
    """Trains job ``index`` in a scratch study directory; returns its run
    directory's files, relative to the run directory."""
    scratch = tempfile.mkdtemp(prefix="uavnav-ray-")
    try:
        study = _study_here(spec, scratch)
        jobs = json.loads(_native.list_jobs(study, os.path.join(scratch, "study"), seeds, steps, sets))
        status = _run_job_until_stopped(stop, study, os.path.join(scratch, "study"), index, seeds, steps, sets)
        run = Path(jobs[index]["dir"])
        files = {str(p.relative_to(run)): p.read_bytes() for p in sorted(run.rglob("*")) if p.is_file()}
        return status, files
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def _write_run(run: Path, files: dict[str, bytes]) -> None:
    """Writes a returned run directory whole: into a staging directory, then
    renamed into place, so a driver stopped midway leaves no half run."""
    staging = run.with_name(run.name + ".incoming")
    shutil.rmtree(staging, ignore_errors=True)
    for rel, data in files.items():
        p = staging / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(data)
    shutil.rmtree(run, ignore_errors=True)
    os.replace(staging, run)


def _runtime_env(wheel: str | None) -> dict | None:
    """The wheel reaches the workers through Ray's ``pip`` runtime
    environment (installed into a copy of each node's Python environment;
    its dependencies, when that environment already has them, are not
    fetched again). Without a wheel the nodes must have ``uavnav`` installed."""
    if wheel is None:
        return None
    wheel = os.path.abspath(wheel)
    if not os.path.isfile(wheel) or not wheel.endswith(".whl"):
        raise ValueError(f"--wheel {wheel}: not a wheel file (build one with maturin; docs/cluster.md)")
    return {"pip": {"packages": [wheel], "pip_check": False}}


def run(
    study: str,
    out: str | os.PathLike,
    address: str | None = None,
    seeds: int | None = None,
    steps: int | None = None,
    cpus_per_job: float = 1,
    max_retries: int = 3,
    shared_fs: bool = True,
    wheel: str | None = None,
    set: list[str] | tuple[str, ...] = (),
    progress: bool = True,
) -> dict:
    """Runs (or continues) a study on the Ray cluster at ``address`` (a
    local one when ``None`` and none is running) and builds its report.
    Returns the counts of ``finished``, ``skipped``, ``interrupted`` and the
    ``failed`` jobs as ``(arm, seed, error)``, with ``dir`` and ``report``."""
    try:
        from tqdm import tqdm  # the driver's alone: the workers need not have it
    except ImportError as e:
        raise _missing_extra(e) from None

    out = os.path.abspath(os.fspath(out))
    sets = list(set)
    jobs = json.loads(_native.list_jobs(study, out, seeds, steps, sets))
    spec = _study_spec(study)
    env = _runtime_env(wheel)
    if not ray.is_initialized():
        ray.init(address=address, log_to_driver=False)
    # With a shared file system every job is handed out: a finished one is
    # skipped at once by its task, after flying any test condition
    # (`[[test]]`) it has not been flown under. Without one, a task would
    # train a finished run again from step 0, so those stay here.
    done = [] if shared_fs else [j for j in jobs if (Path(j["dir"]) / "test.json").exists()]
    todo = [j for j in jobs if j not in done]
    if not shared_fs:
        # The driver's study directory holds the record; the runs arrive whole.
        _native.prepare_study(study, out, seeds, steps, sets)
    options = dict(num_cpus=cpus_per_job, max_retries=max_retries)
    if env is not None:
        options["runtime_env"] = env
    # The actor's class is this module's: it needs the wheel as the tasks do.
    stop = ray.remote(**{"num_cpus": 0, **({"runtime_env": env} if env is not None else {})})(_Stop).remote()
    if shared_fs:
        task = ray.remote(**options)(_job_shared)
        refs = {task.remote(stop, spec, out, j["index"], seeds, steps, sets): j for j in todo}
    else:
        task = ray.remote(**options)(_job_scratch)
        refs = {task.remote(stop, spec, j["index"], seeds, steps, sets): j for j in todo}
    tally = {"finished": 0, "skipped": len(done), "interrupted": 0, "failed": []}
    bar = tqdm(total=len(jobs), initial=len(done), unit="job", disable=not progress, file=sys.stderr)
    started = time.time()

    def show(refresh=True):
        # Ray runs as many as the cluster's CPUs allow; the rest wait.
        slots = int(ray.cluster_resources().get("CPU", 0) // cpus_per_job)
        running = min(len(refs), slots)
        bar.set_postfix(running=running, queued=len(refs) - running, failed=len(tally["failed"]), refresh=refresh)

    show()
    # SIGTERM (a scheduler preempting the driver) and SIGHUP stop it as
    # Ctrl-C does; set after ray.init, whose own SIGTERM handler would end
    # the process at once.
    with _stops_on_termination():
        try:
            while refs:
                # A timeout hands control back to Python each second, so that
                # Ctrl-C is handled at once rather than when a job next ends.
                ready, _ = ray.wait(list(refs), num_returns=1, timeout=1.0)
                for ref in ready:
                    job = refs.pop(ref)
                    try:
                        result = ray.get(ref)
                    except ray.exceptions.RayError as e:
                        tally["failed"].append((job["arm"], job["seed"], str(e).splitlines()[-1] if str(e) else repr(e)))
                    else:
                        status = result if shared_fs else result[0]
                        if not shared_fs and status == "finished":
                            _write_run(Path(job["dir"]), result[1])
                        tally[status if status in ("finished", "skipped", "interrupted") else "failed"] += 1
                    show(refresh=False)
                    bar.update(1)
        except KeyboardInterrupt:
            # Every task checkpoints and returns; a second Ctrl-C (or a
            # minute) stops waiting for them.
            stop.set.remote()
            try:
                ray.wait(list(refs), num_returns=len(refs), timeout=60.0)
            except KeyboardInterrupt:
                pass
            raise
        finally:
            bar.close()
    report = None
    if tally["interrupted"] == 0 and not tally["failed"]:
        report = str(_native.report(out))
    return {"study": study, "dir": out, **tally, "report": report, "seconds": time.time() - started}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m uavnav.ray", description=__doc__.split("\n\n")[0])
    p.add_argument("study", help="a built-in study name or a study .toml")
    p.add_argument("--out", required=True, help="the study directory")
    p.add_argument("--address", default=None, help="the Ray cluster (default: local, or RAY_ADDRESS)")
    p.add_argument("--seeds", type=int, default=None)
    p.add_argument("--steps", type=int, default=None)
    p.add_argument("--cpus-per-job", type=float, default=1)
    p.add_argument("--max-retries", type=int, default=3)
    p.add_argument("--no-shared-fs", action="store_true", help="tasks return their run directories' files")
    p.add_argument("--wheel", default=None, help="ship this wheel to the workers (runtime_env pip)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    a = p.parse_args(argv)
    try:
        r = run(a.study, a.out, a.address, a.seeds, a.steps, a.cpus_per_job, a.max_retries, not a.no_shared_fs, a.wheel, a.set)
    except (ValueError, OSError, ImportError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted; run the same command again to continue", file=sys.stderr)
        return 130
    print(f"{r['study']}: {r['finished']} runs finished, {r['skipped']} already done, "
          f"{r['interrupted']} interrupted, {len(r['failed'])} failed")
    for arm, seed, e in r["failed"]:
        print(f"failed: {arm} seed {seed}: {e}", file=sys.stderr)
    if r["report"]:
        print(f"report: {r['report']}")
    return 1 if r["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
