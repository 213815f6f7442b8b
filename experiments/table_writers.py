"""The Markdown and CSV of a reproduced table, from its spec and its evaluated rows.

:func:`table_csv` writes one line per row and metric (columns :data:`CSV_COLUMNS`);
:func:`table_markdown` writes each row's agent, test episodes and training, its metrics
beside the paper's with a verdict, the paper's claims checked on our rows, the env
parameters in force and the spec's notes.
"""

import csv
import io
import math
from dataclasses import dataclass

import envs
from experiments.claims import evaluate_claim
from experiments.config import Experiment
from experiments.evaluate import TEST_SEED
from experiments.figures import training_spread
from experiments.metrics import lookup
from experiments.paths import ROOT
from experiments.table_spec import BOUND, RowSpec, TableSpec

CSV_COLUMNS = [
    "table", "row", "metric", "paper", "ours", "ci_low", "ci_high", "std", "paper_std", "n",
    "n_episodes",
]  # fmt: skip
COMMANDS = {"paper": "make reproduce-table", "beyond": "make reproduce-beyond"}
"""The Makefile target that writes a spec of each part."""


@dataclass
class RowResult:
    """One evaluated row: its spec, experiment and, per metric, the summary."""

    spec: RowSpec
    exp: Experiment
    summaries: dict[str, dict]
    n_episodes: int
    train_info: dict
    episodes: list
    parts: list["RowResult"] | None = None
    """A ``pool`` row's rows (e.g. one per training seed)."""


def spread_over_parts(res: RowResult, metric: str) -> dict:
    """A pool row's metric per pooled row (e.g. per training seed): their values, the
    mean of those values and their range."""
    values = [part.summaries[metric]["value"] for part in res.parts or []]
    values = [v for v in values if not math.isnan(v)]
    if not values:
        return {"values": [], "mean": math.nan, "low": math.nan, "high": math.nan}
    return {"values": values, "mean": sum(values) / len(values), "low": min(values),
            "high": max(values)}  # fmt: skip


def _number(value: float | None) -> str:
    return (
        "" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{value:.4f}"
    )


def _paper_value(paper) -> float | None:
    if paper is None:
        return None
    match = BOUND.match(str(paper))
    return float(match.group(2)) if match else float(paper)


def table_csv(spec: TableSpec, results: list[RowResult]) -> str:
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for res in results:
        for name in spec.metrics:
            s = res.summaries[name]
            paper = res.spec.paper.get(name)
            writer.writerow(
                [
                    spec.table, res.spec.row, name,
                    paper if isinstance(paper, str) else _number(paper),
                    _number(s["value"]), _number(s["ci_low"]), _number(s["ci_high"]),
                    _number(s["std"]), _number(res.spec.paper_std.get(name)),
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


def leaves(res: RowResult) -> list[RowResult]:
    """The evaluated rows under a row: itself, or a pool's parts (pools of pools too)."""
    return [leaf for part in res.parts for leaf in leaves(part)] if res.parts else [res]


def distinct_agents(res: RowResult) -> list[RowResult]:
    """The row's evaluated rows, one per agent (a pool of one agent's test maps has one)."""
    return list({leaf.spec.agent: leaf for leaf in leaves(res)}.values())


def _training_lines(res: RowResult) -> list[str]:
    """How the row's agent was trained; for a pool of several, each agent's own record."""
    agents = distinct_agents(res)
    if len(agents) == 1:
        return [line] if (line := _training_line(agents[0].train_info)) else []
    lines = ["Each pooled agent's training:", ""]
    for leaf in agents:
        record = _training_line(leaf.train_info) or "no training record."
        lines.append(f"- `{leaf.spec.agent}`: {record}")
    return [*lines, ""]


def _training_line(ti: dict) -> str:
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
        lines.append(f"- {res.spec.row}: {own}.")
    return lines


def _claims(spec: TableSpec, results: list[RowResult]) -> list[str]:
    """The paper's claims of the spec, each checked on our rows (``experiments.claims``)."""
    if not spec.claims:
        return []
    by_row = {res.spec.row: res for res in results}
    lines = ["", "## The paper's claims on our numbers", ""]
    lines += ["| claim | a | b | test | ours | holds here |", "|---|---|---|---|---|---|"]
    for claim in spec.claims:
        a = by_row[claim["a"]]
        stat = claim.get("stat", "value")
        summaries = {name: dict(res.summaries[claim["metric"]]) for name, res in by_row.items()}
        if stat == "training_std":
            for key in ("a", "b"):
                if key in claim:
                    res = by_row[claim[key]]
                    runs = [(ROOT / r.spec.agent).parent for r in res.parts or [res]]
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


def table_markdown(spec: TableSpec, results: list[RowResult]) -> str:
    lines = [f"# {spec.title}", "", f"Paper: {spec.source}.", ""]
    lines.append(
        f"Ours: written by `{COMMANDS[spec.part]}` (`python -m experiments.reproduce`). Rates "
        "are per robot with 95% Wilson intervals on the episode-clustered effective sample size; "
        "means and times have 95% t intervals on episode-clustered variances. "
        "`metric@N` is the metric over the first N test episodes."
    )
    for res in results:
        if res.spec.pool:
            episodes = f"the {res.n_episodes} test episodes of the rows " + "; ".join(
                f"'{name}'" for name in res.spec.pool
            )
        else:
            episodes = (
                f"{res.n_episodes} test episodes"
                + ("" if res.spec.deterministic else ", actions sampled")
                + f" (seeds {TEST_SEED}...{TEST_SEED + res.n_episodes - 1})"
            )
        lines += [
            "",
            f"## {res.spec.row}",
            "",
            (
                f"Agent `{distinct_agents(res)[0].spec.agent}`"
                if len(distinct_agents(res)) == 1
                else "The pooled rows' agents"
            )
            + f" ({res.spec.algo}, experiment "
            f"`{res.spec.experiment}` on `{res.exp.env_id}`"
            + "".join(f", {k}={v!r}" for k, v in res.spec.env_kwargs.items())
            + f"), {episodes}.",
        ]
        lines += _training_lines(res)
        if res.parts:
            per_part = []
            for name in spec.metrics:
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
        for name in spec.metrics:
            m, s = lookup(res.exp.env_id, name), res.summaries[name]
            pct = m.shown_as_percent
            paper = res.spec.paper.get(name)
            if paper is None:
                paper_text = ""
            elif BOUND.match(str(paper)):
                op, value = BOUND.match(str(paper)).groups()
                paper_text = f"{op} {_show(float(value), pct, m.unit)}"
            else:
                paper_text = _show(float(paper), pct, m.unit)
            interval = f"[{_show(s['ci_low'], pct, m.unit)}, {_show(s['ci_high'], pct, m.unit)}]"
            std = _show(s["std"], pct, m.unit)
            paper_std = res.spec.paper_std.get(name)
            if paper_std is not None:
                std += f" (paper {_show(float(paper_std), pct, m.unit)})"
            lines.append(
                f"| {name} | {paper_text} | {_show(s['value'], pct, m.unit)} | {interval} | "
                f"{std} | {s['n']} | {verdict(paper, s, m.higher_is_better)} |"
            )
    lines += _claims(spec, results)
    lines += _parameters(results)
    if spec.notes:
        lines += ["", "## Notes", "", spec.notes.strip()]
    return "\n".join(lines) + "\n"
