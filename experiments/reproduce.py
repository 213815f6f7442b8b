"""Evaluate the shipped agents and print the published tables with our numbers beside them.

    python -m experiments.reproduce                          # every table, 1000 episodes a row
    python -m experiments.reproduce --n-episodes 20 --out /tmp/t --tables table_6_2 -j 1

For each spec in ``experiments/tables/*.yaml`` it writes ``<out>/<folder>/<table>.md``
and ``.csv`` (columns :data:`CSV_COLUMNS`), a trajectory figure per row
``<out>/figures/<table>_<experiment>_trajectories.png`` and the spec's training
curves. A spec lists any metrics its envs declare (``name`` or ``name@N``, the
first N episodes); a row names its experiment, algorithm, shipped agent and the
paper's values (a number, or a bound such as ``"> 0.5"``; ``paper_std`` for the spread
a paper reports). A row may set its own ``n_episodes``, ``trajectories`` and ``env_kwargs``
(e.g. a test map; shown in the table), or ``pool``: the names of earlier rows whose
test episodes it summarizes together, evaluating nothing again (with each pooled
row's value, their mean and range: the spread over training seeds when the rows are
seeds); a spec its ``n_episodes`` cap (long episodes), ``n_parallel`` (env copies
stepped together: speed; the policy sees larger batches) and ``curves``, training
curves from the rows' monitor files.
Everything is seeded: two runs write identical files.
"""

import argparse
import csv
import io
import math
import os
import re
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from contextlib import nullcontext
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import yaml

import envs
from experiments import cli
from experiments.agents import load_agent
from experiments.claims import check_claim, evaluate_claim
from experiments.config import ConfigError, Experiment, get_experiment
from experiments.evaluate import TEST_SEED, run_episodes
from experiments.figures import plot_training_curves, plot_trajectories, training_spread
from experiments.metrics import lookup, summarize
from experiments.paths import ROOT, TABLE_DIR

CSV_COLUMNS = [
    "table", "row", "metric", "paper", "ours", "ci_low", "ci_high", "std", "paper_std", "n",
    "n_episodes",
]  # fmt: skip
COMMAND = "make reproduce-table"
FIGURE_EPISODES = 6
N_PARALLEL = 32
"""Env copies a row's evaluation steps together unless its spec sets ``n_parallel``."""
BOUND = re.compile(r"^\s*(>=|<=|>|<)\s*([-+0-9.eE]+)\s*$")


@dataclass
class RowResult:
    """One evaluated row: its spec, experiment and, per metric, the summary."""

    spec: dict
    exp: Experiment
    summaries: dict[str, dict]
    n_episodes: int
    train_info: dict
    episodes: list
    parts: list["RowResult"] | None = None
    """A ``pool`` row's rows (e.g. one per training seed)."""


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


def config_file(row: dict) -> Path | None:
    """A row may name its own config file (e.g. a tuned config in results/optuna/)."""
    return ROOT / row["config"] if "config" in row else None


def row_experiment(row: dict) -> Experiment:
    """The row's experiment; a row's own ``env_kwargs`` (e.g. a test map) override its config's."""
    exp = get_experiment(row["algo"], row["experiment"], config_file(row))
    if row.get("env_kwargs"):
        exp.env_kwargs = {**exp.env_kwargs, **row["env_kwargs"]}
        envs.make(exp.env_id, **exp.env_kwargs).close()  # a bad override fails here, by name
    return exp


def check_spec(spec: dict) -> None:
    """Every row's experiment parses and every metric is declared by its env."""
    parallel = spec.get("n_parallel", N_PARALLEL)
    if not isinstance(parallel, int) or parallel < 1:
        raise ValueError(f"{spec['table']}: n_parallel={parallel!r} must be a whole number >= 1")
    for row in spec["rows"]:
        exp = row_experiment(row)
        for name in spec["metrics"]:
            lookup(exp.env_id, name)
        unknown = set(row.get("paper", {})) - set(spec["metrics"])
        if unknown:
            raise ValueError(f"{spec['table']}: row {row['row']!r} has paper values for {unknown}")
    names = [row["row"] for row in spec["rows"]]
    for claim in spec.get("claims", []):
        check_claim(claim, names)
        if claim.get("metric") not in spec["metrics"]:
            raise ValueError(
                f"claim {claim.get('claim')!r}: metric {claim.get('metric')!r} is not in the table"
            )
    for k, row in enumerate(spec["rows"]):
        missing = [n for n in row.get("pool", []) if n not in names[:k]]
        if missing:
            raise ValueError(f"{spec['table']}: row {row['row']!r} pools unknown rows {missing}")


