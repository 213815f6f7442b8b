"""Where can a HER agent's relabelled goals lie? The arena its episodes reach, measured (issue 18).

    python -m experiments.analysis.her_goals --algo td3 --env oa_td3_her_fixed \
        --model results/trained_agents/td3/oa_td3_her_fixed_1/oa_td3_her_fixed.zip

HER's ``future`` strategy relabels a transition with a position its own episode reached
later, so the goals a HER learner is taught are the places its episodes visit. The
shipped agent plays seeded test episodes (the table's seeds; its greedy actions, so a
proxy for training's noisy ones) on seed 004's goal variant, and the arena is cut into
``CELL``-metre cells. Written to ``results/tables/her_goals_<experiment>.md``: the share
of the free cells (a robot fits at the centre) some episode visited, the share of the
test goals whose cell some episode visited, and how far from its start an episode got.
"""

import sys
from pathlib import Path

import numpy as np

import envs
from experiments import cli
from experiments.agents import write_text_atomic
from experiments.evaluate import TEST_SEED, run_episodes
from experiments.paths import ROOT

CELL = 0.25
"""The grid's cell [m]: the goal threshold d_th, so a visited cell is a goal reached."""


def free_cells(env) -> np.ndarray:
    """(nx, ny) booleans: the robot fits with its centre at the cell's centre."""
    base = env.unwrapped
    (w, h), radius = base.map.size, base.robot.bounding_radius
    nx, ny = int(np.ceil(w / CELL)), int(np.ceil(h / CELL))
    free = np.zeros((nx, ny), dtype=bool)
    for i in range(nx):
        for j in range(ny):
            free[i, j] = base.is_free(np.array([(i + 0.5) * CELL, (j + 0.5) * CELL]), radius)
    return free


def cell_of(points: np.ndarray, shape: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """The grid indices of ``points`` (k, 2) [m], clipped to the grid."""
    ij = np.floor(np.asarray(points) / CELL).astype(int)
    return np.clip(ij[:, 0], 0, shape[0] - 1), np.clip(ij[:, 1], 0, shape[1] - 1)


def measure(model, env_id: str, env_kwargs: dict, n_episodes: int, seed: int = TEST_SEED) -> dict:
    """The visited share of the free cells, the test goals' cells visited, the reach."""
    env = envs.make(env_id, **env_kwargs)
    free = free_cells(env)
    env.close()
    episodes = run_episodes(model, env_id, env_kwargs, n_episodes, seed, recorded=n_episodes)
    visited = np.zeros_like(free)
    goals, reach, outcomes = [], [], []
    for episode in episodes:
        (info,) = episode["robots"].values()
        path = info["trajectory"]
        visited[cell_of(path, free.shape)] = True
        goals.append(info["goal"])
        reach.append(float(np.max(np.hypot(*(path - path[0]).T))))
        outcomes.append(info["outcome"])
    gi, gj = cell_of(np.array(goals), free.shape)
    return {
        "free_cells": int(free.sum()),
        "visited_free": int((visited & free).sum()),
        "goals_visited": float(visited[gi, gj].mean()),
        "reach": np.array(reach),
        "outcomes": outcomes,
    }


def report(result: dict, exp_name: str, agent: Path, n_episodes: int, seed: int = TEST_SEED) -> str:
    reach, share = result["reach"], result["visited_free"] / result["free_cells"]
    crashed = np.array([o == "collision" for o in result["outcomes"]])
    shown = agent.relative_to(ROOT) if agent.is_relative_to(ROOT) else agent
    lines = [
        f"# Where HER's relabelled goals can lie: `{exp_name}`",
        "",
        f"Written by `make her-goals` (`python -m experiments.analysis.her_goals`): agent "
        f"`{shown}`, {n_episodes} test episodes (seeds {seed}...), its greedy actions. "
        f"HER's `future` goals are positions an episode reached; the arena is cut into "
        f"{CELL:g} m cells (the goal threshold).",
        "",
        "| measure | value |",
        "|---|---|",
        f"| free cells visited by some episode | {share:.1%} ({result['visited_free']} of "
        f"{result['free_cells']}) |",
        f"| test goals whose cell some episode visited | {result['goals_visited']:.1%} |",
        f"| farthest point from the start, median over episodes | {np.median(reach):.2f} m |",
        f"| the same, episodes a collision ended ({int(crashed.sum())}) | "
        + (f"{np.median(reach[crashed]):.2f} m |" if crashed.any() else "n/a |"),
    ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = cli.analysis_parser(__doc__, 100)
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    loaded = cli.analysis_agent(args)
    if loaded is None:
        return 2
    exp, agent, model, _ = loaded
    if "desired_goal" not in getattr(envs.make(exp.env_id).observation_space, "spaces", {}):
        print(f"error: {exp.env_id} is not a goal env (no desired_goal)", file=sys.stderr)
        return 2
    result = measure(model, exp.env_id, exp.env_kwargs, args.n_episodes, args.seed)
    text = report(result, exp.name, agent, args.n_episodes, args.seed)
    write_text_atomic(
        Path(args.out) / "tables" / f"her_goals_{cli.output_name(args, exp)}.md", text
    )
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
