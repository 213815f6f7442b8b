"""Train one experiment of ``zoo_configs/<algo>.yml``, RL Zoo style.

    python -m experiments.train --algo ppo --env nav_circle3_fig6_1 -f logs --seed 0

Writes ``<folder>/<algo>/<exp>_<N>/``: ``<exp>.zip``, ``<exp>/config.yml``,
``<exp>/args.yml``, ``vecnormalize.pkl`` when normalising, ``evaluations.npz``,
``monitor.csv``, checkpoints ``rl_model_<steps>_steps.zip``, ``best_model.zip``
and ``train_info.yml`` (wall time, steps). ``-i`` resumes from a saved model.
"""

import argparse
import platform
import sys
import time
from pathlib import Path

import torch
from stable_baselines3.common.callbacks import CheckpointCallback, EvalCallback
from stable_baselines3.common.vec_env import VecNormalize

from experiments.agents import load_model, next_run_dir, save_model_atomic, write_yaml_atomic
from experiments.config import ConfigError, get_experiment, with_overrides
from experiments.registry import ALGOS, get_algo
from experiments.vectorize import make_vec_env

EVAL_SEED_OFFSET = 10_000
"""Evaluation during training uses seeds from ``seed + 10_000``: never the training seeds."""


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--algo", default="ppo", choices=sorted(ALGOS), help="algorithm")
    p.add_argument("--env", "--exp", dest="exp", required=True, help="experiment in the config")
    p.add_argument("-f", "--log-folder", default="logs", help="where runs are written")
    p.add_argument("-n", "--n-timesteps", type=int, default=-1, help="override n_timesteps")
    p.add_argument("--seed", type=int, default=0, help="random seed of the run")
    p.add_argument("-tb", "--tensorboard-log", default="", help="TensorBoard log dir")
    p.add_argument("-i", "--trained-agent", default="", help="model .zip to continue training")
    p.add_argument("--save-freq", type=int, default=200_000, help="checkpoint every N steps")
    p.add_argument(
        "--eval-freq", type=int, default=100_000, help="evaluate every N steps, -1 never"
    )
    p.add_argument("--eval-episodes", type=int, default=20, help="episodes per evaluation")
    p.add_argument(
        "-params",
        "--hyperparams",
        nargs="+",
        default=None,
        metavar="KEY:VALUE",
        help="override config entries, e.g. n_envs:4 learning_rate:1e-4",
    )
    p.add_argument("-conf", "--conf-file", default=None, help="config file instead of zoo_configs/")
    p.add_argument("--num-threads", type=int, default=1, help="torch threads")
    p.add_argument("--vec-env-cpus", type=int, default=0, help="env worker processes")
    p.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    p.add_argument("-v", "--verbose", type=int, default=1, help="SB3 verbosity")
    args = p.parse_args(argv)
    for name in ("n_timesteps",):
        if getattr(args, name) == 0 or getattr(args, name) < -1:
            p.error(f"--{name.replace('_', '-')} must be positive (or -1 for the config's)")
    if args.eval_episodes < 1:
        p.error("--eval-episodes must be at least 1")
    return args


def train(args: argparse.Namespace) -> Path:
    """Run one training; returns the run folder."""
    exp = with_overrides(get_experiment(args.algo, args.exp, args.conf_file), args.hyperparams)
    algo_class = get_algo(args.algo)
    torch.set_num_threads(args.num_threads)
    n_timesteps = exp.n_timesteps if args.n_timesteps < 0 else args.n_timesteps
    run_dir = next_run_dir(Path(args.log_folder), args.algo, exp.name)
    run_dir.mkdir(parents=True)
    write_yaml_atomic(run_dir / exp.name / "config.yml", {**exp.raw, "n_timesteps": n_timesteps})
    write_yaml_atomic(run_dir / exp.name / "args.yml", vars(args))

    venv = make_vec_env(
        exp.env_id,
        exp.env_kwargs,
        exp.n_envs,
        args.seed,
        args.vec_env_cpus,
        monitor_file=str(run_dir / "monitor.csv"),
    )
    eval_env = make_vec_env(exp.env_id, exp.env_kwargs, 1, args.seed + EVAL_SEED_OFFSET)
    if exp.normalize is not None:
        venv = VecNormalize(venv, **exp.normalize)
        eval_env = VecNormalize(eval_env, training=False, norm_reward=False, **exp.normalize)
    n_slots = venv.num_envs
    callbacks = []
    if args.save_freq > 0:
        callbacks.append(
            CheckpointCallback(
                max(args.save_freq // n_slots, 1),
                str(run_dir),
                "rl_model",
                save_vecnormalize=exp.normalize is not None,
            )
        )
    if args.eval_freq > 0:
        callbacks.append(
            EvalCallback(
                eval_env,
                n_eval_episodes=args.eval_episodes,
                eval_freq=max(args.eval_freq // n_slots, 1),
                log_path=str(run_dir),
                best_model_save_path=str(run_dir),
                deterministic=True,
                verbose=0,
            )
        )
    tb_log = args.tensorboard_log or None
    if args.trained_agent:
        model = load_model(
            args.algo,
            Path(args.trained_agent),
            env=venv,
            tensorboard_log=tb_log,
            verbose=args.verbose,
        )
        model.set_random_seed(args.seed)
    else:
        model = algo_class(
            exp.policy,
            venv,
            seed=args.seed,
            tensorboard_log=tb_log,
            verbose=args.verbose,
            device="cpu",
            **exp.algo_kwargs,
        )
    start = time.time()
    try:
        model.learn(
            n_timesteps,
            callback=callbacks,
            progress_bar=not args.no_progress,
            tb_log_name=exp.name,
            reset_num_timesteps=not args.trained_agent,
        )
    finally:
        save_model_atomic(model, run_dir / f"{exp.name}.zip")
        if exp.normalize is not None:
            venv.save(str(run_dir / "vecnormalize.pkl"))
        write_yaml_atomic(
            run_dir / "train_info.yml",
            {
                "experiment": exp.name,
                "algo": args.algo,
                "seed": args.seed,
                "n_timesteps": int(model.num_timesteps),
                "wall_time_s": round(time.time() - start, 1),
                "torch_threads": args.num_threads,
                "cpu": platform.processor() or platform.machine(),
                "resumed_from": args.trained_agent or None,
            },
        )
        venv.close()
        eval_env.close()
    return run_dir


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        run_dir = train(args)
    except (ConfigError, ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"saved {run_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
