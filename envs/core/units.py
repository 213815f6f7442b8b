"""The thesis's units (pixels, iterations) converted once to SI.

Seed 001, chapter 3: the scale is 5 px : 100 mm, so one pixel is 0.02 m.
The thesis gives speeds per iteration; we choose one iteration = 0.1 s, so
5 px/it = 1 m/s. The time step only labels the iteration; every motion
and reward is computed per iteration exactly as the thesis does.
"""

PX: float = 0.02
"""Metres per thesis pixel (5 px : 100 mm)."""

DT: float = 0.1
"""Seconds per iteration (our choice; the thesis counts iterations)."""


def px(value: float) -> float:
    """Convert a length in thesis pixels to metres."""
    return value * PX
