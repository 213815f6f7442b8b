"""The table spec format (``experiments/tables/*.yaml``), as dataclasses checked on load.

A spec is one published table: its metrics, its rows (each a shipped agent with the
paper's values beside it), the paper's claims to check on our rows, and its figures.
:func:`load_specs` reads every spec (or those named) into :class:`TableSpec`; a key
that is unknown, missing or of the wrong type is a ``ValueError`` naming the table,
the row and the key. :func:`check_spec` then checks what needs the configs and envs:
every row's experiment parses, every metric is declared by its env, the claims and
pools name rows of the table.
"""

import dataclasses
import re
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path

import yaml

import envs
from experiments.claims import check_claim
from experiments.config import Experiment, get_experiment
from experiments.metrics import lookup
from experiments.paths import ROOT, TABLE_DIR

N_PARALLEL = 32
"""Env copies a row's evaluation steps together unless its spec sets ``n_parallel``."""
FIGURE_EPISODES = 6
"""Test episodes drawn in a row's trajectory figure unless the spec or row says."""
PARTS = ("paper", "beyond")
"""A spec's part: ``paper`` reproduces a published table (``make reproduce-table``),
``beyond`` holds our rows past it: other algorithms, tries, checks (``make reproduce-beyond``)."""
BOUND = re.compile(r"^\s*(>=|<=|>|<)\s*([-+0-9.eE]+)\s*$")
"""A paper value given as a bound, e.g. ``"> 0.5"``."""


@dataclass(frozen=True)
class RowSpec:
    """One row of a table: a shipped agent evaluated on its test episodes.

    :param row: the row's name, as the table prints it.
    :param algo: the algorithm (``experiments.registry``).
    :param experiment: the experiment in ``zoo_configs/<algo>.yml`` (or ``config``).
    :param agent: the shipped model, relative to the repository.
    :param paper: the paper's value per metric: a number or a bound such as ``"> 0.5"``.
    :param paper_std: the spread the paper reports, per metric.
    :param config: a config file of its own (e.g. a tuned one in ``results/optuna/``).
    :param env_kwargs: env arguments over the experiment's (e.g. a test map).
    :param n_episodes: its own number of test episodes (at most the spec's and the CLI's).
    :param trajectories: test episodes in its trajectory figure (0: none).
    :param deterministic: greedy actions (False: sampled).
    :param pool: earlier rows whose test episodes this row summarises together (e.g. the
        training seeds of one configuration); it evaluates nothing again.
    :param curve_label: its name in the training-curve figures (default: the experiment).
    """

    row: str
    algo: str
    experiment: str
    agent: str
    paper: dict[str, float | str] = field(default_factory=dict)
    paper_std: dict[str, float] = field(default_factory=dict)
    config: str | None = None
    env_kwargs: dict = field(default_factory=dict)
    n_episodes: int | None = None
    trajectories: int | None = None
    deterministic: bool = True
    pool: list[str] = field(default_factory=list)
    curve_label: str | None = None

    @property
    def config_file(self) -> Path | None:
        return ROOT / self.config if self.config else None

    @property
    def key(self) -> str:
        """The row's name in file names: its agent's run, and its own map if it sets one."""
        extra = "".join(f"_{v}" for v in self.env_kwargs.values())
        return f"{Path(self.agent).parent.name}{extra}"

    def experiment_config(self) -> Experiment:
        """The row's experiment, its own ``env_kwargs`` over its config's."""
        exp = get_experiment(self.algo, self.experiment, self.config_file)
        if self.env_kwargs:
            exp.env_kwargs = {**exp.env_kwargs, **self.env_kwargs}
            envs.make(exp.env_id, **exp.env_kwargs).close()  # a bad override fails here
        return exp


