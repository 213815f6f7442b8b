"""make ship's slim step: a large agent loses its optimizer's moments, never its policy."""

import numpy as np
import pytest
from sb3_contrib import RecurrentPPO
from stable_baselines3 import TD3

from experiments import slim_agent


def _trained(tmp_path, algo_class, env, **kwargs):
    model = algo_class("MlpLstmPolicy" if algo_class is RecurrentPPO else "MlpPolicy", env,
                       seed=0, **kwargs)  # fmt: skip
    model.learn(64)
    path = tmp_path / "agent.zip"
    model.save(path)
    return model, path


def test_a_large_agent_is_saved_without_the_adam_moments_and_acts_as_before(tmp_path):
    model, path = _trained(tmp_path, RecurrentPPO, "CartPole-v1", n_steps=32, batch_size=32)
    before, after = slim_agent.slim("ppo_lstm", path, max_mb=0.0)
    assert after < before
    loaded = RecurrentPPO.load(path)
    assert not loaded.policy.optimizer.state
    assert model.policy.optimizer.state  # the trained model had moments to drop
    obs = np.linspace(-0.1, 0.1, 4, dtype=np.float32)[None]
    start = np.ones(1, dtype=bool)
    assert np.array_equal(
        model.predict(obs, episode_start=start, deterministic=True)[0],
        loaded.predict(obs, episode_start=start, deterministic=True)[0],
    )
    assert loaded.policy.optimizer.param_groups[0]["lr"] == model.learning_rate


def test_every_optimizer_of_an_actor_critic_is_emptied(tmp_path):
    _, path = _trained(tmp_path, TD3, "Pendulum-v1", learning_starts=16)
    slim_agent.slim("td3", path, max_mb=0.0)
    loaded = TD3.load(path)
    assert not loaded.actor.optimizer.state and not loaded.critic.optimizer.state


def test_a_small_agent_is_left_byte_for_byte(tmp_path):
    _, path = _trained(tmp_path, RecurrentPPO, "CartPole-v1", n_steps=32, batch_size=32,
                       policy_kwargs={"lstm_hidden_size": 8})  # fmt: skip
    data = path.read_bytes()
    assert slim_agent.slim("ppo_lstm", path) == (len(data) / 1e6,) * 2
    assert path.read_bytes() == data


def test_a_corrupt_zip_is_named_and_left_as_it_was(tmp_path, capsys):
    path = tmp_path / "agent.zip"
    path.write_bytes(b"not a zip")
    assert slim_agent.main(["--algo", "ppo_lstm", str(path), "--max-mb", "0"]) == 2
    assert "is not a loadable ppo_lstm model" in capsys.readouterr().err
    assert path.read_bytes() == b"not a zip"


def test_a_negative_limit_is_refused():
    with pytest.raises(SystemExit):
        slim_agent.main(["--algo", "ppo", "x.zip", "--max-mb", "-1"])
