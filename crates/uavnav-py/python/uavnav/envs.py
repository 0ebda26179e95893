"""The Gymnasium environments over the Rust simulator.

``UavNavEnv`` is one env (``gymnasium.Env``); ``UavNavVectorEnv`` steps N of
them in Rust per call (``gymnasium.vector.VectorEnv``, same-step autoreset).
The reward is Eq. 19 with every weight 1 (the fixed reward of the non-ARF
methods); ``info["reward_terms"]`` holds the terms for reweighting (ARF).
Actions are in [-1, 1] per component; the pendulum's torque is 2·a.
"""

from __future__ import annotations

import json
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from . import _native

OUTCOMES = np.array(_native.OUTCOMES)
TERMS: tuple[str, ...] = tuple(_native.REWARD_TERMS)
RENDER_SIZE = (400, 400)


def _spaces(native) -> tuple[spaces.Box, spaces.Box, str, int, list[str]]:
    name, obs_low, obs_high, act_low, act_high, max_steps, obs_names = native.spec()
    obs = spaces.Box(np.array(obs_low, np.float32), np.array(obs_high, np.float32), dtype=np.float32)
    act = spaces.Box(np.array(act_low, np.float32), np.array(act_high, np.float32), dtype=np.float32)
    return obs, act, name, max_steps, list(obs_names)


class UavNavEnv(gym.Env):
    """One uavnav scenario: ``simple-avoid``, ``nh-center``, ``pendulum``, or
    a scenario ``.toml`` / scene ``.json`` path.

    ``info`` holds ``outcome`` (running, success, collision, out_of_bounds,
    timeout) and ``reward_terms`` (goal, obstacle, altitude, heading,
    terminal) after every step.

    Further keyword arguments are env options, as a run config's ``[env]``
    section has them (docs/architecture.md, "Design variants" and
    "Imperfections"): ``reward_form`` ("paper", "code_base"), ``success``
    ("horizontal", "3d"), ``start_yaw`` ("fixed", "uniform"),
    ``camera_rows`` ("all", "above_horizon"), ``observation`` ("bands",
    "grid") with ``cells=[rows, columns]``, the imperfections, e.g.
    ``tau_velocity=0.3``, ``wind_mean=[2.0, 0.0, 0.0]``, ``gnss_sigma=0.5``,
    and the vehicle (docs/vehicles.md): ``vehicle="quadrotor"``,
    ``airframe="s500"``, ``physics_hz=500.0``, ``velocity_noise=0.05``,
    ``camera_mount="body"``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, scenario: str = "simple-avoid", render_mode: str | None = None, **env_options):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode={render_mode!r}: allowed are None and 'rgb_array'")
        self.scenario = scenario
        self.render_mode = render_mode
        self.env_options = dict(env_options)
        self._native = _native.NativeEnv(scenario, json.dumps(self.env_options))
        self.observation_space, self.action_space, self.name, self.max_steps, self.obs_names = _spaces(self._native)
        self._seeded = False

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None:
            obs = self._native.reset(seed)
        elif not self._seeded:
            # A first reset without a seed draws one from Gymnasium's entropy.
            obs = self._native.reset(int(self.np_random.integers(0, 2**63)))
        else:
            obs = self._native.reset(None)
        self._seeded = True
        return obs, {"outcome": "running"}

    def step(self, action):
        action = np.asarray(action, dtype=np.float32).reshape(self.action_space.shape)
        obs, reward, terminated, truncated, outcome, terms = self._native.step(action)
        info = {"outcome": outcome, "reward_terms": dict(zip(TERMS, terms))}
        return obs, reward, terminated, truncated, info

    def render(self):
        if self.render_mode == "rgb_array":
            return self._native.render(*RENDER_SIZE)
        return None

    def position(self) -> tuple[float, float, float]:
        """Where the vehicle is (x, y, z in metres)."""
        return tuple(self._native.position())

    def telemetry(self) -> dict:
        """The vehicle's ``position``, ``yaw``, ``start``, ``goal`` (metres,
        radians) and the velocity ``command`` in force (v_xy, v_z in m/s,
        omega in rad/s): what a flight stack's state estimate gives an
        exported policy's front end (docs/export.md)."""
        position, yaw, start, goal, command = self._native.telemetry()
        return {"position": position, "yaw": yaw, "start": start, "goal": goal, "command": command}

    def depth_image(self) -> np.ndarray:
        """The camera's exact planar depth now, ``(height, width)`` float64 in
        metres, capped at the range (row 0 at the top)."""
        return self._native.depth_image()

    def return_scale(self) -> float:
        """The reference return R_goal + c_g·d_0 that normalises returns."""
        return self._native.return_scale()