def train_chain(agent: Path) -> dict:
    """The agent's ``train_info.yml``, its wall time summed over every run it resumed from."""
    info_path = agent.parent / "train_info.yml"
    if not info_path.is_file():
        return {}
    info = yaml.safe_load(info_path.read_text())
    total, seen, parent = info.get("wall_time_s", 0.0), {info_path}, info.get("resumed_from")
    while parent:
        earlier = (ROOT / parent).parent / "train_info.yml"
        if earlier in seen:
            break
        if not earlier.is_file():  # e.g. a run killed before it wrote its record
            return {**info, "total_wall_time_s": total, "unrecorded_parent": parent}
        seen.add(earlier)
        step = yaml.safe_load(earlier.read_text())
        total += step.get("wall_time_s", 0.0)
        parent = step.get("resumed_from")
    return {**info, "total_wall_time_s": total}


def evaluate_row(
    row: dict, metrics: list[str], n_episodes: int, n_parallel: int = N_PARALLEL
) -> tuple[RowResult, object, object]:
    """Evaluate one row's shipped agent on its test episodes (``n_parallel`` env copies
    stepped together: a spec of long episodes sets more, so that the policy sees fewer,
    larger batches)."""
    exp = row_experiment(row)
    agent = ROOT / row["agent"]
    model, normalizer = load_agent(
        row["algo"], agent, exp.normalize is not None, exp.env_id, exp.env_kwargs
    )
    n = min(int(row.get("n_episodes", n_episodes)), n_episodes)  # --n-episodes caps every row
    episodes = run_episodes(
        model, exp.env_id, exp.env_kwargs, n, TEST_SEED, n_parallel, normalizer=normalizer,
        deterministic=row.get("deterministic", True),
    )  # fmt: skip
    summaries = {name: summarize(exp.env_id, name, episodes) for name in metrics}
    return RowResult(row, exp, summaries, n, train_chain(agent), episodes), model, normalizer


def pooled_row(row: dict, parts: list[RowResult], metrics: list[str]) -> RowResult:
    """A ``pool`` row: the episodes of earlier rows summarized together."""
    exp = row_experiment(row)
    episodes = [e for part in parts for e in part.episodes]
    summaries = {name: summarize(exp.env_id, name, episodes) for name in metrics}
    return RowResult(row, exp, summaries, len(episodes), parts[0].train_info, episodes, parts)


def spread_over_parts(res: RowResult, metric: str) -> dict:
    """A pool row's metric per pooled row (e.g. per training seed): their values, the
    mean of those values and their range."""
    values = [part.summaries[metric]["value"] for part in res.parts or []]
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return {"values": [], "mean": math.nan, "low": math.nan, "high": math.nan}
    return {"values": values, "mean": sum(values) / len(values), "low": min(values),
            "high": max(values)}  # fmt: skip


def write_atomic(path: Path, text: str) -> None:
    """Write text through a temporary file and a rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=path.parent, suffix=".tmp", delete=False) as f:
        f.write(text)
    os.chmod(f.name, 0o644)
    os.replace(f.name, path)


def _number(value: float | None) -> str:
    return (
        "" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{value:.4f}"
    )


def _paper_value(paper) -> float | None:
    if paper is None:
        return None
    match = BOUND.match(str(paper))
    return float(match.group(2)) if match else float(paper)


def table_csv(spec: dict, results: list[RowResult]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for res in results:
        for name in spec["metrics"]:
            s = res.summaries[name]
            paper = res.spec.get("paper", {}).get(name)
            writer.writerow(
                [
                    spec["table"], res.spec["row"], name,
                    paper if isinstance(paper, str) else _number(paper),
                    _number(s["value"]), _number(s["ci_low"]), _number(s["ci_high"]),
                    _number(s["std"]), _number(res.spec.get("paper_std", {}).get(name)),
                    s["n"], s["episodes"],
                ]
            )  # fmt: skip
    return buf.getvalue()


def _show(value: float, percent: bool, unit: str) -> str:
    if value is None or math.isnan(value):
        return "n/a"
    return f"{value:.2%}" if percent else f"{value:.3f}{' ' + unit if unit else ''}"


def verdict(paper, summary: dict, higher_is_better: bool) -> str:
    """How our value stands to the paper's: a bound met or missed, or better / worse / within."""
    if paper is None or math.isnan(summary["value"]):
        return ""
    match = BOUND.match(str(paper))
    if match:
        op, bound = match.group(1), float(match.group(2))
        v = summary["value"]
        met = {">": v > bound, ">=": v >= bound, "<": v < bound, "<=": v <= bound}[op]
        return "meets the paper's bound" if met else "misses the paper's bound"
    paper = float(paper)
    if summary["ci_low"] <= paper <= summary["ci_high"]:
        return "within interval"
    better = summary["value"] > paper if higher_is_better else summary["value"] < paper
    return "better" if better else "worse"


