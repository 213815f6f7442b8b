"""IDRL (experiments/algos/idrl.py): its switch, its interlaced target, saving and loading,
exploration noise, its learning-rate schedule, and the target-switch analysis."""

import numpy as np
import pytest
import torch as th

from experiments.algos.idrl import IDRL, interlaced_target
from experiments.vectorize import make_vec_env

B = 7  # beams


def state(target_xy, beams, reached=(0, 0, 0)):
    """A hand-made state: 7 beams / range, 3 targets (x, y, reached), 2 other robots."""
    obs = np.zeros(B + 9 + 4, dtype=np.float32)
    obs[:B] = beams
    for k in range(3):
        obs[B + 3 * k : B + 3 * k + 2] = target_xy[k]
        obs[B + 3 * k + 2] = reached[k]
    return obs


@pytest.fixture(scope="module")
def idrl():
    venv = make_vec_env("idrl_navigation_v0", {"max_time": 2.0}, 1, 0)
    model = IDRL(
        "IDRLPolicy",
        venv,
        learning_starts=20,
        seed=0,
        batch_size=32,
        policy_kwargs={"n_targets": 3, "n_beams": B, "switch_distance": 0.4},
    )
    model.learn(200)
    yield model
    venv.close()


def test_idrl_heads_straight_for_the_target_when_its_way_is_free(idrl):
    p = idrl.policy
    with th.no_grad():  # make target 1 the choice
        p.q_ts[-1].bias[:] = th.tensor([0.0, 100.0, 0.0])
    bearing = np.radians(50)  # target 1 at 50 degrees left: the +60 degree beam is nearest
    target_xy = [(0.1, 0.2), (0.1 * np.cos(bearing), 0.1 * np.sin(bearing)), (-0.2, 0.0)]
    obs = state(target_xy, np.ones(B))  # nothing seen anywhere
    action, _ = idrl.predict(obs, deterministic=True)
    assert action[0] == pytest.approx(bearing / (np.pi / 2), abs=1e-6)  # phi(a_ts): its bearing
    blocked = np.ones(B)
    blocked[5] = 0.2  # the beam at +60 degrees sees an obstacle within d_e
    action, _ = idrl.predict(state(target_xy, blocked), deterministic=True)
    ca, _, free = p.view(th.as_tensor(state(target_xy, blocked))[None], th.tensor([1]))
    assert not free.item()
    assert action[0] == pytest.approx(p.actor(ca).item(), abs=1e-6)  # mu acts
    np.testing.assert_allclose(ca[0, :3].numpy(), [1.0, 0.2, 1.0])  # the 3 beams round 60 deg


def test_idrl_never_chooses_a_reached_target(idrl):
    p = idrl.policy
    with th.no_grad():
        p.q_ts[-1].bias[:] = th.tensor([0.0, 100.0, 0.0])
    obs = state([(0.1, 0.0), (0.0, 0.1), (0.0, -0.1)], np.ones(B), reached=(0, 1, 0))
    target, _, _ = p.act(th.as_tensor(obs)[None])
    assert target.item() != 1


def test_assigned_target_choice_goes_for_the_first_target_whatever_q_ts_says(tmp_path):
    """The DDPG baseline's reading (target_choice="assigned"): target 0, the env's random
    assignment, is chosen greedily, under exploration and in the interlaced target."""
    venv = make_vec_env("idrl_navigation_v0", {"max_time": 2.0, "target_assignment": "random"},
                        1, 0)  # fmt: skip
    kwargs = {"n_targets": 3, "n_beams": B, "switch_distance": 0.4}
    model = IDRL("IDRLPolicy", venv, learning_starts=20, seed=0, batch_size=32,
                 policy_kwargs={**kwargs, "target_choice": "assigned"})  # fmt: skip
    model.learn(100)
    p = model.policy
    with th.no_grad():
        p.q_ts[-1].bias[:] = th.tensor([0.0, 100.0, 100.0])
        p.q_ts_target[-1].weight.zero_()
        p.q_ts_target[-1].bias[:] = th.tensor([1.0, 50.0, 50.0])
    obs = th.as_tensor(np.stack([state([(0.1, 0.0), (0.0, 0.1), (0.0, -0.1)], np.ones(B))] * 64))
    assert p.act(obs)[0].tolist() == [0] * 64
    assert p.act(obs, epsilon=1.0)[0].tolist() == [0] * 64
    y = interlaced_target(p, obs[:1], th.tensor([[-1.0]]), th.tensor([[0.0]]), 0.9)
    assert y.item() == pytest.approx(-1.0 + 0.9 * 1.0)  # Q_ts'(s', target 0), the way free
    model.save(tmp_path / "assigned.zip")
    assert IDRL.load(tmp_path / "assigned.zip").policy.target_choice == "assigned"
    with pytest.raises(ValueError, match="target_choice 'nearest'"):
        IDRL("IDRLPolicy", venv, policy_kwargs={**kwargs, "target_choice": "nearest"})
    venv.close()


