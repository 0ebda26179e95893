"""uavnav from Python: the paper's scenarios as Gymnasium environments and
the Rust trainer of every method.

    import gymnasium as gym
    import uavnav

    env = gym.make("uavnav/NHCenter-v0")
    envs = gym.make_vec("uavnav/NHCenter-v0", num_envs=64, vectorization_mode="vector_entry_point")
    metrics = uavnav.train(method="dpca-arf-per-sac", scenario="simple-avoid", steps=200_000, seed=0)
    policy = uavnav.load_policy(metrics["run_dir"])
    result = uavnav.run_study("ablation-2d", seeds=5, jobs=2)   # a whole study, then its report
    runs = uavnav.load_results(result["dir"])                   # one record per run (a DataFrame with pandas)
    uavnav.export_sb3(metrics["run_dir"], "model.zip")          # a Stable-Baselines3 model (needs SB3)
    uavnav.view(result["dir"], "replay.html")                   # a 3D replay page to open in a browser
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import threading

import gymnasium
import numpy as np

from . import _native
from .envs import UavNavEnv, UavNavVectorEnv
from .results import load_report, load_results
from .sb3 import export_sb3

__all__ = [
    "UavNavEnv",
    "UavNavVectorEnv",
    "Policy",
    "evaluate",
    "train",
    "resume",
    "load_policy",
    "export_sb3",
    "studies",
    "run_study",
    "report",
    "view",
    "load_results",
    "load_report",
    "METHODS",
    "ENV_IDS",
]

METHODS: list[str] = list(_native.METHODS)

#: Gymnasium id -> our scenario name.
ENV_IDS = {
    "uavnav/SimpleAvoid-v0": "simple-avoid",
    "uavnav/NHCenter-v0": "nh-center",
    "uavnav/SimpleAvoidDynamic-v0": "simple-avoid-dynamic",
    "uavnav/NHCenterDynamic-v0": "nh-center-dynamic",
    "uavnav/Pendulum-v1": "pendulum",
}

for _id, _scenario in ENV_IDS.items():
    if _id not in gymnasium.registry:
        gymnasium.register(
            id=_id,
            entry_point="uavnav.envs:UavNavEnv",
            vector_entry_point="uavnav.envs:UavNavVectorEnv",
            # The envs end their own episodes (truncation at the step limit);
            # a TimeLimit wrapper on top would only repeat it.
            max_episode_steps=None,
            kwargs={"scenario": _scenario},
        )


def _path(p: str | os.PathLike | None) -> str | None:
    return None if p is None else os.fspath(p)


def _interrupt(signum, frame):
    raise KeyboardInterrupt(f"stopped by {signal.Signals(signum).name}")


@contextlib.contextmanager
def _stops_on_termination():
    """SIGTERM (a scheduler preempting, Ray cancelling) and SIGHUP (a closed
    terminal) stop the trainer as Ctrl-C does: a checkpoint, then
    ``KeyboardInterrupt``. Python can only set handlers in the main thread;
    elsewhere the process's own handlers stay."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {s: signal.signal(s, _interrupt) for s in (signal.SIGTERM, signal.SIGHUP)}
    try:
        yield
    finally:
        for s, h in previous.items():
            signal.signal(s, h)


def train(
    method: str,
    scenario: str,
    steps: int | None = None,
    seed: int = 0,
    out: str | os.PathLike | None = None,
    set: list[str] | tuple[str, ...] = (),
    config: str | os.PathLike | None = None,
    force: bool = False,
    progress=None,
) -> dict:
    """Train one run with the Rust trainer (as `uavnav train` does), with the
    GIL released, and return the final test's metrics plus ``run_dir`` (and
    ``already_finished``, false).

    ``set`` takes ``"key=value"`` overrides, e.g. ``["train.lr=1e-3"]``.
    ``progress``, a callable, is called with each event as a dict:
    ``{"event": "begin", "step", "total", ...}``, ``"step"`` every 1 000
    steps, ``"evaluating"`` as an evaluation (or, with ``"test"`` true, the
    final test) starts, ``"eval"`` with its metrics. Ctrl-C, SIGTERM or
    SIGHUP (or an exception raised by ``progress``) save a checkpoint within
    a second and raise ``KeyboardInterrupt`` (or that exception); continue
    with :func:`resume`.
    """
    with _stops_on_termination():
        return _native.train(method, scenario, steps, seed, _path(out), list(set), _path(config), force, progress)


