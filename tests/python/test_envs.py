"""The Gymnasium environments: API conformance, and values checked against
independent implementations (Gymnasium's own Pendulum-v1; single envs
against the Rust vector env)."""

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.envs.classic_control.pendulum import PendulumEnv
from gymnasium.utils.env_checker import check_env

import uavnav

IDS = list(uavnav.ENV_IDS)


@pytest.mark.parametrize("env_id", IDS)
def test_passes_gymnasium_env_checker_without_warnings(env_id):
    env = gym.make(env_id, render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)


@pytest.mark.parametrize("env_id,obs_dim,act_dim", [
    ("uavnav/SimpleAvoid-v0", 8, 2),  # Eq. 13: 2D state (5 bands + 3), (v_xy, yaw rate)
    ("uavnav/NHCenter-v0", 10, 3),  # 3D state adds Δz; action adds v_z
    ("uavnav/Pendulum-v1", 3, 1),
])
def test_spaces_are_float32_boxes_of_the_design_dimensions(env_id, obs_dim, act_dim):
    env = gym.make(env_id)
    assert env.observation_space.dtype == np.float32 and env.observation_space.shape == (obs_dim,)
    assert env.action_space.dtype == np.float32 and env.action_space.shape == (act_dim,)
    assert np.all(env.action_space.low == -1.0) and np.all(env.action_space.high == 1.0)
    obs, info = env.reset(seed=5)
    assert obs.dtype == np.float32 and obs in env.observation_space
    assert info == {"outcome": "running"}


def test_pendulum_matches_gymnasiums_own_pendulum_v1():
    ours = gym.make("uavnav/Pendulum-v1").unwrapped
    ref = PendulumEnv()
    ref.reset(seed=0)
    rng = np.random.default_rng(1)
    obs, _ = ours.reset(seed=11)
    # Put Gymnasium's pendulum in our start state, read back from the observation.
    ref.state = np.array([np.arctan2(obs[1], obs[0]), obs[2]], dtype=np.float64)
    for t in range(200):
        a = rng.uniform(-1, 1, size=1).astype(np.float32)
        obs, r, term, trunc, info = ours.step(a)
        # Our action a is torque 2a (the Box [-1, 1] SB3 would rescale to [-2, 2]).
        ref_obs, ref_r, _, _, _ = ref.step(np.array([2.0 * float(a[0])], dtype=np.float32))
        np.testing.assert_allclose(obs, ref_obs, rtol=0, atol=2e-5)
        assert r == pytest.approx(float(ref_r), rel=1e-5, abs=1e-5)
        assert info["reward_terms"]["terminal"] == r
        assert term is False
        assert trunc is (t == 199)  # Pendulum-v1's 200-step limit
    assert info["outcome"] == "timeout"


@pytest.mark.parametrize("env_id", ["uavnav/SimpleAvoid-v0", "uavnav/NHCenter-v0"])
def test_reward_is_the_unit_weight_sum_of_the_terms_and_flags_follow_the_outcome(env_id):
    env = gym.make(env_id).unwrapped
    env.reset(seed=2)
    env.action_space.seed(2)
    ends = {"success": (True, False), "collision": (True, False), "out_of_bounds": (True, False),
            "timeout": (False, True), "running": (False, False)}
    seen = set()
    for _ in range(3000):
        _, r, term, trunc, info = env.step(env.action_space.sample())
        terms = info["reward_terms"]
        assert set(terms) == {"goal", "obstacle", "altitude", "heading", "terminal"}
        assert r == pytest.approx(sum(terms.values()), abs=1e-12)  # Eq. 19, every λ = 1
        assert (term, trunc) == ends[info["outcome"]]
        if env_id == "uavnav/SimpleAvoid-v0":
            assert terms["altitude"] == 0.0  # no altitude term in 2D
        seen.add(info["outcome"])
        if term or trunc:
            env.reset()
    assert "collision" in seen or "out_of_bounds" in seen


def test_same_seed_same_episode_and_seedless_resets_continue_the_stream():
    a = gym.make("uavnav/NHCenter-v0").unwrapped
    b = gym.make("uavnav/NHCenter-v0").unwrapped
    for env in (a, b):
        env.reset(seed=42)
    oa, _ = a.reset()
    ob, _ = b.reset()
    np.testing.assert_array_equal(oa, ob)
    o1, _ = a.reset(seed=7)
    o2, _ = a.reset(seed=8)
    assert not np.array_equal(o1, o2)  # goals are drawn per seed


