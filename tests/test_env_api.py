import numpy as np
import pytest
from pettingzoo.test import parallel_api_test, parallel_seed_test

import envs
from tests.conftest import MAPS


@pytest.mark.parametrize("map_name", MAPS)
def test_parallel_api(make_env, map_name):
    parallel_api_test(make_env(map_name=map_name), num_cycles=200)


@pytest.mark.parametrize("map_name", MAPS)
def test_parallel_seed(map_name):
    parallel_seed_test(lambda: envs.make("multi_robot_navigation_v0", map_name=map_name))


def rollout(env, seed, steps=60):
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    trace = [np.concatenate(list(obs.values()))]
    for _ in range(steps):
        if not env.agents:
            break
        obs, rew, *_ = env.step({a: int(rng.integers(10)) for a in env.agents})
        trace.append(np.concatenate([*obs.values(), np.array(list(rew.values()))]))
        trace.append(env.pose.copy().ravel())
    return trace


@pytest.mark.parametrize("map_name", MAPS)
def test_same_seed_same_trajectory_bit_for_bit(make_env, map_name):
    a, b = rollout(make_env(map_name=map_name), 7), rollout(make_env(map_name=map_name), 7)
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(x, y)
    c = rollout(make_env(map_name=map_name), 8)
    assert not all(np.array_equal(x, y) for x, y in zip(a, c, strict=False))


def test_observation_layout_eq_3_4(make_env):
    env = make_env(map_name="empty")
    obs, _ = env.reset(seed=0)
    o = obs["circle_0"]
    assert o.shape == (4 * 16 + 3,)
    np.testing.assert_array_equal(o[:16], o[16:32])  # t = 0: the first frame repeated
    np.testing.assert_array_equal(o[:16], o[48:64])
    assert np.linalg.norm(o[64:66]) == pytest.approx(1.0, abs=1e-6)  # eq. 3.6
    assert 0.0 <= o[66] < 1.0  # eq. 3.7
    first = o[:16].copy()
    obs, *_ = env.step({"circle_0": 1})
    np.testing.assert_array_equal(obs["circle_0"][16:32], first)  # newest first, then older


def test_every_robot_ends_with_an_outcome(make_env):
    env = make_env(map_name="fig6_1")
    env.reset(seed=3)
    outcomes = {}
    while env.agents:
        _, _, term, trunc, info = env.step({a: 1 for a in env.agents})
        for a in term:
            if term[a] or trunc[a]:
                outcomes[a] = info[a]["outcome"]
    assert sorted(outcomes) == env.possible_agents
    assert set(outcomes.values()) <= {"success", "collision_world", "collision_agent", "timeout"}


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"map_name": "nowhere"}, "map_name"),
        ({"c_world": -1.0}, "c_world"),
        ({"n_beams": 0}, "n_beams"),
        ({"max_steps": 2.5}, "max_steps"),
        ({"render_mode": "human"}, "render_mode"),
        ({"speed": 3}, "speed"),
    ],
)
def test_bad_arguments_name_the_argument(make_env, kwargs, name):
    with pytest.raises(ValueError, match=name):
        make_env(**kwargs)


def test_unknown_env_name():
    with pytest.raises(ValueError, match="unknown env 'nav_v9'"):
        envs.make("nav_v9")


@pytest.mark.parametrize("map_name", ["fig6_1", "corridor"])
def test_render_rgb_array(make_env, map_name):
    env = make_env(map_name=map_name, render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert (frame != 255).any()


def test_random_maps_change_per_episode(make_env):
    env = make_env(map_name="car2_random")
    env.reset(seed=1)
    first = [p.copy() for p in env.world.obstacles]
    env.reset(seed=2)
    assert len(first) != len(env.world.obstacles) or any(
        not np.array_equal(a, b) for a, b in zip(first, env.world.obstacles, strict=False)
    )


def test_heading_range_choice_of_eq_3_7(make_env):
    from tests.conftest import place

    for heading_range, expected in (
        ("0_2pi", 1 - 0.1 / (2 * np.pi)),
        ("pm_pi", -0.1 / (2 * np.pi)),
    ):
        env = make_env(map_name="empty", heading_range=heading_range)
        env.reset(seed=0)
        place(env, 0, 8.0, 8.0, -0.1, (12.0, 8.0))
        obs, *_ = env.step({"circle_0": 0})  # a1: stand still, heading -0.1 rad
        assert obs["circle_0"][-1] == pytest.approx(expected, abs=1e-6)
