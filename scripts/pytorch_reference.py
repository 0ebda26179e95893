"""Reference values for the Rust learners, computed with PyTorch autograd.

Writes crates/uavnav-rl/tests/fixtures/pytorch_reference.json: initial
weights, batches, noise, and the weights and losses after a few updates of
SAC (with a DPCA actor, PER weights), TD3 and DDPG, following the update
order and conventions of Stable-Baselines3 (which the paper's code uses):

  SAC : ent-coef loss on log alpha, critic loss 0.5 * sum_i mean(w (Q_i - y)^2),
        actor loss mean(alpha log pi - min Q), polyak targets.
  TD3 : critic loss sum_i mean(w (Q_i - y)^2), target smoothing noise clipped,
        actor (-Q_1) and targets every policy_delay updates.
  DDPG: TD3 with one critic, delay 1, no smoothing.

Run:  python scripts/pytorch_reference.py   (needs torch; not needed by the tests)
"""
import json
import math
import pathlib

import torch
from torch import nn

torch.set_default_dtype(torch.float64)
OBS, ACT, HIDDEN, BATCH, DPCA_H = 5, 2, [4, 3], 6, 4
GAMMA, TAU, LR = 0.99, 0.005, 3e-4


def mlp(sizes, last_act):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i < len(sizes) - 2 or last_act:
            layers.append(nn.Tanh())
    return nn.Sequential(*layers)


def linears(seq):
    return [m for m in seq if isinstance(m, nn.Linear)]


class Dpca(nn.Module):
    """Eq. 26-30: g = sigmoid(Phi(f) + Phi(max(f) 1)), out = f * g."""

    def __init__(self, d, h):
        super().__init__()
        self.phi = nn.Sequential(nn.Linear(d, h), nn.ReLU(), nn.Linear(h, d))

    def forward(self, f):
        m = f.max(dim=1, keepdim=True).values.expand_as(f)
        return f * torch.sigmoid(self.phi(f) + self.phi(m))


class GaussianActor(nn.Module):
    def __init__(self, dpca):
        super().__init__()
        self.dpca = Dpca(OBS, DPCA_H) if dpca else None
        self.latent = mlp([OBS] + HIDDEN, True)
        self.mu = nn.Linear(HIDDEN[-1], ACT)
        self.log_std = nn.Linear(HIDDEN[-1], ACT)

    def sample(self, obs, eps):
        f = self.dpca(obs) if self.dpca is not None else obs
        h = self.latent(f)
        mu, log_std = self.mu(h), torch.clamp(self.log_std(h), -20, 2)
        std = log_std.exp()
        u = mu + std * eps
        a = torch.tanh(u)
        normal = torch.distributions.Normal(mu, std)
        logp = normal.log_prob(u).sum(dim=1) - torch.log(1 - a**2 + 1e-6).sum(dim=1)
        return a, logp

    def named(self, prefix):
        out = {}
        if self.dpca is not None:
            for i, l in enumerate(linears(self.dpca.phi)):
                out[f"{prefix}dpca.phi.{i}.weight"] = l.weight
                out[f"{prefix}dpca.phi.{i}.bias"] = l.bias
        for i, l in enumerate(linears(self.latent)):
            out[f"{prefix}latent_pi.{i}.weight"] = l.weight
            out[f"{prefix}latent_pi.{i}.bias"] = l.bias
        for n in ["mu", "log_std"]:
            out[f"{prefix}{n}.weight"] = getattr(self, n).weight
            out[f"{prefix}{n}.bias"] = getattr(self, n).bias
        return out


class DetActor(nn.Module):
    def __init__(self):
        super().__init__()
        self.net = mlp([OBS] + HIDDEN + [ACT], True)

    def forward(self, obs):
        return self.net(obs)

    def named(self, prefix):
        out = {}
        for i, l in enumerate(linears(self.net)):
            out[f"{prefix}mu.{i}.weight"] = l.weight
            out[f"{prefix}mu.{i}.bias"] = l.bias
        return out


class Critics(nn.Module):
    def __init__(self, n):
        super().__init__()
        self.qs = nn.ModuleList([mlp([OBS + ACT] + HIDDEN + [1], False) for _ in range(n)])

    def forward(self, obs, act):
        x = torch.cat([obs, act], dim=1)
        return [q(x).squeeze(1) for q in self.qs]

    def named(self, prefix):
        out = {}
        for k, q in enumerate(self.qs):
            for i, l in enumerate(linears(q)):
                out[f"{prefix}qf{k}.{i}.weight"] = l.weight
                out[f"{prefix}qf{k}.{i}.bias"] = l.bias
        return out


def flat(d):
    return {k: v.detach().reshape(-1).tolist() for k, v in d.items()}


def polyak(target, source):
    with torch.no_grad():
        for t, s in zip(target.parameters(), source.parameters()):
            t.mul_(1 - TAU).add_(TAU * s)


def batch(g):
    return {
        "obs": torch.rand(BATCH, OBS, generator=g),
        "actions": torch.rand(BATCH, ACT, generator=g) * 2 - 1,
        "rewards": torch.randn(BATCH, generator=g),
        "next_obs": torch.rand(BATCH, OBS, generator=g),
        "dones": (torch.rand(BATCH, generator=g) < 0.3).double(),
        # Non-uniform IS weights exercise the PER loss (Eq. 48).
        "weights": torch.rand(BATCH, generator=g) * 0.9 + 0.1,
    }


