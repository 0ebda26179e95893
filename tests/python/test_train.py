"""The trainer from Python against the `uavnav` binary, and the loaded
policy against the trainer's own recorded test episodes."""

import json
import subprocess
import threading
import time

import gymnasium as gym
import numpy as np
import pytest

import uavnav

STEPS = 3000
ARGS = dict(method="sac", scenario="simple-avoid", steps=STEPS, seed=3)
# A short run: learning after 1 000 steps, test on 5 episodes.
SETS = ["train.learning_starts=1000", "eval.every=1500", "eval.test_episodes=5", "eval.episodes=2"]


@pytest.fixture(scope="module")
def py_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("py") / "run"
    return out, uavnav.train(**ARGS, out=out, set=SETS)


def test_python_train_is_the_binary_train_bit_for_bit(py_run, uavnav_bin, tmp_path):
    out, metrics = py_run
    cli = tmp_path / "cli"
    cmd = [uavnav_bin, "train", "--method", "sac", "--scenario", "simple-avoid", "--steps", str(STEPS),
           "--seed", "3", "--out", str(cli), "--json"] + [a for s in SETS for a in ("--set", s)]
    res = subprocess.run(cmd, capture_output=True, text=True, check=True)
    cli_metrics = json.loads(res.stdout)
    assert metrics["run_dir"] == str(out)
    assert metrics["already_finished"] is False
    assert {k: v for k, v in metrics.items() if k not in ("run_dir", "already_finished")} == cli_metrics
    assert (out / "model.safetensors").read_bytes() == (cli / "model.safetensors").read_bytes()
    assert (out / "test_episodes.jsonl").read_text() == (cli / "test_episodes.jsonl").read_text()


def test_loaded_policy_replays_the_recorded_test_episodes(py_run):
    out, metrics = py_run
    policy = uavnav.load_policy(out)
    assert (policy.obs_dim, policy.act_dim, policy.method) == (8, 2, "sac")
    episodes = [json.loads(line) for line in (out / "test_episodes.jsonl").read_text().splitlines()]
    assert len(episodes) == 5 and metrics["episodes"] == 5
    env = gym.make("uavnav/SimpleAvoid-v0").unwrapped
    for ep in episodes:
        obs, _ = env.reset(seed=ep["seed"])
        positions = [env.position()]
        total, length = 0.0, 0
        while True:
            obs, r, term, trunc, info = env.step(policy(obs))
            total += r
            length += 1
            positions.append(env.position())
            if term or trunc:
                break
        assert info["outcome"] == ep["outcome"] and length == ep["length"]
        assert total == pytest.approx(ep["reference_return"], rel=1e-12, abs=1e-9)
        np.testing.assert_allclose(np.array(positions), np.array(ep["trajectory"]), rtol=0, atol=1e-12)
    success = sum(ep["outcome"] == "success" for ep in episodes) / 5
    assert metrics["success_rate"] == success


def test_evaluate_elsewhere_matches_flying_the_policy_in_that_env(py_run):
    # uavnav.evaluate (the Rust transfer) against the loaded policy flown in
    # gym.make with the same keyword argument, episode by episode.
    out, _ = py_run
    r = uavnav.evaluate(out, episodes=3, wind_mean=[1.5, -1.0, 0.0])
    assert r["dir"] == str(out / "transfer" / "simple-avoid,wind_mean=1.5,-1.0,0.0")
    assert r["env"] == {"wind_mean": [1.5, -1.0, 0.0]} and r["trained_on"] == "simple-avoid"
    episodes = [json.loads(line) for line in (out / "transfer" / r["dir"].split("/")[-1] / "test_episodes.jsonl").read_text().splitlines()]
    policy = uavnav.load_policy(out)
    env = gym.make("uavnav/SimpleAvoid-v0", wind_mean=[1.5, -1.0, 0.0]).unwrapped
    for ep in episodes:
        obs, _ = env.reset(seed=ep["seed"])
        length = 0
        while True:
            obs, r_, term, trunc, info = env.step(policy(obs))
            length += 1
            if term or trunc:
                break
        assert (info["outcome"], length) == (ep["outcome"], ep["length"])
    with pytest.raises(ValueError, match="are not the policy's"):
        uavnav.evaluate(out, scenario="nh-center")


def test_policy_takes_batches_and_rejects_bad_shapes(py_run):
    out, _ = py_run
    policy = uavnav.load_policy(out)
    obs = np.random.default_rng(0).uniform(0, 1, size=(7, 8)).astype(np.float32)
    batch = policy(obs)
    assert batch.shape == (7, 2) and np.all(np.abs(batch) <= 1)
    for i in range(7):
        np.testing.assert_allclose(policy(obs[i]), batch[i], rtol=0, atol=1e-6)
    with pytest.raises(ValueError, match=r"expected \(8,\)"):
        policy(np.zeros(5, dtype=np.float32))
    with pytest.raises(ValueError, match="not finite"):
        policy(np.full(8, np.nan, dtype=np.float32))


