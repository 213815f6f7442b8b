"""Hyperparameters in the RL Zoo format: ``zoo_configs/<algo>.yml``.

An entry is keyed by a registered env id (RL Zoo's own convention, so the
real ``rl_zoo3`` reads the same file) or by an experiment name; a named
experiment names its env with ``env``, our one addition to the RL Zoo keys.
As in the RL Zoo:

- ``policy`` is an SB3 policy name or a dotted class path;
- ``policy_kwargs`` and ``replay_buffer_kwargs`` may be strings to evaluate or
  mappings; class names inside them, and ``replay_buffer_class``, are resolved by
  :func:`resolve_name` (short names of :data:`NAMES` or dotted paths);
- ``learning_rate``, ``clip_range`` and ``clip_range_vf`` may be ``lin_<x>`` schedules;
- ``noise_type`` (``normal`` or ``ornstein-uhlenbeck``) and ``noise_std`` give DDPG/TD3
  their action noise;
- ``normalize`` asks for ``VecNormalize`` (true, or its arguments);
- YAML anchors and merge keys (``<<: *defaults``) share settings between entries.

Every key, name, the env and its arguments, and whether the algorithm can act
in the env's action space are checked before anything trains; an error names
the file, the entry and the culprit.
"""

import importlib
import inspect
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import stable_baselines3
import torch
import yaml
from gymnasium import spaces
from stable_baselines3 import HerReplayBuffer
from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise

import envs
import experiments
from experiments.algos import NAMED
from experiments.paths import CONFIG_DIR
from experiments.policies import POLICY_CLASSES
from experiments.registry import check_action_space, get_algo

ZOO_KEYS = {
    "n_timesteps", "policy", "n_envs", "normalize", "policy_kwargs", "env_kwargs", "env",
    "noise_type", "noise_std",
}  # fmt: skip
"""Keys that are not algorithm constructor arguments (as they are written)."""
SCHEDULE_KEYS = {"learning_rate", "clip_range", "clip_range_vf"}
CLASS_KEYS = ("_class", "activation_fn")
"""Keys inside ``policy_kwargs`` / ``replay_buffer_kwargs`` whose string values are class names."""
NOISES = {"normal": NormalActionNoise, "ornstein-uhlenbeck": OrnsteinUhlenbeckActionNoise}
NAMES: dict[str, object] = {
    "HerReplayBuffer": HerReplayBuffer,
    "NormalActionNoise": NormalActionNoise,
    "OrnsteinUhlenbeckActionNoise": OrnsteinUhlenbeckActionNoise,
    **POLICY_CLASSES,
    **NAMED,
}
"""Short names a config may use without a dotted path (the RL Zoo's, and ours)."""
EVAL_NAMESPACE = {
    "__builtins__": {},
    "dict": dict,
    "nn": torch.nn,
    "th": torch,
    "torch": torch,
    "stable_baselines3": stable_baselines3,
    "experiments": experiments,
    **NAMES,
}


class ConfigError(ValueError):
    """A zoo config that cannot be used, with the file, experiment and key at fault."""


@dataclass
class Experiment:
    """One config entry, checked and parsed.

    :param name: the entry's key in the YAML file.
    :param algo: the algorithm's registry name.
    :param env_id: the registered env it trains on.
    :param env_kwargs: the env's constructor arguments.
    :param n_timesteps: total agent-steps to train.
    :param n_envs: env copies per VecEnv.
    :param policy: SB3 policy name, or the policy class a dotted name resolved to.
    :param normalize: VecNormalize arguments, or None.
    :param algo_kwargs: every other key, for the algorithm's constructor (parsed).
    :param raw: the entry as written (anchors merged), for ``config.yml``.
    """

    name: str
    algo: str
    env_id: str
    env_kwargs: dict
    n_timesteps: int
    n_envs: int
    policy: str | type
    normalize: dict | None
    algo_kwargs: dict = field(default_factory=dict)
    raw: dict = field(default_factory=dict)


def linear_schedule(initial: float):
    """RL Zoo's ``lin_<x>``: decays linearly from ``initial`` to 0 over training."""

    def schedule(progress_remaining: float) -> float:
        return progress_remaining * initial

    return schedule


