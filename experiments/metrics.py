"""The env's declared metrics computed over evaluated episodes, with 95% intervals.

An episode is ``{"seed": s, "robots": {agent: final info}}`` (see
:func:`experiments.evaluate.run_episodes`). A metric name may carry ``@N``
(``success@100``): the metric over the first N episodes only, as a paper
that counted fewer episodes did. Rates get the episode-clustered Wilson
interval, means and times the clustered t interval (:mod:`experiments.stats`).
"""

import math

import numpy as np

import envs
from envs.core.metrics import Metric
from experiments.stats import clustered_mean, clustered_rate


def split_name(name: str) -> tuple[str, int | None]:
    """``"success@100"`` -> ``("success", 100)``; ``"success"`` -> ``("success", None)``."""
    base, sep, count = name.partition("@")
    if not sep:
        return name, None
    if not count.isdigit() or int(count) < 1:
        raise ValueError(f"metric {name!r}: write <metric>@<episodes>, episodes >= 1")
    return base, int(count)


def lookup(env_id: str, name: str) -> Metric:
    """The declared metric behind ``name`` (``@N`` allowed); ``ValueError`` lists the known."""
    declared = envs.metrics(env_id)
    base, _ = split_name(name)
    if base not in declared:
        raise ValueError(f"{env_id} declares no metric {base!r}; it declares {sorted(declared)}")
    return declared[base]


def _robots(metric: Metric, episode: dict) -> list[dict]:
    """The final infos the metric reads: every robot's, or one named agent's."""
    if metric.agent is not None:
        return [episode["robots"][metric.agent]] if metric.agent in episode["robots"] else []
    return list(episode["robots"].values())


def _timed(metric: Metric, episode: dict) -> list[float]:
    """A mean's or time's single values in one episode (once per episode or per robot)."""
    robots = _robots(metric, episode)
    chosen = robots[-1:] if metric.per_episode else robots
    return [
        float(i[metric.key])
        for i in chosen
        if not metric.outcomes or i["outcome"] in metric.outcomes
    ]


def _values(metric: Metric, episode: dict) -> tuple[float, int]:
    """The episode's sum of the metric's values and how many values it has."""
    if metric.kind == "rate":
        robots = _robots(metric, episode)
        robots = robots[-1:] if metric.per_episode else robots
        return float(sum(i["outcome"] in metric.outcomes for i in robots)), len(robots)
    values = _timed(metric, episode)
    return float(sum(values)), len(values)


def summarize(env_id: str, name: str, episodes: list[dict]) -> dict:
    """One metric over ``episodes``: ``value``, ``ci_low``, ``ci_high``, ``std``, ``n``.

    ``n`` counts what is averaged (robots, or episodes); ``std`` is the spread of
    the single values (for a rate, of the per-episode rates); NaN where no value exists.
    """
    metric = lookup(env_id, name)
    _, count = split_name(name)
    chosen = episodes[:count] if count else episodes
    pairs = np.array([_values(metric, ep) for ep in chosen], dtype=float).reshape(-1, 2)
    sums, counts = pairs[:, 0], pairs[:, 1]
    if metric.kind == "rate":
        r = clustered_rate(sums, counts)
        std = float(np.std(sums / np.maximum(counts, 1), ddof=1)) if len(sums) > 1 else math.nan
        return {"value": r["rate"], "ci_low": r["ci_low"], "ci_high": r["ci_high"],
                "std": std, "n": r["n_robots"], "episodes": len(chosen)}  # fmt: skip
    m = clustered_mean(sums, counts)
    singles = [v for ep in chosen for v in _timed(metric, ep)]
    std = float(np.std(singles, ddof=1)) if len(singles) > 1 else math.nan
    return {"value": m["mean"], "ci_low": m["ci_low"], "ci_high": m["ci_high"],
            "std": std, "n": m["n"], "episodes": len(chosen)}  # fmt: skip


def value(env_id: str, name: str, episodes: list[dict]) -> float:
    """The metric's point value alone (tuning objectives)."""
    return summarize(env_id, name, episodes)["value"]


def outcome_shares(episodes: list[dict]) -> dict[str, float]:
    """The share of robots ending with each outcome."""
    outcomes = [i["outcome"] for ep in episodes for i in ep["robots"].values()]
    return {o: outcomes.count(o) / len(outcomes) for o in sorted(set(outcomes))}
