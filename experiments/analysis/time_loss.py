"""Where do a navigation agent's robots lose their time? Speed, detours and who yields, measured.

    python -m experiments.analysis.time_loss --env nav_circle3_fig6_1_tuned \\
        -conf results/optuna/nav_circle3_fig6_1_rewards_best.yml \\
        --model results/trained_agents/ppo/nav_circle3_fig6_1_tuned_2/nav_circle3_fig6_1_tuned.zip

Issue 11: the best three-circle agent fails by timeouts only, and the budget is thin
(126 steps of at most v_max). The agent plays seeded test episodes (the tables' seeds)
with every robot's path recorded. Per outcome: the straight start-goal distance, the
path driven, their ratio (the detour), the speed as a share of v_max and the share of
steps standing still. For the robots that time out: the rank of their start-goal
distance in their episode (1: the farthest), their goal distance every 10 steps, and
their *slow* steps, in which the goal distance shrank by less than half of v_max's step,
with the distance to the nearest other robot in slow and in other steps (a robot that
yields where paths cross is slow near another robot). Per outcome also the number of
other robots whose straight start-goal segment crosses the robot's own (the crossings a
goal assignment forces), and per crossing count the share of robots in each outcome (the
cars that cross fail by collisions, the circles by timeouts). Written to
``results/tables/time_loss_<experiment>.md``, with the first episodes that have a timeout
drawn in ``results/figures/time_loss_<experiment>.png``.
"""

import sys
from pathlib import Path

import numpy as np

import envs
from envs.core.units import DT
from envs.multi_robot_navigation import OUTCOMES
from experiments import cli
from experiments.agents import write_text_atomic
from experiments.evaluate import run_episodes
from experiments.figures import plot_trajectories
from experiments.paths import ROOT
from experiments.stats import clustered_rate

PROFILE_EVERY = 10
"""Steps between the points of the goal-distance profile."""
SLOW = 0.5
"""A step is slow when the goal distance shrinks by less than this share of v_max's step."""
FIGURE_EPISODES = 6
"""Episodes with a timeout drawn in the figure."""


def segments_cross(a0: np.ndarray, a1: np.ndarray, b0: np.ndarray, b1: np.ndarray) -> bool:
    """Whether the segments a0-a1 and b0-b1 properly intersect (2D orientation test)."""

    def side(p: np.ndarray, q: np.ndarray, r: np.ndarray) -> float:
        return float(np.sign((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])))

    return side(a0, a1, b0) * side(a0, a1, b1) < 0 and side(b0, b1, a0) * side(b0, b1, a1) < 0


def crossings(starts: np.ndarray, goals: np.ndarray) -> np.ndarray:
    """Per robot, how many other robots' straight start-goal segments cross its own.

    :param starts: start positions (n, 2) [m].
    :param goals: goal positions (n, 2) [m], robot i's goal in row i.
    """
    n = len(starts)
    return np.array(
        [
            sum(
                segments_cross(starts[i], goals[i], starts[j], goals[j]) for j in range(n) if j != i
            )
            for i in range(n)
        ]
    )


def robot_stats(trajectory: np.ndarray, goal: np.ndarray, v_step: float) -> dict:
    """One robot's episode from its path.

    :param trajectory: positions (t + 1, 2) [m], the start first.
    :param goal: its goal (2,) [m].
    :param v_step: the longest step, v_max times the step time [m].
    """
    steps = np.linalg.norm(np.diff(trajectory, axis=0), axis=1)
    to_goal = np.linalg.norm(trajectory - goal, axis=1)
    return {
        "straight": float(to_goal[0]),
        "path": float(steps.sum()),
        "detour": float(steps.sum() / to_goal[0]) if to_goal[0] > 0 else 1.0,
        "speed": float(steps.mean() / v_step) if len(steps) else 0.0,
        "stopped": float((steps < 0.1 * v_step).mean()) if len(steps) else 0.0,
        "slow": -np.diff(to_goal) < SLOW * v_step,
        "to_goal": to_goal,
    }