def resume(run_dir: str | os.PathLike, progress=None) -> dict:
    """Continue an interrupted run bit-exactly; returns its test metrics
    (for a run that had finished, its test result as it is, with
    ``already_finished`` true: no error, as ``uavnav resume`` prints so and
    exits 0)."""
    with _stops_on_termination():
        return _native.resume(_path(run_dir), progress)


class Policy:
    """A trained run's deterministic policy: ``policy(obs) -> action``, for
    one observation ``(obs_dim,)`` or a batch ``(n, obs_dim)``."""

    def __init__(self, native: _native.NativePolicy):
        self._native = native
        self.obs_dim: int = native.obs_dim
        self.act_dim: int = native.act_dim
        self.method: str = native.method
        self.scenario: str = native.scenario

    def __call__(self, obs) -> np.ndarray:
        return self._native(np.ascontiguousarray(obs, dtype=np.float32))

    def __repr__(self) -> str:
        return f"Policy(method={self.method!r}, scenario={self.scenario!r})"


def load_policy(run_dir: str | os.PathLike) -> Policy:
    """The policy of a run directory's latest checkpoint."""
    return Policy(_native.load_policy(_path(run_dir)))


def evaluate(
    run_dir: str | os.PathLike,
    scenario: str | None = None,
    episodes: int = 50,
    name: str | None = None,
    **env_options,
) -> dict:
    """Flies a run's policy on the fixed test episodes of another scenario
    (a name, a scenario .toml or a scene .json) or with other env options
    over the run's own (``wind_mean=[2, 0, 0]``, ``gnss_sigma=0.5``, ...), as
    ``uavnav eval RUN_DIR --scenario S --set env.KEY=VALUE`` does. The
    results go to ``RUN_DIR/transfer/NAME/``, never over the run's own;
    returns ``transfer.json`` with ``dir`` added."""
    sets = [f"env.{k}={json.dumps(v)}" for k, v in env_options.items()]
    out, result = _native.transfer(_path(run_dir), scenario, sets, name, episodes)
    return {**json.loads(result), "dir": out}


def studies() -> list[str]:
    """The names of the built-in studies (``configs/experiments/``)."""
    return list(_native.studies())


def run_study(
    study: str,
    out: str | os.PathLike | None = None,
    seeds: int | None = None,
    steps: int | None = None,
    jobs: int | None = None,
    set: list[str] | tuple[str, ...] = (),
) -> dict:
    """Run (or continue) a whole study, as ``uavnav experiment`` does: every
    (method, seed) run, ``jobs`` at a time with the GIL released, then its
    report. ``study`` is a built-in name or a study ``.toml``. Returns the
    counts of ``finished``, ``skipped``, ``interrupted`` runs, the ``failed``
    ones as ``(method, seed, error)``, the study ``dir`` and the ``report``
    path (``None`` if interrupted). Ctrl-C, SIGTERM or SIGHUP stop every run
    at a checkpoint and raise ``KeyboardInterrupt``; the same call continues
    the study.
    """
    with _stops_on_termination():
        return _native.run_study(study, _path(out), seeds, steps, jobs, list(set))


def report(study_dir: str | os.PathLike) -> str:
    """Rebuild a study directory's ``report.md``, ``report.json``, CSV tables
    and figures; returns the report's path."""
    return str(_native.report(_path(study_dir)))


def view(
    dir: str | os.PathLike,
    out: str | os.PathLike,
    episodes: list[int] | str | None = None,
    methods: list[str] | tuple[str, ...] = (),
    seeds: list[int] | tuple[int, ...] = (0,),
) -> dict:
    """Writes the 3D replay page of a run or study directory, as ``uavnav
    view`` does (docs/viewer.md): one HTML file to open in a browser.
    ``episodes``: test episode indices, or ``"all"``; by default the first
    ten. ``methods`` and ``seeds`` choose within a study (all methods, seed
    0 by default). Returns the page's path and its numbers of runs and
    episodes."""
    if episodes is not None and not isinstance(episodes, str):
        episodes = ",".join(str(int(i)) for i in episodes)
    runs, shown = _native.view(_path(dir), _path(out), episodes, list(methods), [int(s) for s in seeds])
    return {"path": os.fspath(out), "runs": runs, "episodes": shown}
