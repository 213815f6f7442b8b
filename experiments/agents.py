"""Trained agents in the RL Zoo layout: ``<folder>/<algo>/<exp>_<N>/<exp>.zip`` and friends."""

import os
import pickle
import re
import tempfile
import zipfile
from pathlib import Path

import yaml
from stable_baselines3.common.save_util import load_from_zip_file
from stable_baselines3.common.vec_env import VecNormalize

from experiments.registry import get_algo

CHECKPOINT = re.compile(r"^rl_model_(\d+)_steps$")


def next_run_dir(folder: Path, algo: str, exp: str) -> Path:
    """``<folder>/<algo>/<exp>_<N>`` with N one above the highest run there (RL Zoo's rule)."""
    parent = Path(folder) / algo
    pattern = re.compile(rf"^{re.escape(exp)}_(\d+)$")
    runs = [int(m.group(1)) for p in parent.glob(f"{exp}_*") if (m := pattern.match(p.name))]
    return parent / f"{exp}_{max(runs, default=0) + 1}"


def make_run_dir(folder: Path, algo: str, exp: str) -> Path:
    """Create and return :func:`next_run_dir`'s folder; runs started at the same moment
    each get their own (a folder made by another run meanwhile moves this one up)."""
    while True:
        run_dir = next_run_dir(folder, algo, exp)
        try:
            run_dir.mkdir(parents=True)
        except FileExistsError:
            continue
        return run_dir


def write_text_atomic(path: Path, text: str) -> None:
    """Write text through a temporary file and a rename, so a crash leaves the old file whole."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=path.parent, suffix=".tmp", delete=False) as f:
        f.write(text)
    os.chmod(f.name, 0o644)
    os.replace(f.name, path)


def write_yaml_atomic(path: Path, data) -> None:
    """Write YAML through a temporary file and a rename, so a crash leaves the old file whole."""
    write_text_atomic(path, yaml.safe_dump(data, sort_keys=True))


def find_agent(folder: Path, algo: str, exp: str, exp_id: int = 0) -> Path:
    """``<folder>/<algo>/<exp>_<exp_id>/<exp>.zip``; ``exp_id`` 0 is the latest run."""
    if exp_id == 0:
        exp_id = int(next_run_dir(folder, algo, exp).name.rsplit("_", 1)[1]) - 1
        if exp_id == 0:
            raise FileNotFoundError(f"no run of {exp!r} under {Path(folder) / algo}")
    return Path(folder) / algo / f"{exp}_{exp_id}" / f"{exp}.zip"


def save_model_atomic(model, path: Path) -> None:
    """``model.save`` to a temporary zip beside ``path``, then rename it over ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp.zip")
    model.save(tmp)
    os.replace(tmp, path)


REPLAY_BUFFER = "replay_buffer.pkl"
"""An off-policy run stopped before its end keeps its replay buffer beside its model (the RL
Zoo's --save-replay-buffer), so that ``-i`` resumes with the transitions it had."""


def save_replay_buffer_atomic(model, path: Path) -> None:
    """``model.save_replay_buffer`` to a temporary file beside ``path``, then rename it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp.pkl")
    model.save_replay_buffer(tmp)
    os.replace(tmp, path)


def save_normalizer_atomic(venv: VecNormalize, path: Path) -> None:
    """``VecNormalize.save`` to a temporary file beside ``path``, then rename it over ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    venv.save(str(tmp))
    os.replace(tmp, path)


def load_model(algo: str, path: Path, **kwargs):
    """``<Algo>.load(path)`` with a clear error for a missing or corrupt file.

    :param algo: registry name of the algorithm that saved the model.
    :param path: the model's ``.zip``.
    :param kwargs: passed to ``load`` (``env``, ``device``, ...).
    """
    algo_class = get_algo(algo)
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no trained agent at {path}")
    try:
        return algo_class.load(path, device=kwargs.pop("device", "cpu"), **kwargs)
    except (zipfile.BadZipFile, KeyError, ValueError, RuntimeError, EOFError, OSError,
            AssertionError) as exc:  # fmt: skip
        raise ValueError(
            f"{path} is not a loadable {algo} model ({type(exc).__name__}: {exc})"
        ) from None


def saved_spaces(path: Path) -> dict:
    """The ``observation_space`` and ``action_space`` a model was saved with, read from its
    zip by SB3's ``load_from_zip_file`` without building the model (SB3's ``load`` of a
    model with ``HerReplayBuffer`` asserts an env, whose spaces are what is being checked).

    :param path: the model's ``.zip``.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no trained agent at {path}")
    try:
        data, _, _ = load_from_zip_file(path, device="cpu")
    except (zipfile.BadZipFile, KeyError, ValueError, RuntimeError, EOFError, OSError) as exc:
        raise ValueError(f"{path} is not a loadable model ({type(exc).__name__}: {exc})") from None
    return {name: (data or {}).get(name) for name in ("observation_space", "action_space")}


def normalizer_path(model_path: Path) -> Path:
    """Where train saved the VecNormalize statistics of the model at ``model_path``.

    A checkpoint ``rl_model_<k>_steps.zip`` has ``rl_model_vecnormalize_<k>_steps.pkl``
    beside it; the final model and ``best_model.zip`` use the run's final statistics,
    ``<run>/<exp>/vecnormalize.pkl`` (the RL Zoo's place).
    """
    model_path = Path(model_path)
    match = CHECKPOINT.match(model_path.stem)
    if match:
        return model_path.with_name(f"rl_model_vecnormalize_{match.group(1)}_steps.pkl")
    run = model_path.parent
    info = run / "train_info.yml"
    exp = yaml.safe_load(info.read_text()).get("experiment") if info.is_file() else model_path.stem
    return run / str(exp) / "vecnormalize.pkl"


def load_normalizer(model_path: Path) -> VecNormalize | None:
    """The model's VecNormalize statistics for evaluation (frozen, rewards raw), if it has any."""
    path = normalizer_path(model_path)
    if not path.is_file():
        return None
    # VecNormalize.load needs a VecEnv to attach to; evaluation has none, and the
    # statistics are all it needs, so the pickle is read as VecNormalize.load reads it.
    try:
        with path.open("rb") as f:
            normalizer = pickle.load(f)
    except (pickle.UnpicklingError, EOFError, AttributeError, ImportError) as exc:
        raise ValueError(f"{path} is not a loadable VecNormalize ({exc})") from None
    normalizer.training, normalizer.norm_reward = False, False
    return normalizer


def load_agent(algo: str, path: Path, normalized: bool, env_id: str | None = None,
               env_kwargs: dict | None = None):  # fmt: skip
    """A trained agent and its VecNormalize statistics, refusing a half-shipped one.

    :param algo: registry name of the algorithm that saved it.
    :param path: the model's ``.zip``.
    :param normalized: whether its config trains with ``normalize``; then the statistics
        must be found, or the agent would be evaluated on raw observations without error.
    :param env_id: its env, for models SB3 cannot load without one (HER's replay buffer).
    :param env_kwargs: that env's arguments.
    :return: ``(model, normalizer or None)``.
    """
    try:
        model = load_model(algo, path)
    except ValueError as exc:
        if "HerReplayBuffer" not in str(exc) or env_id is None:
            raise
        from experiments.vectorize import make_vec_env

        model = load_model(algo, path, env=make_vec_env(env_id, env_kwargs, 1))
    normalizer = load_normalizer(path)
    if normalized and normalizer is None:
        raise FileNotFoundError(
            f"{path} was trained with VecNormalize but {normalizer_path(path)} is missing"
        )
    return model, normalizer
