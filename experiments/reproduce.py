"""Evaluate the shipped agents and print the published tables with our numbers beside them.

    python -m experiments.reproduce --part paper             # the published tables
    python -m experiments.reproduce --part beyond            # our rows beyond them
    python -m experiments.reproduce                          # every table, 1000 episodes a row
    python -m experiments.reproduce --n-episodes 20 --out /tmp/t --tables table_6_2 -j 1

For each spec in ``experiments/tables/*.yaml`` (the format: :mod:`experiments.table_spec`)
it evaluates every row's shipped agent on its test episodes, in worker processes, and
writes ``<out>/<folder>/<table>.md`` and ``.csv`` (:mod:`experiments.table_writers`), a
trajectory figure per row ``<out>/figures/<table>_<row key>_trajectories.png`` and the
spec's training curves. A ``pool`` row summarises earlier rows' episodes together,
evaluating nothing again, and rows of any tables that would play the same episodes with
the same agent play them once (:func:`evaluation_key`). Every spec is checked before
anything is evaluated or written. Everything is seeded: two runs write identical files.
"""

import argparse
import json
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from contextlib import nullcontext
from multiprocessing import get_context
from pathlib import Path

import envs
from experiments import cli
from experiments.agents import load_agent, write_text_atomic
from experiments.config import ConfigError, Experiment
from experiments.evaluate import TEST_SEED, run_episodes
from experiments.figures import plot_training_curves, plot_trajectories
from experiments.metrics import lookup, summarize
from experiments.paths import ROOT
from experiments.table_spec import PARTS, RowSpec, TableSpec, check_spec, load_specs
from experiments.table_writers import RowResult, table_csv, table_markdown
from experiments.train_records import train_chain


def row_experiment(row: RowSpec, max_steps: int | None = None) -> Experiment:
    """The row's experiment; ``max_steps`` (a smoke run's cap) replaces its env's own, for
    the envs whose limit is that argument (seed 000's ``max_time`` is kept)."""
    exp = row.experiment_config()
    if max_steps is not None and "max_steps" in envs.default_arguments(exp.env_id):
        exp.env_kwargs = {**exp.env_kwargs, "max_steps": max_steps}
    return exp


def evaluate_row(
    row: RowSpec,
    metrics: list[str],
    n_episodes: int,
    n_parallel: int,
    max_steps: int | None = None,
    recorded: int = 0,
) -> RowResult:
    """Evaluate one row's shipped agent on its test episodes (``n_parallel`` env copies
    stepped together: a spec of long episodes sets more, so that the policy sees fewer,
    larger batches; ``max_steps`` caps every episode, for smoke runs; the first
    ``recorded`` episodes keep their paths, for the trajectory figure)."""
    exp = row_experiment(row, max_steps)
    agent = ROOT / row.agent
    model, normalizer = load_agent(
        row.algo, agent, exp.normalize is not None, exp.env_id, exp.env_kwargs
    )
    n = min(row.n_episodes or n_episodes, n_episodes)  # --n-episodes caps every row
    episodes = run_episodes(
        model, exp.env_id, exp.env_kwargs, n, TEST_SEED, n_parallel, normalizer=normalizer,
        recorded=recorded, deterministic=row.deterministic,
    )  # fmt: skip
    summaries = {name: summarize(exp.env_id, name, episodes) for name in metrics}
    return RowResult(row, exp, summaries, n, train_chain(agent), episodes)


def pooled_row(
    row: RowSpec, parts: list[RowResult], metrics: list[str], max_steps: int | None = None
) -> RowResult:
    """A ``pool`` row: the episodes of earlier rows summarized together."""
    exp = row_experiment(row, max_steps)
    episodes = [e for part in parts for e in part.episodes]
    summaries = {name: summarize(exp.env_id, name, episodes) for name in metrics}
    return RowResult(row, exp, summaries, len(episodes), parts[0].train_info, episodes, parts)


def row_trajectories(spec: TableSpec, res: RowResult, out: Path) -> list[Path]:
    """The row's trajectory figure: its first test episodes, recorded as they were played
    (none for a pooled row)."""
    count = spec.trajectories_of(res.spec)
    if count < 1:
        return []
    figure = out / "figures" / f"{spec.table}_{res.spec.key}_trajectories.png"
    outcomes = envs.env_class(res.exp.env_id).outcomes
    title = f"{res.spec.row} (first test seeds)"
    plot_trajectories(res.episodes[:count], outcomes, title, figure)
    return [figure]


def training_curves(spec: TableSpec, results: list[RowResult], out: Path) -> list[Path]:
    written = []
    for curve in spec.curves:
        y = curve.y
        runs, seen = [], set()
        for r in results:
            run = (ROOT / r.spec.agent).parent
            if curve.rows and r.spec.experiment not in curve.rows:
                continue
            if run not in seen:
                seen.add(run)
                runs.append((r.spec.curve_label or r.spec.experiment, run))
        metric = None if y == "reward" else lookup(results[0].exp.env_id, y)
        figure = out / "figures" / f"{spec.table}_training_{curve.name or y}.png"
        plot_training_curves(
            runs, metric, curve.title or spec.title, figure, curve.window, curve.x,
            curve.by_agent,
        )  # fmt: skip
        written.append(figure)
    return written


def evaluation_key(spec: TableSpec, row: RowSpec, count: int, max_steps: int | None) -> str:
    """What a row's test episodes depend on: rows of any table with the same key play the
    same episodes (e.g. Table I's agents in a table of tries), so they are played once."""
    exp = row_experiment(row, max_steps)
    return json.dumps(
        [row.algo, row.agent, exp.env_id, exp.env_kwargs, exp.normalize is not None,
         min(row.n_episodes or count, count), row.deterministic, spec.n_parallel],
        sort_keys=True, default=str,
    )  # fmt: skip