def test_bad_actions_raise_value_error_naming_the_problem():
    env = gym.make("uavnav/SimpleAvoid-v0").unwrapped
    env.reset(seed=0)
    with pytest.raises(ValueError, match="action component 1 is NaN"):
        env.step(np.array([0.0, np.nan], dtype=np.float32))
    with pytest.raises(ValueError, match="expects 2"):
        env._native.step(np.zeros(3, dtype=np.float32))
    with pytest.raises(ValueError, match="unknown scenario|no such|cannot"):
        uavnav.UavNavEnv("no-such-scenario")


def test_stepping_after_the_end_is_an_error_until_reset():
    env = gym.make("uavnav/Pendulum-v1").unwrapped
    env.reset(seed=0)
    for _ in range(200):
        env.step(np.zeros(1, np.float32))
    with pytest.raises(ValueError, match="call reset"):
        env.step(np.zeros(1, np.float32))
    env.reset()
    env.step(np.zeros(1, np.float32))


def test_rgb_array_render_draws_the_vehicle_and_goal():
    env = gym.make("uavnav/SimpleAvoid-v0", render_mode="rgb_array")
    env.reset(seed=0)
    img = env.render()
    assert img.shape == (400, 400, 3) and img.dtype == np.uint8
    colours = {tuple(c) for c in img.reshape(-1, 3)}
    assert (210, 40, 40) in colours  # the vehicle (render.rs VEHICLE)
    assert (40, 160, 60) in colours  # the goal
    assert gym.make("uavnav/SimpleAvoid-v0").unwrapped.render() is None  # no render_mode: nothing


def test_env_options_are_keyword_arguments_of_make():
    # At the start of nh-center the full image sees the ground in every band
    # (risk 1 - (5 / v_bottom) / 15 with v_bottom the bottom row's slope);
    # the rows above the horizon do not see it.
    v_bottom = np.tan(np.radians(45)) * 60 / 90 * (1 - 1 / 60)
    ground = 1 - (5 / v_bottom) / 15
    full, _ = gym.make("uavnav/NHCenter-v0").reset(seed=0)
    cropped, _ = gym.make("uavnav/NHCenter-v0", camera_rows="above_horizon").reset(seed=0)
    assert np.all(full[:5] >= ground - 1e-6)
    assert np.all(cropped[:5] <= full[:5]) and np.any(cropped[:5] < full[:5])
    assert np.array_equal(full[5:], cropped[5:])
    vec = gym.make_vec("uavnav/NHCenter-v0", num_envs=2, vectorization_mode="vector_entry_point", camera_rows="above_horizon")
    obs, _ = vec.reset(seed=0)
    assert np.array_equal(obs[0], cropped)
    with pytest.raises(ValueError, match="unknown variant `codebase`"):
        gym.make("uavnav/NHCenter-v0", reward_form="codebase")
    with pytest.raises(ValueError, match="unknown field `wind`"):
        gym.make("uavnav/NHCenter-v0", wind=3.0)


def test_a_grid_observation_is_the_cells_then_the_same_state():
    # 5 x 5 cells, each its nearest depth over the range in 256 levels, then
    # the band env's own d_xy, dz, dpsi, v_xy, v_z; a 3 x 4 grid has 12.
    bands, _ = gym.make("uavnav/NHCenter-v0").reset(seed=3)
    env = gym.make("uavnav/NHCenter-v0", observation="grid")
    assert env.observation_space.shape == (30,)
    grid, _ = env.reset(seed=3)
    levels = grid[:25] * 255
    assert np.allclose(levels, np.round(levels), atol=1e-4) and np.all((grid[:25] >= 0) & (grid[:25] <= 1))
    # The bottom row's cells meet the ground 5 / (2/3) = 7.5 m ahead, if nothing sooner.
    assert np.all(grid[20:25] <= 128 / 255 + 1e-7)
    assert np.array_equal(grid[25:], bands[5:])
    small, _ = gym.make("uavnav/NHCenter-v0", observation="grid", cells=[3, 4]).reset(seed=3)
    assert small.shape == (17,)
    with pytest.raises(ValueError, match=r"cells = \[0, 4\]: a grid or an image needs 1 to 60 rows"):
        gym.make("uavnav/NHCenter-v0", observation="grid", cells=[0, 4])


