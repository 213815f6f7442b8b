"""experiments.analysis.idrl_factors: its corner agents are IDRL and the greedy, exactly."""

import numpy as np
import pytest

from experiments.algos.idrl import IDRL
from experiments.algos.scripted import GreedyTargets
from experiments.analysis.idrl_factors import CrossedAgent, factors_table
from experiments.evaluate import run_episodes
from experiments.metrics import summarize
from experiments.vectorize import make_vec_env

ENV = "idrl_navigation_v0"
KWARGS = {"obstacle_size": "3-4", "max_time": 8.0}


@pytest.fixture(scope="module")
def idrl():
    venv = make_vec_env(ENV, KWARGS, 1, 0)
    model = IDRL("IDRLPolicy", venv, learning_starts=50, seed=0, batch_size=32)
    model.learn(300)
    yield model
    venv.close()


def finals(episodes: list[dict]) -> list:
    """What an episode ended with, robot by robot: steps, collisions and targets reached."""
    return [
        [(r["steps"], r["collisions"], r["arrival_rate"]) for _, r in sorted(ep["robots"].items())]
        for ep in episodes
    ]


def test_learned_choice_with_idrl_steering_is_the_idrl_agent(idrl):
    crossed = CrossedAgent(idrl.policy, "learned", "idrl")
    obs = np.random.default_rng(0).uniform(-1, 1, (64, idrl.observation_space.shape[0]))
    obs = obs.astype(np.float32)
    np.testing.assert_array_equal(crossed.predict(obs)[0], idrl.predict(obs)[0])
    mine = run_episodes(crossed, ENV, KWARGS, 4, seed=7)
    theirs = run_episodes(idrl, ENV, KWARGS, 4, seed=7)
    assert finals(mine) == finals(theirs)


def test_nearest_choice_with_straight_steering_is_the_scripted_greedy(idrl):
    venv = make_vec_env(ENV, KWARGS, 1, 0)
    greedy = GreedyTargets(env=venv)
    crossed = CrossedAgent(idrl.policy, "nearest", "straight")
    mine = run_episodes(crossed, ENV, KWARGS, 6, seed=3)
    theirs = run_episodes(greedy, ENV, KWARGS, 6, seed=3)
    venv.close()
    assert finals(mine) == finals(theirs)
    other = run_episodes(CrossedAgent(idrl.policy, "learned", "straight"), ENV, KWARGS, 6, seed=3)
    assert finals(other) != finals(theirs)  # the learned choice is another agent


def test_crossed_agent_names_a_bad_half(idrl):
    with pytest.raises(ValueError, match="choice"):
        CrossedAgent(idrl.policy, "random", "idrl")
    with pytest.raises(ValueError, match="steering"):
        CrossedAgent(idrl.policy, "learned", "mu")


def test_factors_table_has_a_line_per_crossing(idrl):
    episodes = run_episodes(CrossedAgent(idrl.policy, "nearest", "idrl"), ENV, KWARGS, 2)
    stats = {m: summarize(ENV, m, episodes) for m in ("arrival", "max_time",
             "max_time_complete", "complete", "collision")}  # fmt: skip
    stats["ranks"] = np.array([0.5, 0.25, 0.25])
    table = factors_table({"a": {("nearest", "idrl"): stats, ("learned", "idrl"): stats}}, 2)
    assert table.count("| a | ") == 2 and "| a | nearest | idrl |" in table


def test_choice_ranks_count_the_nearest_choice_first(idrl):
    nearest = CrossedAgent(idrl.policy, "nearest", "straight")
    learned = CrossedAgent(idrl.policy, "learned", "idrl")
    run_episodes(nearest, ENV, KWARGS, 2, seed=3)
    run_episodes(learned, ENV, KWARGS, 2, seed=3)
    assert nearest.ranks[0] > 0 and nearest.ranks[1:].sum() == 0
    assert learned.ranks.sum() > 0
