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


def test_a_move_back_is_a_reversal_and_a_first_move_or_a_wait_is_not():
    actions = np.array([DOWN, LEFT, WAIT, UP])
    previous = np.array([UP, LEFT, DOWN, -1])
    moved = np.array([True, True, False, True])
    np.testing.assert_array_equal(coverage.reversals(actions, previous, moved),
                                  [True, False, False, False])  # fmt: skip


def test_the_nearest_uncovered_cell_is_measured_from_each_robot():
    env = envs.make("swarm_coverage_v0", map_name="fig4")
    env.reset(seed=0, options={"cells": [[0, 0], [0, 1], [5, 5]]})
    d = coverage.nearest_uncovered(env)
    assert d[2] == 1.0  # its own cell is covered, its neighbours are not
    assert d[0] == 1.0 and d[1] == 1.0  # (1, 0) and (1, 1) are free and uncovered on fig4
