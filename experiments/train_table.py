"""Train every row of a table spec, one after another (the shipped agents' recipe).

    python -m experiments.train_table --table seed004_obstacle_avoidance -f logs
    python -m experiments.train_table --table seed004_obstacle_avoidance_beyond --rows oa_td3_fixed

Each row runs ``experiments.train`` with the row's algorithm, experiment and
config, its own seed 0, the rest of the command line passed through; a row
whose run fails stops the whole, naming it.
"""

import argparse
import sys

from experiments import train
from experiments.table_spec import load_specs


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--table", required=True, help="a spec of experiments/tables/")
    p.add_argument("-f", "--folder", default="logs", help="where runs are written")
    p.add_argument("--rows", nargs="*", default=None, help="only these experiments")
    args, rest = p.parse_known_args(argv)
    try:
        (spec,) = load_specs([args.table])
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    done = set()
    for row in spec.rows:
        key = (row.algo, row.experiment)
        if key in done or (args.rows and row.experiment not in args.rows):
            continue
        done.add(key)
        conf = ["-conf", row.config] if row.config else []
        command = ["--algo", row.algo, "--env", row.experiment, "-f", args.folder, *conf]
        print("train", " ".join(command + rest), flush=True)
        if train.main(command + rest) != 0:
            print(f"error: training {row.experiment} failed", file=sys.stderr)
            return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
