"""Keep a shipped agent small: drop its optimizer's running state when the zip is too large.

SB3 saves the optimizer beside the policy so that ``-i`` resumes training where it stopped.
Adam keeps two running moments per parameter, twice the policy's own size: RecurrentPPO's two
LSTMs make a 7.5 MB zip, 5 MB of it Adam's moments. The repository ships agents of a few MB at
most, so ``make ship`` calls this on every zip it copies: one above ``--max-mb`` is saved again
with the optimizer's state emptied (its settings kept), and it still loads with plain
``<Algo>.load``. Its policy is untouched; training resumed from it restarts Adam's moments.

    python -m experiments.slim_agent --algo ppo_lstm results/trained_agents/ppo_lstm/<run>/<exp>.zip
"""

import argparse
import sys
from operator import attrgetter
from pathlib import Path

import torch

from experiments.agents import load_model, save_model_atomic
from experiments.registry import ALGOS

MAX_MB = 4.0
"""The largest zip shipped as it was trained."""


def slim(algo: str, path: Path, max_mb: float = MAX_MB) -> tuple[float, float]:
    """Drop the optimizer state of the model at ``path`` if the file is above ``max_mb``.

    :param algo: registry name of the algorithm that saved the model.
    :param path: the model's ``.zip``; replaced through a temporary file and a rename.
    :param max_mb: files up to this size (in MB, 1e6 bytes) are left as they are.
    :return: the file's size before and after, in MB.
    """
    before = Path(path).stat().st_size / 1e6
    if before <= max_mb:
        return before, before
    model = load_model(algo, path)
    optimizers = [attrgetter(name)(model) for name in model._get_torch_save_params()[0]]
    optimizers = [o for o in optimizers if isinstance(o, torch.optim.Optimizer)]
    if not optimizers:
        return before, before
    for optimizer in optimizers:
        optimizer.state.clear()
    save_model_atomic(model, Path(path))
    return before, Path(path).stat().st_size / 1e6


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--algo", required=True, choices=sorted(ALGOS), help="the models' algorithm")
    p.add_argument("models", nargs="+", type=Path, help="the .zip files")
    p.add_argument("--max-mb", type=float, default=MAX_MB, help="leave files up to this size")
    args = p.parse_args(argv)
    if args.max_mb < 0:
        p.error(f"--max-mb must be >= 0, got {args.max_mb:g}")
    for path in args.models:
        try:
            before, after = slim(args.algo, path, args.max_mb)
        except (FileNotFoundError, ValueError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        if after < before:
            print(f"{path}: {before:.1f} MB -> {after:.1f} MB (the optimizer's state dropped)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
