"""Pick a training run's best checkpoint on validation episodes, as SB3's EvalCallback would.

    python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline \\
        --run logs/ddqn/ct_ddqn_baseline_1 --n-episodes 10 --last 10

EvalCallback evaluates during training and keeps ``best_model.zip``; for runs that
trained without it (seed 002's long episodes made it costly), this evaluates the saved
checkpoints ``rl_model_<steps>_steps.zip`` afterwards, the same way: deterministic
actions on the run's evaluation seeds (its training seed + ``EVAL_SEED_OFFSET``, never
a test seed), scored by one of the env's declared metrics (``--metric``; default its
first). The best is copied to ``<run>/best_model.zip`` and every score written to
``<run>/checkpoint_selection.yml``. Seed 002's paper tested "the best models learned".
"""

import argparse
import shutil
import sys
from pathlib import Path

import yaml

import envs
from experiments import cli
from experiments.agents import load_agent, write_yaml_atomic
from experiments.analysis.transport import checkpoints
from experiments.config import ConfigError, get_experiment, with_overrides
from experiments.evaluate import run_episodes
from experiments.metrics import lookup, summarize
from experiments.train import EVAL_SEED_OFFSET


def score_checkpoints(
    algo: str, exp, run: Path, metric, n_episodes: int, last: int, n_parallel: int = 10
) -> list[dict]:
    """Each of the last ``last`` checkpoints' score on the run's evaluation seeds.

    :param algo: registry name of the algorithm.
    :param exp: the run's experiment (env and its arguments).
    :param run: the run's folder (``train_info.yml`` gives its training seed).
    :param metric: the env's :class:`~envs.core.metrics.Metric` that scores.
    :param n_episodes: validation episodes per checkpoint.
    :param last: how many of the newest checkpoints compete.
    :param n_parallel: env copies stepped together.
    """
    info = yaml.safe_load((run / "train_info.yml").read_text())
    seed = int(info["seed"]) + EVAL_SEED_OFFSET
    found = checkpoints(run, most=10**9)[-last:]
    if not found:
        raise FileNotFoundError(f"no rl_model_<steps>_steps.zip in {run}")
    scores = []
    for steps, path in found:
        model, normalizer = load_agent(algo, path, exp.normalize is not None, exp.env_id,
                                       exp.env_kwargs)  # fmt: skip
        episodes = run_episodes(model, exp.env_id, exp.env_kwargs, n_episodes, seed, n_parallel,
                                normalizer=normalizer)  # fmt: skip
        value = summarize(exp.env_id, metric.name, episodes)["value"]
        scores.append({"steps": steps, "checkpoint": path.name, metric.name: float(value)})
        print(f"{path.name}: {metric.name} {value:.4g}", flush=True)
    return scores


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter,
        parents=[cli.experiment_parent()],
    )  # fmt: skip
    p.add_argument("--run", required=True, help="the training run's folder")
    p.add_argument("-n", "--n-episodes", type=int, default=10, help="episodes per checkpoint")
    p.add_argument("--last", type=int, default=10, help="the newest N checkpoints compete")
    p.add_argument("--metric", default=None, help="the score (default: the env's first metric)")
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    cli.check_positive(p, args, "last")
    run = Path(args.run)
    try:
        exp = with_overrides(get_experiment(args.algo, args.exp, args.conf_file), None,
                             args.env_kwargs)  # fmt: skip
        if not (run / "train_info.yml").is_file():
            raise FileNotFoundError(f"{run} has no train_info.yml: not a training run")
        declared = envs.env_class(exp.env_id).metrics
        metric = lookup(exp.env_id, args.metric) if args.metric else declared[0]
        scores = score_checkpoints(args.algo, exp, run, metric, args.n_episodes, args.last)
    except (ConfigError, ValueError, FileNotFoundError, KeyError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    pick = max if metric.higher_is_better else min
    best = pick(scores, key=lambda s: s[metric.name])
    tmp = run / ".best_model.zip.tmp"
    shutil.copyfile(run / best["checkpoint"], tmp)
    tmp.replace(run / "best_model.zip")
    write_yaml_atomic(run / "checkpoint_selection.yml", {
        "command": "python -m experiments.select_checkpoint " + " ".join(argv or sys.argv[1:]),
        "metric": metric.name, "higher_is_better": metric.higher_is_better,
        "seeds": f"training seed + {EVAL_SEED_OFFSET}, {args.n_episodes} episodes",
        "best": best, "scores": scores,
    })  # fmt: skip
    print(f"best: {best['checkpoint']} ({metric.name} {best[metric.name]:.4g})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
