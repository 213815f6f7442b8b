"""swarm-zoo environments: PettingZoo ParallelEnvs on pymunk, registered by versioned name."""

from collections.abc import Callable

from pettingzoo import ParallelEnv

from envs import multi_robot_navigation

ENV_REGISTRY: dict[str, Callable[..., ParallelEnv]] = {
    "multi_robot_navigation_v0": multi_robot_navigation.parallel_env,
}


def make(env_id: str, **kwargs) -> ParallelEnv:
    """Build a registered environment by name, e.g. ``make("multi_robot_navigation_v0")``.

    :param env_id: registered name with its version suffix.
    :param kwargs: the environment's constructor arguments.
    """
    if env_id not in ENV_REGISTRY:
        raise ValueError(f"unknown env {env_id!r}; registered envs: {sorted(ENV_REGISTRY)}")
    return ENV_REGISTRY[env_id](**kwargs)
