"""The README's results and speed sections, written from ``results/`` (never by hand).

    python -m experiments.summary          # after make reproduce-table, reproduce-beyond or bench

Each table spec gives one README table: per row its headline metrics (the spec's
``headline``, else its first metric), ours with the 95% interval beside the paper's,
and the agent's training (agent-steps, wall time summed over resumed runs). The speed
section reads ``results/bench.json``. The text goes between the README's
``<!-- results:begin -->`` / ``<!-- results:end -->`` and ``<!-- bench:begin -->`` /
``<!-- bench:end -->`` markers, through a temporary file and a rename.
"""

import argparse
import csv
import json
import sys
from pathlib import Path

from envs.core.metrics import Metric
from experiments.agents import write_text_atomic
from experiments.metrics import lookup
from experiments.paths import ROOT
from experiments.table_spec import BOUND, TableSpec, load_specs
from experiments.table_writers import COMMANDS
from experiments.train_records import train_chain

PART_HEADINGS = {
    "paper": f"**The published tables** (`{COMMANDS['paper']}`)",
    "beyond": f"**Beyond the papers** (`{COMMANDS['beyond']}`): other learners, tries, checks",
}
MARKERS = {"results": ("<!-- results:begin -->", "<!-- results:end -->"),
           "bench": ("<!-- bench:begin -->", "<!-- bench:end -->")}  # fmt: skip


def _show(text: str, metric: Metric) -> str:
    if text == "":
        return "n/a"
    value = float(text)
    return f"{value:.1%}" if metric.shown_as_percent else f"{value:.3g}"


def _paper(text: str, metric: Metric) -> str:
    if text == "":
        return ""
    match = BOUND.match(text)
    if match:
        return f"{match.group(1)} {_show(match.group(2), metric)}"
    return _show(text, metric)


def _training(agent: Path) -> str:
    info = train_chain(agent)
    if not info or info.get("n_timesteps", 0) <= 1:
        return "scripted" if info else ""
    steps = info["n_timesteps"]
    steps_text = f"{steps / 1e6:.1f}M" if steps >= 1e6 else f"{steps / 1e3:.0f}k"
    more = " + unrecorded" if info.get("unrecorded_parent") else ""
    return f"{steps_text}, {info['total_wall_time_s'] / 60:.0f} min{more}"


def table_section(spec: TableSpec, folder: Path) -> list[str]:
    """One spec's rows: headline metrics, ours [interval] (paper), training."""
    path = folder / spec.folder / f"{spec.table}.csv"
    if not path.is_file():
        return [f"### {spec.title}", "", f"(not yet reproduced: `{path.name}` is missing)", ""]
    values = {(r["row"], r["metric"]): r for r in csv.DictReader(path.open())}
    headline = spec.headline or spec.metrics[:1]
    env_id = spec.rows[0].experiment_config().env_id
    metrics = [lookup(env_id, name) for name in headline]
    lines = [
        f"### {spec.title}",
        "",
        f"[full table](results/{spec.folder}/{spec.table}.md)",
        "",
        "| row | " + " | ".join(f"{name} (paper)" for name in headline) + " | training |",
        "|---|" + "---|" * len(headline) + "---|",
    ]
    for row in spec.rows:
        cells = []
        for name, metric in zip(headline, metrics, strict=True):
            r = values.get((row.row, name))
            if r is None:
                cells.append("")
                continue
            ours = _show(r["ours"], metric)
            if r["ci_low"] != "" and r["ours"] != "":
                ours += f" [{_show(r['ci_low'], metric)}, {_show(r['ci_high'], metric)}]"
            paper = _paper(r["paper"], metric)
            cells.append(ours + (f" ({paper})" if paper else ""))
        n = next((r["n_episodes"] for (rn, _), r in values.items() if rn == row.row), "")
        label = f"{row.row} ({n} episodes)" if n else row.row
        cells.append(_training(ROOT / row.agent))
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines + [""]


def results_section(folder: Path) -> str:
    lines = [
        "Written by `make reproduce-table` and `make reproduce-beyond` (`python -m "
        "experiments.summary`) from `results/tables/`. Ours with its 95% interval, the "
        "paper's value in brackets; training is agent-steps and wall time on this 2-core "
        "machine.",
        "",
    ]
    for part, heading in PART_HEADINGS.items():
        lines += [heading, ""]
        for spec in load_specs(part=part):
            lines += table_section(spec, folder)
    return "\n".join(lines).rstrip() + "\n"


