"""Seed 002's value-based learners (experiments/algos/dqn_family.py): the double-Q target,
the horizon buffer, held exploration and the message policy."""

import numpy as np
import pytest
import torch as th


def test_double_dqn_target_on_a_hand_built_batch():
    from experiments.algos.dqn_family import double_q_target

    online = th.tensor([[1.0, 5.0, 2.0], [0.0, -1.0, 3.0]])
    target = th.tensor([[10.0, 4.0, 20.0], [7.0, 8.0, 1.0]])
    rewards, dones = th.tensor([[1.0], [2.0]]), th.tensor([[0.0], [1.0]])
    y = double_q_target(online, target, rewards, dones, 0.5)
    assert y.tolist() == [[1.0 + 0.5 * 4.0], [2.0]]  # online picks action 1; the target values it
    dqn = rewards + (1 - dones) * 0.5 * target.max(dim=1, keepdim=True).values
    assert dqn.tolist() == [[11.0], [2.0]] and y[0] != dqn[0]


def test_horizon_buffer_returns_runs_that_never_cross_an_episode_end():
    from gymnasium import spaces

    from experiments.algos.dqn_family import HorizonReplayBuffer

    buffer = HorizonReplayBuffer(1000, spaces.Box(-1e6, 1e6, (1,)), spaces.Discrete(2), n_envs=2,
                                 horizon=6, device="cpu")  # fmt: skip
    for step in range(150):  # episodes of 5 steps in slot 0, 7 in slot 1; obs = time step
        done = np.array([(step + 1) % 5 == 0, (step + 1) % 7 == 0])
        obs = np.array([[step], [step]], dtype=np.float32)
        buffer.add(obs, obs + 1, np.zeros((2, 1)), np.zeros(2), done, [{}, {}])
    np.random.seed(0)
    runs = buffer.runs(400)
    for slot, times in runs:
        assert (np.diff(times) == 1).all()  # consecutive
        length = 5 if slot == 0 else 7
        assert all(t % length != length - 1 for t in times[:-1])  # no episode ends inside
        assert times[-1] < 150  # nor past the newest transition
    assert max(len(t) for _, t in runs) == 6 and sum(len(t) for _, t in runs) >= 400
    batch = buffer.sample(64)
    assert batch.observations.shape == (64, 1)


def test_message_ddqn_saves_and_loads_with_the_same_actions(tmp_path):
    from experiments.algos.dqn_family import MessageDDQN
    from experiments.vectorize import make_vec_env

    venv = make_vec_env("collective_transport_v0", {"comm": "undirected", "max_steps": 50}, 1, 0)
    model = MessageDDQN("MlpPolicy", venv, learning_starts=50, seed=0, device="cpu")
    model.learn(400)
    model.save(tmp_path / "m.zip")
    again = MessageDDQN.load(tmp_path / "m.zip", device="cpu")
    obs = (
        np.random.default_rng(0)
        .uniform(0, 1, (16, venv.observation_space.shape[0]))
        .astype(np.float32)
    )
    a, _ = model.predict(obs, deterministic=True)
    b, _ = again.predict(obs, deterministic=True)
    assert a.shape == (16, 2) and (a[:, 1] < 4).all()
    np.testing.assert_array_equal(a, b)
    venv.close()


@pytest.mark.parametrize("algo", ["ddqn", "message_ddqn"])
def test_held_exploration_repeats_each_random_action_for_its_draw(algo):
    from experiments.algos import ALGO_CLASSES
    from experiments.vectorize import make_vec_env

    comm = "directed" if algo == "message_ddqn" else "none"
    venv = make_vec_env("collective_transport_v0", {"comm": comm, "max_steps": 50}, 1, 0)
    model = ALGO_CLASSES[algo]("MlpPolicy", venv, exploration_hold=8, seed=0, device="cpu")
    model.exploration_rate = 1.0
    obs = np.zeros((4, venv.observation_space.shape[0]), dtype=np.float32)
    actions = np.stack([model.predict(obs)[0] for _ in range(400)])  # (time, slot[, part])
    flat = actions.reshape(400, 4, -1)
    changes = (flat[1:] != flat[:-1]).any(axis=2)
    runs = [np.diff(np.flatnonzero(np.r_[True, changes[:, k], True])) for k in range(4)]
    lengths = np.concatenate(runs)
    # holds of 1..8 steps (mean 4.5), a little longer where equal draws follow each other;
    # plain epsilon-greedy at rate 1 would change the action 8 times in 9 (runs of ~1.1)
    assert 3.5 < lengths.mean() < 7.0
    model.exploration_rate = 0.0
    greedy = model.predict(obs, deterministic=True)[0]
    for _ in range(8):  # every hold in progress runs out within 8 steps
        model.predict(obs)
    np.testing.assert_array_equal(model.predict(obs)[0], greedy)
    with pytest.raises(ValueError, match="exploration_hold=0"):
        ALGO_CLASSES[algo]("MlpPolicy", venv, exploration_hold=0, device="cpu")
    venv.close()


