"""Seed 004's env: the P3-DX's sonars against analytic distances, each term of eq. 8 on a
hand-built state, and the goal variant's compute_reward against the rewards it gave."""

import gymnasium
import numpy as np
import pytest

import envs

ENV, GOAL_ENV = "swarmzoo/ObstacleAvoidance-v0", "swarmzoo/ObstacleAvoidanceGoal-v0"
FULL, STOP = np.array([1.0, 1.0]), np.array([-1 / 3, -1 / 3])  # wheels at 12 rad/s, at 0


def hand_made(start, goal, env_id=ENV, **kwargs):
    env = gymnasium.make(env_id, **kwargs).unwrapped
    env.reset(seed=0, options={"start": start, "goal": goal})
    return env


def test_sonar_reads_the_analytic_distance_to_a_wall_and_a_cylinder():
    env = hand_made((0.6, 3.0, np.pi), (5.0, 5.0))  # facing the left wall x = 0
    angles, mounts = env.robot.sonars()

    def origin_and_direction(k):
        c, s = np.cos(np.pi), np.sin(np.pi)
        o = np.array(
            [0.6 + c * mounts[k, 0] - s * mounts[k, 1], 3.0 + s * mounts[k, 0] + c * mounts[k, 1]]
        )
        return o, np.array([np.cos(np.pi + angles[k]), np.sin(np.pi + angles[k])])

    front = int(np.flatnonzero(np.isclose(np.degrees(angles), -10))[0])
    o, d = origin_and_direction(front)
    assert env.sonar[front] == pytest.approx(o[0] / -d[0])  # the wall x = 0 along the beam
    rear = int(np.flatnonzero(np.isclose(np.degrees(angles), 170))[0])
    o, d = origin_and_direction(rear)
    oc = o - np.array([3.0, 3.0])  # the central cylinder, r = 0.5
    b = d @ oc
    expected = -b - np.sqrt(b * b - (oc @ oc - 0.25))
    assert 1.0 < expected < 2.0 and env.sonar[rear] == pytest.approx(expected)
    side = int(np.flatnonzero(np.isclose(np.degrees(angles), -90))[0])
    assert env.sonar[side] == pytest.approx(2.0)  # nothing within range: the longest reading


def test_progress_term_is_v_cos_theta():
    env = hand_made((1.0, 3.0, 0.0), (2.2, 3.0))  # goal straight ahead, cylinder beyond it
    _, reward, term, trunc, _ = env.step(FULL)
    assert reward == pytest.approx(env.robot.v_max)  # cos(0) = 1
    env = hand_made((1.0, 3.0, np.pi / 3), (2.2, 3.0))
    _, reward, *_ = env.step(FULL)  # theta: from the heading to the goal, after the step
    x, y, phi = env.pose[0]
    theta = np.arctan2(3.0 - y, 2.2 - x) - phi
    assert np.pi / 3 < -theta < np.pi / 2
    assert reward == pytest.approx(env.robot.v_max * np.cos(theta), rel=1e-9)
    assert not term and not trunc


def test_proximity_penalty():
    env = hand_made((0.3, 3.0, 0.0), (2.2, 3.0))  # the rear sonars 9 cm from the wall
    assert env.sonar.min() < 0.1
    _, reward, term, _, info = env.step(STOP)
    assert reward == -0.1 and not term and not info["collision"]


def test_collision_ends_the_episode():
    env = hand_made((0.25, 3.0, np.pi), (4.0, 3.0))  # the nose 2 cm from the wall, driving at it
    _, reward, term, trunc, info = env.step(FULL)
    assert reward == -1.0 and term and not trunc
    assert info["outcome"] == "collision" and info["collision"] and info["collisions"] == 1


@pytest.mark.parametrize(("env_id", "penalty"), [(ENV, -1.0), (GOAL_ENV, -50.0)])
def test_the_stop_rule_refuses_the_move_and_the_episode_goes_on(env_id, penalty):
    start = (0.25, 3.0, np.pi)  # the nose 2 cm from the wall, driving at it
    env = hand_made(start, (4.0, 3.0), env_id, collision="stop", max_steps=3)
    sonar = env.sonar.copy()
    for _ in range(3):
        obs, reward, term, trunc, info = env.step(FULL)
        assert reward == penalty and not term and info["collision"]
        np.testing.assert_array_equal(env.pose[0], start)  # back where the step began
        assert (env.velocity == 0).all() and env.sonar == pytest.approx(sonar)
        assert not env.world.contacts(0)[0]
    assert trunc and info["outcome"] == "timeout" and info["collisions"] == 3
    if env_id == GOAL_ENV:
        np.testing.assert_allclose(obs["achieved_goal"], start[:2])
        assert env.compute_reward(obs["achieved_goal"], obs["desired_goal"], info) == penalty
    _, reward, term, _, info = env.reset(
        seed=0, options={"start": (1.0, 3.0, 0.0), "goal": (1.2, 3.0)}
    ) and env.step(STOP)
    assert term and info["outcome"] == "success" and info["collisions"] == 0


