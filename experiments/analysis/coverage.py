"""Does a coverage agent cover, or has it memorised its map? Numbers for issue 17.

    python -m experiments.analysis.coverage --algo ppo --env cov_fig4 \\
        --model results/trained_agents/ppo/cov_fig4_1/cov_fig4.zip

Per map (the training map ``fig4`` and the nine test maps), over seeded test episodes
of the agent's policy, its actions sampled as the seed 003 table samples them (torch
seeded per episode; ``--deterministic`` for the greedy ones), written to
``results/tables/coverage_diagnosis_<exp>.md``:

- completion (share of free cells covered at the end) and the share of full coverage;
- refused moves: the share of robot-steps whose move the env refused (off the grid,
  into an obstacle or a robot), and how they repeat: the mean and longest run of one
  robot refusing the same move step after step (a refused move leaves the robot's view
  as it was, so a policy without memory repeats it: stuck);
- the same completion with refused moves masked at test time (the policy's distribution
  renormalised over the moves that stay on the grid and out of obstacles), which says
  how much of the gap the refusals explain;
- where an episode stalls: the steps after the team's last new cell, and over those
  steps the share of moves that undo the robot's previous move (pacing to and fro) and
  the median distance from a robot to the nearest uncovered free cell (Chebyshev, in
  cells: the egocentric window reaches ``view_size // 2``). An agent that never
  completes a map, with its missing cells in view, paces where it cannot see them.
"""

import sys
from pathlib import Path

import numpy as np
import torch as th

import envs
from envs.swarm_coverage import MOVES, TEST_MAPS
from experiments import cli
from experiments.agents import write_text_atomic

WAIT = 0
MAPS = ("fig4", *TEST_MAPS)
OPPOSITE = np.array([WAIT, 2, 1, 4, 3])
"""The action that undoes each action (wait undoes nothing)."""


def refused(env, actions: np.ndarray) -> np.ndarray:
    """Per robot, whether ``actions`` would leave the grid or enter an obstacle (the
    refusals a robot can see in its own view; moves into robots are left out)."""
    target = env.pos + MOVES[actions]
    rows, cols = env.obstacles.shape
    off = (target[:, 0] < 0) | (target[:, 0] >= rows) | (target[:, 1] < 0) | (target[:, 1] >= cols)
    inside = np.clip(target, 0, [rows - 1, cols - 1])
    return off | env.obstacles[inside[:, 0], inside[:, 1]]


def reversals(actions: np.ndarray, previous: np.ndarray, moved: np.ndarray) -> np.ndarray:
    """Per robot, whether it moved back where its previous move came from.

    :param actions: this step's actions (n,).
    :param previous: each robot's last action that moved it (-1 before its first move).
    :param moved: whether this step's action moved the robot (n,).
    """
    return moved & (actions != WAIT) & (OPPOSITE[actions] == previous)


def nearest_uncovered(env) -> np.ndarray:
    """Per robot, the Chebyshev distance [cells] to the nearest free cell no robot has
    covered yet (NaN when every cell is covered)."""
    cells = np.argwhere((env.owner == 0) & ~env.obstacles)
    if len(cells) == 0:
        return np.full(len(env.pos), np.nan)
    return np.abs(env.pos[:, None, :] - cells[None]).max(axis=2).min(axis=1).astype(float)


def legal_mask(env) -> np.ndarray:
    """(n, 5): which actions keep each robot on the grid and out of obstacles (the env's
    ``action_masks``, which MaskablePPO reads)."""
    return np.stack(list(env.action_masks().values()))


def choose(model, obs: np.ndarray, mask: np.ndarray | None, deterministic: bool) -> np.ndarray:
    """The policy's actions; with ``mask`` (n, 5) its distribution renormalised over the
    allowed actions (sb3-contrib's MaskablePPO does the same with the env's masks)."""
    if mask is None:
        return np.asarray(model.predict(obs, deterministic=deterministic)[0], dtype=np.int64)
    with th.no_grad():
        probs = model.policy.get_distribution(th.as_tensor(obs)).distribution.probs
    probs = probs * th.as_tensor(mask, dtype=probs.dtype)
    if deterministic:
        return probs.argmax(dim=1).numpy()
    return th.multinomial(probs / probs.sum(dim=1, keepdim=True), 1)[:, 0].numpy()


