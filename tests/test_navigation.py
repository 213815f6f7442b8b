"""Seed 001's env beyond the shared conformance tests: eqs. 3.4-3.7, its maps, its API corners."""

import numpy as np
import pytest

import envs
from envs import multi_robot_navigation
from tests.conftest import start_at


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


def test_observation_space_declares_the_true_bounds(make_env):
    space = make_env(map_name="fig6_1").observation_space("circle_0")
    assert (space.low[:64] == 0).all() and (space.high[:64] == 1).all()  # lasers / l_max
    assert list(space.low[64:]) == [-1, -1, 0] and list(space.high[64:]) == [1, 1, 1]
    centred = make_env(map_name="fig6_1", heading_range="pm_pi").observation_space("circle_0")
    assert centred.low[-1] == -0.5 and centred.high[-1] == 0.5


def test_random_maps_change_per_episode(make_env):
    env = make_env(map_name="car2_random")
    env.reset(seed=1)
    first = [p.copy() for p in env.world.obstacles]
    env.reset(seed=2)
    assert len(first) != len(env.world.obstacles) or any(
        not np.array_equal(a, b) for a, b in zip(first, env.world.obstacles, strict=False)
    )


def test_heading_range_choice_of_eq_3_7(make_env):
    for heading_range, expected in (
        ("0_2pi", 1 - 0.1 / (2 * np.pi)),
        ("pm_pi", -0.1 / (2 * np.pi)),
    ):
        env = make_env(map_name="empty", heading_range=heading_range)
        start_at(env, [[8.0, 8.0, -0.1]], [[12.0, 8.0]])
        obs, *_ = env.step({"circle_0": 0})  # a1: stand still, heading -0.1 rad
        assert obs["circle_0"][-1] == pytest.approx(expected, abs=1e-6)


def test_reset_options_place_robots_exactly_and_are_checked(make_env):
    env = make_env(map_name="fig6_1")
    poses = [[3.0, 5.0, 0.1], [3.0, 6.5, 0.2], [3.0, 8.0, 0.3]]
    start_at(env, poses, [[11, 3], [11, 6], [11, 9]])
    np.testing.assert_array_equal(env.pose, poses)
    with pytest.raises(ValueError, match="poses"):
        env.reset(options={"poses": [[1.0, 2.0, 0.0]]})


def test_step_after_the_end_is_empty_and_before_reset_is_an_error(make_env):
    env = make_env(map_name="fig6_1", max_steps=2)
    with pytest.raises(RuntimeError, match="reset"):
        env.step({})
    env.reset(seed=0)
    while env.agents:
        env.step({a: 0 for a in env.agents})
    assert env.step({}) == ({}, {}, {}, {}, {})


def test_mixed_end_then_empty_step_as_rllib_does(make_env):
    """One robot terminates and the others time out on the same last step (RLlib then
    calls step({}), issue 10): the empty step must answer five empty dicts."""
    env = make_env(map_name="fig6_1", max_steps=1)
    v = 0.1
    start_at(env, [[0.6 + v / 2, 6.0, np.pi], [3.0, 6.0, 0.0], [3.0, 8.0, 0.0]],
             [[11, 3], [11, 6], [11, 9]])  # fmt: skip
    _, _, term, trunc, _ = env.step({"circle_0": 1, "circle_1": 0, "circle_2": 0})
    assert term["circle_0"] and trunc["circle_1"] and trunc["circle_2"]
    assert env.agents == [] and env.step({}) == ({}, {}, {}, {}, {})


def test_timeout_rule_makes_the_step_limit_a_termination_and_changes_nothing_else(make_env):
    ends = {}
    for rule in ("truncate", "terminate"):
        env = make_env(map_name="fig6_1", max_steps=3, timeout=rule)
        env.reset(seed=4)
        steps = []
        while env.agents:
            steps.append(env.step({a: 0 for a in env.agents}))
        ends[rule] = steps
    (*before_t, last_t), (*before_m, last_m) = ends["truncate"], ends["terminate"]
    assert len(before_t) == len(before_m) == 2
    for a, b in zip(before_t + [last_t], before_m + [last_m], strict=True):
        assert a[1] == b[1]  # the same rewards
        for agent in a[0]:
            np.testing.assert_array_equal(a[0][agent], b[0][agent])
    assert all(last_t[3].values()) and not any(last_t[2].values())
    assert all(last_m[2].values()) and not any(last_m[3].values())
    assert {i["outcome"] for i in last_m[4].values()} == {"timeout"}
    with pytest.raises(ValueError, match="timeout"):
        make_env(map_name="fig6_1", timeout="stop")


