import math

import pytest

from experiments.claims import check_claim, evaluate_claim

ENV = "idrl_navigation_v0"  # arrival: higher is better; max_time: lower is better


def summary(value, low, high, std=0.1):
    return {"value": value, "ci_low": low, "ci_high": high, "std": std}


ROWS = {"ours": summary(0.96, 0.95, 0.97, 0.05), "theirs": summary(0.80, 0.78, 0.82, 0.2)}


@pytest.mark.parametrize(
    ("holds_if", "stat", "expected"),
    [
        ("a >= 1.16 * b", "value", True),  # 0.96 / 0.80 = 1.2
        ("a >= 1.25 * b", "value", False),
        ("a <= b", "std", True),
        ("a >= 0.97", "value", False),
        ("a better than b", "value", True),
        ("a not better than b", "value", False),
    ],
)
def test_claims_on_hand_made_summaries(holds_if, stat, expected):
    claim = {"claim": "c", "metric": "arrival", "a": "ours", "b": "theirs",
             "holds_if": holds_if, "stat": stat}  # fmt: skip
    check_claim(claim, list(ROWS))
    words, holds = evaluate_claim(claim, ROWS, ENV)
    assert holds is expected and "a = " in words


def test_better_follows_the_metrics_direction():
    """For a time, lower is better: the faster row is better than the slower one."""
    rows = {"fast": summary(40.0, 39.0, 41.0), "slow": summary(48.0, 47.0, 49.0)}
    claim = {"claim": "c", "metric": "max_time", "a": "fast", "b": "slow",
             "holds_if": "a better than b"}  # fmt: skip
    assert evaluate_claim(claim, rows, ENV)[1] is True
    claim["holds_if"] = "a <= 0.85 * b"  # 40 / 48 = 0.83
    assert evaluate_claim(claim, rows, ENV)[1] is True
    assert math.isclose(40 / 48, 0.8333, abs_tol=1e-3)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"holds_if": "a > b or so"}, "cannot read holds_if"),
        ({"b": "nobody"}, "b='nobody' is no row"),
        ({"stat": "median"}, "stat must be value, std or training_std"),
    ],
)
def test_malformed_claims_are_named(change, message):
    claim = {"claim": "c", "metric": "arrival", "a": "ours", "b": "theirs",
             "holds_if": "a >= b", **change}  # fmt: skip
    with pytest.raises(ValueError, match=message):
        check_claim(claim, list(ROWS))