def play(model, env, seed: int, mask: bool, deterministic: bool) -> dict:
    """One episode; with ``mask`` the policy chooses among the moves that stay on the grid
    and out of obstacles."""
    obs, _ = env.reset(seed=seed)
    th.manual_seed(seed)
    names = list(env.possible_agents)
    n = len(names)
    steps = refusals = 0
    run, last, runs = np.zeros(n, dtype=int), np.full(n, -1), []
    previous = np.full(n, -1)
    covered, back, distance = [], [], []  # per step: team cells, reversals, distances
    info = {}
    while env.agents:
        batch = np.stack([obs[a] for a in names])
        actions = choose(model, batch, legal_mask(env) if mask else None, deterministic)
        before = env.pos.copy()
        obs, _, _, _, infos = env.step(dict(zip(names, actions.tolist(), strict=True)))
        moved = np.any(env.pos != before, axis=1)
        back.append(reversals(actions, previous, moved))
        previous = np.where(moved, actions, previous)
        covered.append(env.n_covered)
        distance.append(nearest_uncovered(env))
        stuck = (actions != WAIT) & ~moved  # walls and robots
        steps, refusals = steps + n, refusals + int(stuck.sum())
        repeat = stuck & (actions == last)
        for i in range(n):
            if repeat[i]:
                run[i] += 1
            else:
                if run[i] > 0:
                    runs.append(run[i] + 1)
                run[i] = 0
        last = np.where(stuck, actions, -1)
        info = infos[names[0]] or info
    runs += [r + 1 for r in run if r > 0]
    stall = int(np.flatnonzero(np.diff([0, *covered]) > 0)[-1]) + 1  # steps up to the last new cell
    return {"completion": info["completion"], "complete": info["outcome"] == "complete",
            "refused": refusals / steps, "runs": runs, "stalled_steps": len(covered) - stall,
            "stall_reversals": back[stall:], "stall_distances": distance[stall:]}  # fmt: skip


def map_rows(model, exp, n_episodes: int, seed: int, deterministic: bool) -> list[str]:
    lines = [
        "| map | completion | full coverage | refused moves (share of robot-steps) | "
        "repeated refusals: mean run, longest | completion, refused moves masked | "
        "steps after the last new cell | moves undoing the last, after it | "
        "distance to the nearest uncovered cell, after it (median, cells) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    totals = {"plain": [], "masked": []}
    for name in MAPS:
        env = envs.make(exp.env_id, **{**exp.env_kwargs, "map_name": name})
        plain = [play(model, env, seed + k, False, deterministic) for k in range(n_episodes)]
        masked = [play(model, env, seed + k, True, deterministic) for k in range(n_episodes)]
        runs = [r for e in plain for r in e["runs"]]
        completion = np.mean([e["completion"] for e in plain])
        masked_completion = np.mean([e["completion"] for e in masked])
        if name != "fig4":
            totals["plain"].append(completion)
            totals["masked"].append(masked_completion)
        back = [r for e in plain for r in e["stall_reversals"]]
        far = [d for e in plain for step in e["stall_distances"] for d in step if d == d]
        lines.append(
            f"| {name} | {completion:.1%} | {np.mean([e['complete'] for e in plain]):.0%} | "
            f"{np.mean([e['refused'] for e in plain]):.1%} | "
            + (f"{np.mean(runs):.1f}, {max(runs)}" if runs else "none")
            + f" | {masked_completion:.1%} | {np.mean([e['stalled_steps'] for e in plain]):.0f} | "
            + (f"{np.mean(back):.1%} | {np.median(far):.0f} |" if far else "n/a | n/a |")
        )
    lines.append(
        f"| the 9 test maps | {np.mean(totals['plain']):.1%} | | | | "
        f"{np.mean(totals['masked']):.1%} | | | |"
    )
    return lines


def main(argv: list[str] | None = None) -> int:
    p = cli.analysis_parser(__doc__, 5)
    p.add_argument("--deterministic", action="store_true", help="greedy actions, not sampled")
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    loaded = cli.analysis_agent(args, "swarm_coverage_v0")
    if loaded is None:
        return 2
    exp, agent, model, _ = loaded
    seed = args.seed
    text = "\n".join(
        [
            f"# Coverage diagnosis: {exp.name}",
            "",
            "Written by `python -m experiments.analysis.coverage "
            f"--algo {args.algo} --env {exp.name} --model {agent}` (make coverage-diagnosis); "
            f"{args.n_episodes} episodes a map from seed {seed}, actions "
            + ("greedy" if args.deterministic else "sampled")
            + "; the same seeds with and without masking.",
            "",
            *map_rows(model, exp, args.n_episodes, seed, args.deterministic),
            "",
        ]
    )
    write_text_atomic(
        Path(args.out) / "tables" / f"coverage_diagnosis_{cli.output_name(args, exp)}.md", text
    )
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