def bench_section(bench_file: Path) -> str:
    if not bench_file.is_file():
        return "(`make bench` has not been run: `results/bench.json` is missing)\n"
    rows = json.loads(bench_file.read_text())
    lines = [
        "Written by `make bench` (`python -m experiments.bench`, then "
        "`python -m experiments.summary`) from `results/bench.json`: agent-steps/s on one "
        "core with random actions, medians of interleaved rounds, the peer measured in the "
        "same run.",
        "",
        "| env | agent-steps/s | raw scene | peer | ratio to peer (range) | training "
        "agent-steps/s | largest parts of `step` |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        train = ", ".join(f"{k} {v:,}" for k, v in r.get("train", {}).items())
        if "train_share_of_ceiling" in r:
            low, high = r["train_share_of_ceiling_range"]
            train += f" ({r['train_share_of_ceiling']} x the ceiling, rounds {low}-{high})"
        for pair, ratio in r.get("train_ratio", {}).items():
            train += f"; {pair}: {ratio}x"
        if "sampling_env_steps_per_s" in r:
            sampling = ", ".join(f"{k} {v:,}" for k, v in r["sampling_env_steps_per_s"].items())
            train += f"; sampling env-steps/s: {sampling}"
        split = r.get("step_split", {})
        parts = ", ".join(f"{k} {v:.0%}" for k, v in list(split.items())[:3])
        low, high = r.get("ratio_to_peer_range", ["", ""])
        lines.append(
            f"| `{r['env']}` | {r['agent_steps_per_s']:,} | {r['raw_agent_steps_per_s']:,} | "
            f"{r['peer']}: {r['peer_agent_steps_per_s']:,} | {r.get('ratio_to_peer', '')} "
            f"({low}-{high}) | {train} | {parts} |"
        )
    rllib = [r["rllib"] for r in rows if "rllib" in r]
    if rllib:
        lines += [
            "",
            "RLlib beside SB3 in one process (`python -m experiments.bench --rllib`, "
            "`experiments/bench_rllib.py`), env-steps/s (one step of one env copy, all its "
            "robots); sampling in interleaved rounds, the median and the range of the ratio:",
            "",
            "| experiment | env copies a runner | sampling SB3 | sampling RLlib | RLlib / SB3 "
            "(range) | training SB3 | training RLlib | RLlib / SB3 | RLlib sampling, 1 and 2 "
            "env runners | 2 / 1 |",
            "|---|---|---|---|---|---|---|---|---|---|",
        ]
        for b in rllib:
            low, high = b["sampling_rllib_over_sb3_range"]
            by_runners = b["rllib_sampling_by_env_runners"]
            lines.append(
                f"| {b['experiment']} | {b['envs_per_runner']} | {b['sampling']['sb3']:,} | "
                f"{b['sampling']['rllib']:,} | {b['sampling_rllib_over_sb3']} ({low}-{high}) | "
                f"{b['training']['sb3']:,} | {b['training']['rllib']:,} | "
                f"{b['training_rllib_over_sb3']} | "
                + ", ".join(f"{v:,}" for v in by_runners.values())
                + f" | {b['rllib_two_runners_over_one']} |"
            )
    return "\n".join(lines) + "\n"


def splice(text: str, section: str, body: str) -> str:
    """``text`` with the body between ``section``'s markers replaced; ValueError if absent."""
    begin, end = MARKERS[section]
    if begin not in text or end not in text:
        raise ValueError(f"the README has no {begin} ... {end} markers")
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    return f"{head}{begin}\n{body}{end}{tail}"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--results", default=str(ROOT / "results"), help="the results folder")
    p.add_argument("--readme", default=str(ROOT / "README.md"), help="the README to update")
    args = p.parse_args(argv)
    readme, results = Path(args.readme), Path(args.results)
    try:
        text = readme.read_text()
        text = splice(text, "results", results_section(results))
        text = splice(text, "bench", bench_section(results / "bench.json"))
    except (OSError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    write_text_atomic(readme, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
