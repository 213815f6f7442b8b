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
