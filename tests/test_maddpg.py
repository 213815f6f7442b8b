"""MADDPG (experiments/algos/maddpg.py): its critics' joint view of one env copy's robots,
saving and loading, and its learning-rate schedule."""

import numpy as np

import envs
from experiments.algos.maddpg import MADDPG
from experiments.vectorize import make_vec_env

OTHERS = envs.make("idrl_navigation_v0").obs_parts["robots"]  # (x, y) of every other robot


def test_maddpg_critic_sees_one_episodes_robots_in_agent_order(tmp_path):
    venv = make_vec_env("idrl_navigation_v0", {"max_time": 2.0}, 2, 0)  # 2 copies x 3 robots
    model = MADDPG("MlpPolicy", venv, n_agents=3, learning_starts=10, seed=0, batch_size=16)
    model.learn(120)
    buffer = model.replay_buffer
    obs = buffer.observations[: buffer.pos]
    for copy in range(2):  # each copy's row of the buffer is its 3 robots' states, in order
        robots = obs[:, copy].reshape(-1, 3, venv.observation_space.shape[0])
        # robot i sees robot j (j != i) where robot j sees robot i mirrored: same distances
        first_other = slice(OTHERS.start, OTHERS.start + 2)
        d01 = np.hypot(*robots[:, 0, first_other].T)
        d10 = np.hypot(*robots[:, 1, first_other].T)
        np.testing.assert_allclose(d01, d10, atol=1e-5)
    model.save(tmp_path / "maddpg.zip")
    again = MADDPG.load(tmp_path / "maddpg.zip", device="cpu")
    probe = obs[:5, 0, : venv.observation_space.shape[0]]
    np.testing.assert_array_equal(model.predict(probe, deterministic=True)[0],
                                  again.predict(probe, deterministic=True)[0])  # fmt: skip
    venv.close()


def test_maddpg_joint_grouping_is_copy_major():
    venv = make_vec_env("idrl_navigation_v0", {}, 2, 0)
    model = MADDPG("MlpPolicy", venv, n_agents=3, learning_starts=10)
    slots = np.arange(6 * 2).reshape(6, 2)  # slot k holds (2k, 2k + 1)
    np.testing.assert_array_equal(model.joint(slots), [[0, 1, 2, 3, 4, 5], [6, 7, 8, 9, 10, 11]])
    venv.close()


def test_a_linear_learning_rate_schedule_decays_both_optimizers():
    from stable_baselines3.common.utils import LinearSchedule

    venv = make_vec_env("idrl_navigation_v0", {"max_time": 2.0}, 1, 0)
    model = MADDPG("MlpPolicy", venv, n_agents=3, learning_starts=10, batch_size=16,
                   learning_rate=LinearSchedule(1e-3, 0.0, 1.0))  # fmt: skip
    model.learn(120)
    for optimizer in (model.policy.optimizer, model.policy.actor_optimizer):
        assert optimizer.param_groups[0]["lr"] < 0.3e-3  # the last update's, near the end
    venv.close()


def test_robots_ending_apart_get_their_own_done_and_leave_the_loss_while_padded():
    """episode_end="robot": robot i's done is set in the step it ends; afterwards, until the
    team's episode ends, its padded slot is not live (no reward, no loss)."""
    kwargs = {"episode_end": "robot", "arena": 6.0, "n_obstacles": 0, "target_radius": 1.5,
              "max_time": 3.0}  # fmt: skip
    venv = make_vec_env("idrl_navigation_v0", kwargs, 2, 0)
    model = MADDPG("MlpPolicy", venv, n_agents=3, learning_starts=50, seed=0, batch_size=16)
    model.learn(600)
    b = model.replay_buffer
    live, done, reward = (x[: b.pos].reshape(-1, 3) for x in (b.agent_live, b.agent_dones,
                                                              b.agent_rewards))  # fmt: skip
    padded = live == 0
    assert padded.any() and (done[padded] == 1).all() and (reward[padded] == 0).all()
    ended_alone = (live == 1) & (done == 1) & ((done == 0).sum(axis=1, keepdims=True) > 0)
    assert ended_alone.any()  # a robot ended while a teammate drove on
    data = b.sample(32)
    assert data.dones.shape == data.live.shape == data.rewards.shape == (32, 3)
    venv.close()