def test_interlaced_target_on_a_hand_built_batch(idrl):
    p = idrl.policy
    free_next = state([(0.1, 0.0), (0.0, 0.1), (0.0, -0.1)], np.ones(B))  # target 0 ahead, free
    blocked_next = free_next.copy()
    blocked_next[3] = 0.1  # the beam straight ahead: an obstacle within d_e
    next_obs = th.as_tensor(np.stack([free_next, blocked_next]))
    rewards, dones = th.tensor([[-1.0], [-1.0]]), th.tensor([[0.0], [0.0]])
    with th.no_grad():
        p.q_ts_target[-1].weight.zero_()
        p.q_ts_target[-1].bias[:] = th.tensor([5.0, 1.0, 2.0])  # a'* = target 0
        y = interlaced_target(p, next_obs, rewards, dones, 0.9)
        ca, _, _ = p.view(next_obs[1:], th.tensor([0]))
        q_ca = p.critic_target(th.cat([ca, p.actor_target(ca)], dim=1)).item()
    assert y[0].item() == pytest.approx(-1.0 + 0.9 * 5.0)  # free: r + gamma max Q_ts'
    assert y[1].item() == pytest.approx(-1.0 + 0.9 * q_ca)  # blocked: r + gamma Q_ca'(o, mu'(o))
    done = interlaced_target(p, next_obs, rewards, th.tensor([[1.0], [1.0]]), 0.9)
    assert done.flatten().tolist() == [-1.0, -1.0]


def test_idrl_saves_and_loads_with_the_same_actions(idrl, tmp_path):
    idrl.save(tmp_path / "idrl.zip")
    again = IDRL.load(tmp_path / "idrl.zip", device="cpu")
    obs = np.random.default_rng(0).uniform(-1, 1, (16, B + 13)).astype(np.float32)
    obs[:, :B] = np.abs(obs[:, :B])
    np.testing.assert_array_equal(idrl.predict(obs, deterministic=True)[0],
                                  again.predict(obs, deterministic=True)[0])  # fmt: skip
    assert idrl.predict(obs[0], deterministic=True)[0].shape == (1,)


def test_idrl_explores_with_action_noise_on_several_envs():
    """The config's setting: Gaussian noise on mu's steering, 2 envs of 3 robots (6 slots),
    where SB3 wraps the noise in a VectorizedActionNoise."""
    from stable_baselines3.common.noise import NormalActionNoise

    venv = make_vec_env("idrl_navigation_v0", {"max_time": 2.0}, 2, 0)
    noise = NormalActionNoise(np.zeros(1), 0.2 * np.ones(1))
    model = IDRL(
        "IDRLPolicy", venv, learning_starts=20, seed=0, batch_size=32, action_noise=noise,
        policy_kwargs={"n_targets": 3, "n_beams": B, "switch_distance": 0.4},
    )  # fmt: skip
    model.learn(120)
    stored = model.replay_buffer.actions[: model.replay_buffer.pos]
    assert stored.shape[1:] == (6, 3)
    assert np.all(np.abs(stored[:, :, 1]) <= 1.0)
    assert set(np.unique(stored[:, :, 0])) <= {0.0, 1.0, 2.0}
    venv.close()


