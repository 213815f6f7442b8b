"""Trained agents in the RL Zoo layout: ``<folder>/<algo>/<exp>_<N>/<exp>.zip`` and friends."""

import os
import re
import tempfile
import zipfile
from pathlib import Path

import yaml
from stable_baselines3.common.base_class import BaseAlgorithm

from experiments.registry import get_algo


def next_run_dir(folder: Path, algo: str, exp: str) -> Path:
    """``<folder>/<algo>/<exp>_<N>`` with N one above the highest run there (RL Zoo's rule)."""
    parent = Path(folder) / algo
    pattern = re.compile(rf"^{re.escape(exp)}_(\d+)$")
    runs = [int(m.group(1)) for p in parent.glob(f"{exp}_*") if (m := pattern.match(p.name))]
    return parent / f"{exp}_{max(runs, default=0) + 1}"


def write_yaml_atomic(path: Path, data) -> None:
    """Write YAML through a temporary file and a rename, so a crash leaves the old file whole."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=path.parent, suffix=".tmp", delete=False) as f:
        yaml.safe_dump(data, f, sort_keys=True)
    os.chmod(f.name, 0o644)
    os.replace(f.name, path)


def save_model_atomic(model: BaseAlgorithm, path: Path) -> None:
    """``model.save`` to a temporary zip beside ``path``, then rename it over ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.tmp.zip")
    model.save(tmp)
    os.replace(tmp, path)


def load_model(algo: str, path: Path, **kwargs) -> BaseAlgorithm:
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
    except (zipfile.BadZipFile, KeyError, ValueError, RuntimeError, EOFError, OSError) as exc:
        raise ValueError(
            f"{path} is not a loadable {algo} model ({type(exc).__name__}: {exc})"
        ) from None
