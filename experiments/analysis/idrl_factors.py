"""Where IDRL loses time to the scripted greedy: its target choice or its steering (seed 000).

    python -m experiments.analysis.idrl_factors
    # results/tables/seed000_idrl_factors.md

IDRL acts in two halves (``IDRLPolicy.act``): ``Q_ts`` chooses a target, then the robot
heads straight for it, or lets the avoidance actor ``mu`` steer when an obstacle is
within ``d_e`` in its direction. The scripted greedy (``GreedyTargets``) takes the
nearest unreached target and always heads straight for it. Crossing the two halves
gives four agents on the same test episodes:

- choice ``learned`` (argmax of ``Q_ts``) or ``nearest`` (the greedy's);
- steering ``idrl`` (phi, or mu near an obstacle) or ``straight`` (the greedy's phi).

``learned`` x ``idrl`` is the shipped IDRL agent, ``nearest`` x ``straight`` the greedy,
action for action (tests/test_idrl_factors.py checks both). The rows between say which
half costs the time.
"""

import argparse
import sys
from pathlib import Path

import numpy as np
import torch as th

from experiments.agents import load_agent, write_text_atomic
from experiments.config import get_experiment
from experiments.evaluate import TEST_SEED, run_episodes
from experiments.metrics import summarize
from experiments.paths import ROOT
from experiments.policies.idrl_policy import IDRLPolicy, phi

CHOICES = ("learned", "nearest")
STEERINGS = ("idrl", "straight")
METRICS = ("arrival", "max_time", "max_time_complete", "complete", "collision")
AGENTS = {  # experiment: shipped agent
    "idrl_small_switch": "results/trained_agents/idrl/idrl_small_switch_1/idrl_small_switch.zip",
    "idrl_large_switch": "results/trained_agents/idrl/idrl_large_switch_1/idrl_large_switch.zip",
    "idrl_small_switch_dist": (
        "results/trained_agents/idrl/idrl_small_switch_dist_1/idrl_small_switch_dist.zip"
    ),
    "idrl_large_switch_dist": (
        "results/trained_agents/idrl/idrl_large_switch_dist_1/idrl_large_switch_dist.zip"
    ),
}


class CrossedAgent:
    """IDRL's target choice or the greedy's, with IDRL's steering or the greedy's.

    :param policy: the trained IDRL policy whose halves are used.
    :param choice: ``"learned"`` (argmax of ``Q_ts`` over unreached targets) or
        ``"nearest"`` (the nearest unreached target, as ``GreedyTargets``).
    :param steering: ``"idrl"`` (straight, or ``mu`` when an obstacle is within ``d_e``
        towards the target) or ``"straight"`` (always straight, as ``GreedyTargets``).
    """

    def __init__(self, policy: IDRLPolicy, choice: str, steering: str) -> None:
        if choice not in CHOICES:
            raise ValueError(f"choice must be one of {CHOICES}, got {choice!r}")
        if steering not in STEERINGS:
            raise ValueError(f"steering must be one of {STEERINGS}, got {steering!r}")
        self.policy, self.choice, self.steering = policy, choice, steering
        self.ranks = np.zeros(policy.n_targets, dtype=int)
        """How often the chosen target was the nearest free one, the second, ..., counted
        over the robots that had two free targets or more."""

    def targets(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Each row's chosen target, and its (x, y) in the robot frame."""
        b, m = self.policy.n_beams, self.policy.n_targets
        rel = obs[:, b : b + 3 * m].reshape(len(obs), m, 3)
        distance = np.where(rel[:, :, 2] > 0.5, np.inf, np.hypot(rel[:, :, 0], rel[:, :, 1]))
        if self.choice == "learned":
            with th.no_grad():
                q = self.policy.target_q(th.as_tensor(obs, dtype=th.float32))
            target = q.argmax(dim=1).numpy()
        else:
            target = distance.argmin(1)
        several = np.isfinite(distance).sum(1) >= 2
        rank = (distance < distance[np.arange(len(obs)), target][:, None]).sum(1)
        np.add.at(self.ranks, rank[several], 1)
        return target, rel[np.arange(len(obs)), target, :2]

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation, dtype=float)
        target, rel = self.targets(obs)
        if self.steering == "straight":
            steering = th.as_tensor(phi(np.arctan2(rel[:, 1], rel[:, 0])), dtype=th.float32)
        else:
            with th.no_grad():
                ca, straight, free = self.policy.view(
                    th.as_tensor(obs, dtype=th.float32), th.as_tensor(target)
                )
                steering = th.where(free, straight, self.policy.actor(ca).squeeze(1))
        return self.policy.env_action(th.as_tensor(target), steering).numpy(), state


