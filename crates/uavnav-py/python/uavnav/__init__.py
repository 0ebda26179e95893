"""uavnav from Python: the paper's scenarios as Gymnasium environments and
the Rust trainer of every method.

    import gymnasium as gym
    import uavnav

    env = gym.make("uavnav/NHCenter-v0")
    envs = gym.make_vec("uavnav/NHCenter-v0", num_envs=64, vectorization_mode="vector_entry_point")
    metrics = uavnav.train(method="dpca-arf-per-sac", scenario="simple-avoid", steps=200_000, seed=0)
    policy = uavnav.load_policy(metrics["run_dir"])
"""

from __future__ import annotations

import os

import gymnasium
import numpy as np

from . import _native
from .envs import UavNavEnv, UavNavVectorEnv

__all__ = ["UavNavEnv", "UavNavVectorEnv", "Policy", "train", "resume", "load_policy", "METHODS", "ENV_IDS"]

METHODS: list[str] = list(_native.METHODS)

#: Gymnasium id -> our scenario name.
ENV_IDS = {
    "uavnav/SimpleAvoid-v0": "simple-avoid",
    "uavnav/NHCenter-v0": "nh-center",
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


def train(
    method: str,
    scenario: str,
    steps: int | None = None,
    seed: int = 0,
    out: str | os.PathLike | None = None,
    set: list[str] | tuple[str, ...] = (),
    config: str | os.PathLike | None = None,
    force: bool = False,
) -> dict:
    """Train one run with the Rust trainer (as `uavnav train` does), with the
    GIL released, and return the final test's metrics plus ``run_dir``.

    ``set`` takes ``"key=value"`` overrides, e.g. ``["train.lr=1e-3"]``.
    Ctrl-C saves a checkpoint and raises ``KeyboardInterrupt``; continue
    with :func:`resume`.
    """
    return _native.train(method, scenario, steps, seed, _path(out), list(set), _path(config), force)


def resume(run_dir: str | os.PathLike) -> dict:
    """Continue an interrupted run bit-exactly; returns its test metrics."""
    return _native.resume(_path(run_dir))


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