def _row_job(
    rows: list[tuple[TableSpec, RowSpec]], count: int, out: str, max_steps: int | None
) -> tuple[list[RowResult], list[Path], float]:
    """Rows of one :func:`evaluation_key` in a worker process: the first one's evaluation,
    summarized for each row with its table's metrics, each row's trajectory figure and
    the seconds. The experiment is left out of the results (schedules do not pickle); the
    caller re-reads it."""
    start = time.perf_counter()
    (spec, row), *others = rows
    recorded = max(s.trajectories_of(r) for s, r in rows)
    res = evaluate_row(row, spec.metrics, count, spec.n_parallel, max_steps, recorded)
    results = [res]
    for other_spec, other in others:
        summaries = {m: summarize(res.exp.env_id, m, res.episodes) for m in other_spec.metrics}
        results.append(RowResult(other, res.exp, summaries, res.n_episodes, res.train_info,
                                 res.episodes))  # fmt: skip
    figures = []
    for (row_spec, _), row_res in zip(rows, results, strict=True):
        figures += row_trajectories(row_spec, row_res, Path(out))
    for row_res in results:
        row_res.exp = None
    seconds = time.perf_counter() - start
    shared = f" (also for {', '.join(s.table for s, _ in others)})" if others else ""
    print(
        f"{spec.table}: {row.row}: {res.n_episodes} episodes in {seconds:.0f} s{shared}",
        file=sys.stderr, flush=True,
    )  # fmt: skip
    return results, figures, seconds


def reproduce(
    names: list[str] | None,
    n_episodes: int,
    out: Path,
    jobs: int = 1,
    max_steps: int | None = None,
    part: str | None = None,
) -> list[Path]:
    """Evaluate every row of the chosen tables; write Markdown, CSV and figures under ``out``.

    :param names: the tables (``experiments/tables/<name>.yaml``); None for all.
    :param n_episodes: test episodes a row at most (a spec or row may ask for fewer).
    :param out: the results folder.
    :param jobs: rows evaluated at once, each in its own process (every row is seeded on
        its own, so the files do not depend on it).
    :param max_steps: for smoke runs of the pipeline: the ``max_steps`` of every env that
        has one set to this (the tables' parameters say so); None keeps each env's own
        limit, as the published tables need.
    :param part: only the specs of this part (``paper``: the published tables, ``beyond``:
        our rows past them; ``experiments.table_spec.PARTS``); None for both.
    """
    specs = load_specs(names, part)
    for spec in specs:  # every spec is checked before anything is evaluated or written
        check_spec(spec)
    groups: dict[str, tuple[int, list[tuple[int, int]]]] = {}  # key: (episodes cap, rows)
    for k, spec in enumerate(specs):
        count = min(n_episodes, spec.n_episodes or n_episodes)
        for j, row in enumerate(spec.rows):
            if not row.pool:
                key = evaluation_key(spec, row, count, max_steps)
                groups.setdefault(key, (count, []))[1].append((k, j))
    done: dict[tuple[int, int], RowResult] = {}
    written: list[Path] = []
    with (
        ProcessPoolExecutor(jobs, mp_context=get_context("spawn"))
        if jobs > 1
        else nullcontext() as pool
    ):
        submit = pool.submit if pool else lambda f, *a: _Done(f(*a))
        futures = {}
        for count, keys in groups.values():
            rows = [(specs[k], specs[k].rows[j]) for k, j in keys]
            futures[tuple(keys)] = submit(_row_job, rows, count, str(out), max_steps)
        row_seconds = dict.fromkeys(range(len(specs)), 0.0)
        for keys, future in futures.items():
            results, figures, seconds = future.result()
            for key, res in zip(keys, results, strict=True):
                res.exp = row_experiment(res.spec, max_steps)
                done[key] = res
            written += figures
            row_seconds[keys[0][0]] += seconds
    for k, seconds in row_seconds.items():  # where a run's time goes, table by table
        print(f"{specs[k].table}: its rows took {seconds:.0f} s in all", file=sys.stderr)
    for k, spec in enumerate(specs):
        results, by_name = [], {}
        for j, row in enumerate(spec.rows):
            if row.pool:
                parts = [by_name[name] for name in row.pool]
                res = pooled_row(row, parts, spec.metrics, max_steps)
            else:
                res = done[(k, j)]
            by_name[row.row] = res
            results.append(res)
        written += training_curves(spec, results, out)
        folder = out / spec.folder
        for path, text in (
            (folder / f"{spec.table}.md", table_markdown(spec, results)),
            (folder / f"{spec.table}.csv", table_csv(spec, results)),
        ):
            write_text_atomic(path, text)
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
    p.add_argument(
        "--part", choices=PARTS, default=None,
        help="only the published tables (paper: make reproduce-table) or our rows beyond "
        "them (beyond: make reproduce-beyond); default: both",
    )  # fmt: skip
    p.add_argument("--out", default=str(ROOT / "results"), help="results folder")
    p.add_argument(
        "-j", "--jobs", type=int, default=os.cpu_count() or 1,
        help="rows evaluated at once, one process each (default: the CPU count)",
    )  # fmt: skip
    p.add_argument(
        "--max-steps", type=int, default=None,
        help="smoke runs only: set the max_steps of every env that has one to this (the "
        "published tables keep each env's own limit)",
    )  # fmt: skip
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    cli.check_positive(p, args, "jobs")
    if args.max_steps is not None:
        cli.check_positive(p, args, "max_steps")
    try:
        reproduce(
            args.tables, args.n_episodes, Path(args.out), args.jobs, args.max_steps, args.part
        )
    except (ConfigError, ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