def nearest_other(trajectories: list[np.ndarray], i: int) -> np.ndarray:
    """Robot ``i``'s distance to the nearest other robot at each of its positions [m].

    A robot that finished stays where it stopped (the env keeps it as an obstacle), so a
    shorter path is held at its last position.
    """
    own = trajectories[i]
    nearest = np.full(len(own), np.inf)
    for j, other in enumerate(trajectories):
        if j != i:
            held = other[np.minimum(np.arange(len(own)), len(other) - 1)]
            nearest = np.minimum(nearest, np.linalg.norm(own - held, axis=1))
    return nearest


def outcomes_by_crossings(
    episodes: list[dict], crossed: list[np.ndarray], outcomes: tuple[str, ...]
) -> dict[int, dict[str, dict]]:
    """Per crossing count, the share of its robots that end in each outcome
    (:func:`clustered_rate`: its 95% interval allows for robots of one episode agreeing).

    :param episodes: played episodes, their ``robots`` in the order of ``crossed``'s rows.
    :param crossed: per episode, each robot's crossings (:func:`crossings`).
    :param outcomes: the outcomes to count (the env's ``outcomes``).
    :return: ``{crossings: {outcome: clustered_rate(...)}}``.
    """
    out = {}
    for count in sorted({int(c) for row in crossed for c in row}):
        mine = []
        for episode, row in zip(episodes, crossed, strict=True):
            ends = [info["outcome"] for info in episode["robots"].values()]
            here = [o for o, c in zip(ends, row, strict=True) if c == count]
            if here:
                mine.append(here)
        robots = np.array([len(m) for m in mine])
        out[count] = {
            o: clustered_rate(np.array([m.count(o) for m in mine]), robots) for o in outcomes
        }
    return out


def measure(episodes: list[dict], v_step: float, outcomes: tuple[str, ...] = OUTCOMES) -> dict:
    """Per-outcome statistics and the timed-out robots' profile over played episodes.

    :param episodes: played episodes with each robot's ``trajectory`` and ``goal``.
    :param v_step: the longest step, v_max times the step time [m].
    :param outcomes: the env's outcomes, counted per crossing count.
    """
    by_outcome: dict[str, list[dict]] = {}
    ranks, profiles, near_slow, near_other, crossed_per_episode = [], [], [], [], []
    for episode in episodes:
        infos = list(episode["robots"].values())
        trajectories = [info["trajectory"] for info in infos]
        stats = [robot_stats(info["trajectory"], info["goal"], v_step) for info in infos]
        crossed = crossings(
            np.array([t[0] for t in trajectories]), np.array([info["goal"] for info in infos])
        )
        for s, c in zip(stats, crossed, strict=True):
            s["crossings"] = int(c)
        crossed_per_episode.append(crossed)
        order = np.argsort([-s["straight"] for s in stats])
        for i, (info, s) in enumerate(zip(infos, stats, strict=True)):
            by_outcome.setdefault(info["outcome"], []).append(s)
            if info["outcome"] != "timeout":
                continue
            ranks.append(int(np.flatnonzero(order == i)[0]) + 1)
            profiles.append(s["to_goal"][::PROFILE_EVERY])
            nearest = nearest_other(trajectories, i)[1:]
            near_slow += nearest[s["slow"]].tolist()
            near_other += nearest[~s["slow"]].tolist()
    length = min((len(p) for p in profiles), default=0)
    return {
        "by_crossings": outcomes_by_crossings(episodes, crossed_per_episode, outcomes),
        "by_outcome": by_outcome,
        "ranks": np.bincount(ranks, minlength=len(episodes[0]["robots"]) + 1)[1:]
        if ranks
        else np.zeros(0, int),
        "profile": np.mean([p[:length] for p in profiles], axis=0) if profiles else None,
        "slow_share": len(near_slow) / max(1, len(near_slow) + len(near_other)),
        "nearest_slow": float(np.median(near_slow)) if near_slow else float("nan"),
        "nearest_other": float(np.median(near_other)) if near_other else float("nan"),
    }


