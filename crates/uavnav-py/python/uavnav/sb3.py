"""Our trained runs as Stable-Baselines3 models, and the one name map
between our tensors and SB3's.

    model = uavnav.export_sb3("runs/sac/nh-center/seed0", "model.zip")
    # later, anywhere with SB3 and no uavnav:
    from stable_baselines3 import SAC
    model = SAC.load("model.zip")
    action, _ = model.predict(obs, deterministic=True)

SB3 can hold the actors that are an MLP: the methods on SAC (``sac``,
``per-sac``, ``arf-sac``, ``arf-per-sac``, ``arf-final-sac``, ``wide-sac``),
``td3`` and ``ddpg``. DPCA's gate, AM-SAC's attention and scale-sac's scale
are not SB3 modules; export those with ``uavnav export --format onnx``.

What the file holds (docs/export.md, "Stable-Baselines3"): the actor, the
critics and their targets (from the run's newest checkpoint; a run that keeps
only ``model.safetensors`` has no targets, so they start as copies of the
critics, as SB3 initialises them), SAC's temperature, and SB3 hyperparameters
equal to the run's. SB3's optimizers start fresh (Adam's moments are ours,
not carried) and its replay buffer is empty; SB3 continues with its own
uniform replay and the env's fixed reward, as PER and ARF are ours.
"""

from __future__ import annotations

import json
import os
import re

from . import _native

#: The ``actor_body`` values whose actor is a plain MLP.
MLP_BODIES = ("mlp", "wide")


def sb3_name(ours: str) -> str:
    """SB3's name for one of our tensors. The same words (``actor.latent_pi``,
    ``actor.mu``, ``critic.qf0``, ``critic_target``, ...); only the layer
    numbers differ: our MLPs number their Linear layers 0, 1, 2, ...; SB3's
    ``nn.Sequential`` counts the activation modules between them too, so our
    layer ``i`` is SB3's module ``2 i``. Names without a layer number
    (``actor.mu.weight`` of SAC, ``log_ent_coef``) are the same."""
    return re.sub(r"\b(latent_pi|mu|qf\d+)\.(\d+)\.", lambda m: f"{m[1]}.{2 * int(m[2])}.", ours)


def _widths(tensors: dict, prefix: str) -> list[int]:
    """The output widths of the Linear layers ``prefix0``, ``prefix1``, ..."""
    widths = []
    while f"{prefix}{len(widths)}.bias" in tensors:
        widths.append(len(tensors[f"{prefix}{len(widths)}.bias"]))
    return widths


def _model(cfg: dict, tensors: dict, env):
    """The SB3 algorithm object with the run's hyperparameters and networks'
    shapes (not yet its weights)."""
    import numpy as np
    import torch
    import stable_baselines3 as sb3
    from stable_baselines3.common.noise import NormalActionNoise

    t = cfg["train"]
    activation = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}[t["activation"]]
    common = dict(
        learning_rate=t["lr"],
        buffer_size=t["buffer_size"],
        learning_starts=t["learning_starts"],
        batch_size=t["batch_size"],
        tau=t["tau"],
        gamma=t["gamma"],
        train_freq=t["train_freq"],
        gradient_steps=t["gradient_steps"],
        seed=cfg["seed"],
        device="cpu",
        verbose=0,
    )
    qf = _widths(tensors, "critic.qf0.")[:-1]
    if cfg["algorithm"] == "sac":
        pi = _widths(tensors, "actor.latent_pi.")
        sac = cfg["sac"]
        target_entropy = "auto" if sac.get("target_entropy") is None else sac["target_entropy"]  # auto: -dim(A), ours too
        return sb3.SAC(
            "MlpPolicy",
            env,
            ent_coef=f"auto_{sac['initial_alpha']}",
            target_entropy=target_entropy,
            policy_kwargs=dict(net_arch=dict(pi=pi, qf=qf), activation_fn=activation),
            **common,
        )
    pi = _widths(tensors, "actor.mu.")[:-1]
    td3 = cfg["td3"]
    act_dim = env.action_space.shape[0]
    noise = NormalActionNoise(np.zeros(act_dim), np.full(act_dim, td3["action_noise"]))
    kwargs = dict(policy_kwargs=dict(net_arch=dict(pi=pi, qf=qf), activation_fn=activation), action_noise=noise)
    if cfg["algorithm"] == "ddpg":  # SB3's DDPG is TD3 with the same three switches off (algo/ddpg.rs)
        return sb3.DDPG("MlpPolicy", env, **kwargs, **common)
    return sb3.TD3(
        "MlpPolicy",
        env,
        policy_delay=td3["policy_delay"],
        target_policy_noise=td3["target_noise"],
        target_noise_clip=td3["target_noise_clip"],
        **kwargs,
        **common,
    )


def export_sb3(run_dir: str | os.PathLike, path: str | os.PathLike, env=None):
    """Writes a run's trained agent as a Stable-Baselines3 model file that
    ``SAC.load`` / ``TD3.load`` / ``DDPG.load`` open with no uavnav code,
    built by SB3 itself and saved with its own ``save``; returns the model.

    ``env``: the env the model is attached to (for continuing with
    ``model.learn``); by default the run's own scenario and env options.
    Raises ``ValueError`` for a method whose actor SB3 cannot represent."""
    from .envs import UavNavEnv

    config, source, tensors = _native.run_tensors(os.fspath(run_dir))
    cfg = json.loads(config)
    if cfg["actor_body"] not in MLP_BODIES:
        raise ValueError(
            f"method {cfg['method']!r} has a {cfg['actor_body']!r} actor body, which SB3 cannot represent: "
            f"SB3 export takes actor bodies {', '.join(MLP_BODIES)} (methods on sac, td3, ddpg); "
            "use `uavnav export --format onnx` for the others"
        )
    try:
        import torch
        import stable_baselines3  # noqa: F401
    except ImportError as e:
        missing = e.name or e
        raise ImportError(f"export_sb3 needs the [sb3] extra ({missing} is not installed): pip install 'uavnav[sb3]'") from None
    env = env if env is not None else UavNavEnv(cfg["scenario"], **cfg.get("env", {}))
    model = _model(cfg, tensors, env)

    expected = model.policy.state_dict()
    weights = {}
    for ours, v in tensors.items():
        if ours.startswith("optim.") or ours == "log_ent_coef":
            continue
        name = sb3_name(ours)
        if name not in expected or expected[name].numel() != v.size:
            raise ValueError(f"tensor {ours!r} ({v.size} values) has no SB3 counterpart {name!r} of that size")
        weights[name] = torch.from_numpy(v.copy()).reshape(expected[name].shape)
    if source == "model":  # no targets kept: copies of the networks, as SB3 starts them
        for name in expected:
            for target in ("critic_target.", "actor_target."):
                if name.startswith(target):
                    weights[name] = weights[target.replace("_target", "") + name[len(target):]].clone()
    missing = sorted(set(expected) - set(weights))
    if missing:
        raise ValueError(f"the run has no tensors for SB3's {', '.join(missing)}")
    model.policy.load_state_dict(weights, strict=True)
    if cfg["algorithm"] == "sac":
        with torch.no_grad():
            model.log_ent_coef.copy_(torch.from_numpy(tensors["log_ent_coef"].copy()))
    # Saved with the model's attributes and restored by SB3's load.
    model.uavnav_source = {
        "run_dir": os.fspath(run_dir),
        "method": cfg["method"],
        "scenario": cfg["scenario"],
        "seed": cfg["seed"],
        "networks_from": source,
    }
    model.save(os.fspath(path))
    return model
