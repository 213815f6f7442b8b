"""Every shipped config builds its model and learns a few steps on its own env, with its
own n_envs, noise, replay buffer and policy: one entry per distinct combination of those
(configs differing only in numbers or env arguments share one)."""

import pytest

import envs
from experiments.config import get_experiment, load_config
from experiments.paths import CONFIG_DIR
from experiments.registry import ALGOS, get_algo
from experiments.vectorize import make_vec_env

STEPS = 64


def _kinds() -> list[tuple[str, str]]:
    chosen, seen = [], set()
    for algo in sorted(ALGOS):
        if not (CONFIG_DIR / f"{algo}.yml").is_file():
            continue
        for name in load_config(algo):
            exp = get_experiment(algo, name)
            kw = exp.algo_kwargs
            kind = (
                algo, exp.env_id, exp.n_envs > 1, str(exp.policy),
                type(kw.get("action_noise")).__name__, str(kw.get("replay_buffer_class")),
                str(kw.get("policy_kwargs", {}).get("features_extractor_class")),
                tuple(sorted(k for k, v in exp.env_kwargs.items() if isinstance(v, bool) and v)),
            )  # fmt: skip
            if kind not in seen:
                seen.add(kind)
                chosen.append((algo, name))
    return chosen


@pytest.mark.parametrize(("algo", "name"), _kinds(), ids=lambda v: str(v))
def test_config_learns_a_few_steps(algo, name):
    exp = get_experiment(algo, name)
    kwargs = dict(exp.algo_kwargs)
    n_envs = min(exp.n_envs, 2)
    env_kwargs = dict(exp.env_kwargs)
    if "max_steps" in envs.default_arguments(exp.env_id):  # episodes end, so HER can sample
        env_kwargs["max_steps"] = 16
    venv = make_vec_env(exp.env_id, env_kwargs, n_envs, seed=0)
    if "learning_starts" in kwargs:
        kwargs["learning_starts"] = STEPS // 2  # so the update runs too
    if "n_steps" in kwargs:
        kwargs["n_steps"], kwargs["batch_size"] = 8, 8 * venv.num_envs
    if "buffer_size" in kwargs:
        kwargs["buffer_size"] = 4 * STEPS * venv.num_envs
    model = get_algo(algo)(exp.policy, venv, seed=0, device="cpu", **kwargs)
    model.learn(STEPS * venv.num_envs)
    obs = venv.reset()
    actions, _ = model.predict(obs, deterministic=True)
    assert len(actions) == venv.num_envs
    venv.close()