def report(result: dict, exp_name: str, agent: Path, n_episodes: int, v_step: float) -> str:
    by_crossings = result["by_crossings"]
    outcomes = tuple(next(iter(by_crossings.values())))
    shown = agent.relative_to(ROOT) if agent.is_relative_to(ROOT) else agent
    lines = [
        f"# Where the robots lose their time: `{exp_name}`",
        "",
        "Written by `make time-loss` (`python -m experiments.analysis.time_loss`): "
        f"agent `{shown}`, {n_episodes} test episodes (seeds {cli.TEST_SEED}...), "
        f"v_max's step {v_step:.3f} m.",
        "",
        "| outcome | robots | straight start-goal [m] | path driven [m] | path / straight "
        "| speed / v_max | steps standing | crossings |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for outcome, rows in sorted(result["by_outcome"].items()):
        mean = {
            k: float(np.mean([r[k] for r in rows])) for k in rows[0] if k not in ("slow", "to_goal")
        }
        lines.append(
            f"| {outcome} | {len(rows)} | {mean['straight']:.2f} | {mean['path']:.2f} | "
            f"{mean['detour']:.2f} | {mean['speed']:.3f} | {mean['stopped']:.1%} | "
            f"{mean['crossings']:.2f} |"
        )
    lines += [
        "",
        "Crossings: the mean number of other robots whose straight start-goal segment crosses "
        "the robot's own. Share of robots that time out, by their crossings: "
        + ", ".join(
            f"{c}: {r['rate']:.1%} of {r['n_robots']} [{r['ci_low']:.1%}, {r['ci_high']:.1%}]"
            for c, r in ((c, shares["timeout"]) for c, shares in sorted(by_crossings.items()))
        )
        + " (95% intervals clustered by episode; every agent plays the same test episodes).",
        "",
        "Every outcome by the robot's crossings (95% intervals clustered by episode):",
        "",
        "| crossings | robots | " + " | ".join(outcomes) + " |",
        "|---|---|" + "---|" * len(outcomes),
    ]
    for c, shares in sorted(by_crossings.items()):
        cells = [
            f"{shares[o]['rate']:.1%} [{shares[o]['ci_low']:.1%}, {shares[o]['ci_high']:.1%}]"
            for o in outcomes
        ]
        lines.append(f"| {c} | {shares[outcomes[0]]['n_robots']} | " + " | ".join(cells) + " |")
    ranks = result["ranks"]
    if len(ranks):
        lines += [
            "",
            "Robots that time out, by the rank of their start-goal distance in their episode "
            "(1: the farthest): "
            + ", ".join(f"rank {k + 1}: {n}" for k, n in enumerate(ranks))
            + ".",
            "",
            f"Their mean goal distance every {PROFILE_EVERY} steps [m]: "
            + " ".join(f"{d:.2f}" for d in result["profile"])
            + ".",
            "",
            f"Slow steps (goal distance shrinking by less than {SLOW:g} of v_max's step): "
            f"{result['slow_share']:.1%} of their steps; median distance to the nearest other "
            f"robot {result['nearest_slow']:.2f} m in slow steps, "
            f"{result['nearest_other']:.2f} m in the others.",
        ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = cli.analysis_parser(__doc__, 200)
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    loaded = cli.analysis_agent(args, "multi_robot_navigation_v0")
    if loaded is None:
        return 2
    exp, agent, model, normalizer = loaded
    v_step = envs.make(exp.env_id, **exp.env_kwargs).robot.v_max * DT
    episodes = run_episodes(
        model, exp.env_id, exp.env_kwargs, args.n_episodes, args.seed,
        normalizer=normalizer, recorded=args.n_episodes,
    )  # fmt: skip
    outcomes = envs.env_class(exp.env_id).outcomes
    text = report(measure(episodes, v_step, outcomes), exp.name, agent, args.n_episodes, v_step)
    write_text_atomic(
        Path(args.out) / "tables" / f"time_loss_{cli.output_name(args, exp)}.md", text
    )
    timed_out = [
        e for e in episodes if any(r["outcome"] == "timeout" for r in e["robots"].values())
    ]
    if timed_out:
        plot_trajectories(
            timed_out[:FIGURE_EPISODES],
            outcomes,
            f"{exp.name}: the first test episodes with a timeout",
            Path(args.out) / "figures" / f"time_loss_{cli.output_name(args, exp)}.png",
        )
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