def resolve_name(name: str, where: str) -> object:
    """A class (or function) by short name (:data:`NAMES`) or dotted path, as the RL Zoo does."""
    if name in NAMES:
        return NAMES[name]
    module_name, _, attr = name.rpartition(".")
    if not module_name:
        raise ConfigError(f"{where}: unknown name {name!r}; known short names: {sorted(NAMES)}")
    try:
        return getattr(importlib.import_module(module_name), attr)
    except (ImportError, AttributeError) as exc:
        raise ConfigError(f"{where}: {name!r} cannot be imported: {exc}") from None


def _resolve_classes(value: dict, where: str) -> dict:
    out = {}
    for key, item in value.items():
        if isinstance(item, str) and key.endswith(CLASS_KEYS):
            item = resolve_name(item, f"{where}:{key}")
        elif isinstance(item, dict):
            item = _resolve_classes(item, where)
        out[key] = item
    return out


def parse_kwargs(value, key: str, where: str) -> dict:
    """``policy_kwargs``-like value: a string evaluated in a small namespace, or a mapping."""
    if isinstance(value, str):
        try:
            value = eval(value, dict(EVAL_NAMESPACE))  # noqa: S307 - config files only
        except Exception as exc:
            raise ConfigError(f"{where}: {key} {value!r} cannot be read: {exc}") from None
    if not isinstance(value, dict):
        raise ConfigError(f"{where}: {key} must be a dict, got {value!r}")
    return _resolve_classes(value, where)


def parse_policy_kwargs(text, where: str) -> dict:
    """An RL Zoo ``policy_kwargs`` string or mapping, class names resolved."""
    return parse_kwargs(text, "policy_kwargs", where)


def _parse_value(key: str, value, where: str):
    if key in SCHEDULE_KEYS and isinstance(value, str):
        if not value.startswith("lin_"):
            raise ConfigError(f"{where}: {key}={value!r}: schedules are written lin_<number>")
        try:
            return linear_schedule(float(value[4:]))
        except ValueError:
            raise ConfigError(f"{where}: {key}={value!r} is not lin_<number>") from None
    if key in ("policy_kwargs", "replay_buffer_kwargs"):
        return parse_kwargs(value, key, where)
    if key == "replay_buffer_class" and isinstance(value, str):
        return resolve_name(value, f"{where}:{key}")
    if key == "train_freq" and isinstance(value, list):
        return tuple(value)
    return value


def load_config(algo: str, config_file: Path | None = None) -> dict:
    """Read a whole zoo config file as a mapping of entry name to entry (anchors merged)."""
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
    where = f"{Path(config_file).name if config_file else f'{algo}.yml'}:{name}"
    return parse_entry(algo, name, data[name], where)


def _env_spaces(env_id: str, env_kwargs: dict, where: str) -> spaces.Space:
    """Build the env once (checking its arguments) and return its action space."""
    try:
        env = envs.make(env_id, **env_kwargs)
    except ValueError as exc:
        raise ConfigError(f"{where}: {exc}") from None
    try:
        return (
            env.action_space(env.possible_agents[0])
            if envs.is_multi_agent(env_id)
            else (env.action_space)
        )
    finally:
        env.close()


def _action_noise(entry: dict, action_space: spaces.Space, where: str):
    kind, std = entry.get("noise_type"), entry.get("noise_std")
    if kind is None:
        if std is not None:
            raise ConfigError(f"{where}: noise_std is given without noise_type")
        return None
    if kind not in NOISES:
        raise ConfigError(f"{where}: noise_type={kind!r} must be one of {sorted(NOISES)}")
    if not isinstance(action_space, spaces.Box):
        raise ConfigError(f"{where}: action noise needs a Box action space, not {action_space}")
    if not isinstance(std, int | float) or std < 0:
        raise ConfigError(f"{where}: noise_std={std!r} must be a number >= 0")
    n = int(np.prod(action_space.shape))
    return NOISES[kind](mean=np.zeros(n), sigma=float(std) * np.ones(n))


def constructor_arguments(cls: type) -> set[str]:
    """Named constructor arguments of ``cls``, following ``**kwargs`` up the class tree."""
    names: set[str] = set()
    for klass in cls.__mro__:
        if "__init__" not in vars(klass):
            continue
        params = inspect.signature(klass.__init__).parameters.values()
        names |= {p.name for p in params if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)}
        if not any(p.kind is p.VAR_KEYWORD for p in params):
            break
    return names - {"self", "env"}


