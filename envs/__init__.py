"""swarm-zoo environments, registered by versioned name.

Multi-robot studies are PettingZoo ``ParallelEnv``s, built with :func:`make`;
single-robot studies are Gymnasium envs registered as ``swarmzoo/<Name>-v0``
when this package is imported, so ``gymnasium.make`` and the RL Zoo
(``--gym-packages envs``) find them too. Every env class declares its
``outcomes`` and ``metrics`` (:mod:`envs.core.metrics`) and its parameters
dataclass ``params_class``; :func:`env_class` gives the class behind a name.
"""

from collections.abc import Callable
from dataclasses import MISSING, fields
from types import ModuleType

import gymnasium

from envs import (
    collective_transport,
    idrl_navigation,
    multi_robot_navigation,
    obstacle_avoidance,
    swarm_coverage,
)
from envs.core.metrics import Metric

PARALLEL_MODULES: dict[str, ModuleType] = {
    "multi_robot_navigation_v0": multi_robot_navigation,
    "swarm_coverage_v0": swarm_coverage,
    "collective_transport_v0": collective_transport,
    "idrl_navigation_v0": idrl_navigation,
}
"""Multi-robot envs: name -> module exporting ``env()``, ``parallel_env()`` and ``raw_env``."""
PARALLEL_ENVS: dict[str, Callable] = {k: m.parallel_env for k, m in PARALLEL_MODULES.items()}
PARALLEL_CLASSES: dict[str, type] = {k: m.raw_env for k, m in PARALLEL_MODULES.items()}
GYM_ENVS: dict[str, type[gymnasium.Env]] = {
    "swarmzoo/ObstacleAvoidance-v0": obstacle_avoidance.ObstacleAvoidanceEnv,
    "swarmzoo/ObstacleAvoidanceGoal-v0": obstacle_avoidance.ObstacleAvoidanceGoalEnv,
}
"""Single-robot envs: Gymnasium id -> class."""

for _env_id, _cls in GYM_ENVS.items():
    if _env_id not in gymnasium.registry:
        gymnasium.register(_env_id, entry_point=f"{_cls.__module__}:{_cls.__name__}")


def registered() -> list[str]:
    """Every env name, multi-robot and single-robot."""
    return sorted(PARALLEL_ENVS) + sorted(GYM_ENVS)


def _check(env_id: str) -> None:
    if env_id not in PARALLEL_ENVS and env_id not in GYM_ENVS:
        raise ValueError(f"unknown env {env_id!r}; registered envs: {registered()}")


def is_multi_agent(env_id: str) -> bool:
    """Whether ``env_id`` is a PettingZoo ParallelEnv (else a Gymnasium env)."""
    _check(env_id)
    return env_id in PARALLEL_ENVS


def env_class(env_id: str) -> type:
    """The class behind a registered name (its ``metrics``, ``outcomes``, ``params_class``)."""
    _check(env_id)
    return PARALLEL_CLASSES.get(env_id) or GYM_ENVS[env_id]


def metrics(env_id: str) -> dict[str, Metric]:
    """The metrics the env declares, by name."""
    return {m.name: m for m in env_class(env_id).metrics}


def default_arguments(env_id: str) -> dict:
    """The env's constructor arguments with their defaults (its parameters dataclass)."""
    return {
        f.name: (f.default if f.default is not MISSING else None)
        for f in fields(env_class(env_id).params_class)
    }


def make(env_id: str, **kwargs):
    """Build a registered environment by name, e.g. ``make("multi_robot_navigation_v0")``.

    Multi-robot names give a PettingZoo ``ParallelEnv``; ``swarmzoo/...`` names give
    ``gymnasium.make(env_id, **kwargs)``.

    :param env_id: registered name with its version suffix.
    :param kwargs: the environment's constructor arguments.
    """
    _check(env_id)
    if env_id in PARALLEL_ENVS:
        return PARALLEL_ENVS[env_id](**kwargs)
    return gymnasium.make(env_id, **kwargs)
