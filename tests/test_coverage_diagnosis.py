"""The coverage diagnosis (experiments/analysis/coverage.py): which moves it counts as
refused, how it masks them, and a clear error for another env's agent."""

import numpy as np

import envs
from experiments.analysis import coverage

WAIT, UP, DOWN, LEFT, RIGHT = range(5)


def test_moves_off_the_grid_and_into_obstacles_are_refused():
    env = envs.make("swarm_coverage_v0", map_name="fig4")
    env.reset(seed=0, options={"cells": [[0, 0], [0, 8], [2, 5]]})  # fig4: (0, 9) is a wall
    np.testing.assert_array_equal(coverage.refused(env, np.array([UP, RIGHT, WAIT])),
                                  [True, True, False])  # fmt: skip
    np.testing.assert_array_equal(coverage.refused(env, np.array([LEFT, LEFT, UP])),
                                  [True, False, False])  # fmt: skip
    mask = coverage.legal_mask(env)
    assert mask.shape == (3, 5) and mask[:, WAIT].all()
    np.testing.assert_array_equal(mask[0], [True, False, True, False, True])


def test_another_envs_agent_is_refused_by_name(capsys):
    model = "results/trained_agents/ppo/nav_circle1_empty_1/nav_circle1_empty.zip"
    code = coverage.main(["--algo", "ppo", "--env", "nav_circle1_empty", "--model", model])
    assert code == 2 and "coverage" in capsys.readouterr().err
