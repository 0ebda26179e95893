"""Every run writes TensorBoard event files (`RUN_DIR/tb/`): TensorBoard's
own reader gives back the scalars the JSONL logs hold, to f32 precision;
a killed and resumed run reads as the uninterrupted one (TensorBoard drops
what the killed session logged past its checkpoint); and a study's
directory shows each method and seed as a run of its own."""

import json
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator
from tensorboard.backend.event_processing.event_multiplexer import EventMultiplexer

ARGS = ["train", "--method", "dpca-arf-per-sac", "--scenario", "nh-center", "--steps", "6000", "--seed", "4"]
SETS = ["train.learning_starts=500", "eval.every=1000", "eval.episodes=2", "eval.test_episodes=2"]
# Tags that hold wall-clock speed: they differ between any two runs.
CLOCK = {"time/steps_per_sec"}


def train_cmd(uavnav_bin, out):
    return [uavnav_bin, *ARGS, "--out", str(out)] + [a for s in SETS for a in ("--set", s)]


def scalars(tb: Path) -> dict:
    ea = EventAccumulator(str(tb), size_guidance={"scalars": 0})
    ea.Reload()
    return {t: [(e.step, e.value) for e in ea.Scalars(t)] for t in ea.Tags()["scalars"]}


def lines(path: Path) -> list:
    return [json.loads(x) for x in path.read_text().splitlines()]


@pytest.fixture(scope="module")
def run(tmp_path_factory, uavnav_bin):
    out = tmp_path_factory.mktemp("tb") / "run"
    subprocess.run(train_cmd(uavnav_bin, out), check=True, capture_output=True)
    return out


def f32(x):
    return float(np.float32(x))


def test_tensorboard_reads_back_the_jsonl_scalars(run):
    s = scalars(run / "tb")
    evals, episodes = lines(run / "evals.jsonl"), lines(run / "episodes.jsonl")
    assert len(evals) == 6
    for key in ["success_rate", "collision_rate", "avg_episode_length", "reference_return", "normalized_return"]:
        assert s[f"eval/{key}"] == [(e["step"], f32(e[key])) for e in evals], key
    assert s["eval/mean_alpha"] == [(e["step"], f32(e["alpha"])) for e in evals]
    assert s["eval/mean_critic_loss"] == [(e["step"], f32(e["critic_loss"])) for e in evals]
    for term in ["goal", "obstacle", "altitude", "heading"]:
        assert s[f"arf/lambda_{term}"] == [(e["step"], f32(e["lambda"][term])) for e in evals]
    # ARF moves the weights: the last λ_goal is not the first.
    assert s["arf/lambda_goal"][0][1] != s["arf/lambda_goal"][-1][1]
    names = ["p1", "p2", "p3", "p4", "p5", "d_xy", "dz", "dpsi", "v_xy", "v_z"]
    for i, name in enumerate(names):
        assert s[f"gate/{name}"] == [(e["step"], f32(e["gate"][i])) for e in evals]
    assert s["train/return"] == [(e["step"], f32(e["return"])) for e in episodes]
    assert s["train/length"] == [(e["step"], f32(e["length"])) for e in episodes]
    assert s["train/success"] == [(e["step"], float(e["outcome"] == "success")) for e in episodes]
    # Losses and alpha of the update at every 1000th step, after learning starts.
    assert [step for step, _ in s["loss/critic"]] == [1000, 2000, 3000, 4000, 5000, 6000]
    assert all(v > 0 for _, v in s["loss/alpha"])


def test_a_resumed_run_reads_as_the_uninterrupted_one(run, uavnav_bin, tmp_path):
    out = tmp_path / "run"
    child = subprocess.Popen(train_cmd(uavnav_bin, out), stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    # Killed (no chance to checkpoint) once two episodes past the second
    # evaluation's checkpoint are in episodes.jsonl: the first of them is
    # then in the event file too (a kill can fall between an episode's JSONL
    # line and its TensorBoard record), and the resumed run does those steps again.
    deadline = time.time() + 120
    while time.time() < deadline and child.poll() is None:
        ev, ep = out / "evals.jsonl", out / "episodes.jsonl"
        evals = ev.read_text().split("\n")[:-1] if ev.exists() else []  # whole lines only
        if len(evals) >= 2:
            past = [x for x in ep.read_text().split("\n")[:-1] if json.loads(x)["step"] > json.loads(evals[1])["step"]]
            if len(past) >= 2:
                child.kill()
                break
        time.sleep(0.002)
    child.communicate(timeout=120)
    assert not (out / "test.json").exists(), "the run finished before the kill; nothing was tested"
    checkpoint_step = json.loads((out / "checkpoint" / "state.json").read_text())["step"]
    logged = scalars(out / "tb")["train/return"]
    assert logged[-1][0] > checkpoint_step, "nothing was logged past the checkpoint; nothing was tested"
    subprocess.run([uavnav_bin, "resume", str(out)], check=True, capture_output=True)
    assert len(list((out / "tb").glob("events.out.tfevents.*"))) == 2
    resumed, whole = scalars(out / "tb"), scalars(run / "tb")
    assert resumed.keys() == whole.keys()
    for tag in whole.keys() - CLOCK:
        assert resumed[tag] == whole[tag], tag


def test_a_study_shows_each_method_and_seed_as_a_run(tmp_path, uavnav_bin):
    study = tmp_path / "study.toml"
    study.write_text('name = "tb"\nscenario = "simple-avoid"\nmethods = ["sac", "td3"]\nseeds = 2\nsteps = 1500\n'
                     'reference = "sac"\nproposed = "td3"\n'
                     'set = ["train.learning_starts=500", "eval.every=1500", "eval.test_episodes=2", "eval.episodes=1"]\n')
    out = tmp_path / "out"
    res = subprocess.run([uavnav_bin, "experiment", str(study), "--out", str(out), "--jobs", "2"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    m = EventMultiplexer()
    m.AddRunsFromDirectory(str(out))
    m.Reload()
    assert sorted(m.Runs()) == ["sac/seed0/tb", "sac/seed1/tb", "td3/seed0/tb", "td3/seed1/tb"]
    for r in m.Runs():
        assert len(m.Scalars(r, "eval/success_rate")) == 1
