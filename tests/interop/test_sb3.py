"""`uavnav.export_sb3`: our runs as Stable-Baselines3 model files.

SB3's own `load` opens the file (no uavnav code on that path), and its
`predict(obs, deterministic=True)` gives our policy's actions to 1e-5 on
random observations and on a run's recorded test episodes, for every method
whose actor is an MLP (the refusal of the others is in tests/python, which
needs no SB3). The critics and their targets are checked against a
NumPy forward pass over our tensors under our own names, so a wrong name map
(layer numbers, critic order, targets) cannot pass by being wrong twice."""

import json
import tomllib
from pathlib import Path

import numpy as np
import pytest
import stable_baselines3 as sb3

import uavnav
from uavnav.envs import UavNavEnv

ROOT = Path(__file__).resolve().parents[2]
METHODS = ["sac", "per-sac", "arf-sac", "arf-per-sac", "arf-final-sac", "wide-sac", "td3", "ddpg"]
CLASS = {"sac": sb3.SAC, "td3": sb3.TD3, "ddpg": sb3.DDPG}
SETS = ["train.learning_starts=500", "eval.every=1500", "eval.test_episodes=3", "eval.episodes=1"]
TOL = 1e-5


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("sb3")
    for m in METHODS:
        uavnav.train(method=m, scenario="nh-center", steps=1500, seed=4, out=base / m, set=SETS)
    return base


def config(run: Path) -> dict:
    return tomllib.loads((run / "config.toml").read_text())


def load(run: Path, path: Path):
    return CLASS[config(run)["algorithm"]].load(str(path), device="cpu")


def obs_batch(seed: int, n: int = 10_000) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-0.25, 1.25, size=(n, 10)).astype(np.float32)


def q_numpy(tensors: dict, prefix: str, obs: np.ndarray, act: np.ndarray, activation) -> np.ndarray:
    """Q(s, a) of one of our critics from our tensors, in float64."""
    h = np.concatenate([obs, act], axis=1).astype(np.float64)
    layers = sum(1 for k in tensors if k.startswith(prefix) and k.endswith(".bias"))
    for i in range(layers):
        b = tensors[f"{prefix}{i}.bias"].astype(np.float64)
        w = tensors[f"{prefix}{i}.weight"].astype(np.float64).reshape(len(b), -1)
        h = h @ w.T + b
        if i < layers - 1:
            h = activation(h)
    return h[:, 0]


def episodes_match(model, run: Path) -> int:
    env = UavNavEnv("nh-center")
    steps = 0
    for ep in map(json.loads, (run / "test_episodes.jsonl").read_text().splitlines()):
        obs, _ = env.reset(seed=ep["seed"])
        for recorded in ep["steps"]["action"]:
            got, _ = model.predict(obs, deterministic=True)
            np.testing.assert_allclose(got, recorded, rtol=0, atol=TOL)
            obs, *_ = env.step(np.array(recorded, np.float32))
            steps += 1
    return steps


@pytest.mark.parametrize("method", METHODS)
def test_sb3_load_predicts_our_actions(runs, tmp_path, method):
    run = runs / method
    uavnav.export_sb3(run, tmp_path / "model.zip")
    model = load(run, tmp_path / "model.zip")
    obs = obs_batch(5)
    got, _ = model.predict(obs, deterministic=True)
    np.testing.assert_allclose(got, uavnav.load_policy(run)(obs), rtol=0, atol=TOL)
    assert episodes_match(model, run) > 30
    assert model.uavnav_source["method"] == method and model.uavnav_source["networks_from"] == "checkpoint"


