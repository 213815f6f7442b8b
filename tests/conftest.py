import numpy as np
import pytest

import envs

MAPS = ["fig6_1", "empty", "difficult", "corridor", "car2_random"]
ENV_VARIANTS = [
    (env_id, kwargs) for env_id in envs.registered() for kwargs in envs.env_class(env_id).variants()
]
"""Every registered env with each of its settings: a new env is tested by being registered."""
MULTI_AGENT = [(e, k) for e, k in ENV_VARIANTS if envs.is_multi_agent(e)]
SINGLE_AGENT = [(e, k) for e, k in ENV_VARIANTS if not envs.is_multi_agent(e)]


def variant_id(item) -> str:
    env_id, kwargs = item
    return env_id + "".join(f"-{v}" for v in kwargs.values())


@pytest.fixture
def make_env():
    def _make(**kwargs):
        return envs.make("multi_robot_navigation_v0", **kwargs)

    return _make


def start_at(env, poses, goals, seed: int = 0):
    """Reset a navigation env into a hand-made situation: robots at ``poses`` with ``goals``."""
    return env.reset(seed=seed, options={"poses": np.asarray(poses), "goals": np.asarray(goals)})