def _training_line(res: RowResult) -> str:
    ti = res.train_info
    if not ti:
        return ""
    minutes = ti.get("total_wall_time_s", ti.get("wall_time_s", 0.0)) / 60
    resumed = f", resumed from `{ti['resumed_from']}`" if ti.get("resumed_from") else ""
    if ti.get("unrecorded_parent"):
        timed = f"in {minutes:.1f} min plus the unrecorded time of `{ti['unrecorded_parent']}`"
    else:
        timed = f"in {minutes:.1f} min in all"
    return (
        f"Trained {ti.get('n_timesteps')} agent-steps {timed} on this "
        f"2-core machine ({ti.get('torch_threads')} torch thread), seed {ti.get('seed')}{resumed}."
    )


def _parameters(results: list[RowResult]) -> list[str]:
    """Each env's parameters in force: its defaults, then each row's own arguments."""
    lines, shown = ["", "## Environment parameters", ""], set()
    for res in results:
        env_id = res.exp.env_id
        if env_id not in shown:
            shown.add(env_id)
            defaults = ", ".join(f"{k}={v!r}" for k, v in envs.default_arguments(env_id).items())
            lines.append(f"- `{env_id}` defaults: {defaults}.")
    for res in results:
        own = ", ".join(f"{k}={v!r}" for k, v in res.exp.env_kwargs.items()) or "the defaults"
        lines.append(f"- {res.spec['row']}: {own}.")
    return lines


def _claims(spec: dict, results: list[RowResult]) -> list[str]:
    """The paper's claims of the spec, each checked on our rows (``experiments.claims``)."""
    if not spec.get("claims"):
        return []
    by_row = {res.spec["row"]: res for res in results}
    lines = ["", "## The paper's claims on our numbers", ""]
    lines += ["| claim | a | b | test | ours | holds here |", "|---|---|---|---|---|---|"]
    for claim in spec["claims"]:
        a = by_row[claim["a"]]
        stat = claim.get("stat", "value")
        summaries = {name: dict(res.summaries[claim["metric"]]) for name, res in by_row.items()}
        if stat == "training_std":
            for key in ("a", "b"):
                if key in claim:
                    res = by_row[claim[key]]
                    runs = [(ROOT / r.spec["agent"]).parent for r in res.parts or [res]]
                    # a pooled row (training seeds): the mean of its runs' spreads
                    spreads = [training_spread(run) for run in runs]
                    summaries[claim[key]]["training_std"] = sum(spreads) / len(spreads)
        words, holds = evaluate_claim(claim, summaries, a.exp.env_id)
        test = claim["holds_if"] + {
            "value": "", "std": " (std over test episodes)",
            "training_std": " (std of the training episode reward, second half of training)",
        }[stat]  # fmt: skip
        lines.append(
            f"| {claim['claim']} | {claim['a']} | {claim.get('b', '')} | "
            f"{claim['metric']}: {test} | {words} | {'yes' if holds else '**no**'} |"
        )
    return lines


