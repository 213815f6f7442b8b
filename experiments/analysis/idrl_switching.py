"""IDRL and DDPG on the same seeded episode: IDRL's robots switching targets (seed 000).

    python -m experiments.analysis.idrl_switching
    # results/figures/seed000_idrl_switching.png, results/tables/seed000_idrl_switching.md

The shipped IDRL agent plays the first test episode (seeds from ``TEST_SEED`` on) in which
one of its robots changes its chosen target and keeps the new one for 10 steps or more;
the target-selection network's choice is read at every step (``IDRLPolicy.act``), each
robot's path is drawn in the colour of the target it was heading for, a ring where a
held switch happened (the choice also flickers between near-equal targets; the title
counts every change). IDRL trained with a cost for changing its announced target
(``idrl_small_switch``, issue 16) and the DDPG agent, whose targets are assigned at random
in advance, play the same seed beside it. The table counts the IDRL agents' changes of
target over the first ``--count`` test episodes: before and after the switch cost, and
with Q_ts given each target's distances (``idrl_small_switch_dist``); and how often two
robots head for the same target, against how often they would had each taken its
nearest unreached target on the same steps (issue 16: whether Q_ts splits the targets).
"""

import argparse
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import torch as th

import envs
from experiments.agents import load_agent, write_text_atomic
from experiments.config import get_experiment
from experiments.evaluate import TEST_SEED, torch_threads
from experiments.figures import _draw_scene, save_figure_atomic
from experiments.paths import ROOT

IDRL_AGENT = "results/trained_agents/idrl/idrl_small_1/idrl_small.zip"
DDPG_AGENT = "results/trained_agents/ddpg/idrl_ddpg_small_1/idrl_ddpg_small.zip"
SWITCH_AGENT = "results/trained_agents/idrl/idrl_small_switch_1/idrl_small_switch.zip"
DIST_AGENT = "results/trained_agents/idrl/idrl_small_switch_dist_1/idrl_small_switch_dist.zip"
TARGET_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple"]


def play(
    model, env_kwargs: dict, seed: int, choices: bool, duplicates: list | None = None
) -> tuple[dict, dict, dict]:
    """One episode: each robot's path, its chosen target per step (IDRL) and the scene.

    :param duplicates: if given, gets per step with two or more robots driving and two or
        more targets unreached a pair (two robots chose one target, two robots' nearest
        unreached target is one).
    """
    env = envs.make("idrl_navigation_v0", **env_kwargs, record_trajectories=True)
    obs, _ = env.reset(seed=seed)
    chosen: dict[str, list[int]] = {a: [] for a in env.possible_agents}
    finals: dict[str, dict] = {}
    with torch_threads(1):
        while env.agents:
            agents = list(env.agents)
            batch = np.stack([obs[a] for a in agents])
            if choices:
                target, _, _ = model.policy.act(th.as_tensor(batch, dtype=th.float32))
                for a, t in zip(agents, target.tolist(), strict=True):
                    chosen[a].append(int(t))
                free = np.flatnonzero(~env.reached)
                if duplicates is not None and len(agents) > 1 and free.size > 1:
                    duplicates.append((_shared(target.tolist()), _shared(nearest(env, agents))))
            actions, _ = model.predict(batch, deterministic=True)
            obs, _, terms, truncs, infos = env.step(dict(zip(agents, actions, strict=True)))
            finals.update({a: infos[a] for a in agents if terms[a] or truncs[a]})
    scene = next(iter(finals.values()))["scene"]
    return finals, chosen, scene


def nearest(env, agents: list[str]) -> list[int]:
    """Each of ``agents``' nearest unreached target, from the env's state."""
    rows = [env.possible_agents.index(a) for a in agents]
    d = np.hypot(*(env.pose[rows, None, :2] - env.targets[None]).transpose(2, 0, 1))
    d[:, env.reached] = np.inf
    return d.argmin(axis=1).tolist()


def _shared(targets: list[int]) -> bool:
    return len(set(targets)) < len(targets)


HELD = 10
"""A switch is *held* when the new choice lasts at least this many steps."""