@dataclass(frozen=True)
class CurveSpec:
    """A training-curve figure from the rows' monitor files.

    :param y: ``reward`` or a metric of the env.
    :param name: the figure's file name part (default: ``y``).
    :param rows: only the rows of these experiments (default: every row).
    :param title: the figure's title (default: the table's).
    :param window: episodes in the moving average.
    :param x: ``episodes`` or ``timesteps``.
    :param by_agent: one curve per robot.
    """

    y: str
    name: str | None = None
    rows: list[str] = field(default_factory=list)
    title: str | None = None
    window: int = 100
    x: str = "episodes"
    by_agent: bool = False


@dataclass(frozen=True)
class TableSpec:
    """One table: a published one, or our rows beyond it.

    :param table: its file name (``<folder>/<table>.md`` and ``.csv``).
    :param title: its heading.
    :param source: the paper and where in it.
    :param metrics: the metrics its envs declare (``name`` or ``name@N``: the first N).
    :param rows: its rows.
    :param headline: the metrics the README shows (default: the first).
    :param folder: the folder of ``results/`` it is written to.
    :param n_episodes: a cap on every row's test episodes (long episodes).
    :param n_parallel: env copies stepped together (speed; the policy sees larger batches).
    :param trajectories: test episodes in each row's trajectory figure.
    :param curves: its training-curve figures.
    :param claims: the paper's claims, checked on our rows (``experiments.claims``).
    :param notes: Markdown printed under the table.
    :param part: ``paper`` (the published table, reproduced by ``make reproduce-table``) or
        ``beyond`` (rows past the paper, ``make reproduce-beyond``); see :data:`PARTS`.
    """

    table: str
    title: str
    source: str
    metrics: list[str]
    rows: list[RowSpec]
    headline: list[str] | None = None
    folder: str = "tables"
    n_episodes: int | None = None
    n_parallel: int = N_PARALLEL
    trajectories: int = FIGURE_EPISODES
    curves: list[CurveSpec] = field(default_factory=list)
    claims: list[dict] = field(default_factory=list)
    notes: str = ""
    part: str = "paper"

    def row_named(self, name: str) -> RowSpec:
        return next(row for row in self.rows if row.row == name)

    def trajectories_of(self, row: RowSpec) -> int:
        """Test episodes in ``row``'s trajectory figure: its own count, else the table's."""
        return self.trajectories if row.trajectories is None else row.trajectories


def _matches(value, hint) -> bool:
    """Whether a YAML value fits a field's type hint (loosely: ints pass for floats)."""
    origin = typing.get_origin(hint)
    if hint is typing.Any:
        return True
    if origin in (typing.Union, types.UnionType):
        return any(_matches(value, h) for h in typing.get_args(hint))
    if hint is type(None):
        return value is None
    if hint is float:
        return isinstance(value, int | float) and not isinstance(value, bool)
    if hint is int:
        return isinstance(value, int) and not isinstance(value, bool)
    if origin is list:
        return isinstance(value, list)
    if origin is dict or hint is dict:
        return isinstance(value, dict)
    return isinstance(value, hint)


