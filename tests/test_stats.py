import numpy as np
import pytest

from experiments.stats import clustered_rate, wilson_interval


def test_wilson_known_values():
    low, high = wilson_interval(0.5, 100)
    assert low == pytest.approx(0.4038, abs=1e-4) and high == pytest.approx(0.5962, abs=1e-4)
    low, high = wilson_interval(1.0, 1000)
    assert high == 1.0 and low == pytest.approx(0.99617, abs=1e-4)


def test_one_robot_per_episode_is_plain_wilson():
    hits = np.array([1] * 90 + [0] * 10)
    r = clustered_rate(hits, np.ones(100))
    assert r["rate"] == 0.9
    assert (r["ci_low"], r["ci_high"]) == pytest.approx(wilson_interval(0.9, 100))


def test_correlated_robots_widen_the_interval():
    together = clustered_rate(np.array([3] * 50 + [0] * 50), np.full(100, 3))
    spread = clustered_rate(np.array([2, 1] * 50), np.full(100, 3))
    assert together["rate"] == spread["rate"] == 0.5
    assert together["ci_high"] - together["ci_low"] > spread["ci_high"] - spread["ci_low"]


def test_clustered_mean_t_interval():
    from scipy import stats as scipy_stats

    from experiments.stats import clustered_mean

    values = np.array([1.0, 2.0, 3.0, 4.0, 10.0])
    m = clustered_mean(values, np.ones(5))  # one value per episode: the plain t interval
    half = scipy_stats.t.ppf(0.975, 4) * values.std(ddof=1) / np.sqrt(5)
    assert m["mean"] == 4.0 and m["n"] == 5
    assert (m["ci_low"], m["ci_high"]) == pytest.approx((4.0 - half, 4.0 + half))
    empty = clustered_mean(np.zeros(3), np.zeros(3))
    assert empty["n"] == 0 and np.isnan(empty["mean"])


def test_metric_summaries_follow_the_declaration():
    from experiments.metrics import summarize

    episodes = [
        {"seed": 0, "robots": {"a": {"outcome": "success", "navigation_time": 2.0},
                               "b": {"outcome": "timeout", "navigation_time": 9.0}}},
        {"seed": 1, "robots": {"a": {"outcome": "success", "navigation_time": 4.0},
                               "b": {"outcome": "collision_agent", "navigation_time": 1.0}}},
    ]  # fmt: skip
    env = "multi_robot_navigation_v0"
    assert summarize(env, "success", episodes)["value"] == 0.5
    assert summarize(env, "collision", episodes)["value"] == 0.25
    assert summarize(env, "navigation_time", episodes)["value"] == 3.0  # successes only
    assert summarize(env, "success@1", episodes)["value"] == 0.5
    assert summarize(env, "success@1", episodes)["episodes"] == 1
    with pytest.raises(ValueError, match="declares no metric 'speed'"):
        summarize(env, "speed", episodes)