def switch_steps(pick: np.ndarray, held: int = 1) -> np.ndarray:
    """Steps where the choice changes and then stays for ``held`` steps or more."""
    steps = np.flatnonzero(np.diff(pick)) + 1
    ends = np.append(steps[1:], len(pick))
    return steps[ends - steps >= held]


def switches(chosen: dict[str, list[int]], held: int = 1) -> int:
    return sum(len(switch_steps(np.asarray(c), held)) for c in chosen.values())


def reversals(chosen: dict[str, list[int]]) -> int:
    """Changes of target straight back to the one before (A-B-A), summed over the robots."""
    total = 0
    for c in chosen.values():
        runs = np.asarray(c)[np.flatnonzero(np.diff(c, prepend=-1))]  # one entry a run
        total += int(np.sum(runs[2:] == runs[:-2]))
    return total


def choice_counts(model, env_kwargs: dict, seeds: range) -> dict[str, float]:
    """Per test episode, means over ``seeds``: changes of target (all robots), A-B-A
    reversals among them, switches held 10+ steps, and the arrival rate; over the steps
    of all of them with a choice to share (:func:`play`), the share on which two robots
    chose one target, and on which two robots' nearest unreached target is one."""
    rows, duplicates = [], []
    for seed in seeds:
        finals, chosen, _ = play(model, env_kwargs, seed, True, duplicates)
        info = next(iter(finals.values()))
        rows.append((switches(chosen), reversals(chosen), switches(chosen, HELD),
                     info["arrival_rate"], info["steps"]))  # fmt: skip
    mean = np.mean(rows, axis=0)
    counts = dict(zip(["changes", "reversals", "held", "arrival", "steps"], mean, strict=True))
    shared = np.mean(duplicates, axis=0) if duplicates else (np.nan, np.nan)
    return counts | {"shared": shared[0], "shared_nearest": shared[1]}


