"""Where the harness finds its data and writes its results, checked out or installed.

Maps, table specs and zoo configs are package data (``envs/core/maps``,
``experiments/tables``, the ``zoo_configs`` package), found wherever the
project is installed. Results (shipped agents, tables, figures) live under
:data:`ROOT`: ``$SWARM_ZOO_ROOT`` if set, else the checkout this file is in,
else the current folder.
"""

import os
from importlib.resources import files
from pathlib import Path

CONFIG_DIR = Path(str(files("zoo_configs")))
"""The RL Zoo configs and search spaces (``zoo_configs/*.yml``)."""
TABLE_DIR = Path(str(files("experiments"))) / "tables"
"""One spec per published table (``experiments/tables/*.yaml``)."""


def _root() -> Path:
    if os.environ.get("SWARM_ZOO_ROOT"):
        return Path(os.environ["SWARM_ZOO_ROOT"]).resolve()
    checkout = Path(__file__).resolve().parent.parent
    if (checkout / "results").is_dir() and (checkout / "pyproject.toml").is_file():
        return checkout
    return Path.cwd()


ROOT = _root()
"""The project folder: results are read from and written to ``ROOT / "results"``."""
