#!/usr/bin/env python3
"""Stable-Baselines3's SAC fed our trainer's random numbers: is it the same run?

A diagnostic for the SB3 comparison (docs/benchmarks.md). Our `sac` trainer,
built with `bench/lockstep.patch`, records every random number it draws —
the uniform warm-up actions, the exploration noise ε of each step, the
noise of a^π and a' in each update — and every batch's replay slots. This
script runs SB3's own `SAC.learn` on `uavnav/NHCenter-v0` with all of that
injected (`action_space.sample`, `Normal.rsample` and `replay_buffer.sample`
replaced), from our initial weights and our first episode seed, and then
compares: the training episodes (step and outcome of each), log α, and every
weight of the actor, critics and target critics. What remains different is
floating-point rounding (PyTorch's kernels against ours, both f32), so any
difference in the algorithm, the data path or the replay would show at once,
while rounding alone grows slowly.

The patch (made against commit bb21bd9) adds four small hooks: a
`uavnav_rl::trace` module holding the two streams, a call in the trainer's
warm-up, in `Agent::explore` and in `Sac::update`, and the dump before the
final test (with the first reset's seed in `reset_seed.txt`); if it stops
applying, those are what to redo.

    git worktree add /tmp/lockstep HEAD && cd /tmp/lockstep && git apply bench/lockstep.patch
    cargo build --release
    B=target/release/uavnav
    # initial weights: a run that stops before its first update
    $B train --method sac --scenario nh-center --seed 0 --steps 2001 --set train.train_freq=1000 --out /tmp/ls/init
    $B train --method sac --scenario nh-center --seed 0 --steps 8000 --out /tmp/ls/n8000
    python bench/lockstep.py --init /tmp/ls/init --run /tmp/ls/n8000
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

from sb3_compare import ENV_ID, sb3_sac
from uavnav.sb3 import sb3_name  # the one name map (uavnav.export_sb3 uses it)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--init", required=True, type=Path, help="a patched run stopped before its first update")
    ap.add_argument("--run", required=True, type=Path, help="the patched run to reproduce")
    a = ap.parse_args()

    import gymnasium as gym
    import torch
    from safetensors.numpy import load_file
    from stable_baselines3.common.callbacks import BaseCallback

    import uavnav  # noqa: F401  (registers the envs)

    torch.set_num_threads(1)
    steps = json.loads((a.run / "checkpoint" / "state.json").read_text())["step"]
    noise = np.fromfile(a.run / "noise.f32", dtype=np.float32)
    slots = np.fromfile(a.run / "index.u32", dtype=np.uint32).astype(np.int64)
    at = {"noise": 0, "slots": 0}

    def take(k: int) -> np.ndarray:
        x = noise[at["noise"]:at["noise"] + k]
        at["noise"] += k
        return x.copy()

    model = sb3_sac(gym.make(ENV_ID))
    sd = model.policy.state_dict()
    init = load_file(a.init / "checkpoint" / "agent.safetensors")
    weights = {sb3_name(k): torch.tensor(v).reshape(sd[sb3_name(k)].shape)
               for k, v in init.items() if k.startswith(("actor.", "critic.", "critic_target."))}
    assert set(weights) == set(sd), set(sd) ^ set(weights)
    model.policy.load_state_dict(weights)
    model.env.seed(int((a.run / "reset_seed.txt").read_text()))  # the first reset's seed

    model.action_space.sample = lambda: take(3)  # warm-up actions

    def rsample(self, sample_shape=torch.Size()):  # exploration, a^π, a' — in our order
        return self.loc + self.scale * torch.from_numpy(take(self.loc.numel())).reshape(self.loc.shape)

    torch.distributions.Normal.rsample = rsample
    rb = model.replay_buffer

    def sample(batch_size, env=None):
        idx = slots[at["slots"]:at["slots"] + batch_size]
        at["slots"] += batch_size
        return rb._get_samples(idx, env)

    rb.sample = sample

    class Episodes(BaseCallback):
        def __init__(self):
            super().__init__()
            self.ends = []

        def _on_step(self) -> bool:
            for done, info in zip(self.locals["dones"], self.locals["infos"]):
                if done:
                    self.ends.append((self.num_timesteps, info["outcome"]))
            return True

    cb = Episodes()
    model.learn(total_timesteps=steps, callback=cb)
    assert at["noise"] == len(noise) and at["slots"] == len(slots), "SB3 drew a different amount of randomness"

    ours = [(e["step"], e["outcome"]) for e in map(json.loads, open(a.run / "episodes.jsonl"))]
    same = next((i for i, (x, y) in enumerate(zip(cb.ends, ours)) if x != y), min(len(cb.ends), len(ours)))
    after = load_file(a.run / "checkpoint" / "agent.safetensors")
    sd = model.policy.state_dict()
    worst = max((float(np.abs(sd[sb3_name(k)].numpy().ravel() - v.ravel()).max()), k)
                for k, v in after.items() if k.startswith(("actor.", "critic.", "critic_target.")))
    d_alpha = abs(model.log_ent_coef.item() - float(after["log_ent_coef"][0]))
    print(f"| {steps} | {max(0, steps - 2000)} | {same} of {len(ours)} (SB3 {len(cb.ends)}) | "
          f"{d_alpha:.1e} | {worst[0]:.1e} ({worst[1]}) |")


if __name__ == "__main__":
    main()