def test_message_ddqn_takes_sb3_dqns_defaults_and_warns_as_dqn_does():
    from stable_baselines3 import DQN

    from experiments.algos.dqn_family import MessageDDQN
    from experiments.vectorize import make_vec_env

    venv = make_vec_env("collective_transport_v0", {"comm": "directed", "max_steps": 20}, 2, 0)
    model = MessageDDQN("MlpPolicy", venv, buffer_size=100)
    reference = DQN("MlpPolicy", make_vec_env("collective_transport_v0", {"max_steps": 20}, 2, 0))
    for key in ("exploration_final_eps", "target_update_interval", "batch_size", "gamma", "tau"):
        assert getattr(model, key) == getattr(reference, key), key
    with pytest.warns(UserWarning, match="target network update interval"):
        MessageDDQN("MlpPolicy", venv, buffer_size=100, target_update_interval=4)


def test_the_dueling_network_is_value_plus_centred_advantage_and_trains_in_ddqn(tmp_path):
    from experiments.algos.dqn_family import DoubleDQN
    from experiments.config import get_experiment
    from experiments.policies.dueling import DuelingHead, DuelingQNetwork
    from experiments.vectorize import make_vec_env

    exp = get_experiment("ddqn", "ct_ddqn_baseline_dueling")
    venv = make_vec_env(exp.env_id, {**exp.env_kwargs, "max_steps": 50}, 1, 0)
    model = DoubleDQN(exp.policy, venv, learning_starts=50, buffer_size=1000, seed=0,
                      device="cpu", policy_kwargs={"net_arch": [16, 32]})  # fmt: skip
    assert isinstance(model.q_net, DuelingQNetwork)
    assert isinstance(model.q_net_target, DuelingQNetwork)
    model.learn(300)
    head: DuelingHead = model.q_net.q_net
    features = th.randn(8, venv.observation_space.shape[0])
    with th.no_grad():
        q, hidden = head(features), head.trunk(features)
        value, advantage = head.value(hidden), head.advantage(hidden)
    assert q.shape == (8, 9)
    th.testing.assert_close(q.mean(dim=1, keepdim=True), value)  # eq. 9: mean_a Q = V
    th.testing.assert_close(q - q.mean(dim=1, keepdim=True), advantage - advantage.mean(1, True))
    model.save(tmp_path / "m.zip")
    again = DoubleDQN.load(tmp_path / "m.zip", device="cpu")
    with th.no_grad():
        th.testing.assert_close(again.q_net(features), model.q_net(features))
    with pytest.raises(ValueError, match="hidden layer"):
        DuelingHead(4, 3, [], th.nn.ReLU)
    venv.close()


def test_the_dueling_message_network_has_one_value_and_centred_advantages_per_head(tmp_path):
    from experiments.algos.dqn_family import FactoredDuelingDQNPolicy, MessageDDQN
    from experiments.config import get_experiment
    from experiments.policies.dueling import DuelingHead
    from experiments.vectorize import make_vec_env

    exp = get_experiment("message_ddqn", "ct_msg_directed_obstacles_dueling_progress")
    assert exp.policy == "DuelingMlpPolicy"  # MessageDDQN's own name, not the single-head one
    venv = make_vec_env(exp.env_id, {**exp.env_kwargs, "max_steps": 50}, 1, 0)
    model = MessageDDQN(exp.policy, venv, learning_starts=50, buffer_size=1000, seed=0,
                        device="cpu", policy_kwargs={"net_arch": [16, 32]})  # fmt: skip
    assert isinstance(model.policy, FactoredDuelingDQNPolicy)
    model.learn(300)
    head: DuelingHead = model.q_net.q_net
    assert head.parts == [int(n) for n in venv.action_space.nvec]
    features = th.randn(8, venv.observation_space.shape[0])
    with th.no_grad():
        parts, value = model.q_net.heads(head(features)), head.value(head.trunk(features))
    for q in parts:  # eq. 9 per head, one shared V
        th.testing.assert_close(q.mean(dim=1, keepdim=True), value)
    assert not th.allclose(parts[0][:, :1], parts[1][:, :1])  # each head its own advantages
    model.save(tmp_path / "m.zip")
    again = MessageDDQN.load(tmp_path / "m.zip", device="cpu")
    obs = features.numpy()
    np.testing.assert_array_equal(
        again.predict(obs, deterministic=True)[0], model.predict(obs, deterministic=True)[0]
    )
    venv.close()
