"""The native vector env against N single envs stepped one by one in Python."""

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode

import uavnav


@pytest.mark.parametrize("env_id", ["uavnav/SimpleAvoid-v0", "uavnav/NHCenter-v0", "uavnav/Pendulum-v1"])
def test_vector_env_equals_single_envs_with_same_step_autoreset(env_id):
    n, seed = 6, 100
    vec = gym.make_vec(env_id, num_envs=n, vectorization_mode="vector_entry_point")
    assert isinstance(vec.unwrapped, uavnav.UavNavVectorEnv)
    assert vec.metadata["autoreset_mode"] == AutoresetMode.SAME_STEP
    singles = [gym.make(env_id).unwrapped for _ in range(n)]
    obs, _ = vec.reset(seed=seed)
    assert obs.shape == (n,) + vec.single_observation_space.shape and obs.dtype == np.float32
    for i, env in enumerate(singles):
        o, _ = env.reset(seed=seed + i)
        np.testing.assert_array_equal(obs[i], o)
    rng = np.random.default_rng(0)
    ends = 0
    for _ in range(400):
        actions = rng.uniform(-1, 1, size=vec.action_space.shape).astype(np.float32)
        obs, rew, term, trunc, infos = vec.step(actions)
        for i, env in enumerate(singles):
            o, r, te, tr, info = env.step(actions[i])
            assert (term[i], trunc[i]) == (te, tr)
            assert rew[i] == r
            assert infos["outcome"][i] == info["outcome"]
            for k, v in info["reward_terms"].items():
                assert infos["reward_terms"][k][i] == v
            if te or tr:
                ends += 1
                assert infos["_final_obs"][i]
                np.testing.assert_array_equal(infos["final_obs"][i], o)
                assert infos["final_info"]["outcome"][i] == info["outcome"]
                o, _ = env.reset()
            elif "_final_obs" in infos:
                assert not infos["_final_obs"][i]
            np.testing.assert_array_equal(obs[i], o)
    assert ends > 0  # the autoreset path was exercised


def test_vector_env_rejects_bad_shapes_and_sizes():
    vec = uavnav.UavNavVectorEnv(4, scenario="simple-avoid")
    vec.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \[4, 3\].*expects \[4, 2\]"):
        vec._native.step(np.zeros((4, 3), dtype=np.float32))
    with pytest.raises(ValueError, match=r"num_envs = 0 is not allowed: expected a whole number in \[1, 4096\]"):
        uavnav.UavNavVectorEnv(0, scenario="simple-avoid")


def test_vector_render_stacks_every_env():
    vec = uavnav.UavNavVectorEnv(3, scenario="nh-center", render_mode="rgb_array")
    vec.reset(seed=1)
    assert vec.render().shape == (3, 400, 400, 3)


def test_vector_seeds_are_s_plus_i_whether_given_as_one_int_or_a_list():
    a = uavnav.UavNavVectorEnv(3, scenario="simple-avoid")
    b = uavnav.UavNavVectorEnv(3, scenario="simple-avoid")
    oa, _ = a.reset(seed=20)
    ob, _ = b.reset(seed=[20, 21, 22])
    np.testing.assert_array_equal(oa, ob)
    single = gym.make("uavnav/SimpleAvoid-v0").unwrapped
    np.testing.assert_array_equal(oa[2], single.reset(seed=22)[0])
    with pytest.raises(ValueError, match="env i gets s \\+ i"):
        a.reset(seed=[1, 5, 9])
    with pytest.raises(ValueError, match="2 seeds for 3 envs"):
        a.reset(seed=[1, 2])
