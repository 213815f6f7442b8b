"""What a study measures, declared by its env and read by the harness.

Every env class carries ``outcomes`` (the values its robots' final
``info["outcome"]`` takes) and ``metrics`` (a tuple of :class:`Metric`).
Tables, tuning objectives, figures and evaluation read these declarations;
they never name a study's terms themselves.
"""

from dataclasses import KW_ONLY, dataclass
from typing import Literal

MetricKind = Literal["rate", "mean", "time"]
KINDS = ("rate", "mean", "time")


@dataclass(frozen=True)
class Metric:
    """One figure of a study's table, computed from the robots' final ``info``.

    :param name: how table specs, ``--objective`` and result files name it.
    :param kind: ``rate``: the share of robots whose ``outcome`` is one of ``outcomes``;
        ``mean``: the mean of ``info[key]``; ``time``: the mean of ``info[key]`` [s].
    :param higher_is_better: the direction tuning optimises and tables compare in.
    :param description: one line for table notes.
    :param outcomes: ``rate``: the outcomes counted; ``mean``/``time``: only robots (or
        episodes) with one of these outcomes are averaged (empty: all of them).
    :param key: ``mean``/``time``: the final-``info`` key read.
    :param per_episode: the episode's figure, read once per episode from the final info of
        the last robot to end (the one that closes the episode; where robots end together,
        every robot's holds the same), a rate then counting episodes; otherwise once per
        robot.
    :param percent: show the value as a percentage (rates always are).
    :param agent: only this agent's info counts (a per-robot figure of a table).
    :param unit: the unit shown after the value; a time defaults to seconds.
    """

    name: str
    _: KW_ONLY  # the rest by keyword: Metric("failure", kind="rate", higher_is_better=False)
    kind: MetricKind
    higher_is_better: bool
    description: str = ""
    outcomes: tuple[str, ...] = ()
    key: str | None = None
    per_episode: bool = False
    percent: bool = False
    agent: str | None = None
    unit_name: str | None = None

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"metric {self.name!r}: kind={self.kind!r} must be one of {KINDS}")
        if self.kind == "rate" and not self.outcomes:
            raise ValueError(f"metric {self.name!r}: a rate counts outcomes; name them")
        if self.kind != "rate" and not self.key:
            raise ValueError(f"metric {self.name!r}: a {self.kind} reads an info key; name it")

    @property
    def shown_as_percent(self) -> bool:
        return self.kind == "rate" or self.percent

    @property
    def unit(self) -> str:
        if self.unit_name is not None:
            return self.unit_name
        return "s" if self.kind == "time" else ""


def outcome_rates(outcomes: tuple[str, ...], higher: tuple[str, ...]) -> tuple[Metric, ...]:
    """One rate per outcome; those in ``higher`` are better high, the rest better low."""
    return tuple(
        Metric(
            o,
            kind="rate",
            higher_is_better=o in higher,
            description=f"share of robots ending with {o}",
            outcomes=(o,),
        )
        for o in outcomes
    )