def test_train_releases_the_gil(tmp_path):
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    t = threading.Thread(target=count)
    t.start()
    start = time.monotonic()
    uavnav.train(method="sac", scenario="pendulum", steps=2000, seed=0, out=tmp_path / "r",
                 set=["train.learning_starts=500", "eval.every=2000", "eval.test_episodes=1",
                      "eval.episodes=1"])
    end = time.monotonic()
    done.set()
    t.join()
    # With the GIL held the thread could not run at all while Rust trains; it
    # runs in both middle quarters of the call (the first holds the setup,
    # done with the GIL), however fast the machine.
    quarter = (end - start) / 4
    for q in (1, 2):
        lo, hi = start + q * quarter, start + (q + 1) * quarter
        assert any(lo <= x < hi for x in ticks), f"no tick in quarter {q + 1} of {end - start:.3f} s"


def test_bad_config_and_existing_run_are_clear_errors(py_run):
    out, _ = py_run
    with pytest.raises(ValueError, match="unknown method `nope`"):
        uavnav.train(method="nope", scenario="simple-avoid", out=out / "x")
    with pytest.raises(ValueError, match="train.lr = -1 is not allowed"):
        uavnav.train(method="sac", scenario="simple-avoid", set=["train.lr=-1"], out=out / "x")
    with pytest.raises(ValueError, match="already holds a run"):
        uavnav.train(**ARGS, out=out, set=SETS)
    # Resuming a finished run is no error: its test result, as `uavnav resume --json` prints it.
    again = uavnav.resume(out)
    assert again["already_finished"] is True
    assert {k: v for k, v in again.items() if k != "already_finished"} == {
        k: v for k, v in py_run[1].items() if k != "already_finished"
    }
    with pytest.raises(OSError, match="config.toml"):
        uavnav.load_policy(out / "missing")


@pytest.mark.parametrize("sig", ["SIGTERM", "SIGHUP"])
def test_sigterm_and_sighup_checkpoint_like_ctrl_c(tmp_path, uavnav_bin, sig):
    import signal
    import sys

    run = tmp_path / "run"
    script = (
        "import uavnav, sys\n"
        "try:\n"
        f"    uavnav.train(method='sac', scenario='simple-avoid', steps=6000, seed=3, out={str(run)!r}, set={SETS!r})\n"
        "except KeyboardInterrupt as e:\n"
        "    print('interrupted:', e); sys.exit(3)\n"
    )
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 120
    while not (run / "evals.jsonl").exists() or not (run / "evals.jsonl").read_text():
        assert time.time() < deadline and child.poll() is None, child.communicate()
        time.sleep(0.02)
    child.send_signal(getattr(signal, sig))
    out, err = child.communicate(timeout=120)
    assert child.returncode == 3, (out, err)
    assert f"stopped by {sig}" in out
    assert (run / "checkpoint" / "COMPLETE").exists() and not (run / "test.json").exists()
    uavnav.resume(run)
    full = tmp_path / "full"
    cmd = [uavnav_bin, "train", "--method", "sac", "--scenario", "simple-avoid", "--steps", "6000", "--seed", "3",
           "--out", str(full)]
    for s in SETS:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True, capture_output=True)
    assert (run / "model.safetensors").read_bytes() == (full / "model.safetensors").read_bytes()


CHILD = """
import json, sys
import uavnav
def progress(e):
    if e["event"] == "evaluating":
        print(json.dumps(e), flush=True)
try:
    uavnav.train(method="sac", scenario="simple-avoid", steps=1000, seed=5, out=sys.argv[1], progress=progress,
                 set=["train.learning_starts=400", "eval.every=500", "eval.episodes=10000", "eval.test_episodes=3",
                      "train.buffer_size=5000"])
except KeyboardInterrupt as e:
    print("interrupted:", e, flush=True)
    sys.exit(130)
"""


@pytest.mark.parametrize("signal_name", ["SIGTERM", "SIGINT"])
def test_a_signal_inside_an_evaluation_stops_python_training_within_a_second(tmp_path, signal_name):
    """`uavnav.train` in a Python process: the progress callback says the
    first evaluation (10 000 episodes, seconds of flying) has started; the
    signal then ends the call within a second with a checkpoint that keeps
    the evaluation due, and `uavnav.resume` finishes as the CLI would."""
    import signal
    import sys

    out = tmp_path / "run"
    child = subprocess.Popen([sys.executable, "-c", CHILD, str(out)], stdout=subprocess.PIPE, text=True)
    line = json.loads(child.stdout.readline())
    assert (line["step"], line["episodes"], line["test"]) == (500, 10000, False)
    sent = time.monotonic()
    child.send_signal(getattr(signal, signal_name))
    rest, _ = child.communicate(timeout=60)
    took = time.monotonic() - sent
    assert child.returncode == 130 and "interrupted" in rest, rest
    assert took <= 1.0, f"{signal_name} took {took:.2f} s to stop the run"
    state = json.loads((out / "checkpoint" / "state.json").read_text())
    assert (state["step"], state["pending"]) == (500, "evaluation")
    events = []
    resumed = uavnav.resume(out, progress=events.append)
    assert resumed["already_finished"] is False and (out / "test.json").exists()
    assert [e["step"] for e in events if e["event"] == "evaluating" and not e["test"]] == [500, 1000]