class UavNavVectorEnv(gym.vector.VectorEnv):
    """``num_envs`` copies of a scenario, stepped together in Rust.

    Finished sub-envs reset within the same step (``AutoresetMode.SAME_STEP``):
    ``infos["final_obs"]`` and ``infos["final_info"]`` hold what they ended
    with, masked by ``infos["_final_obs"]``.
    """

    metadata = {"render_modes": ["rgb_array"], "autoreset_mode": AutoresetMode.SAME_STEP}

    def __init__(self, num_envs: int, scenario: str = "simple-avoid", render_mode: str | None = None, **env_options):
        if render_mode is not None and render_mode != "rgb_array":
            raise ValueError(f"render_mode={render_mode!r}: allowed are None and 'rgb_array'")
        self.num_envs = int(num_envs)
        self.scenario = scenario
        self.render_mode = render_mode
        self.env_options = dict(env_options)
        options = json.dumps(self.env_options)
        self._native = _native.NativeVecEnv(scenario, self.num_envs, 0, options)
        probe = _native.NativeEnv(scenario, options)
        self.single_observation_space, self.single_action_space, self.name, self.max_steps, self.obs_names = _spaces(
            probe
        )
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._seeded = False

    def reset(self, *, seed: int | list[int | None] | None = None, options: dict[str, Any] | None = None):
        if isinstance(seed, (list, tuple)):
            if len(seed) != self.num_envs:
                raise ValueError(f"{len(seed)} seeds for {self.num_envs} envs")
            if all(s is None for s in seed):
                seed = None
            elif seed[0] is not None and list(seed) == [seed[0] + i for i in range(self.num_envs)]:
                seed = seed[0]
            else:
                raise ValueError("uavnav vector envs take a seed s (env i gets s + i), the list [s, s+1, ...], or None")
        super().reset(seed=seed)
        if seed is None and not self._seeded:
            seed = int(self.np_random.integers(0, 2**62))
        self._seeded = True
        obs = self._native.reset(seed)
        return obs, {}

    def step(self, actions):
        actions = np.ascontiguousarray(actions, dtype=np.float32).reshape(self.num_envs, -1)
        obs, rewards, terminated, truncated, final_obs, codes, terms = self._native.step(actions)
        done = terminated | truncated
        infos: dict[str, Any] = {
            "outcome": OUTCOMES[codes],
            "_outcome": np.ones(self.num_envs, dtype=bool),
            "reward_terms": {k: terms[:, i] for i, k in enumerate(TERMS)},
            "_reward_terms": np.ones(self.num_envs, dtype=bool),
        }
        if done.any():
            infos["final_obs"] = final_obs
            infos["_final_obs"] = done
            infos["final_info"] = {
                "outcome": infos["outcome"],
                "_outcome": done,
                "reward_terms": infos["reward_terms"],
                "_reward_terms": done,
            }
            infos["_final_info"] = done
        return obs, rewards, terminated, truncated, infos

    def render(self):
        """Top views of every sub-env, stacked: ``(num_envs, H, W, 3)``."""
        if self.render_mode != "rgb_array":
            return None
        return np.stack([self._native.render(i, *RENDER_SIZE) for i in range(self.num_envs)])
