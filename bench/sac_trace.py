#!/usr/bin/env python3
"""SAC's inner state over training, SB3 against ours, on nh-center (a diagnostic).

For the open question of docs/benchmarks.md (why SB3's SAC tests better than
ours with the same settings). Every `--every` steps it records, for each
trainer and seed: the temperature α, the policy entropy −E[log π(a|s)] and
min-Q of the policy's and of the stored actions, all on 4 096 states drawn
from that trainer's own replay buffer and computed by the same PyTorch code
(our weights are loaded into an SB3 policy; our safetensors use SB3's names
but number only the Linear layers), and the training-episode success rate
over the last `--every` steps. Ours at step n is a run of n steps (the `sac`
trainer has no schedule that depends on the total, so it is the same run
stopped at n).

    pip install -r bench/requirements.txt   # into the venv scripts/test-python builds
    python bench/sac_trace.py --steps 50000 --every 10000 --seeds 0 1 --out target/sac-trace
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
from pathlib import Path

from sb3_compare import ENV_ID, sb3_sac  # the same SB3 SAC in one place
from uavnav.sb3 import sb3_name  # the one name map (uavnav.export_sb3 uses it)
SAMPLES = 4096


def _policy_stats(model, obs, act) -> dict:
    import torch

    with torch.no_grad():
        a, logp = model.actor.action_log_prob(obs)
        q_pi = torch.min(*model.critic(obs, a)).mean().item()
        q_data = torch.min(*model.critic(obs, act)).mean().item()
    return {"entropy": -logp.mean().item(), "q_pi": q_pi, "q_data": q_data}


def trace_sb3(seed: int, steps: int, every: int, out: str) -> list[dict]:
    import gymnasium as gym
    import torch
    from stable_baselines3.common.callbacks import BaseCallback

    import uavnav  # noqa: F401  (registers the envs)

    torch.set_num_threads(1)

    class Trace(BaseCallback):
        def __init__(self):
            super().__init__()
            self.rows, self.episodes = [], []

        def _on_step(self) -> bool:
            for done, info in zip(self.locals["dones"], self.locals["infos"]):
                if done:
                    self.episodes.append((self.num_timesteps, info.get("outcome")))
            if self.num_timesteps % every == 0:
                data = self.model.replay_buffer.sample(SAMPLES)
                row = {"trainer": "sb3", "seed": seed, "step": self.num_timesteps,
                       "alpha": self.model.log_ent_coef.exp().item()}
                row.update(_policy_stats(self.model, data.observations, data.actions))
                row.update(_train_success(self.episodes, self.num_timesteps, every))
                self.rows.append(row)
            return True

    model = sb3_sac(gym.make(ENV_ID), seed)
    cb = Trace()
    model.learn(total_timesteps=steps, callback=cb)
    return cb.rows


def _train_success(episodes: list, step: int, every: int) -> dict:
    recent = [o for t, o in episodes if t > step - every]
    return {"train_success": sum(o == "success" for o in recent) / max(1, len(recent)), "episodes": len(recent)}


def trace_ours(seed: int, steps: int, every: int, out: str) -> list[dict]:
    import gymnasium as gym
    import numpy as np
    import torch
    from safetensors.numpy import load_file

    import uavnav

    torch.set_num_threads(1)
    model = sb3_sac(gym.make(ENV_ID))
    sd = model.policy.state_dict()
    rng = np.random.default_rng(seed)
    rows = []
    for n in range(every, steps + 1, every):
        run = Path(out) / f"uavnav-seed{seed}-n{n}"
        uavnav.train(method="sac", scenario="nh-center", steps=n, seed=seed, out=run, force=True)
        agent = load_file(run / "checkpoint" / "agent.safetensors")
        weights = {sb3_name(k): torch.tensor(v).reshape(sd[sb3_name(k)].shape)
                   for k, v in agent.items() if k.startswith(("actor.", "critic.")) and sb3_name(k) in sd}
        missing = [k for k in sd if k.startswith(("actor.", "critic.")) and k not in weights]
        assert not missing, f"weights missing from our checkpoint: {missing}"
        model.policy.load_state_dict(weights, strict=False)
        replay = load_file(run / "checkpoint" / "replay.safetensors")
        idx = rng.integers(0, min(n, len(replay["obs"])), SAMPLES)
        row = {"trainer": "uavnav", "seed": seed, "step": n, "alpha": float(np.exp(agent["log_ent_coef"][0]))}
        row.update(_policy_stats(model, torch.tensor(replay["obs"][idx]), torch.tensor(replay["actions"][idx])))
        episodes = [json.loads(line) for line in open(run / "episodes.jsonl")]
        row.update(_train_success([(e["step"], e["outcome"]) for e in episodes], n, every))
        rows.append(row)
    return rows


def _call(args):
    fn, seed, steps, every, out = args
    return fn(seed, steps, every, out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=50_000)
    ap.add_argument("--every", type=int, default=10_000)
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1])
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--out", default="target/sac-trace")
    a = ap.parse_args()
    if a.every <= 2000:
        ap.error("--every must exceed the 2 000 learning_starts steps")
    Path(a.out).mkdir(parents=True, exist_ok=True)
    jobs = [(fn, s, a.steps, a.every, a.out) for fn in (trace_sb3, trace_ours) for s in a.seeds]
    with mp.get_context("spawn").Pool(a.jobs) as pool:
        rows = [r for rs in pool.map(_call, jobs) for r in rs]
    rows.sort(key=lambda r: (r["seed"], r["step"], r["trainer"]))
    lines = ["| seed | step | trainer | α | entropy (target −3) | min-Q of π | min-Q of data | train success |",
             "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['seed']} | {r['step']} | {r['trainer']} | {r['alpha']:.3f} | {r['entropy']:.2f} | "
                     f"{r['q_pi']:.1f} | {r['q_data']:.1f} | {r['train_success']:.2f} ({r['episodes']} eps) |")
    print("\n".join(lines))
    Path(a.out, "sac_trace.json").write_text(json.dumps(rows, indent=1) + "\n")
    Path(a.out, "sac_trace.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