def test_held_switches_are_changes_that_last():
    from experiments.analysis.idrl_switching import switch_steps, switches

    pick = np.array([0, 0, 1, 0, 0, 0, 2, 2, 2, 2])
    np.testing.assert_array_equal(switch_steps(pick), [2, 3, 6])
    np.testing.assert_array_equal(switch_steps(pick, held=3), [3, 6])
    assert switches({"a": pick.tolist(), "b": [1, 1]}, held=4) == 1


def test_reversals_count_changes_straight_back_to_the_target_before():
    from experiments.analysis.idrl_switching import reversals

    assert reversals({"a": [0, 0, 1, 0, 0, 2, 0], "b": [1, 2, 1, 2]}) == 2 + 2
    assert reversals({"a": [0, 1, 2, 0, 1, 2]}) == 0
    assert reversals({"a": [0]}) == 0


def test_the_nearest_rule_skips_reached_targets():
    import envs
    from experiments.analysis.idrl_switching import _shared, nearest

    env = envs.make("idrl_navigation_v0")
    targets = [[5.0, 5.0], [20.0, 20.0], [5.0, 12.0]]
    poses = [[5, 6, 0], [6, 5, 0], [19, 19, 0]]
    env.reset(seed=0, options={"poses": poses, "targets": targets, "obstacles": []})
    assert nearest(env, env.agents) == [0, 0, 1]
    assert _shared(nearest(env, env.agents)) and not _shared(nearest(env, ["robot_0", "robot_2"]))
    env.reached[0] = True
    assert nearest(env, env.agents) == [2, 2, 1]


def test_a_linear_learning_rate_schedule_decays_every_optimizer():
    from stable_baselines3.common.utils import LinearSchedule

    venv = make_vec_env("idrl_navigation_v0", {"max_time": 2.0}, 1, 0)
    model = IDRL("IDRLPolicy", venv, learning_starts=10, batch_size=16,
                 learning_rate=LinearSchedule(1e-3, 0.0, 1.0),
                 policy_kwargs={"n_targets": 3, "n_beams": B})  # fmt: skip
    model.learn(120)
    p = model.policy
    for optimizer in (p.optimizer, p.critic_optimizer, p.actor_optimizer):
        assert optimizer.param_groups[0]["lr"] < 0.3e-3  # the last update's, near the end
    venv.close()


def test_distance_features_are_the_robots_distances_to_each_target_and_turn_free():
    """ts_features="distances": per target the robot's own distance and the nearest other
    robot's, times distance_gain, whatever the robot's heading."""
    venv = make_vec_env("idrl_navigation_v0", {"max_time": 2.0}, 1, 0)
    kwargs = {"n_targets": 3, "n_beams": B, "ts_features": "distances", "distance_gain": 2.0}
    model = IDRL("IDRLPolicy", venv, learning_starts=20, seed=0, policy_kwargs=kwargs)
    p = model.policy
    obs = state([(0.3, 0.0), (0.0, 0.1), (-0.2, -0.2)], np.ones(B))
    obs[B + 9 : B + 13] = [0.3, 0.1, -0.2, 0.0]  # the other robots: near target 0, near 2
    features = p.ts_input(th.as_tensor(obs)[None])[0, -6:].numpy()
    own = [0.3, 0.1, np.hypot(0.2, 0.2)]
    nearest_other = [0.1, np.hypot(0.2, 0.1), 0.2]  # target 1: (0, .1) to (-.2, 0)
    np.testing.assert_allclose(features, 2.0 * np.array(own + nearest_other), rtol=1e-5)
    turn = 0.7  # the same scene seen after the robot turned: every (x, y) rotated
    c, s = np.cos(turn), np.sin(turn)
    turned = obs.copy()
    for col in [B, B + 3, B + 6, B + 9, B + 11]:
        x, y = obs[col], obs[col + 1]
        turned[col : col + 2] = [c * x + s * y, -s * x + c * y]
    turned_features = p.ts_input(th.as_tensor(turned)[None])[0, -6:].numpy()
    np.testing.assert_allclose(turned_features, features, rtol=1e-5)
    assert p.q_ts[0].in_features == obs.size + 6
    with pytest.raises(ValueError, match="ts_features 'polar'"):
        IDRL("IDRLPolicy", venv, policy_kwargs={**kwargs, "ts_features": "polar"})
    venv.close()