def crossed_rows(model, env_id: str, env_kwargs: dict, n_episodes: int) -> dict[tuple, dict]:
    """Each (choice, steering)'s metrics over the test episodes ``TEST_SEED`` on."""
    rows = {}
    for choice in CHOICES:
        for steering in STEERINGS:
            agent = CrossedAgent(model.policy, choice, steering)
            episodes = run_episodes(agent, env_id, env_kwargs, n_episodes, TEST_SEED)
            rows[choice, steering] = {m: summarize(env_id, m, episodes) for m in METRICS}
            rows[choice, steering]["ranks"] = agent.ranks / max(agent.ranks.sum(), 1)
    return rows


def cell(s: dict, metric: str) -> str:
    if metric in ("complete", "collision"):
        return f"{100 * s['value']:.1f}%"
    if metric.startswith("max_time"):
        return f"{s['value']:.1f} s [{s['ci_low']:.1f}, {s['ci_high']:.1f}]"
    return f"{s['value']:.3f} [{s['ci_low']:.3f}, {s['ci_high']:.3f}]"


def factors_table(results: dict[str, dict], n_episodes: int) -> str:
    lines = [
        "# Seed 000: IDRL's target choice and steering crossed with the scripted greedy's",
        "",
        "Written by `make reproduce-beyond` (`python -m experiments.analysis.idrl_factors`): "
        f"the {n_episodes} test episodes {TEST_SEED}...{TEST_SEED + n_episodes - 1} of each "
        "trained agent, its target-selection network (choice `learned`) or the nearest "
        "unreached target (`nearest`), its steering (straight, or its avoidance actor mu "
        "when an obstacle is within d_e towards the target: `idrl`) or always straight "
        "(`straight`). learned x idrl is the agent itself, nearest x straight the scripted "
        "greedy. Means with 95% intervals (the seed 000 table's metrics).",
        "",
        "| agent | choice | steering | " + " | ".join(METRICS) + " | chose the nearest free |",
        "|" + "---|" * (4 + len(METRICS)),
    ]
    for name, rows in results.items():
        for (choice, steering), stats in rows.items():
            cells = " | ".join(cell(stats[m], m) for m in METRICS)
            ranks = ", ".join(f"{100 * r:.0f}%" for r in stats["ranks"])
            lines.append(f"| {name} | {choice} | {steering} | {cells} | {ranks} |")
    lines += [
        "",
        "chose the nearest free: of the robot-steps with two free targets or more, the share "
        "in which the chosen target was the nearest free one, the second nearest, the third.",
    ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--n-episodes", type=int, default=100, help="test episodes per agent")
    p.add_argument("--out", default=str(ROOT / "results"), help="results folder")
    args = p.parse_args(argv)
    if args.n_episodes < 1:
        p.error("--n-episodes must be positive")
    results = {}
    for name, path in AGENTS.items():
        if not (ROOT / path).exists():
            print(f"skipped {name}: {path} is not shipped", file=sys.stderr)
            continue
        exp = get_experiment("idrl", name)
        try:
            model, _ = load_agent("idrl", ROOT / path, False, exp.env_id, exp.env_kwargs)
        except (ValueError, FileNotFoundError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        results[name] = crossed_rows(model, exp.env_id, exp.env_kwargs, args.n_episodes)
    table = Path(args.out) / "tables" / "seed000_idrl_factors.md"
    write_text_atomic(table, factors_table(results, args.n_episodes))
    print(f"wrote {table}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