def test_the_clock_counts_the_steps_left_down_to_0_and_changes_nothing_else(make_env):
    clocked, plain = (
        make_env(map_name="fig6_1", max_steps=4, observe_time=True),
        make_env(map_name="fig6_1", max_steps=4),
    )
    space = clocked.observation_space("circle_0")
    assert space.shape == (4 * 16 + 4,) and (space.low[-1], space.high[-1]) == (0, 1)
    obs, _ = clocked.reset(seed=5)
    reference, _ = plain.reset(seed=5)
    clocks = [obs["circle_0"][-1]]
    while clocked.agents:
        obs, rewards, *_ = clocked.step({a: 2 for a in clocked.agents})
        reference, expected, *_ = plain.step({a: 2 for a in plain.agents})
        assert rewards == expected
        for agent, o in obs.items():
            np.testing.assert_array_equal(o[:-1], reference[agent])
            assert space.contains(o)
        clocks.append(obs["circle_0"][-1])
    assert clocks == [1.0, 0.75, 0.5, 0.25, 0.0]  # 4 steps: no robot is home before the limit


def test_the_index_is_each_robots_one_hot_and_changes_nothing_else(make_env):
    indexed, plain = (
        make_env(map_name="car2_random", max_steps=30, observe_index=True),
        make_env(map_name="car2_random", max_steps=30),
    )
    space = indexed.observation_space("car_0")
    assert space.shape == (4 * 16 + 3 + 2,)
    # car_1 starts at its goal and stops at the first step; car_0 drives on alone
    options = {"poses": [[4.0, 5.0, 0.0], [19.6, 13.0, 0.0]], "goals": [[20.0, 5.0], [20.0, 13.0]]}
    obs, _ = indexed.reset(seed=3, options=options)
    reference, _ = plain.reset(seed=3, options=options)
    ended_alone = False
    while True:
        for k, agent in enumerate(indexed.possible_agents):
            if agent in obs:
                assert space.contains(obs[agent])
                np.testing.assert_array_equal(obs[agent][-2:], np.eye(2)[k])
                np.testing.assert_array_equal(obs[agent][:-2], reference[agent])
        if not indexed.agents:
            break
        actions = dict.fromkeys(indexed.agents, 1)
        obs, rewards, *_ = indexed.step(actions)
        reference, expected, *_ = plain.step(actions)
        assert rewards == expected
        ended_alone |= len(indexed.agents) == 1
    assert ended_alone  # the one-hot rows follow the live robots once one has stopped


def test_random_starts_cover_the_free_arena_and_are_seeded(make_env):
    env = make_env(map_name="difficult", random_starts=True)
    corners = make_env(map_name="difficult")
    starts, corner_starts = [], []
    for seed in range(30):
        env.reset(seed=seed)
        corners.reset(seed=seed)
        np.testing.assert_array_equal(env.goals, corners.goals)  # the same goal draw
        for i in range(len(env.possible_agents)):
            assert env.world.contacts(i) == (False, [])
        starts.append(env.pose.copy())
        corner_starts.append(corners.pose.copy())
    starts, corner_starts = np.concatenate(starts), np.concatenate(corner_starts)
    moved = np.linalg.norm(starts[:, :2] - corner_starts[:, :2], axis=1)
    assert np.median(moved) > 2.0  # metres: not the corners' jitter of 20 px
    w, h = env.map.size
    assert (starts[:, 0] > 0).all() and (starts[:, 0] < w).all()
    assert (starts[:, 1] > 0).all() and (starts[:, 1] < h).all()
    env.reset(seed=3)
    again = env.pose.copy()
    env.reset(seed=3)
    np.testing.assert_array_equal(env.pose, again)


def test_pettingzoo_module_exports_and_max_cycles():
    assert multi_robot_navigation.raw_env is multi_robot_navigation.MultiRobotNavigationEnv
    env = multi_robot_navigation.parallel_env(map_name="fig6_1", max_cycles=7)
    assert env.max_steps == 7
    with pytest.raises(ValueError, match="max_cycles"):
        multi_robot_navigation.parallel_env(max_cycles=7, max_steps=8)


def test_navigation_maps_only(make_env):
    with pytest.raises(ValueError, match="map_name='p3dx_arena'"):
        make_env(map_name="p3dx_arena")
    assert {v["map_name"] for v in envs.env_class("multi_robot_navigation_v0").variants()} == {
        "fig6_1", "empty", "difficult", "corridor", "car2_random",
    }  # fmt: skip


def test_robots_next_to_each_other_see_each_other_and_never_themselves():
    from experiments.analysis.visibility import seen_matrix

    env = envs.make("multi_robot_navigation_v0", map_name="fig6_1")
    env.reset(seed=0)
    pose = env.pose.copy()
    gap = 3 * env.robot.bounding_radius
    pose[1] = pose[0] + (gap, 0.0, 0.0)
    env.reset(options={"poses": pose})
    seen = seen_matrix(env)
    assert seen[0, 1] and seen[1, 0]
    assert not seen.diagonal().any()
