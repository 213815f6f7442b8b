"""The envs from the clients users bring: TorchRL (every multi-robot env and setting),
pickling, and SuperSuit with worker processes."""

import pickle

import numpy as np
import pytest

import envs
from tests.conftest import MULTI_AGENT, variant_id


@pytest.mark.parametrize("item", MULTI_AGENT, ids=variant_id)
def test_torchrl_check_env_specs_keeping_each_robots_own_end(item):
    from torchrl.envs.libs.pettingzoo import PettingZooWrapper
    from torchrl.envs.utils import check_env_specs

    env_id, kwargs = item
    wrapped = PettingZooWrapper(
        env=envs.make(env_id, **kwargs), use_mask=True, done_on_any=False, categorical_actions=True
    )
    check_env_specs(wrapped, seed=0)


@pytest.mark.parametrize("item", MULTI_AGENT, ids=variant_id)
def test_multi_robot_envs_pickle_and_resume(item):
    env_id, kwargs = item
    env = envs.make(env_id, **kwargs)
    again = pickle.loads(pickle.dumps(env))
    a, _ = env.reset(seed=5)
    b, _ = again.reset(seed=5)
    for agent in a:
        np.testing.assert_array_equal(a[agent], b[agent])