def test_an_unknown_collision_rule_is_refused_by_name():
    with pytest.raises(ValueError, match="collision"):
        gymnasium.make(ENV, collision="bounce")


def test_goal_ends_the_episode():
    env = hand_made((1.0, 3.0, 0.0), (1.2, 3.0))
    _, reward, term, _, info = env.step(STOP)
    assert reward == 1.0 and term and info["outcome"] == "success" and info["is_success"]
    assert info["navigation_time"] == pytest.approx(0.05)


def test_timeout_truncates():
    env = hand_made((1.0, 3.0, 0.0), (2.2, 3.0), max_steps=1)
    _, _, term, trunc, info = env.step(STOP)
    assert trunc and not term and info["outcome"] == "timeout"


def test_random_pairs_keep_clear_of_obstacles():
    env = gymnasium.make(ENV, pairs="random").unwrapped
    for seed in range(50):
        env.reset(seed=seed)
        assert env.is_free(env.pose[0, :2], 0.45) and env.is_free(env.goal, 0.45)
        assert np.hypot(*(env.goal - env.pose[0, :2])) >= 2.0


def test_fixed_pairs_are_the_fifteen_of_the_map():
    env = gymnasium.make(ENV).unwrapped
    goals = {tuple(env.reset(seed=s) and env.goal) for s in range(300)}
    assert len(goals) == 15


def test_goal_variant_compute_reward_matches_the_rewards_given():
    env = gymnasium.make(GOAL_ENV).unwrapped
    env.action_space.seed(0)
    achieved, desired, infos, rewards, terms = [], [], [], [], []
    for seed in range(20):
        obs, _ = env.reset(seed=seed)
        done = False
        while not done:
            obs, reward, term, trunc, info = env.step(env.action_space.sample())
            achieved.append(obs["achieved_goal"])
            desired.append(obs["desired_goal"])
            infos.append(info)
            rewards.append(reward)
            terms.append(term)
            done = term or trunc
    rewards = np.array(rewards)
    assert {-1.0, -50.0} <= set(rewards)  # steps and collisions both occur
    batch = env.compute_reward(np.array(achieved), np.array(desired), np.array(infos))
    np.testing.assert_array_equal(batch, rewards.astype(np.float32))
    relabelled = env.compute_reward(np.array(achieved), np.array(achieved), [{}] * len(infos))
    assert (relabelled == 0).all()  # every reached position is a goal reached
    ended = env.compute_terminated(np.array(achieved), np.array(desired), np.array(infos))
    np.testing.assert_array_equal(ended, terms)
    assert any(terms)
    assert env.compute_terminated(np.array(achieved), np.array(achieved), [{}] * len(infos)).all()


def test_goal_variant_observation():
    env = gymnasium.make(GOAL_ENV).unwrapped
    obs, _ = env.reset(seed=0, options={"start": (1.0, 3.0, 0.3), "goal": (4.0, 1.0)})
    assert env.observation_space.contains(obs)
    np.testing.assert_allclose(obs["achieved_goal"], [1.0, 3.0])
    np.testing.assert_allclose(obs["desired_goal"], [4.0, 1.0])
    np.testing.assert_allclose(obs["observation"][16:18], [np.cos(0.3), np.sin(0.3)], rtol=1e-6)


def test_declared_metrics():
    m = envs.metrics(ENV)
    assert m["success"].higher_is_better and not m["collision"].higher_is_better
    assert m["time_to_goal"].kind == "time" and m["time_to_goal"].outcomes == ("success",)


def test_how_far_an_episode_got_when_a_collision_ended_it():
    env = hand_made((1.0, 3.0, np.pi), (4.0, 3.0))  # driving away from the goal, at the wall
    for _ in range(400):
        *_, term, trunc, info = env.step(FULL)
        if term or trunc:
            break
    assert info["outcome"] == "collision"
    x, y = env.pose[0, :2]
    assert 0.3 < info["distance_from_start"] == pytest.approx(np.hypot(x - 1.0, y - 3.0))
    assert info["goal_progress"] == pytest.approx(1 - np.hypot(4.0 - x, 3.0 - y) / 3.0)
    assert info["goal_progress"] < 0  # further from the goal than the start
    m = envs.metrics(ENV)
    assert m["time_to_collision"].outcomes == m["reach_at_collision"].outcomes == ("collision",)


def test_how_far_an_episode_got_when_the_step_limit_ended_it():
    env = hand_made((1.0, 3.0, 0.0), (4.0, 3.0), max_steps=10)  # 3 m to go, 10 steps
    for _ in range(10):
        *_, term, trunc, info = env.step(FULL)
    assert trunc and not term and info["outcome"] == "timeout"
    x, y = env.pose[0, :2]
    assert info["goal_progress"] == pytest.approx(1 - np.hypot(4.0 - x, 3.0 - y) / 3.0)
    assert 0 < info["goal_progress"] < 1
    assert envs.metrics(ENV)["progress_at_timeout"].outcomes == ("timeout",)
