"""Evaluate the shipped agents and print the published tables with our numbers beside them.

    python -m experiments.reproduce                 # every table, 1000 episodes a row
    python -m experiments.reproduce -n 20 --out /tmp/t --tables table_6_2

For each spec in ``experiments/tables/*.yaml`` it writes
``<out>/tables/<table>.md`` and ``<out>/tables/<table>.csv`` (columns
``table,row,metric,paper,ours,ci_low,ci_high,n_episodes``) and a trajectory
figure ``<out>/figures/<table>_trajectories.png``. Everything is seeded:
two runs write identical files.
"""

import argparse
import csv
import io
import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
import yaml
from stable_baselines3.common.base_class import BaseAlgorithm

from experiments.agents import load_model
from experiments.config import Experiment, get_experiment
from experiments.evaluate import TEST_SEED, run_episodes
from experiments.figures import plot_trajectories
from experiments.stats import clustered_rate

ROOT = Path(__file__).resolve().parent.parent
TABLE_DIR = Path(__file__).resolve().parent / "tables"
CSV_COLUMNS = ["table", "row", "metric", "paper", "ours", "ci_low", "ci_high", "n_episodes"]
COMMAND = "make reproduce-table"
FIGURE_EPISODES = 6


@dataclass
class RowResult:
    """One evaluated row: its spec and, per metric, the rate with its interval."""

    spec: dict
    rates: dict[str, dict]
    n_episodes: int
    train_info: dict


def load_specs(names: list[str] | None = None) -> list[dict]:
    """The table specs, all or those named; ``ValueError`` naming an unknown one."""
    paths = sorted(TABLE_DIR.glob("*.yaml"))
    known = {p.stem: p for p in paths}
    if names:
        unknown = sorted(set(names) - set(known))
        if unknown:
            raise ValueError(f"unknown table(s) {unknown}; known: {sorted(known)}")
        paths = [known[n] for n in names]
    return [yaml.safe_load(p.read_text()) for p in paths]


def evaluate_row(
    row: dict, metrics: list[str], n_episodes: int
) -> tuple[RowResult, Experiment, BaseAlgorithm]:
    """Evaluate one row's shipped agent on ``n_episodes`` test episodes."""
    exp = get_experiment(row["algo"], row["experiment"], _config_file(row))
    agent = ROOT / row["agent"]
    model = load_model(row["algo"], agent)
    episodes = run_episodes(model, exp.env_id, exp.env_kwargs, n_episodes, TEST_SEED)
    robots = np.array([len(ep["robots"]) for ep in episodes])
    rates = {}
    for metric in metrics:
        hits = np.array(
            [sum(i["outcome"] == metric for i in ep["robots"].values()) for ep in episodes]
        )
        rates[metric] = clustered_rate(hits, robots)
    info_path = agent.parent / "train_info.yml"
    train_info = yaml.safe_load(info_path.read_text()) if info_path.is_file() else {}
    return RowResult(row, rates, n_episodes, train_info), exp, model


def _config_file(row: dict) -> Path | None:
    """A row may name its own config file (e.g. a tuned config in results/optuna/)."""
    return ROOT / row["config"] if "config" in row else None


