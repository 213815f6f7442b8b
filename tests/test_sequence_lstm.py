"""SequenceLstmPolicy computes what sb3-contrib's per-step loop computes, in one LSTM call."""

import gymnasium as gym
import numpy as np
import pytest
import torch as th
from sb3_contrib import RecurrentPPO
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy

from experiments.policies import SequenceLstmPolicy


def _sequences(starts_at: list[list[int]], length: int = 7, n_in: int = 5, hidden: int = 4):
    th.manual_seed(0)
    lstm = th.nn.LSTM(n_in, hidden)
    n_seq = len(starts_at)
    features = th.randn(n_seq * length, n_in)
    states = (th.randn(1, n_seq, hidden), th.randn(1, n_seq, hidden))
    starts = th.zeros(n_seq, length)
    for row, steps in enumerate(starts_at):
        starts[row, steps] = 1.0
    return features, states, starts.flatten(), lstm


@pytest.mark.parametrize(
    "starts_at",
    [[[0], [], [0]], [[], [], []], [[0], [0], [0]], [[0], [3], []]],
    ids=["some-first-steps", "none", "all-first-steps", "one-mid-sequence"],
)
def test_same_output_and_state_as_the_per_step_loop(starts_at):
    features, states, starts, lstm = _sequences(starts_at)
    out, (h, c) = SequenceLstmPolicy._process_sequence(features, states, starts, lstm)
    ref, (h_ref, c_ref) = RecurrentActorCriticPolicy._process_sequence(
        features, states, starts, lstm
    )
    assert th.allclose(out, ref, atol=1e-6)
    assert th.allclose(h, h_ref, atol=1e-6) and th.allclose(c, c_ref, atol=1e-6)


def test_a_reset_at_the_first_step_forgets_the_state_before_it():
    features, states, starts, lstm = _sequences([[0], []])
    out, _ = SequenceLstmPolicy._process_sequence(features, states, starts, lstm)
    zero = (th.zeros_like(states[0]), th.zeros_like(states[1]))
    fresh, _ = SequenceLstmPolicy._process_sequence(features, zero, th.zeros_like(starts), lstm)
    assert th.allclose(out[:7], fresh[:7], atol=1e-6)
    assert not th.allclose(out[7:], fresh[7:], atol=1e-3)


def test_training_gives_the_parameters_the_upstream_policy_gives():
    def trained(policy):
        env = gym.make("CartPole-v1")
        model = RecurrentPPO(policy, env, n_steps=64, batch_size=32, n_epochs=2, seed=3,
                             policy_kwargs={"lstm_hidden_size": 8, "net_arch": []})  # fmt: skip
        model.learn(128)
        return th.cat([p.detach().flatten() for p in model.policy.parameters()])

    fast, upstream = trained(SequenceLstmPolicy), trained("MlpLstmPolicy")
    assert fast.shape == upstream.shape
    np.testing.assert_allclose(fast.numpy(), upstream.numpy(), atol=1e-4)


def test_a_saved_agent_loads_with_plain_recurrent_ppo_load(tmp_path):
    model = RecurrentPPO(SequenceLstmPolicy, "CartPole-v1", n_steps=16, batch_size=16, seed=0,
                         policy_kwargs={"lstm_hidden_size": 8})  # fmt: skip
    model.save(tmp_path / "agent.zip")
    loaded = RecurrentPPO.load(tmp_path / "agent.zip")
    assert type(loaded.policy) is SequenceLstmPolicy
    obs = np.zeros((1, 4), dtype=np.float32)
    start = np.ones(1, dtype=bool)
    assert np.array_equal(
        model.predict(obs, episode_start=start, deterministic=True)[0],
        loaded.predict(obs, episode_start=start, deterministic=True)[0],
    )
