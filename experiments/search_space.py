"""Optuna search spaces as data (``zoo_configs/search_spaces.yml``), checked before any trial."""

from pathlib import Path

import optuna
import yaml

import envs
from experiments.config import CONFIG_DIR, ConfigError, Experiment

SEARCH_SPACE_FILE = CONFIG_DIR / "search_spaces.yml"
TUNE_MODES = ("rewards", "hyperparams", "both")


def _check_entry(name: str, spec, where: str) -> None:
    if not isinstance(spec, dict):
        raise ConfigError(f"{where}: {name} must be a mapping, got {spec!r}")
    if "choices" in spec:
        if set(spec) != {"choices"} or not isinstance(spec["choices"], list) or not spec["choices"]:
            raise ConfigError(f"{where}: {name} must be {{choices: [a non-empty list]}}")
        return
    unknown = set(spec) - {"low", "high", "log", "step"}
    if unknown or not {"low", "high"} <= set(spec):
        raise ConfigError(
            f"{where}: {name} needs low and high (and optionally log, step); "
            f"got keys {sorted(spec)}"
        )
    low, high = spec["low"], spec["high"]
    if not all(isinstance(v, int | float) for v in (low, high)) or not low < high:
        raise ConfigError(f"{where}: {name} needs numbers low < high, got {low!r}, {high!r}")
    if spec.get("log") and low <= 0:
        raise ConfigError(f"{where}: {name} is log-scaled, so low must be > 0 (got {low})")


def load_search_space(exp: Experiment, mode: str, path: Path | None = None) -> dict[str, dict]:
    """The parameters to sample, ``{"env:<name>" | "algo:<name>": spec}``, checked.

    :param exp: the experiment being tuned (its env and algorithm choose the entries).
    :param mode: ``rewards``, ``hyperparams`` or ``both``.
    :param path: the search space file (default ``zoo_configs/search_spaces.yml``).
    """
    if mode not in TUNE_MODES:
        raise ConfigError(f"--tune {mode!r} must be one of {TUNE_MODES}")
    path = Path(path or SEARCH_SPACE_FILE)
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f"search space {path} cannot be read: {exc}") from None
    space: dict[str, dict] = {}
    if mode in ("rewards", "both"):
        rewards = (data.get("rewards") or {}).get(exp.env_id)
        if not rewards:
            raise ConfigError(f"{path}: no reward weights for env {exp.env_id!r} under 'rewards'")
        known = set(envs.default_arguments(exp.env_id))
        for name, spec in rewards.items():
            _check_entry(name, spec, f"{path}:rewards:{exp.env_id}")
            if name not in known:
                raise ConfigError(f"{path}: {name!r} is not an argument of {exp.env_id}")
            space[f"env:{name}"] = spec
    if mode in ("hyperparams", "both"):
        hyper = (data.get("hyperparams") or {}).get(exp.algo)
        if not hyper:
            raise ConfigError(f"{path}: no hyperparameters for {exp.algo!r} under 'hyperparams'")
        for name, spec in hyper.items():
            _check_entry(name, spec, f"{path}:hyperparams:{exp.algo}")
            space[f"algo:{name}"] = spec
    return space


def sample(trial: optuna.Trial, space: dict[str, dict]) -> tuple[dict, dict]:
    """Sample one point: ``(env_kwargs overrides, algorithm kwargs overrides)``."""
    env_kwargs, algo_kwargs = {}, {}
    for key, spec in space.items():
        kind, name = key.split(":", 1)
        if "choices" in spec:
            value = trial.suggest_categorical(key, spec["choices"])
        elif all(isinstance(spec[k], int) for k in ("low", "high")) and not spec.get("log"):
            value = trial.suggest_int(key, spec["low"], spec["high"], step=spec.get("step", 1))
        else:
            value = trial.suggest_float(
                key,
                float(spec["low"]),
                float(spec["high"]),
                log=bool(spec.get("log")),
                step=spec.get("step"),
            )
        (env_kwargs if kind == "env" else algo_kwargs)[name] = value
    return env_kwargs, algo_kwargs
