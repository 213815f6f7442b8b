"""TerminalHerReplayBuffer: a relabelled transition ends where its new goal ends it (seed
004's goal variant, issue 18; SB3 keeps the stored flag, DLR-RM/stable-baselines3#627)."""

import numpy as np
import pytest
from stable_baselines3 import SAC, HerReplayBuffer

import envs
from experiments.algos.her import TerminalHerReplayBuffer
from experiments.vectorize import make_vec_env

GOAL_ENV = "swarmzoo/ObstacleAvoidanceGoal-v0"
HER_KWARGS = dict(n_sampled_goal=4, goal_selection_strategy="future", copy_info_dict=True)


def _filled_buffer(buffer_class, collision: str = "end"):
    venv = make_vec_env(GOAL_ENV, {"max_steps": 60, "collision": collision}, 2, seed=0)
    model = SAC(
        "MultiInputPolicy", venv, replay_buffer_class=buffer_class,
        replay_buffer_kwargs=HER_KWARGS, learning_starts=10**6, seed=0, device="cpu",
    )  # fmt: skip
    model.learn(600)
    return model.replay_buffer, venv


def _virtual(buffer, n: int = 512):
    valid = np.flatnonzero(buffer.ep_length > 0)
    rng = np.random.default_rng(0)
    b, e = np.unravel_index(rng.choice(valid, n), buffer.ep_length.shape)
    np.random.seed(0)  # SB3 draws the future goals from numpy's global generator
    return b, e, buffer._get_virtual_samples(b, e)


@pytest.mark.parametrize("collision", ["end", "stop"])
def test_relabelled_dones_are_the_envs_compute_terminated(collision):
    buffer, venv = _filled_buffer(TerminalHerReplayBuffer, collision)
    b, e, samples = _virtual(buffer)
    goals = samples.observations["desired_goal"].numpy()
    achieved = buffer.next_observations["achieved_goal"][b, e]
    expected = venv.env_method("compute_terminated", achieved, goals, buffer.infos[b, e])[0]
    dones = samples.dones.numpy().ravel().astype(bool)
    np.testing.assert_array_equal(dones, expected)
    reached = np.linalg.norm(achieved - goals, axis=1) < 0.25
    assert reached.any() and dones[reached].all()  # a relabelled goal reached ends it
    stored = buffer.dones[b, e].astype(bool)
    assert (dones & ~stored).any()  # transitions SB3's stored flag would bootstrap on
    collided = np.array([i.get("collision", False) for i in buffer.infos[b, e]])
    rewards = samples.rewards.numpy().ravel()
    assert (rewards[reached & ~collided] == 0).all()


def test_sb3s_buffer_keeps_the_stored_flag():
    buffer, _ = _filled_buffer(HerReplayBuffer)
    b, e, samples = _virtual(buffer)
    stored = buffer.dones[b, e] * (1 - buffer.timeouts[b, e])
    np.testing.assert_array_equal(samples.dones.numpy().ravel(), stored)


def test_the_buffer_needs_the_infos():
    venv = make_vec_env(GOAL_ENV, {"max_steps": 60}, 1, seed=0)
    with pytest.raises(ValueError, match="copy_info_dict"):
        SAC(
            "MultiInputPolicy", venv, replay_buffer_class=TerminalHerReplayBuffer,
            replay_buffer_kwargs={**HER_KWARGS, "copy_info_dict": False}, device="cpu",
        )  # fmt: skip


class _Straight:
    """Full speed ahead on both wheels, whatever the observation."""

    def predict(self, obs, state=None, episode_start=None, deterministic=True):
        return np.ones((len(obs["observation"]), 2), dtype=np.float32), None


def test_her_goals_counts_the_cells_its_episodes_visit():
    from experiments.analysis import her_goals

    env = envs.make(GOAL_ENV)
    free = her_goals.free_cells(env)
    assert 0 < free.sum() < free.size  # obstacles and walls take cells
    assert not free[0, 0]  # the corner cell's centre is 0.18 m from two walls: the robot
    result = her_goals.measure(_Straight(), GOAL_ENV, {"max_steps": 40}, 5)
    assert 0 < result["visited_free"] <= result["free_cells"] == free.sum()
    assert (result["reach"] > 0).all() and len(result["outcomes"]) == 5