def test_an_image_observation_is_a_finer_grid_then_the_same_state():
    # 12 x 16 pixels by default, row by row, each its cell's nearest depth in
    # 256 levels, then the band env's rest of the state. Cells split the
    # slopes equally, so a 24 x 32 image's 2 x 2 blocks tile the 12 x 16
    # image's pixels: each pixel is the minimum of its block.
    bands, _ = gym.make("uavnav/NHCenter-v0").reset(seed=3)
    env = gym.make("uavnav/NHCenter-v0", observation="image")
    assert env.observation_space.shape == (197,)
    image, _ = env.reset(seed=3)
    assert np.array_equal(image[192:], bands[5:])
    fine, _ = gym.make("uavnav/NHCenter-v0", observation="image", cells=[24, 32]).reset(seed=3)
    assert fine.shape == (24 * 32 + 5,)
    blocks = fine[:768].reshape(12, 2, 16, 2).min(axis=(1, 3))
    assert np.array_equal(blocks.flatten(), image[:192])


def test_imperfections_are_keyword_arguments_too():
    # Hovering (v_xy = 0, v_z = 0, omega = 0) in a steady wind of (1, -0.5, 0) m/s
    # drifts 0.1 s x wind per step; without the keyword the UAV stays put.
    env = gym.make("uavnav/NHCenter-v0", wind_mean=[1.0, -0.5, 0.0]).unwrapped
    still = gym.make("uavnav/NHCenter-v0").unwrapped
    env.reset(seed=3)
    still.reset(seed=3)
    p0 = np.array(env.position())
    for k in range(1, 6):
        env.step(np.array([-1.0, 0.0, 0.0], dtype=np.float32))
        still.step(np.array([-1.0, 0.0, 0.0], dtype=np.float32))
        assert np.allclose(np.array(env.position()) - p0, [0.1 * k, -0.05 * k, 0.0], atol=1e-9)
        assert np.allclose(still.position(), p0, atol=1e-12)
    with pytest.raises(ValueError, match="imperfections.tau_velocity = 0 is not allowed"):
        gym.make("uavnav/NHCenter-v0", tau_velocity=0.0)


def test_the_quadrotor_is_a_keyword_and_rejects_a_steady_wind():
    # The same hover command in a steady 3 m/s wind for 10 s: the kinematic
    # model drifts 30 m; the quadrotor's flight controller holds the vehicle
    # (its only drift the transient of the wind's onset, below 1.73 m for
    # the s500, docs/vehicles.md), and its ground speed settles near 0.
    kin = gym.make("uavnav/NHCenter-v0", wind_mean=[0.0, 3.0, 0.0]).unwrapped
    quad = gym.make("uavnav/NHCenter-v0", wind_mean=[0.0, 3.0, 0.0], vehicle="quadrotor").unwrapped
    hold = np.array([-1.0, 0.0, 0.0], dtype=np.float32)
    starts = []
    for env in (kin, quad):
        env.reset(seed=3)
        starts.append(np.array(env.position()))
        for _ in range(100):
            env.step(hold)
    assert abs(np.array(kin.position())[1] - starts[0][1] - 30.0) < 1e-6
    assert np.linalg.norm(np.array(quad.position()) - starts[1]) < 1.73
    with pytest.raises(ValueError, match="unknown airframe `blimp`"):
        gym.make("uavnav/NHCenter-v0", vehicle="quadrotor", airframe="blimp")


def test_moving_obstacles_are_a_scenario_and_a_keyword():
    # nh-center-dynamic is nh-center with 20 movers: the same episodes as
    # nh-center with movers=20, and nh-center's own with movers=0.
    rng = np.random.default_rng(4)
    actions = rng.uniform(-1, 1, size=(120, 3)).astype(np.float32)

    def episode(env_id, **kw):
        env = gym.make(env_id, **kw)
        obs, _ = env.reset(seed=9)
        seen = [obs]
        for a in actions:
            obs, _, term, trunc, _ = env.step(a)
            seen.append(obs)
            if term or trunc:
                break
        return np.array(seen)

    dynamic = episode("uavnav/NHCenterDynamic-v0")
    assert np.array_equal(dynamic, episode("uavnav/NHCenter-v0", movers=20))
    assert np.array_equal(episode("uavnav/NHCenterDynamic-v0", movers=0), episode("uavnav/NHCenter-v0"))
    with pytest.raises(ValueError, match="map.movers = 5000 is not allowed: expected at most 1000"):
        gym.make("uavnav/NHCenter-v0", movers=5000)
