"""Each term of eqs. 4.2-4.6 on a hand-built situation."""

import numpy as np
import pytest

from envs.core.units import px
from tests.conftest import start_at

V = px(5)  # circle robot's v_max per iteration


def test_direction_and_distance_rewards(make_env):
    env = make_env(map_name="empty")
    start_at(env, [[4.0, 8.0, 0.0]], [[10.0, 8.0]])  # goal 6 m straight ahead, far from walls
    _, rew, term, trunc, _ = env.step({"circle_0": 1})  # a2: full speed ahead
    r_dir = 1.0 * V / V  # eq. 4.4: moved v_max closer
    r_dist = 0.75 * V / 6.0  # eq. 4.5: (d0 - d) / d0
    assert rew["circle_0"] == pytest.approx(r_dir + r_dist)
    assert not term["circle_0"] and not trunc["circle_0"]
    _, rew, *_ = env.step({"circle_0": 0})  # a1: stand still, eq. 4.5 still pays
    assert rew["circle_0"] == pytest.approx(0.75 * V / 6.0)


def test_progress_variant_pays_only_the_change(make_env):
    env = make_env(map_name="empty", distance_reward="progress")
    start_at(env, [[4.0, 8.0, 0.0]], [[10.0, 8.0]])
    _, rew, *_ = env.step({"circle_0": 1})
    assert rew["circle_0"] == pytest.approx(1.0 + 0.75 * V / 6.0)
    _, rew, *_ = env.step({"circle_0": 0})
    assert rew["circle_0"] == pytest.approx(0.0)


def test_laser_penalty_near_a_wall(make_env):
    env = make_env(map_name="empty")
    clearance = 0.2  # metres between the robot's outline and the bottom wall after the step
    y = px(30) + clearance
    start_at(env, [[8.0, y, 0.0]], [[8.0 + 6.0, y]])
    _, rew, *_ = env.step({"circle_0": 1})
    r_laser = -0.2 * (px(25) - clearance)  # eq. 4.3 with r_collision = radius
    assert rew["circle_0"] == pytest.approx(r_laser + 1.0 + 0.75 * V / 6.0)


def test_goal_reached(make_env):
    env = make_env(map_name="empty")
    start_at(env, [[8.0, 8.0, 0.0]], [[8.0 + px(25) + V / 2, 8.0]])
    _, rew, term, _, info = env.step({"circle_0": 1})
    assert rew["circle_0"] == 2.0 and term["circle_0"]
    assert info["circle_0"]["outcome"] == "success"
    assert env.agents == []


def test_collision_with_world(make_env):
    env = make_env(map_name="empty")
    start_at(env, [[px(30) + V / 2, 8.0, np.pi]], [[10.0, 8.0]])  # facing the left wall
    _, rew, term, _, info = env.step({"circle_0": 1})
    assert rew["circle_0"] == -1.2 and term["circle_0"]
    assert info["circle_0"]["outcome"] == "collision_world"


def test_collision_with_agent_told_apart(make_env):
    env = make_env(map_name="fig6_1")
    start_at(
        env,
        [[8.0, 6.0, 0.0], [8.0 + 2 * px(30) + 1.5 * V, 6.0, np.pi], [8.0, 9.0, 0.0]],
        [[12.0, 6.0], [4.0, 6.0], [12.0, 9.0]],
    )
    _, rew, term, _, info = env.step({"circle_0": 1, "circle_1": 1, "circle_2": 0})
    for agent in ("circle_0", "circle_1"):
        assert rew[agent] == -1.5 and term[agent]
        assert info[agent]["outcome"] == "collision_agent"
    assert not term["circle_2"]
    assert env.agents == ["circle_2"]


def test_timeout_pays_nothing_and_truncates(make_env):
    env = make_env(map_name="empty", max_steps=1)
    start_at(env, [[8.0, 8.0, 0.0]], [[12.0, 8.0]])
    _, rew, term, trunc, info = env.step({"circle_0": 1})
    assert rew["circle_0"] == 0.0 and trunc["circle_0"] and not term["circle_0"]
    assert info["circle_0"]["outcome"] == "timeout"
