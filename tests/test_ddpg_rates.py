"""DDPG's critic at its own rate (qf_learning_rate), and SB3's one rate without it."""

import pytest

import envs
from experiments.config import get_experiment
from experiments.registry import get_algo


def _rates(model) -> tuple[float, float]:
    return (
        model.actor.optimizer.param_groups[0]["lr"],
        model.critic.optimizer.param_groups[0]["lr"],
    )


@pytest.mark.parametrize(("qf_rate", "critic"), [(1e-3, 1e-3), (None, 1e-4)])
def test_the_critic_trains_at_qf_learning_rate_and_the_rate_survives_save(
    qf_rate, critic, tmp_path
):
    ddpg = get_algo("ddpg")
    env = envs.make("swarmzoo/ObstacleAvoidance-v0")
    model = ddpg("MlpPolicy", env, learning_rate=1e-4, qf_learning_rate=qf_rate,
                 learning_starts=50, batch_size=16, buffer_size=1000, train_freq=1,
                 seed=0, device="cpu")  # fmt: skip
    model.learn(120)
    assert _rates(model) == (1e-4, critic)
    model.save(tmp_path / "ddpg.zip")
    again = ddpg.load(tmp_path / "ddpg.zip", env=env, device="cpu")
    again.learn(20, reset_num_timesteps=False)
    assert again.qf_learning_rate == qf_rate and _rates(again) == (1e-4, critic)


def test_the_two_rate_config_reaches_the_algorithm():
    exp = get_experiment("ddpg", "oa_ddpg_fixed_two_rates")
    assert exp.algo_kwargs["learning_rate"] == 1e-4
    assert exp.algo_kwargs["qf_learning_rate"] == 1e-3


@pytest.mark.parametrize("bad", [0.0, -1e-3])
def test_a_rate_that_is_not_positive_is_refused_by_name(bad):
    with pytest.raises(ValueError, match="qf_learning_rate"):
        get_algo("ddpg")("MlpPolicy", envs.make("swarmzoo/ObstacleAvoidance-v0"),
                         qf_learning_rate=bad)  # fmt: skip
