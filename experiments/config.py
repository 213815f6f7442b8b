"""Hyperparameters in the RL Zoo format: ``zoo_configs/<algo>.yml``, one entry per experiment.

An entry is keyed by an experiment name and names its env (``env``, our one
addition to the RL Zoo keys) and ``env_kwargs``. ``policy_kwargs`` is a
string as in the RL Zoo; learning rates and clip ranges may be ``lin_<x>``
schedules. Every key, the env name and every env argument are checked
before anything trains, and an error names the culprit.
"""

import inspect
from dataclasses import dataclass, field
from pathlib import Path

import torch
import yaml
from stable_baselines3.common.base_class import BaseAlgorithm

import envs
from experiments.policies import FEATURES_EXTRACTORS
from experiments.registry import get_algo

CONFIG_DIR = Path(__file__).resolve().parent.parent / "zoo_configs"
ZOO_KEYS = {"n_timesteps", "policy", "n_envs", "normalize", "policy_kwargs", "env_kwargs", "env"}
"""Keys that are not algorithm constructor arguments."""
SCHEDULE_KEYS = {"learning_rate", "clip_range", "clip_range_vf"}


class ConfigError(ValueError):
    """A zoo config that cannot be used, with the file, experiment and key at fault."""


@dataclass
class Experiment:
    """One config entry, checked and parsed.

    :param name: the experiment's key in the YAML file.
    :param algo: the algorithm's registry name.
    :param env_id: the registered env it trains on.
    :param env_kwargs: the env's constructor arguments.
    :param n_timesteps: total agent-steps to train.
    :param n_envs: env copies per VecEnv.
    :param policy: SB3 policy name.
    :param normalize: VecNormalize arguments, or None.
    :param algo_kwargs: every other key, for the algorithm's constructor (parsed).
    :param raw: the entry as written, for ``config.yml``.
    """

    name: str
    algo: str
    env_id: str
    env_kwargs: dict
    n_timesteps: int
    n_envs: int
    policy: str
    normalize: dict | None
    algo_kwargs: dict = field(default_factory=dict)
    raw: dict = field(default_factory=dict)


def linear_schedule(initial: float):
    """RL Zoo's ``lin_<x>``: decays linearly from ``initial`` to 0 over training."""

    def schedule(progress_remaining: float) -> float:
        return progress_remaining * initial

    return schedule


def parse_policy_kwargs(text: str, where: str) -> dict:
    """Evaluate an RL Zoo ``policy_kwargs`` string with only ``dict``, ``nn`` and our extractors."""
    namespace = {"__builtins__": {}, "dict": dict, "nn": torch.nn, **FEATURES_EXTRACTORS}
    try:
        value = eval(text, namespace)  # noqa: S307 - restricted namespace, config files only
    except Exception as exc:
        raise ConfigError(f"{where}: policy_kwargs {text!r} cannot be read: {exc}") from None
    if not isinstance(value, dict):
        raise ConfigError(f"{where}: policy_kwargs must evaluate to a dict, got {value!r}")
    return value


def _parse_value(key: str, value, where: str):
    if key in SCHEDULE_KEYS and isinstance(value, str):
        if not value.startswith("lin_"):
            raise ConfigError(f"{where}: {key}={value!r}: schedules are written lin_<number>")
        try:
            return linear_schedule(float(value[4:]))
        except ValueError:
            raise ConfigError(f"{where}: {key}={value!r} is not lin_<number>") from None
    if key == "policy_kwargs" and isinstance(value, str):
        return parse_policy_kwargs(value, where)
    return value


def load_config(algo: str, config_file: Path | None = None) -> dict:
    """Read a whole zoo config file as a mapping of experiment name to entry."""
    path = Path(config_file) if config_file else CONFIG_DIR / f"{algo}.yml"
    if not path.is_file():
        raise ConfigError(f"no config file {path} for algorithm {algo!r}")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path} is not valid YAML: {exc}") from None
    if not isinstance(data, dict) or not all(isinstance(v, dict) for v in data.values()):
        raise ConfigError(f"{path} must map experiment names to mappings of hyperparameters")
    return data


def get_experiment(algo: str, name: str, config_file: Path | None = None) -> Experiment:
    """The checked entry ``name`` of ``zoo_configs/<algo>.yml`` (or ``config_file``)."""
    get_algo(algo)
    data = load_config(algo, config_file)
    if name not in data:
        raise ConfigError(f"experiment {name!r} is not in the {algo} config; known: {sorted(data)}")
    return parse_entry(algo, name, data[name], f"{algo}.yml:{name}")


def parse_entry(algo: str, name: str, raw: dict, where: str) -> Experiment:
    """Check and parse one config entry; ``where`` names it in error messages."""
    algo_class: type[BaseAlgorithm] = get_algo(algo)
    entry = dict(raw)
    allowed = ZOO_KEYS | set(inspect.signature(algo_class.__init__).parameters) - {"self", "env"}
    unknown = sorted(set(entry) - allowed)
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {unknown} for {algo_class.__name__}")
    for required in ("env", "n_timesteps", "policy"):
        if required not in entry:
            raise ConfigError(f"{where}: the key {required!r} is missing")
    env_id, env_kwargs = entry["env"], dict(entry.get("env_kwargs") or {})
    try:
        envs.make(env_id, **env_kwargs).close()
    except ValueError as exc:
        raise ConfigError(f"{where}: {exc}") from None
    normalize = entry.get("normalize", False)
    if isinstance(normalize, str):
        normalize = parse_policy_kwargs(normalize, where)
    n_envs = entry.get("n_envs", 1)
    if not isinstance(n_envs, int) or n_envs < 1:
        raise ConfigError(f"{where}: n_envs={n_envs!r} must be a whole number >= 1")
    algo_kwargs = {
        k: _parse_value(k, v, where)
        for k, v in entry.items()
        if k not in ZOO_KEYS - {"policy_kwargs"}
    }
    return Experiment(
        name=name,
        algo=algo,
        env_id=env_id,
        env_kwargs=env_kwargs,
        n_timesteps=int(float(entry["n_timesteps"])),
        n_envs=n_envs,
        policy=entry["policy"],
        normalize=(normalize if isinstance(normalize, dict) else {}) if normalize else None,
        algo_kwargs=algo_kwargs,
        raw=dict(raw),
    )


def with_overrides(exp: Experiment, overrides: list[str] | None) -> Experiment:
    """The experiment with RL Zoo ``-params key:value`` overrides applied and checked again."""
    if not overrides:
        return exp
    raw = dict(exp.raw)
    for item in overrides:
        key, sep, value = item.partition(":")
        if not sep or not key:
            raise ConfigError(f"-params {item!r} must be written key:value")
        try:
            raw[key] = yaml.safe_load(value)
        except yaml.YAMLError as exc:
            raise ConfigError(f"-params {item!r}: {exc}") from None
    return parse_entry(exp.algo, exp.name, raw, f"{exp.algo}.yml:{exp.name} with -params")