def counts_table(counts: dict[str, dict[str, float]], seeds: range) -> str:
    lines = [
        "# Seed 000: how often IDRL changes its chosen target, before and after a switch cost",
        "",
        "Written by `make reproduce-beyond` (`python -m experiments.analysis.idrl_switching`): "
        f"means over the {len(seeds)} test episodes {seeds.start}...{seeds.stop - 1} (U(1, 2) m"
        ", 3 robots), the target-selection network's greedy choice read at every step; a "
        f"change counts each robot's every change, a reversal one straight back to the target "
        f"before (A-B-A), a held switch one kept {HELD}+ steps. Same target: the share of "
        "the steps with two or more robots driving and two or more targets unreached on "
        "which two robots chose one target; nearest rule: on the same steps, the share on "
        "which two robots' nearest unreached target is one (the scripted greedy's choice "
        "without its claims). A choice that splits the targets sits below the rule.",
        "",
        "| agent | changes of target | of them A-B-A | held switches | steps | arrival "
        "| same target | nearest rule, same steps |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for name, c in counts.items():
        lines.append(f"| {name} | {c['changes']:.1f} | {c['reversals']:.1f} | {c['held']:.2f} "
                     f"| {c['steps']:.0f} | {c['arrival']:.3f} | {c['shared']:.3f} "
                     f"| {c['shared_nearest']:.3f} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--search", type=int, default=50, help="test seeds searched for a switch")
    p.add_argument("--out", default=str(ROOT / "results"), help="results folder")
    p.add_argument("--ddpg", default=DDPG_AGENT, help="the DDPG agent beside IDRL")
    p.add_argument("--switch", default=SWITCH_AGENT, help="IDRL trained with a switch cost")
    p.add_argument("--dist", default=DIST_AGENT, help="the switch-cost IDRL, Q_ts given distances")
    p.add_argument("--count", type=int, default=50, help="test episodes the table counts over")
    args = p.parse_args(argv)
    exp = get_experiment("idrl", "idrl_small")
    switch_exp = get_experiment("idrl", "idrl_small_switch")
    ddpg_exp = get_experiment("ddpg", "idrl_ddpg_small")
    dist_exp = get_experiment("idrl", "idrl_small_switch_dist")
    try:
        idrl, _ = load_agent("idrl", ROOT / IDRL_AGENT, False, exp.env_id, exp.env_kwargs)
        costly, _ = load_agent("idrl", ROOT / args.switch, False, exp.env_id, switch_exp.env_kwargs)
        ddpg, _ = load_agent("ddpg", ROOT / args.ddpg, False, exp.env_id, ddpg_exp.env_kwargs)
        dist, _ = load_agent("idrl", ROOT / args.dist, False, exp.env_id, dist_exp.env_kwargs)
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    for seed in range(TEST_SEED, TEST_SEED + args.search):
        finals, chosen, scene = play(idrl, exp.env_kwargs, seed, True)
        if switches(chosen, HELD):
            break
    kept, kept_chosen, kept_scene = play(costly, switch_exp.env_kwargs, seed, True)
    other, _, other_scene = play(ddpg, ddpg_exp.env_kwargs, seed, False)
    fig, axes = plt.subplots(1, 3, figsize=(15, 5))
    panels = (
        (axes[0], f"IDRL ({switches(chosen)} changes)", finals, chosen, scene),
        (axes[1], f"IDRL, switch cost 1 ({switches(kept_chosen)} changes)", kept, kept_chosen,
         kept_scene),
        (axes[2], "DDPG", other, None, other_scene),
    )  # fmt: skip
    for ax, name, robots, picks, arena in panels:
        _draw_scene(ax, arena)
        for agent, info in sorted(robots.items()):
            xy = info["trajectory"]
            if picks is None:
                ax.plot(xy[:, 0], xy[:, 1], "-", color="0.4", lw=1.5)
            else:
                pick = np.asarray(picks[agent])
                for k in range(len(pick)):
                    colour = TARGET_COLOURS[pick[k] % len(TARGET_COLOURS)]
                    ax.plot(xy[k : k + 2, 0], xy[k : k + 2, 1], "-", color=colour, lw=1.8)
                for k in switch_steps(pick, HELD):
                    ax.plot(*xy[k], "o", mfc="none", mec="black", ms=8, mew=1.5)
            ax.plot(*xy[0], "s", color="black", ms=4)
        info = next(iter(robots.values()))
        ax.set_title(
            f"{name}: arrival {info['arrival_rate']:.2f}, "
            f"last target at {info['max_navigation_time']:.1f} s", fontsize=9,
        )  # fmt: skip
        ax.set_aspect("equal")
    fig.suptitle(
        f"Seed {seed}: IDRL's paths coloured by the target chosen at each step; rings: "
        f"switches held {HELD}+ steps ({switches(chosen, HELD)} without, "
        f"{switches(kept_chosen, HELD)} with the switch cost)\nDDPG (grey): targets assigned "
        "at random in advance",
        fontsize=9,
    )
    n_targets = len(scene["targets"])
    handles = [plt.Line2D([], [], color=TARGET_COLOURS[k], label=f"heading for T{k}")
               for k in range(n_targets)]  # fmt: skip
    fig.legend(handles=handles, loc="lower center", ncol=n_targets, fontsize=8)
    path = Path(args.out) / "figures" / "seed000_idrl_switching.png"
    save_figure_atomic(fig, path)
    print(
        f"wrote {path}: seed {seed}, {switches(chosen)} target switches, "
        f"{switches(chosen, HELD)} held {HELD}+ steps; with the switch cost "
        f"{switches(kept_chosen)}, {switches(kept_chosen, HELD)}"
    )
    seeds = range(TEST_SEED, TEST_SEED + args.count)
    counts = {
        "IDRL (idrl_small)": choice_counts(idrl, exp.env_kwargs, seeds),
        "IDRL, switch cost 1 (idrl_small_switch)": choice_counts(
            costly, switch_exp.env_kwargs, seeds
        ),
        "IDRL, switch cost 1, Q_ts given distances (idrl_small_switch_dist)": choice_counts(
            dist, dist_exp.env_kwargs, seeds
        ),
    }
    table = Path(args.out) / "tables" / "seed000_idrl_switching.md"
    write_text_atomic(table, counts_table(counts, seeds))
    print(f"wrote {table}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
