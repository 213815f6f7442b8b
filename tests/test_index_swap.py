"""experiments/analysis/index_swap.py: the shifted index, the comparison, and its CLI."""

import numpy as np
import pytest

from experiments.analysis import index_swap
from experiments.cli import SHIPPED

INDEX_AGENT = SHIPPED / "ppo" / "nav_car2_random_index_1" / "nav_car2_random_index.zip"


class Recorder:
    """A policy that remembers what it was shown."""

    def predict(self, observation, state=None, episode_start=None, deterministic=False):
        self.seen = observation
        return np.zeros(len(observation)), None


def test_each_robot_is_handed_the_next_robots_index_and_nothing_else_changes():
    obs = np.array([[0.3, 0.7, 1, 0, 0], [0.4, 0.6, 0, 1, 0], [0.5, 0.5, 0, 0, 1]], np.float32)
    inner = Recorder()
    index_swap.ShiftedIndex(inner, 3).predict(obs, deterministic=True)
    np.testing.assert_array_equal(inner.seen[:, :2], obs[:, :2])
    np.testing.assert_array_equal(inner.seen[:, 2:], [[0, 1, 0], [0, 0, 1], [1, 0, 0]])
    assert obs[0, 2] == 1  # the caller's batch is not written to


def test_compare_counts_only_the_robots_whose_outcome_differs():
    given = {(0, "a"): "success", (0, "b"): "timeout", (1, "a"): "success"}
    shifted = {(0, "a"): "success", (0, "b"): "success", (1, "a"): "collision_world"}
    result = index_swap.compare(given, shifted)
    assert result["robots"] == 3
    assert result["given"]["success"] == 2 and result["shifted"]["success"] == 2
    assert result["changed"] == {("timeout", "success"): 1, ("success", "collision_world"): 1}
    assert result["by_robot"] == {("a", "success"): 2, ("b", "timeout"): 1}
    with pytest.raises(ValueError, match="different robots"):
        index_swap.compare(given, {(0, "a"): "success"})


def test_the_cli_writes_its_table_and_refuses_an_agent_without_the_index(tmp_path, capsys):
    args = ["--env", "nav_car2_random_index", "--model", str(INDEX_AGENT), "--n-episodes", "2"]
    assert index_swap.main([*args, "--out", str(tmp_path)]) == 0
    text = (tmp_path / "tables" / "index_swap_nav_car2_random_index.md").read_text()
    assert "of 4 (" in text  # 2 episodes, 2 cars
    assert index_swap.main([*args, "--out", str(tmp_path), "--name", "chosen"]) == 0
    named = (tmp_path / "tables" / "index_swap_chosen.md").read_text()
    assert named == text  # the same agent and episodes under another file name
    model = SHIPPED / "ppo" / "nav_car2_random_2" / "nav_car2_random.zip"
    none = ["--env", "nav_car2_random", "--model", str(model), "--out", str(tmp_path)]
    assert index_swap.main(none) == 2
    assert "observe_index" in capsys.readouterr().err
