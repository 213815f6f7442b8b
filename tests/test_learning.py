"""Training checks: slow, so `make test` skips them (`make test-all` runs them)."""

import pytest

from experiments.config import get_experiment
from experiments.evaluate import run_episodes
from experiments.metrics import value
from experiments.vectorize import make_vec_env


@pytest.mark.slow
def test_ppo_learns_the_empty_map():
    from stable_baselines3 import PPO

    exp = get_experiment("ppo", "nav_circle1_empty")
    venv = make_vec_env(exp.env_id, exp.env_kwargs, exp.n_envs, seed=0)
    model = PPO(exp.policy, venv, seed=0, device="cpu", verbose=0, **exp.algo_kwargs)
    model.learn(150_000)
    venv.close()
    episodes = run_episodes(model, exp.env_id, exp.env_kwargs, 100, seed=123_456)
    assert value(exp.env_id, "success", episodes) >= 0.9