def _build(cls, data, where: str):
    """``cls`` from a YAML mapping, naming an unknown, missing or mistyped key."""
    if not isinstance(data, dict):
        raise ValueError(f"{where}: expected a mapping, got {type(data).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(data) - set(fields))
    if unknown:
        raise ValueError(f"{where}: unknown key(s) {unknown}; known: {sorted(fields)}")
    required = [
        name for name, f in fields.items()
        if f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
    ]  # fmt: skip
    missing = [name for name in required if name not in data]
    if missing:
        raise ValueError(f"{where}: missing key(s) {missing}")
    hints = typing.get_type_hints(cls)
    for name, value in data.items():
        if name in ("rows", "curves"):
            continue
        if not _matches(value, hints[name]):
            raise ValueError(f"{where}: {name}={value!r} is not a {hints[name]}")
    return data


def parse_spec(data: dict, name: str = "?") -> TableSpec:
    """A spec from its YAML mapping (``name``: the file's, for messages)."""
    _build(TableSpec, data, f"table spec {name}")
    rows = data.get("rows")
    if not isinstance(rows, list) or not rows:
        raise ValueError(f"table spec {name}: rows must be a non-empty list")
    parsed_rows = []
    for k, row in enumerate(rows):
        label = row.get("row", "?") if isinstance(row, dict) else "?"
        where = f"table spec {name}, row {k + 1} ({label})"
        parsed_rows.append(RowSpec(**_build(RowSpec, row, where)))
    curves = data.get("curves", [])
    if not isinstance(curves, list):
        raise ValueError(f"table spec {name}: curves must be a list")
    parsed_curves = [
        CurveSpec(**_build(CurveSpec, c, f"table spec {name}, curve {k + 1}"))
        for k, c in enumerate(curves)
    ]
    spec = TableSpec(**{**data, "rows": parsed_rows, "curves": parsed_curves})
    if spec.part not in PARTS:
        raise ValueError(f"table spec {name}: part={spec.part!r} is not one of {list(PARTS)}")
    if spec.n_parallel < 1:
        raise ValueError(f"{name}: n_parallel={spec.n_parallel!r} must be a whole number >= 1")
    return spec


def _read_yaml(path: Path) -> dict:
    """A spec file's YAML; a malformed one is an error naming the file."""
    try:
        return yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ValueError(f"{path.name}: malformed YAML: {exc}") from None


def load_specs(names: list[str] | None = None, part: str | None = None) -> list[TableSpec]:
    """The table specs, all or those named, of one :data:`PARTS` entry or of both;
    ``ValueError`` naming an unknown table or part."""
    if part is not None and part not in PARTS:
        raise ValueError(f"unknown part {part!r}; known: {list(PARTS)}")
    paths = sorted(TABLE_DIR.glob("*.yaml"))
    known = {p.stem: p for p in paths}
    if names:
        unknown = sorted(set(names) - set(known))
        if unknown:
            raise ValueError(f"unknown table(s) {unknown}; known: {sorted(known)}")
        paths = [known[n] for n in names]
    specs = [parse_spec(_read_yaml(p), p.stem) for p in paths]
    if names and part is not None:
        other = [s.table for s in specs if s.part != part]
        if other:
            raise ValueError(f"table(s) {other} are not of the part {part!r}")
    return [s for s in specs if part is None or s.part == part]


def check_spec(spec: TableSpec) -> None:
    """Every row's experiment parses and every metric is declared by its env; claims and
    pools name rows of the table, curves its experiments; no two rows' trajectory figures
    share a file."""
    for row in spec.rows:
        exp = row.experiment_config()
        for name in spec.metrics:
            lookup(exp.env_id, name)
        unknown = set(row.paper) - set(spec.metrics)
        if unknown:
            raise ValueError(f"{spec.table}: row {row.row!r} has paper values for {unknown}")
    names = [row.row for row in spec.rows]
    for claim in spec.claims:
        check_claim(claim, names)
        if claim.get("metric") not in spec.metrics:
            raise ValueError(
                f"claim {claim.get('claim')!r}: metric {claim.get('metric')!r} is not in the table"
            )
    figures: dict[str, str] = {}
    for row in spec.rows:
        shown = spec.trajectories_of(row)
        if row.pool or shown < 1:
            continue
        if row.key in figures:
            raise ValueError(
                f"{spec.table}: rows {figures[row.key]!r} and {row.row!r} would write the same "
                f"trajectory figure ({row.key}); give one of them trajectories: 0"
            )
        figures[row.key] = row.row
    experiments = {row.experiment for row in spec.rows}
    for curve in spec.curves:
        stray = [name for name in curve.rows if name not in experiments]
        if stray:
            raise ValueError(
                f"{spec.table}: curve {curve.name or curve.y!r} names experiments {stray} "
                "that no row of the table has"
            )
    for k, row in enumerate(spec.rows):
        missing = [n for n in row.pool if n not in names[:k]]
        if missing:
            raise ValueError(f"{spec.table}: row {row.row!r} pools unknown rows {missing}")
