"""A shipped agent's training record, over every run it was resumed from.

Each run writes ``train_info.yml`` beside its model (wall time, steps, seed, and the model it
resumed from with ``-i``). A run resumed in chunks points at earlier runs in ``logs/``, which a
clone does not have; so ``make ship`` also copies the earlier runs' records into the shipped
folder as :data:`CHAIN_FILE`, keyed by the model path each run was resumed from, and
:func:`train_chain` reads them there first (the path may be gone, or hold a newer run).

    python -m experiments.train_records logs/ppo/<exp>_5 results/trained_agents/ppo/<exp>_1
"""

import argparse
import sys
from pathlib import Path

import yaml

from experiments.agents import write_yaml_atomic
from experiments.paths import ROOT

INFO_FILE = "train_info.yml"
CHAIN_FILE = "train_chain.yml"
"""The earlier runs' ``train_info.yml`` records, ``{resumed-from model path: record}``."""


def _read(path: Path) -> dict:
    return yaml.safe_load(path.read_text()) or {}


def earlier_records(run_dir: Path) -> dict[str, dict]:
    """The records of the runs ``run_dir`` resumed from, newest first, as far as they are found.

    A shipped copy wins over the record now at that path: run folders are numbered anew in
    a fresh ``logs/`` (``<exp>_1``, ``<exp>_2``, ...), so the path may hold another run.

    :param run_dir: a run's folder (or a shipped agent's), holding its ``train_info.yml``.
    :return: ``{model path as written in resumed_from: that run's train_info record}``.
    """
    shipped = run_dir / CHAIN_FILE
    copies = _read(shipped) if shipped.is_file() else {}
    records: dict[str, dict] = {}
    parent = _read(run_dir / INFO_FILE).get("resumed_from")
    while parent and parent not in records:
        on_disk = (ROOT / parent).parent / INFO_FILE
        if parent in copies:
            records[parent] = copies[parent]
        elif on_disk.is_file():
            records[parent] = _read(on_disk)
        else:
            break
        parent = records[parent].get("resumed_from")
    return records


def train_chain(agent: Path) -> dict:
    """The agent's ``train_info.yml``, its wall time summed over every run it resumed from.

    :param agent: the model file; its folder holds the record.
    :return: the record with ``total_wall_time_s``, and ``unrecorded_parent`` naming the first
        earlier run whose record is neither on disk nor shipped (``{}`` without a record).
    """
    folder = agent.parent
    if not (folder / INFO_FILE).is_file():
        return {}
    info = _read(folder / INFO_FILE)
    records = earlier_records(folder)
    total = info.get("wall_time_s", 0.0) + sum(r.get("wall_time_s", 0.0) for r in records.values())
    last = list(records.values())[-1] if records else info
    parent = last.get("resumed_from")
    if parent and parent not in records:
        return {**info, "total_wall_time_s": total, "unrecorded_parent": parent}
    return {**info, "total_wall_time_s": total}


def ship_records(run_dir: Path, dest: Path) -> int:
    """Write the earlier runs' records of ``run_dir`` into ``dest`` (atomically).

    :param run_dir: the run being shipped.
    :param dest: the shipped agent's folder.
    :return: how many records were written (none: no file is written).
    """
    records = earlier_records(run_dir)
    if records:
        write_yaml_atomic(dest / CHAIN_FILE, records)
    return len(records)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path, help="the run's folder, holding its train_info.yml")
    parser.add_argument("dest", type=Path, help="the shipped agent's folder")
    args = parser.parse_args(argv)
    if not (args.run / INFO_FILE).is_file():
        parser.error(f"{args.run} has no {INFO_FILE}")
    n = ship_records(args.run, args.dest)
    print(f"{n} earlier run record(s) in {args.dest / CHAIN_FILE}" if n else "no earlier runs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