def table_markdown(spec: dict, results: list[RowResult]) -> str:
    lines = [f"# {spec['title']}", "", f"Paper: {spec['source']}.", ""]
    lines.append(
        f"Ours: written by `{COMMAND}` (`python -m experiments.reproduce`). Rates are per "
        "robot with 95% Wilson intervals on the episode-clustered effective sample size; "
        "means and times have 95% t intervals on episode-clustered variances. "
        "`metric@N` is the metric over the first N test episodes."
    )
    for res in results:
        if "pool" in res.spec:
            episodes = f"the {res.n_episodes} test episodes of the rows " + "; ".join(
                f"'{name}'" for name in res.spec["pool"]
            )
        else:
            episodes = (
                f"{res.n_episodes} test episodes"
                + ("" if res.spec.get("deterministic", True) else ", actions sampled")
                + f" (seeds {TEST_SEED}...{TEST_SEED + res.n_episodes - 1})"
            )
        lines += [
            "",
            f"## {res.spec['row']}",
            "",
            f"Agent `{res.spec['agent']}` ({res.spec['algo']}, experiment "
            f"`{res.spec['experiment']}` on `{res.exp.env_id}`"
            + "".join(f", {k}={v!r}" for k, v in (res.spec.get("env_kwargs") or {}).items())
            + f"), {episodes}.",
        ]
        if line := _training_line(res):
            lines.append(line)
        if res.parts:
            per_part = []
            for name in spec["metrics"]:
                m, sp = lookup(res.exp.env_id, name), spread_over_parts(res, name)
                shown = lambda v, m=m: _show(v, m.shown_as_percent, m.unit)  # noqa: E731
                values = " / ".join(shown(v) for v in sp["values"])
                per_part.append(
                    f"{name} {values} (mean {shown(sp['mean'])}, "
                    f"range {shown(sp['low'])} to {shown(sp['high'])})"
                )
            lines.append("Per pooled row: " + "; ".join(per_part) + ".")
        lines += [
            "",
            "| metric | paper | ours | 95% interval | std | n | ours vs paper |",
            "|---|---|---|---|---|---|---|",
        ]
        for name in spec["metrics"]:
            m, s = lookup(res.exp.env_id, name), res.summaries[name]
            pct = m.shown_as_percent
            paper = res.spec.get("paper", {}).get(name)
            if paper is None:
                paper_text = ""
            elif BOUND.match(str(paper)):
                op, value = BOUND.match(str(paper)).groups()
                paper_text = f"{op} {_show(float(value), pct, m.unit)}"
            else:
                paper_text = _show(float(paper), pct, m.unit)
            interval = f"[{_show(s['ci_low'], pct, m.unit)}, {_show(s['ci_high'], pct, m.unit)}]"
            std = _show(s["std"], pct, m.unit)
            paper_std = res.spec.get("paper_std", {}).get(name)
            if paper_std is not None:
                std += f" (paper {_show(float(paper_std), pct, m.unit)})"
            lines.append(
                f"| {name} | {paper_text} | {_show(s['value'], pct, m.unit)} | {interval} | "
                f"{std} | {s['n']} | {verdict(paper, s, m.higher_is_better)} |"
            )
    lines += _claims(spec, results)
    lines += _parameters(results)
    if spec.get("notes"):
        lines += ["", "## Notes", "", spec["notes"].strip()]
    return "\n".join(lines) + "\n"


def row_trajectories(spec: dict, res: RowResult, model, normalizer, out: Path) -> list[Path]:
    """The row's trajectory figure: its first test episodes (none for a pooled row)."""
    count = int(res.spec.get("trajectories", spec.get("trajectories", FIGURE_EPISODES)))
    if count < 1 or model is None:
        return []
    shown = run_episodes(
        model, res.exp.env_id, res.exp.env_kwargs, count, TEST_SEED,
        normalizer=normalizer, record_trajectories=True,
        deterministic=res.spec.get("deterministic", True),
    )  # fmt: skip
    figure = out / "figures" / f"{spec['table']}_{_row_key(res.spec)}_trajectories.png"
    outcomes = envs.env_class(res.exp.env_id).outcomes
    plot_trajectories(shown, outcomes, f"{res.spec['row']} (first test seeds)", figure)
    return [figure]


