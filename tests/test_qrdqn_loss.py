"""Our QR-DQN (experiments/algos/qrdqn.py): sb3-contrib's loss and updates, bit for bit."""

import gymnasium as gym
import pytest
import sb3_contrib
import torch as th
from sb3_contrib.common.utils import quantile_huber_loss as contrib_loss
from sb3_contrib.qrdqn import qrdqn as contrib_qrdqn

from experiments.algos.qrdqn import CONTRIB_LOSS, QRDQN, _contrib_loss, quantile_huber_loss
from experiments.registry import get_algo


@pytest.mark.parametrize(
    ("current_shape", "target_shape"),
    [((64, 25), (64, 25)), ((64, 50), (64, 50)), ((32, 2, 25), (32, 1, 40))],  # QR-DQN, TQC
)
def test_the_loss_and_its_gradient_are_sb3_contribs_to_the_last_bit(current_shape, target_shape):
    gen = th.Generator().manual_seed(0)
    ours = (3 * th.randn(current_shape, generator=gen)).requires_grad_()
    theirs = ours.detach().clone().requires_grad_()
    target = 3 * th.randn(target_shape, generator=gen)  # many pairs beyond the Huber kink at 1
    loss, expected = quantile_huber_loss(ours, target), contrib_loss(theirs, target)
    loss.backward(), expected.backward()
    assert th.equal(loss, expected)
    assert th.equal(ours.grad, theirs.grad)
    assert ours.grad.abs().sum() > 0


def _learned(cls: type) -> list[th.Tensor]:
    model = cls(
        "MlpPolicy",
        gym.make("CartPole-v1"),
        learning_starts=50,
        batch_size=32,
        target_update_interval=100,
        policy_kwargs={"n_quantiles": 25, "net_arch": [32]},
        seed=3,
    )
    model.learn(400)
    return [p.detach().clone() for p in model.policy.parameters()]


def test_training_is_sb3_contribs_update_for_update_and_leaves_its_loss_in_place():
    ours, theirs = _learned(QRDQN), _learned(sb3_contrib.QRDQN)
    assert all(th.equal(a, b) for a, b in zip(ours, theirs, strict=True))
    assert contrib_qrdqn.quantile_huber_loss is contrib_loss is CONTRIB_LOSS
    assert get_algo("qrdqn") is QRDQN


def test_a_saved_agent_loads_with_plain_sb3_contrib(tmp_path):
    model = QRDQN("MlpPolicy", gym.make("CartPole-v1"), policy_kwargs={"n_quantiles": 5}, seed=0)
    model.save(tmp_path / "agent.zip")
    loaded = sb3_contrib.QRDQN.load(tmp_path / "agent.zip")
    assert loaded.n_quantiles == 5
    for a, b in zip(model.policy.parameters(), loaded.policy.parameters(), strict=True):
        assert th.equal(a, b)


def test_only_qr_dqns_own_call_is_served():
    with pytest.raises(NotImplementedError, match="only QR-DQN"):
        _contrib_loss(th.zeros(2, 3), th.zeros(2, 3), sum_over_quantiles=False)