def write_atomic(path: Path, text: str) -> None:
    """Write text through a temporary file and a rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=path.parent, suffix=".tmp", delete=False) as f:
        f.write(text)
    os.chmod(f.name, 0o644)
    os.replace(f.name, path)


def _fmt(value: float | None) -> str:
    return "" if value is None else f"{value:.4f}"


def table_csv(spec: dict, results: list[RowResult]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for res in results:
        for metric in spec["metrics"]:
            r = res.rates[metric]
            paper = res.spec.get("paper", {}).get(metric)
            writer.writerow(
                [
                    spec["table"],
                    res.spec["row"],
                    metric,
                    _fmt(paper),
                    _fmt(r["rate"]),
                    _fmt(r["ci_low"]),
                    _fmt(r["ci_high"]),
                    res.n_episodes,
                ]
            )
    return buf.getvalue()


def table_markdown(spec: dict, results: list[RowResult]) -> str:
    lines = [f"# {spec['title']}", "", f"Paper: {spec['source']}.", ""]
    lines.append(
        f"Ours: written by `{COMMAND}` (`python -m experiments.reproduce`); rates per robot, "
        "95% Wilson intervals on the episode-clustered effective sample size."
    )
    for res in results:
        ti = res.train_info
        lines += [
            "",
            f"## {res.spec['row']}",
            "",
            f"Agent `{res.spec['agent']}` ({res.spec['algo']}, experiment "
            f"`{res.spec['experiment']}`), {res.n_episodes} test episodes "
            f"(seeds {TEST_SEED}...{TEST_SEED + res.n_episodes - 1}), "
            f"{next(iter(res.rates.values()))['n_robots']} robot-episodes.",
        ]
        if ti:
            minutes, parent = ti.get("wall_time_s", 0) / 60, ti.get("resumed_from")
            earlier = (ROOT / parent).parent / "train_info.yml" if parent else None
            if earlier is not None and earlier.is_file():
                minutes += yaml.safe_load(earlier.read_text()).get("wall_time_s", 0) / 60
            resumed = f", resumed from `{parent}`" if parent else ""
            lines.append(
                f"Trained {ti.get('n_timesteps')} agent-steps in {minutes:.1f} min in all "
                f"on this 2-core machine ({ti.get('torch_threads')} torch thread), "
                f"seed {ti.get('seed')}{resumed}."
            )
        lines += [
            "",
            "| metric | paper | ours | 95% interval | ours vs paper |",
            "|---|---|---|---|---|",
        ]
        for metric in spec["metrics"]:
            r = res.rates[metric]
            paper = res.spec.get("paper", {}).get(metric)
            verdict = ""
            if paper is not None:
                better = r["rate"] > paper if metric == "success" else r["rate"] < paper
                inside = r["ci_low"] <= paper <= r["ci_high"]
                verdict = "within interval" if inside else ("better" if better else "worse")
            lines.append(
                f"| {metric} | {'' if paper is None else f'{paper:.2%}'} | "
                f"{r['rate']:.2%} | [{r['ci_low']:.2%}, {r['ci_high']:.2%}] | {verdict} |"
            )
    if spec.get("notes"):
        lines += ["", "## Notes", "", spec["notes"].strip()]
    return "\n".join(lines) + "\n"


def reproduce(names: list[str] | None, n_episodes: int, out: Path) -> list[Path]:
    """Evaluate every row of the chosen tables; write Markdown, CSV and figures under ``out``."""
    written = []
    for spec in load_specs(names):
        results = []
        for row in spec["rows"]:
            res, exp, model = evaluate_row(row, spec["metrics"], n_episodes)
            results.append(res)
            shown = run_episodes(
                model,
                exp.env_id,
                exp.env_kwargs,
                FIGURE_EPISODES,
                TEST_SEED,
                record_trajectories=True,
            )
            figure = out / "figures" / f"{spec['table']}_{row['experiment']}_trajectories.png"
            plot_trajectories(
                exp.env_kwargs["map_name"], shown, f"{row['row']} (first test seeds)", figure
            )
            written.append(figure)
        folder = out / spec.get("folder", "tables")
        for path, text in (
            (folder / f"{spec['table']}.md", table_markdown(spec, results)),
            (folder / f"{spec['table']}.csv", table_csv(spec, results)),
        ):
            write_atomic(path, text)
            written.append(path)
        print(table_markdown(spec, results))
    return written


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("-n", "--n-episodes", type=int, default=1000, help="test episodes per row")
    p.add_argument("--tables", nargs="*", default=None, help="table names (default: all)")
    p.add_argument("--out", default=str(ROOT / "results"), help="results folder")
    args = p.parse_args(argv)
    torch.set_num_threads(1)  # batches are small: threads only contend
    if args.n_episodes < 1:
        p.error("--n-episodes must be at least 1")
    try:
        reproduce(args.tables, args.n_episodes, Path(args.out))
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