def parse_entry(algo: str, name: str, raw: dict, where: str) -> Experiment:
    """Check and parse one config entry; ``where`` names it in error messages."""
    algo_class = get_algo(algo)
    entry = dict(raw)
    arguments = constructor_arguments(algo_class)
    allowed = ZOO_KEYS | arguments | set(getattr(algo_class, "gains", {}))
    unknown = sorted(set(entry) - allowed)
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {unknown} for {algo_class.__name__}")
    for required in ("n_timesteps", "policy"):
        if required not in entry:
            raise ConfigError(f"{where}: the key {required!r} is missing")
    env_id = entry.get("env", name)
    if "env" not in entry and name not in envs.registered():
        raise ConfigError(
            f"{where}: the key 'env' is missing (an entry not keyed by an env id names its env)"
        )
    env_kwargs = dict(entry.get("env_kwargs") or {})
    if env_id not in envs.registered():
        raise ConfigError(f"{where}: unknown env {env_id!r}; registered envs: {envs.registered()}")
    action_space = _env_spaces(env_id, env_kwargs, where)
    try:
        check_action_space(algo, action_space, env_id)
    except ValueError as exc:
        raise ConfigError(f"{where}: {exc}") from None
    normalize = entry.get("normalize", False)
    if isinstance(normalize, str):
        normalize = parse_kwargs(normalize, "normalize", where)
    if normalize and not isinstance(normalize, dict):
        normalize = {}
    if isinstance(normalize, dict) and "gamma" in entry:
        normalize = {"gamma": entry["gamma"], **normalize}  # RL Zoo: the algorithm's discount
    n_envs = entry.get("n_envs", 1)
    if not isinstance(n_envs, int) or isinstance(n_envs, bool) or n_envs < 1:
        raise ConfigError(f"{where}: n_envs={n_envs!r} must be a whole number >= 1")
    try:
        n_timesteps = int(float(entry["n_timesteps"]))
    except (TypeError, ValueError):
        raise ConfigError(
            f"{where}: n_timesteps={entry['n_timesteps']!r} is not a number"
        ) from None
    if n_timesteps < 0:
        raise ConfigError(f"{where}: n_timesteps={n_timesteps} must be >= 0")
    policy = entry["policy"]
    own_names = getattr(algo_class, "policy_aliases", {})  # SB3: the algorithm's names win
    if (
        isinstance(policy, str)
        and policy not in own_names
        and (policy in POLICY_CLASSES or "." in policy)
    ):
        policy = resolve_name(policy, f"{where}:policy")
    algo_kwargs = {
        k: _parse_value(k, v, where)
        for k, v in entry.items()
        if k not in ZOO_KEYS - {"policy_kwargs"}
    }
    noise = _action_noise(entry, action_space, where)
    if noise is not None:
        algo_kwargs["action_noise"] = noise
    return Experiment(
        name=name,
        algo=algo,
        env_id=env_id,
        env_kwargs=env_kwargs,
        n_timesteps=n_timesteps,
        n_envs=n_envs,
        policy=policy,
        normalize=normalize if isinstance(normalize, dict) else None,
        algo_kwargs=algo_kwargs,
        raw=dict(raw),
    )


def parse_key_values(items: list[str] | None, flag: str) -> dict:
    """RL Zoo's ``key:value`` command-line pairs, values read as YAML."""
    out = {}
    for item in items or []:
        key, sep, value = item.partition(":")
        if not sep or not key:
            raise ConfigError(f"{flag} {item!r} must be written key:value")
        try:
            out[key] = yaml.safe_load(value)
        except yaml.YAMLError as exc:
            raise ConfigError(f"{flag} {item!r}: {exc}") from None
    return out


def with_overrides(
    exp: Experiment, overrides: list[str] | None, env_overrides: list[str] | None = None
) -> Experiment:
    """The experiment with ``-params key:value`` and ``--env-kwargs key:value`` applied, checked."""
    if not overrides and not env_overrides:
        return exp
    raw = {**exp.raw, **parse_key_values(overrides, "-params")}
    if env_overrides:
        raw["env_kwargs"] = {
            **(raw.get("env_kwargs") or {}),
            **parse_key_values(env_overrides, "--env-kwargs"),
        }
    return parse_entry(exp.algo, exp.name, raw, f"{exp.algo}.yml:{exp.name} with overrides")
