"""The checks every env's parameters and constructor arguments share.

An env's parameters are a frozen dataclass (SI units, one docstring line a field) whose
``__post_init__`` calls :func:`check_choice`, :func:`check_ranges` and
:func:`check_flag`; the env's constructor turns its keyword arguments into that
dataclass with :func:`params_from_arguments`, which also takes PettingZoo's
``max_cycles`` and checks ``render_mode``. Every error names the argument at fault.
"""

from collections.abc import Iterable
from dataclasses import fields


def check_choice(name: str, value, choices: Iterable) -> None:
    """``value`` is one of ``choices``."""
    choices = tuple(choices)
    if value not in choices:
        raise ValueError(f"{name}={value!r} must be one of {choices}")


def check_flag(name: str, value) -> None:
    """``value`` is a bool (YAML's true/false)."""
    if not isinstance(value, bool):
        raise ValueError(f"{name}={value!r} must be true or false")


def check_ranges(params, ranges: dict[str, tuple[float, float]], whole: Iterable[str] = ()) -> None:
    """Each field of ``ranges`` is a number within its closed range, or None when its
    default is None; each field of ``whole`` is a whole number.

    :param params: the parameters dataclass.
    :param ranges: field name -> (lowest, highest) allowed value.
    :param whole: fields that must be whole numbers (counts, steps).
    """
    optional = {f.name for f in fields(params) if f.default is None}
    for name, (lo, hi) in ranges.items():
        value = getattr(params, name)
        if value is None and name in optional:
            continue
        if isinstance(value, bool) or not isinstance(value, int | float) or not lo <= value <= hi:
            raise ValueError(f"{name}={value!r} is out of range: it must be in [{lo}, {hi}]")
    for name in whole:
        value = getattr(params, name)
        if value is not None and int(value) != value:
            raise ValueError(f"{name}={value!r} must be a whole number")


def params_from_arguments(
    params_class: type,
    env_name: str,
    kwargs: dict,
    render_mode: str | None,
    render_modes: Iterable[str],
    max_cycles: int | None = None,
    dt: float | None = None,
):
    """The env's parameters from its constructor's keyword arguments.

    :param params_class: the env's parameters dataclass.
    :param env_name: the env's registered name, for messages.
    :param kwargs: the constructor's keyword arguments (the dataclass's fields).
    :param render_mode: None or one of ``render_modes``.
    :param render_modes: the env's ``metadata["render_modes"]``.
    :param max_cycles: PettingZoo's episode length in steps, the same as ``max_steps``
        (or, when ``dt`` is given, as ``max_time / dt``); giving both, they must agree.
    :param dt: the step [s] of an env whose length is a ``max_time`` [s].
    """
    kwargs = dict(kwargs)
    if max_cycles is not None:
        if dt is None:
            if kwargs.get("max_steps", max_cycles) != max_cycles:
                raise ValueError(f"max_cycles={max_cycles} and max_steps disagree; give one")
            kwargs["max_steps"] = max_cycles
        else:
            if "max_time" in kwargs and abs(kwargs["max_time"] - max_cycles * dt) > 1e-9:
                raise ValueError(f"max_cycles={max_cycles} and max_time disagree; give one")
            kwargs["max_time"] = max_cycles * dt
    known = sorted(f.name for f in fields(params_class))
    unknown = sorted(set(kwargs) - set(known))
    if unknown:
        raise ValueError(f"unknown argument(s) {unknown} for {env_name}; known: {known}")
    modes = tuple(render_modes)
    if render_mode not in (None, *modes):
        raise ValueError(f"render_mode={render_mode!r} must be None or one of {list(modes)}")
    return params_class(**kwargs)
