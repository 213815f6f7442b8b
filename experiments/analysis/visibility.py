"""Can the robots of a navigation agent see each other? Beam hits on the other robots, measured.

    python -m experiments.analysis.visibility --env nav_car2_random \
        --model results/trained_agents/ppo/nav_car2_random_2/nav_car2_random.zip

Issue 11 asks it of the two cars of Table 6.4, most of whose failures are the cars
colliding. The shipped agent plays seeded test episodes (the table's seeds); at every
step, for every ordered pair of live robots, the other robot counts as *seen* when at
least one of the robot's beams ends on its outline (the nearest hit along that beam is
the other robot, walls in front of it hide it). A robot's own body never hides its
beams: the scan skips its owner's outline (``envs/core/sensors.py``). Written to
``results/tables/visibility_<experiment>.md``: the share of pair-steps seen by distance,
and for each robot-robot collision whether the other was seen in the 5 steps before.
"""

import sys
from pathlib import Path

import numpy as np

import envs
from experiments import cli
from experiments.agents import write_text_atomic
from experiments.evaluate import TEST_SEED, torch_threads
from experiments.paths import ROOT
from experiments.policy_memory import PolicyMemory

BINS = (0.0, 2.0, 4.0, 6.0, 10.0, np.inf)
LOOKBACK = 5


def seen_matrix(env) -> np.ndarray:
    """(n, n) booleans: robot i has a beam whose nearest hit is robot j's outline."""
    base = env.unwrapped
    segments, seg_owner, circles, circ_owner = base.world.sensing_scene(base.pose)
    n = len(base.possible_agents)
    everyone = np.arange(n)
    full = base.scanner.scan(base.pose, segments, seg_owner, circles, circ_owner, everyone)
    seen = np.zeros((n, n), dtype=bool)
    for j in range(n):
        only = seg_owner == j
        alone = base.scanner.scan(
            base.pose, segments[only], seg_owner[only], circles[circ_owner == j],
            circ_owner[circ_owner == j], everyone,
        )  # fmt: skip
        hit = (alone < base.scanner.max_range) & np.isclose(alone, full)
        seen[:, j] = hit.any(axis=1)
    np.fill_diagonal(seen, False)
    return seen


def measure(model, env_id: str, env_kwargs: dict, n_episodes: int, seed: int = TEST_SEED) -> dict:
    """Seen pair-steps by distance bin and the collisions' look-back, over seeded episodes."""
    env = envs.make(env_id, **env_kwargs)
    counts = np.zeros((len(BINS) - 1, 2), dtype=int)  # per bin: pair-steps, seen
    collisions = seen_before = 0
    with torch_threads(1):
        for k in range(n_episodes):
            obs, _ = env.reset(seed=seed + k)
            names = list(env.possible_agents)
            history: list[np.ndarray] = []
            memory = PolicyMemory()  # a recurrent policy's state per robot, this episode
            while env.agents:
                live = [names.index(a) for a in env.agents]
                batch = np.stack([obs[a] for a in env.agents])
                actions = memory.predict(model, batch, list(env.agents), True)
                obs, _, _, _, infos = env.step(dict(zip(env.agents, actions, strict=True)))
                seen = seen_matrix(env)
                history = (history + [seen])[-LOOKBACK:]
                pose = env.unwrapped.pose
                for i in live:
                    for j in live:
                        if i != j:
                            d = float(np.hypot(*(pose[i, :2] - pose[j, :2])))
                            b = np.searchsorted(BINS, d, side="right") - 1
                            counts[b] += (1, int(seen[i, j]))
                for agent, info in infos.items():
                    if info.get("outcome") == "collision_agent":
                        i = names.index(agent)
                        collisions += 1
                        seen_before += int(
                            any(h[i, [j for j in live if j != i]].any() for h in history)
                        )
    return {"bins": counts, "collisions": collisions, "seen_before": seen_before}


def report(result: dict, exp_name: str, agent: Path, n_episodes: int, seed: int = TEST_SEED) -> str:
    lines = [
        f"# Do the robots see each other? `{exp_name}`",
        "",
        f"Written by `make visibility` (`python -m experiments.analysis.visibility`): agent "
        f"`{agent.relative_to(ROOT) if agent.is_relative_to(ROOT) else agent}`, "
        f"{n_episodes} test episodes (seeds {seed}...). A robot sees another when one "
        "of its beams ends on the other's outline; its own body never hides a beam.",
        "",
        "| distance between the robots | pair-steps | other robot seen by >= 1 beam |",
        "|---|---|---|",
    ]
    for k, (total, seen) in enumerate(result["bins"]):
        lo, hi = BINS[k], BINS[k + 1]
        share = f"{seen / total:.1%}" if total else "n/a"
        lines.append(f"| {lo:g}-{hi:g} m | {total} | {share} |")
    c, s = result["collisions"], result["seen_before"]
    lines += [
        "",
        f"Robot-robot collisions: {c}; the other robot was seen in the {LOOKBACK} steps "
        f"before {s} of them" + (f" ({s / c:.0%})." if c else "."),
    ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = cli.analysis_parser(__doc__, 200)
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    loaded = cli.analysis_agent(args)
    if loaded is None:
        return 2
    exp, agent, model, _ = loaded
    result = measure(model, exp.env_id, exp.env_kwargs, args.n_episodes, args.seed)
    text = report(result, exp.name, agent, args.n_episodes, args.seed)
    write_text_atomic(Path(args.out) / "tables" / f"visibility_{exp.name}.md", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
