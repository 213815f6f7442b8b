"""Our QR-DQN and TQC (experiments/algos/quantile_loss.py): sb3-contrib's steps, bit for bit."""

import gymnasium as gym
import pytest
import sb3_contrib
import torch as th
from sb3_contrib.qrdqn import qrdqn as contrib_qrdqn
from sb3_contrib.tqc import tqc as contrib_tqc

from experiments.algos.qrdqn import QRDQN
from experiments.algos.quantile_loss import CONTRIB_LOSS, quantile_huber_loss, served_loss
from experiments.algos.tqc import TQC
from experiments.evaluate import torch_threads
from experiments.registry import get_algo


@pytest.mark.parametrize("summed", [True, False])  # QR-DQN's call, TQC's
@pytest.mark.parametrize(
    ("current_shape", "target_shape"),
    [((64, 25), (64, 25)), ((64, 50), (64, 50)), ((32, 2, 25), (32, 1, 40))],  # QR-DQN, TQC
)
def test_the_loss_and_its_gradient_are_sb3_contribs_to_the_last_bit(
    current_shape, target_shape, summed
):
    gen = th.Generator().manual_seed(0)
    ours = (3 * th.randn(current_shape, generator=gen)).requires_grad_()
    theirs = ours.detach().clone().requires_grad_()
    target = 3 * th.randn(target_shape, generator=gen)  # many pairs beyond the Huber kink at 1
    loss = quantile_huber_loss(ours, target, sum_over_quantiles=summed)
    expected = CONTRIB_LOSS(theirs, target, sum_over_quantiles=summed)
    loss.backward(), expected.backward()
    assert th.equal(loss, expected)
    assert th.equal(ours.grad, theirs.grad)
    assert ours.grad.abs().sum() > 0


def _learned(cls: type) -> list[th.Tensor]:
    if issubclass(cls, sb3_contrib.QRDQN):
        model = cls(
            "MlpPolicy",
            gym.make("CartPole-v1"),
            learning_starts=50,
            batch_size=32,
            target_update_interval=100,
            policy_kwargs={"n_quantiles": 25, "net_arch": [32]},
            seed=3,
        )
    else:
        model = cls(
            "MlpPolicy",
            gym.make("Pendulum-v1"),
            learning_starts=50,
            batch_size=32,
            policy_kwargs={"n_quantiles": 10, "n_critics": 2, "net_arch": [32]},
            seed=3,
        )
    with torch_threads(1):  # a few small steps: more threads only wait on each other
        model.learn(300)
    return [p.detach().clone() for p in model.policy.parameters()]


@pytest.mark.parametrize(
    ("ours", "theirs", "module", "name"),
    [
        (QRDQN, sb3_contrib.QRDQN, contrib_qrdqn, "qrdqn"),
        (TQC, sb3_contrib.TQC, contrib_tqc, "tqc"),
    ],
)
def test_training_is_sb3_contribs_update_for_update_and_leaves_its_loss_in_place(
    ours, theirs, module, name
):
    mine, upstream = _learned(ours), _learned(theirs)
    assert all(th.equal(a, b) for a, b in zip(mine, upstream, strict=True))
    assert module.quantile_huber_loss is CONTRIB_LOSS
    assert get_algo(name) is ours


def test_a_failing_step_still_puts_sb3_contribs_loss_back(monkeypatch):
    kwargs = {"net_arch": [32], "n_quantiles": 5}
    model = TQC("MlpPolicy", gym.make("Pendulum-v1"), learning_starts=0, policy_kwargs=kwargs)
    model.learn(10)

    def broken(*args, **kwargs):
        assert contrib_tqc.quantile_huber_loss is served_loss
        raise RuntimeError("a step that fails")

    monkeypatch.setattr(model.actor, "action_log_prob", broken)
    with pytest.raises(RuntimeError, match="a step that fails"):
        model.train(1, 8)
    assert contrib_tqc.quantile_huber_loss is CONTRIB_LOSS


@pytest.mark.parametrize(("cls", "upstream"), [(QRDQN, sb3_contrib.QRDQN), (TQC, sb3_contrib.TQC)])
def test_a_saved_agent_loads_with_plain_sb3_contrib(tmp_path, cls, upstream):
    env = gym.make("CartPole-v1" if cls is QRDQN else "Pendulum-v1")
    model = cls("MlpPolicy", env, policy_kwargs={"n_quantiles": 5}, seed=0)
    model.save(tmp_path / "agent.zip")
    loaded = upstream.load(tmp_path / "agent.zip")
    assert loaded.policy_kwargs["n_quantiles"] == 5
    for a, b in zip(model.policy.parameters(), loaded.policy.parameters(), strict=True):
        assert th.equal(a, b)


def test_only_the_midpoint_tau_is_served():
    with pytest.raises(NotImplementedError, match="only the midpoint tau"):
        served_loss(th.zeros(2, 3), th.zeros(2, 3), cum_prob=th.ones(1, 3, 1))