def training_curves(spec: dict, results: list[RowResult], out: Path) -> list[Path]:
    written = []
    for curve in spec.get("curves", []):
        y = curve["y"]
        runs, seen = [], set()
        for r in results:
            run = (ROOT / r.spec["agent"]).parent
            if curve.get("rows") and r.spec["experiment"] not in curve["rows"]:
                continue
            if run not in seen:
                seen.add(run)
                runs.append((r.spec.get("curve_label", r.spec["experiment"]), run))
        metric = None if y == "reward" else lookup(results[0].exp.env_id, y)
        figure = out / "figures" / f"{spec['table']}_training_{curve.get('name', y)}.png"
        plot_training_curves(
            runs, metric, curve.get("title", spec["title"]), figure, curve.get("window", 100),
            curve.get("x", "episodes"), curve.get("by_agent", False),
        )  # fmt: skip
        written.append(figure)
    return written


def _row_key(row: dict) -> str:
    """The row's name in file names: its agent's run, and its own map if it sets one."""
    extra = "".join(f"_{v}" for v in (row.get("env_kwargs") or {}).values())
    return f"{Path(row['agent']).parent.name}{extra}"


def _row_job(spec: dict, row: dict, count: int, out: str) -> tuple[RowResult, list[Path]]:
    """One row in a worker process: its evaluation and its trajectory figure. The
    experiment is left out of the result (schedules do not pickle); the caller re-reads it."""
    start = time.perf_counter()
    res, model, normalizer = evaluate_row(
        row, spec["metrics"], count, spec.get("n_parallel", N_PARALLEL)
    )
    figures = row_trajectories(spec, res, model, normalizer, Path(out))
    res.exp = None
    print(
        f"{spec['table']}: {row['row']}: {res.n_episodes} episodes in "
        f"{time.perf_counter() - start:.0f} s",
        file=sys.stderr, flush=True,
    )  # fmt: skip
    return res, figures


def reproduce(names: list[str] | None, n_episodes: int, out: Path, jobs: int = 1) -> list[Path]:
    """Evaluate every row of the chosen tables; write Markdown, CSV and figures under ``out``.

    :param jobs: rows evaluated at once, each in its own process (every row is seeded on
        its own, so the files do not depend on it).
    """
    specs = load_specs(names)
    for spec in specs:  # every spec is checked before anything is evaluated or written
        check_spec(spec)
    tasks = [
        (k, j, min(n_episodes, int(spec.get("n_episodes", n_episodes))))
        for k, spec in enumerate(specs)
        for j, row in enumerate(spec["rows"])
        if "pool" not in row
    ]
    done: dict[tuple[int, int], RowResult] = {}
    written: list[Path] = []
    with (
        ProcessPoolExecutor(jobs, mp_context=get_context("spawn"))
        if jobs > 1
        else nullcontext() as pool
    ):
        submit = pool.submit if pool else lambda f, *a: _Done(f(*a))
        futures = {
            (k, j): submit(_row_job, specs[k], specs[k]["rows"][j], count, str(out))
            for k, j, count in tasks
        }
        for key, future in futures.items():
            res, figures = future.result()
            res.exp = row_experiment(res.spec)
            done[key] = res
            written += figures
    for k, spec in enumerate(specs):
        results, by_name = [], {}
        for j, row in enumerate(spec["rows"]):
            if "pool" in row:
                res = pooled_row(row, [by_name[name] for name in row["pool"]], spec["metrics"])
            else:
                res = done[(k, j)]
            by_name[row["row"]] = res
            results.append(res)
        written += training_curves(spec, results, out)
        folder = out / spec.get("folder", "tables")
        for path, text in (
            (folder / f"{spec['table']}.md", table_markdown(spec, results)),
            (folder / f"{spec['table']}.csv", table_csv(spec, results)),
        ):
            write_atomic(path, text)
            written.append(path)
        print(table_markdown(spec, results))
    return written


class _Done:
    """A finished computation with ``Future``'s ``result()`` (the one-process path)."""

    def __init__(self, value) -> None:
        self.value = value

    def result(self):
        return self.value


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--n-episodes", type=int, default=1000, help="test episodes per row")
    p.add_argument("--tables", nargs="*", default=None, help="table names (default: all)")
    p.add_argument("--out", default=str(ROOT / "results"), help="results folder")
    p.add_argument(
        "-j", "--jobs", type=int, default=os.cpu_count() or 1,
        help="rows evaluated at once, one process each (default: the CPU count)",
    )  # fmt: skip
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    cli.check_positive(p, args, "jobs")
    try:
        reproduce(args.tables, args.n_episodes, Path(args.out), args.jobs)
    except (ConfigError, ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
