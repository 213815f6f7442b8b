import numpy as np
import pytest

import envs

MAPS = ["fig6_1", "empty", "difficult", "corridor", "car2_random"]


@pytest.fixture
def make_env():
    def _make(**kwargs):
        return envs.make("multi_robot_navigation_v0", **kwargs)

    return _make


def place(env, i: int, x: float, y: float, phi: float, goal: tuple[float, float]) -> None:
    """Put robot i of a reset env at a pose with a goal, as if the episode had started there."""
    env.pose[i] = (x, y, phi)
    env.world.place(i, x, y, phi)
    env.goals[i] = goal
    d = float(np.hypot(goal[0] - x, goal[1] - y))
    env.d0[i] = d
    env.d_prev[i] = d