@pytest.mark.parametrize("method", ["sac", "td3", "ddpg"])
def test_critics_and_targets_are_ours(runs, tmp_path, method):
    run = runs / method
    uavnav.export_sb3(run, tmp_path / "model.zip")
    model = load(run, tmp_path / "model.zip")
    _, source, tensors = uavnav._native.run_tensors(str(run))
    assert source == "checkpoint"
    act_fn = {"tanh": np.tanh, "relu": lambda x: np.maximum(x, 0)}[config(run)["train"]["activation"]]
    import torch

    obs = obs_batch(6, 2000)
    act = np.random.default_rng(7).uniform(-1, 1, size=(len(obs), 3)).astype(np.float32)
    with torch.no_grad():
        qs = model.critic(torch.from_numpy(obs), torch.from_numpy(act))
        qs_target = model.critic_target(torch.from_numpy(obs), torch.from_numpy(act))
    critics = 1 if method == "ddpg" else 2
    assert len(qs) == len(qs_target) == critics
    for k in range(critics):
        ours = q_numpy(tensors, f"critic.qf{k}.", obs, act, act_fn)
        ours_target = q_numpy(tensors, f"critic_target.qf{k}.", obs, act, act_fn)
        assert np.abs(ours - ours_target).max() > 1e-4  # 1000 Polyak steps apart: a target is not its critic
        np.testing.assert_allclose(qs[k].numpy()[:, 0], ours, rtol=0, atol=1e-4)
        np.testing.assert_allclose(qs_target[k].numpy()[:, 0], ours_target, rtol=0, atol=1e-4)
    if method == "sac":
        assert model.log_ent_coef.item() == pytest.approx(float(tensors["log_ent_coef"][0]), abs=0)


def test_hyperparameters_are_the_runs(runs, tmp_path):
    for method in ["sac", "td3"]:
        run = runs / method
        uavnav.export_sb3(run, tmp_path / f"{method}.zip")
        model, cfg = load(run, tmp_path / f"{method}.zip"), config(run)
        t = cfg["train"]
        assert (model.gamma, model.tau, model.batch_size, model.buffer_size, model.learning_starts) == (
            t["gamma"], t["tau"], t["batch_size"], t["buffer_size"], t["learning_starts"])
        assert model.learning_rate == t["lr"] and model.seed == cfg["seed"]
        assert model.policy.net_arch == {"pi": t["hidden"], "qf": t["hidden"]}
        if method == "sac":
            assert model.target_entropy == -3.0
        else:
            assert (model.policy_delay, model.target_policy_noise, model.target_noise_clip) == (
                cfg["td3"]["policy_delay"], cfg["td3"]["target_noise"], cfg["td3"]["target_noise_clip"])
            assert model.action_noise._sigma.tolist() == [cfg["td3"]["action_noise"]] * 3


def test_the_widened_actor_keeps_its_width(runs, tmp_path):
    run = runs / "wide-sac"
    model = uavnav.export_sb3(run, tmp_path / "model.zip")
    pi = model.policy.net_arch["pi"]
    assert pi[0] > config(run)["train"]["hidden"][0] and pi[1:] == config(run)["train"]["hidden"][1:]


@pytest.mark.parametrize("method", ["sac", "td3", "ddpg"])
def test_published_runs_export_from_their_model_file(tmp_path, method):
    """A published run keeps `model.safetensors` only: no targets, which
    start as copies of the networks (as SB3 starts them)."""
    run = ROOT / "docs" / "results" / "main-3d" / method / "seed0"
    uavnav.export_sb3(run, tmp_path / "model.zip")
    model = load(run, tmp_path / "model.zip")
    assert model.uavnav_source["networks_from"] == "model"
    obs = obs_batch(8)
    got, _ = model.predict(obs, deterministic=True)
    np.testing.assert_allclose(got, uavnav.load_policy(run)(obs), rtol=0, atol=TOL)
    sd = model.policy.state_dict()
    for name, v in sd.items():
        if "_target." in name:
            assert (v == sd[name.replace("_target.", ".")]).all(), name


def test_sb3_continues_training_from_the_file(runs, tmp_path):
    uavnav.export_sb3(runs / "sac", tmp_path / "model.zip")
    model = sb3.SAC.load(str(tmp_path / "model.zip"), env=UavNavEnv("nh-center"), device="cpu")
    before = model.actor.mu.weight.detach().clone()
    model.learn(total_timesteps=700)  # learning_starts 500: 200 updates
    assert model.num_timesteps == 700
    assert not (model.actor.mu.weight.detach() == before).all()