def sac_case(g):
    actor, critic = GaussianActor(dpca=True), Critics(2)
    critic_t = Critics(2)
    critic_t.load_state_dict(critic.state_dict())
    log_alpha = torch.zeros(1, requires_grad=True)
    opt_a = torch.optim.Adam(actor.parameters(), lr=LR)
    opt_c = torch.optim.Adam(critic.parameters(), lr=LR)
    opt_e = torch.optim.Adam([log_alpha], lr=LR)
    target_entropy = -float(ACT)
    init = {**flat(actor.named("actor.")), **flat(critic.named("critic.")), **flat(critic_t.named("critic_target.")), "log_ent_coef": [0.0]}
    steps = []
    for _ in range(3):
        b = batch(g)
        eps_pi, eps_next = torch.randn(BATCH, ACT, generator=g), torch.randn(BATCH, ACT, generator=g)
        a_pi, logp = actor.sample(b["obs"], eps_pi)
        alpha = log_alpha.detach().exp()
        ent_loss = -(log_alpha * (logp + target_entropy).detach()).mean()
        opt_e.zero_grad(); ent_loss.backward(); opt_e.step()
        with torch.no_grad():
            a_next, logp_next = actor.sample(b["next_obs"], eps_next)
            q_next = torch.min(*critic_t(b["next_obs"], a_next)) - alpha * logp_next
            y = b["rewards"] + (1 - b["dones"]) * GAMMA * q_next
        qs = critic(b["obs"], b["actions"])
        critic_loss = 0.5 * sum((b["weights"] * (q - y) ** 2).mean() for q in qs)
        opt_c.zero_grad(); critic_loss.backward(); opt_c.step()
        with torch.no_grad():
            td = y - torch.min(*critic(b["obs"], b["actions"]))
        q_pi = torch.min(*critic(b["obs"], a_pi))
        actor_loss = (alpha * logp - q_pi).mean()
        opt_a.zero_grad(); actor_loss.backward(); opt_a.step()
        polyak(critic_t, critic)
        steps.append({
            "batch": {k: v.reshape(-1).tolist() for k, v in b.items()},
            "eps_pi": eps_pi.reshape(-1).tolist(), "eps_next": eps_next.reshape(-1).tolist(),
            "critic_loss": critic_loss.item(), "actor_loss": actor_loss.item(), "alpha": alpha.item(),
            "td_error": td.tolist(),
        })
    after = {**flat(actor.named("actor.")), **flat(critic.named("critic.")), **flat(critic_t.named("critic_target.")), "log_ent_coef": log_alpha.detach().tolist()}
    return {"init": init, "steps": steps, "after": after}


def td3_case(g, ddpg):
    n, delay, noise_std, clip = (1, 1, 0.0, 0.0) if ddpg else (2, 2, 0.2, 0.5)
    actor, critic = DetActor(), Critics(n)
    actor_t, critic_t = DetActor(), Critics(n)
    actor_t.load_state_dict(actor.state_dict()); critic_t.load_state_dict(critic.state_dict())
    opt_a = torch.optim.Adam(actor.parameters(), lr=LR)
    opt_c = torch.optim.Adam(critic.parameters(), lr=LR)
    names = lambda: {**flat(actor.named("actor.")), **flat(actor_t.named("actor_target.")), **flat(critic.named("critic.")), **flat(critic_t.named("critic_target."))}
    init = names()
    steps = []
    for k in range(1, 5):
        b = batch(g)
        noise = torch.randn(BATCH, ACT, generator=g) * noise_std
        with torch.no_grad():
            a_next = (actor_t(b["next_obs"]) + noise.clamp(-clip, clip)).clamp(-1, 1)
            y = b["rewards"] + (1 - b["dones"]) * GAMMA * torch.stack(critic_t(b["next_obs"], a_next)).min(dim=0).values
        qs = critic(b["obs"], b["actions"])
        critic_loss = sum((b["weights"] * (q - y) ** 2).mean() for q in qs)
        opt_c.zero_grad(); critic_loss.backward(); opt_c.step()
        actor_loss = None
        if k % delay == 0:
            actor_loss = -critic(b["obs"], actor(b["obs"]))[0].mean()
            opt_a.zero_grad(); actor_loss.backward(); opt_a.step()
            polyak(critic_t, critic); polyak(actor_t, actor)
        steps.append({"batch": {kk: v.reshape(-1).tolist() for kk, v in b.items()}, "noise": noise.reshape(-1).tolist(),
                      "critic_loss": critic_loss.item(), "actor_loss": None if actor_loss is None else actor_loss.item()})
    return {"init": init, "steps": steps, "after": names()}


def main():
    torch.manual_seed(0)
    g = torch.Generator().manual_seed(1234)
    out = {"dims": {"obs": OBS, "act": ACT, "hidden": HIDDEN, "batch": BATCH, "dpca_hidden": DPCA_H},
           "torch": torch.__version__, "sac": sac_case(g), "td3": td3_case(g, False), "ddpg": td3_case(g, True)}
    path = pathlib.Path(__file__).resolve().parents[1] / "crates/uavnav-rl/tests/fixtures/pytorch_reference.json"
    path.write_text(json.dumps(out))
    print("wrote", path)


if __name__ == "__main__":
    main()
