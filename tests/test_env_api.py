"""Conformance of every registered env and setting: PettingZoo's or Gymnasium's API tests,
seeding, bit-for-bit determinism, bad arguments, rendering, declared metrics."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env
from pettingzoo.test import parallel_api_test, parallel_seed_test
from stable_baselines3.common.env_checker import check_env as sb3_check_env

import envs
from tests.conftest import ENV_VARIANTS, MULTI_AGENT, SINGLE_AGENT, variant_id


@pytest.mark.parametrize("item", MULTI_AGENT, ids=variant_id)
def test_parallel_api(item):
    env_id, kwargs = item
    parallel_api_test(envs.make(env_id, **kwargs), num_cycles=200)


@pytest.mark.parametrize("item", MULTI_AGENT, ids=variant_id)
def test_parallel_seed(item):
    env_id, kwargs = item
    parallel_seed_test(lambda: envs.make(env_id, **kwargs))


@pytest.mark.parametrize("item", SINGLE_AGENT, ids=variant_id)
def test_gymnasium_and_sb3_check_env(item):
    env_id, kwargs = item
    check_env(gymnasium.make(env_id, **kwargs).unwrapped, skip_render_check=True)
    sb3_check_env(gymnasium.make(env_id, **kwargs).unwrapped, warn=False)


def _random_actions(env, multi: bool, rng: np.random.Generator) -> dict | np.ndarray:
    if multi:
        spaces = {a: env.action_space(a) for a in env.agents}
        return {a: s.sample() for a, s in spaces.items()}
    return env.action_space.sample()


def rollout(env_id: str, kwargs: dict, seed: int, steps: int = 60) -> list[np.ndarray]:
    """Observations, rewards and every final info value of a seeded random-action rollout."""
    env = envs.make(env_id, **kwargs)
    multi = envs.is_multi_agent(env_id)
    obs, _ = env.reset(seed=seed)
    if multi:
        for a in env.possible_agents:
            env.action_space(a).seed(seed)
    else:
        env.action_space.seed(seed)
    trace = [np.concatenate([np.ravel(v) for v in _flat(obs)])]
    for _ in range(steps):
        if multi and not env.agents:
            break
        obs, rew, term, trunc, _ = env.step(_random_actions(env, multi, None))
        trace.append(np.concatenate([np.ravel(v) for v in _flat(obs)] + [np.ravel(_flat(rew))]))
        if not multi and (term or trunc):
            obs, _ = env.reset()
    return trace


def _flat(x) -> list:
    if isinstance(x, dict):
        return [v for k in sorted(x) for v in _flat(x[k])]
    return [np.asarray(x, dtype=float)]


@pytest.mark.parametrize("item", ENV_VARIANTS, ids=variant_id)
def test_same_seed_same_trajectory_bit_for_bit(item):
    env_id, kwargs = item
    a, b = rollout(env_id, kwargs, 7), rollout(env_id, kwargs, 7)
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(x, y)
    c = rollout(env_id, kwargs, 8)
    assert not all(np.array_equal(x, y) for x, y in zip(a, c, strict=False))


@pytest.mark.parametrize("item", ENV_VARIANTS, ids=variant_id)
def test_every_robot_ends_with_a_declared_outcome_and_metric_keys(item):
    env_id, kwargs = item
    env = envs.make(env_id, **kwargs)
    cls = envs.env_class(env_id)
    finals = {}
    obs, _ = env.reset(seed=3)
    multi = envs.is_multi_agent(env_id)
    for _ in range(100_000):
        obs, _, term, trunc, info = env.step(_random_actions(env, multi, None))
        if multi:
            finals.update({a: info[a] for a in term if term[a] or trunc[a]})
            if not env.agents:
                break
        elif term or trunc:
            finals["robot"] = info
            break
    assert len(finals) == (len(env.possible_agents) if multi else 1)
    for info in finals.values():
        assert info["outcome"] in cls.outcomes
        assert info["is_success"] == (info["outcome"] == "success")
        for metric in cls.metrics:
            if metric.key:
                assert metric.key in info, (metric.name, metric.key)
            assert set(metric.outcomes) <= set(cls.outcomes)


@pytest.mark.parametrize("item", ENV_VARIANTS, ids=variant_id)
def test_render_rgb_array(item):
    env_id, kwargs = item
    env = envs.make(env_id, render_mode="rgb_array", **kwargs)
    env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert (frame != 255).any()


@pytest.mark.parametrize("env_id", envs.registered())
def test_bad_arguments_name_the_argument(env_id):
    """An unknown argument, and every numeric parameter far out of range or (whole numbers)
    fractional, raise a ValueError naming the argument."""
    cases = [
        ({"no_such_argument": 1}, "no_such_argument"),
        ({"render_mode": "nonsense"}, "render_mode"),
    ]
    for name, default in envs.default_arguments(env_id).items():
        if isinstance(default, bool) or not isinstance(default, int | float):
            continue
        cases.append(({name: -1e9}, name))
        if isinstance(default, int):
            cases.append(({name: default + 0.5}, name))
    assert len(cases) > 4
    for kwargs, name in cases:
        with pytest.raises(ValueError, match=name):
            envs.make(env_id, **kwargs)


def test_unknown_env_name():
    with pytest.raises(ValueError, match="unknown env 'nav_v9'"):
        envs.make("nav_v9")
    with pytest.raises(ValueError, match="unknown env"):
        envs.metrics("swarmzoo/Nowhere-v0")


def test_single_robot_envs_are_gymnasium_registered():
    for env_id in envs.GYM_ENVS:
        assert env_id.startswith("swarmzoo/") and env_id in gymnasium.registry
        assert isinstance(gymnasium.make(env_id).unwrapped, envs.GYM_ENVS[env_id])


@pytest.mark.parametrize("env_id", sorted(envs.PARALLEL_CLASSES))
def test_multi_robot_envs_step_through_the_contracts_hooks(env_id):
    """The base class's step and the four hooks of envs/core/base.py, in every env."""
    from envs.core.base import StudyParallelEnv

    cls = envs.PARALLEL_CLASSES[env_id]
    assert issubclass(cls, StudyParallelEnv) and cls.step is StudyParallelEnv.step
    for hook in ("_move", "_reward", "_outcomes", "_observe"):
        assert getattr(cls, hook) is not getattr(StudyParallelEnv, hook), (env_id, hook)


