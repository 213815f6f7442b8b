"""experiments/analysis/time_loss.py on hand-made paths, and its CLI on a shipped agent."""

import numpy as np
import pytest

from experiments.analysis import time_loss
from experiments.cli import SHIPPED


def straight(start, goal, n):
    return np.linspace(start, goal, n + 1)


def test_robot_stats_of_a_straight_path_and_a_detour():
    goal = np.array([1.0, 0.0])
    s = time_loss.robot_stats(straight([0.0, 0.0], goal, 10), goal, v_step=0.1)
    assert s["straight"] == pytest.approx(1.0)
    assert s["path"] == pytest.approx(1.0)
    assert s["detour"] == pytest.approx(1.0)
    assert s["speed"] == pytest.approx(1.0)
    assert s["stopped"] == 0.0
    assert not s["slow"].any()
    # up 0.5 m, across, down: 2 m driven for 1 m of straight line; the sideways
    # steps are slow (the goal distance barely shrinks), the standing step too
    detour = np.array([[0, 0], [0, 0.25], [0, 0.5], [0.25, 0.5], [0.5, 0.5], [0.75, 0.5],
                       [1, 0.5], [1, 0.25], [1, 0], [1, 0]], float)  # fmt: skip
    s = time_loss.robot_stats(detour, goal, v_step=0.25)
    assert s["path"] == pytest.approx(2.0)
    assert s["detour"] == pytest.approx(2.0)
    assert s["stopped"] == pytest.approx(1 / 9)
    assert s["slow"][[0, 1, 8]].all()


def test_nearest_other_holds_a_finished_robot_where_it_stopped():
    a = straight([0.0, 0.0], [4.0, 0.0], 4)  # 5 positions
    b = np.array([[0.0, 3.0], [1.0, 3.0]])  # stopped after one step at (1, 3)
    near = time_loss.nearest_other([a, b], 0)
    np.testing.assert_allclose(near, [3.0, 3.0, np.hypot(1, 3), np.hypot(2, 3), np.hypot(3, 3)])


def test_measure_ranks_the_timed_out_robot_by_its_distance():
    goal_far, goal_near = np.array([5.0, 0.0]), np.array([0.0, 1.0])
    far = {"outcome": "timeout", "trajectory": straight([0, 0], [2, 0], 20), "goal": goal_far}
    near = {"outcome": "success", "trajectory": straight([0, 0], [0, 1], 10), "goal": goal_near}
    episode = {"robots": {"far": far, "near": near}}
    result = time_loss.measure([episode], v_step=0.1)
    assert list(result["ranks"]) == [1, 0]
    assert sorted(result["by_outcome"]) == ["success", "timeout"]
    np.testing.assert_allclose(result["profile"], [5.0, 4.0, 3.0])
    assert result["slow_share"] == 0.0


def test_crossings_count_the_straight_paths_that_cross():
    # three lanes; robot 0 (top) goes to the bottom goal and crosses both others, which
    # drive parallel to each other one lane up
    starts = np.array([[0.0, 2.0], [0.0, 1.0], [0.0, 0.0]])
    goals = np.array([[5.0, 0.0], [5.0, 2.0], [5.0, 1.0]])
    np.testing.assert_array_equal(time_loss.crossings(starts, goals), [2, 1, 1])
    parallel = np.array([[5.0, 2.0], [5.0, 1.0], [5.0, 0.0]])
    np.testing.assert_array_equal(time_loss.crossings(starts, parallel), [0, 0, 0])
    swap_top_two = np.array([[5.0, 1.0], [5.0, 2.0], [5.0, 0.0]])
    np.testing.assert_array_equal(time_loss.crossings(starts, swap_top_two), [1, 1, 0])


def test_measure_splits_timeouts_by_crossings():
    # robot a crosses b (a timeout), c keeps clear of both (a success)
    a = {
        "outcome": "timeout",
        "trajectory": straight([0, 1], [2, 0.6], 20),
        "goal": np.array([4.0, 0.0]),
    }
    b = {
        "outcome": "success",
        "trajectory": straight([0, 0], [4, 1], 40),
        "goal": np.array([4.0, 1.0]),
    }
    c = {
        "outcome": "success",
        "trajectory": straight([0, 5], [4, 5], 40),
        "goal": np.array([4.0, 5.0]),
    }
    result = time_loss.measure([{"robots": {"a": a, "b": b, "c": c}}], v_step=0.1)
    shares = {c: r["timeout"] for c, r in result["by_crossings"].items()}
    assert {c: (r["rate"], r["n_robots"]) for c, r in shares.items()} == {0: (0.0, 1), 1: (0.5, 2)}
    assert shares[1]["ci_low"] < 0.5 < shares[1]["ci_high"]
    success = {c: r["success"]["rate"] for c, r in result["by_crossings"].items()}
    assert success == {0: 1.0, 1: 0.5}
    assert all(r["collision_world"]["rate"] == 0.0 for r in result["by_crossings"].values())


def test_the_crossing_shares_interval_counts_an_episode_once():
    # ten episodes whose two crossing robots time out together or arrive together, against
    # ten in which one of the two times out: the same rate, a wider interval
    def episode(outcome):
        return {"robots": {k: {"outcome": outcome} for k in "ab"}}, np.array([1, 1])

    (e1, c1), (e2, c2) = episode("timeout"), episode("success")
    outcomes = ("success", "timeout")
    together = time_loss.outcomes_by_crossings([e1, e2] * 5, [c1, c2] * 5, outcomes)[1]["timeout"]
    apart = time_loss.outcomes_by_crossings(
        [{"robots": {"a": {"outcome": "timeout"}, "b": {"outcome": "success"}}}] * 10,
        [np.array([1, 1])] * 10,
        outcomes,
    )[1]["timeout"]
    assert together["rate"] == apart["rate"] == 0.5 and together["n_robots"] == 20
    assert together["ci_high"] - together["ci_low"] > apart["ci_high"] - apart["ci_low"]


def test_cli_refuses_an_env_it_cannot_read(capsys):
    assert time_loss.main(["--algo", "td3", "--env", "oa_td3_fixed", "--n-episodes", "1"]) == 2
    assert "reads multi_robot_navigation_v0" in capsys.readouterr().err


def test_cli_writes_its_table(tmp_path):
    model = str(SHIPPED / "ppo/nav_circle3_fig6_1_1/nav_circle3_fig6_1.zip")
    args = ["--env", "nav_circle3_fig6_1", "--n-episodes", "2", "--out", str(tmp_path)]
    args += ["--model", model]
    assert time_loss.main(args) == 0
    text = (tmp_path / "tables" / "time_loss_nav_circle3_fig6_1.md").read_text()
    assert "| outcome | robots |" in text and "2 test episodes" in text
    assert "| crossings |" in text
    assert "| crossings | robots | success | collision_world | collision_agent | timeout |" in text