def test_a_step_before_reset_or_without_an_action_names_the_problem():
    env = envs.make("swarm_coverage_v0")
    with pytest.raises(RuntimeError, match="swarm_coverage_v0: call reset"):
        env.step({})
    env.reset(seed=0)
    with pytest.raises(KeyError, match="no action given for active agent 'robot_1'"):
        env.step({"robot_0": 0})


def _module_for(env_id: str, kwargs: dict):
    """The env's PettingZoo module with this setting's arguments bound (env, parallel_env)."""
    from functools import partial
    from types import SimpleNamespace

    mod = envs.PARALLEL_MODULES[env_id]
    return SimpleNamespace(
        env=partial(mod.env, **kwargs), parallel_env=partial(mod.parallel_env, **kwargs)
    )


@pytest.mark.parametrize("item", MULTI_AGENT, ids=variant_id)
def test_pettingzoo_render_and_max_cycles_tests(item, monkeypatch):
    from types import SimpleNamespace

    from pettingzoo.test import max_cycles_test, render_test

    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")
    env_id, kwargs = item
    mod = _module_for(env_id, kwargs)
    render_test(lambda render_mode=None: mod.env(render_mode=render_mode))
    # max_cycles_test resets and samples unseeded and assumes most robots survive four random
    # steps; fig6_1's robots start close enough to collide in 3 % of such runs, so seed both.
    max_cycles_test(SimpleNamespace(env=_seeded(mod.env), parallel_env=_seeded(mod.parallel_env)))


def _seeded(make):
    """``make`` whose envs reset with seed 0 when given none and sample seeded actions."""

    def build(**kwargs):
        env = make(**kwargs)
        unseeded_reset = env.reset

        def reset(seed=None, options=None):
            result = unseeded_reset(seed=0 if seed is None else seed, options=options)
            for agent in env.possible_agents:
                env.action_space(agent).seed(0)
            return result

        env.reset = reset
        return env

    return build


@pytest.mark.parametrize("item", MULTI_AGENT, ids=variant_id)
def test_aec_api_through_parallel_to_aec(item):
    from pettingzoo.test import api_test

    env_id, kwargs = item
    api_test(_module_for(env_id, kwargs).env(), num_cycles=50)


@pytest.mark.parametrize("item", ENV_VARIANTS, ids=variant_id)
def test_observations_stay_within_the_declared_bounds(item):
    env_id, kwargs = item
    env = envs.make(env_id, **kwargs)
    multi = envs.is_multi_agent(env_id)
    space = env.observation_space(env.possible_agents[0]) if multi else env.observation_space
    obs, _ = env.reset(seed=0)
    episode, seen = 0, 0
    while seen < 10_000:
        for o in obs.values() if multi else [obs]:
            assert space.contains(o), (env_id, kwargs, o)
            seen += 1
        obs, _, term, trunc, _ = env.step(_random_actions(env, multi, None))
        if (multi and not env.agents) or (not multi and (term or trunc)):
            episode += 1
            obs, _ = env.reset(seed=episode)
