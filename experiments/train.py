"""Train one experiment of ``zoo_configs/<algo>.yml``, RL Zoo style.

    python -m experiments.train --algo ppo --env nav_circle3_fig6_1 -f logs --seed 0
    python -m experiments.train --algo ddpg --env oa_ddpg_fixed -f logs

Writes ``<folder>/<algo>/<exp>_<N>/``: ``<exp>.zip``, ``<exp>/config.yml``,
``<exp>/args.yml``, ``<exp>/vecnormalize.pkl`` when normalising, ``evaluations.npz``,
monitor CSVs, checkpoints ``rl_model_<steps>_steps.zip``, ``best_model.zip``
and ``train_info.yml`` (wall time, steps). ``-i`` resumes from a saved model
(and its VecNormalize statistics). A run stopped early, by an interruption or by
``--max-wall-time``, also saves an off-policy learner's ``replay_buffer.pkl`` beside
``<exp>.zip`` (a completed one with ``--save-replay-buffer``, the RL Zoo's flag);
``-i <run>/<exp>.zip -n <remaining>`` resumes it with that buffer. SIGTERM (``kill``, the end
of a session) interrupts a run as Ctrl-C does, and so does SIGINT where the shell ignores it
(a background job of a script), so either leaves a run that ``-i`` resumes. ``--surgery -i``
starts from a saved agent that observed fewer entries (:mod:`experiments.surgery`).
"""

import argparse
import platform
import signal
import sys
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import torch
from stable_baselines3.common.callbacks import CheckpointCallback, EvalCallback
from stable_baselines3.common.logger import configure
from stable_baselines3.common.vec_env import VecNormalize

from experiments import cli
from experiments.agents import (
    REPLAY_BUFFER,
    load_model,
    make_run_dir,
    normalizer_path,
    save_model_atomic,
    save_normalizer_atomic,
    save_replay_buffer_atomic,
    saved_spaces,
    write_yaml_atomic,
)
from experiments.callbacks import StopTrainingOnWallTime
from experiments.config import ConfigError, get_experiment, with_overrides
from experiments.paths import ROOT
from experiments.registry import get_algo
from experiments.surgery import transplant
from experiments.vectorize import make_vec_env

EVAL_SEED_OFFSET = 10_000
"""Evaluation during training uses seeds from ``seed + 10_000``: never the training seeds."""


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(
        description=__doc__,
        formatter_class=argparse.RawTextHelpFormatter,
        parents=[cli.experiment_parent(), cli.training_parent()],
    )
    p.add_argument("-f", "--folder", "--log-folder", default="logs", help="where runs are written")
    p.add_argument("-tb", "--tensorboard-log", default="", help="TensorBoard log dir")
    p.add_argument("-i", "--trained-agent", default="", help="model .zip to continue training")
    p.add_argument(
        "--surgery", action="store_true",
        help="with -i: the saved agent observed fewer entries (appended since); start from its "
        "weights, the new entries' at zero, with a fresh optimizer (experiments/surgery.py)",
    )  # fmt: skip
    p.add_argument("--save-freq", type=int, default=200_000, help="checkpoint every N steps")
    p.add_argument(
        "--eval-freq", type=int, default=100_000, help="evaluate every N steps, -1 never"
    )
    p.add_argument("--eval-episodes", type=int, default=20, help="episodes per evaluation")
    p.add_argument(
        "--max-wall-time", type=float, default=0.0,
        help="stop after this many seconds and save for -i to resume (0: no limit)",
    )  # fmt: skip
    p.add_argument(
        "--save-replay-buffer", action="store_true",
        help="save an off-policy replay buffer at the end of a completed run too (RL Zoo)",
    )  # fmt: skip
    p.add_argument("--no-progress", action="store_true", help="hide the progress bar")
    p.add_argument("-v", "--verbose", type=int, default=1, help="SB3 verbosity")
    args = p.parse_args(argv)
    if args.n_timesteps == 0 or args.n_timesteps < -1:
        p.error("--n-timesteps must be positive (or -1 for the config's)")
    cli.check_positive(p, args, "eval_episodes", "num_threads")
    if args.max_wall_time < 0:
        p.error("--max-wall-time must be 0 (no limit) or positive")
    if args.surgery and not args.trained_agent:
        p.error("--surgery needs -i, the saved agent to start from")
    return args


def _resume(args, exp, venv, tb_log):
    """The model of ``-i``, on the new VecEnv, with the config's hyperparameters but the saved
    network (as the RL Zoo's ``_load_pretrained_agent``: a config that continues a run may
    change its learning rate, say, but not its ``policy_kwargs``); spaces that differ only in
    bounds are accepted (the saved bounds are replaced by the env's, so a model survives a
    tightened Box)."""
    saved = saved_spaces(Path(args.trained_agent))
    custom = {}
    for name in ("observation_space", "action_space"):
        old, new = saved[name], getattr(venv, name)
        if getattr(old, "shape", None) == getattr(new, "shape", None) and type(old) is type(new):
            custom[name] = new
    model = load_model(
        args.algo,
        Path(args.trained_agent),
        env=venv,
        tensorboard_log=tb_log,
        verbose=args.verbose,
        custom_objects=custom,
        **{k: v for k, v in exp.algo_kwargs.items() if k != "policy_kwargs"},
    )
    buffer = Path(args.trained_agent).with_name(REPLAY_BUFFER)
    final = Path(args.trained_agent).parent / f"{args.exp}.zip"  # not an earlier checkpoint
    if buffer.is_file() and Path(args.trained_agent) == final:
        model.load_replay_buffer(buffer)
        steps, slots = model.replay_buffer.size(), model.replay_buffer.n_envs
        print(f"resumed with the replay buffer of {buffer} ({steps} steps of {slots} slots)")
    return model


def train(args: argparse.Namespace) -> Path:
    """Run one training; returns the run folder."""
    exp = get_experiment(args.algo, args.exp, args.conf_file)
    exp = with_overrides(exp, args.hyperparams, args.env_kwargs)
    algo_class = get_algo(args.algo)
    torch.set_num_threads(args.num_threads)
    n_timesteps = exp.n_timesteps if args.n_timesteps < 0 else args.n_timesteps
    if args.trained_agent and not Path(args.trained_agent).is_file():
        raise FileNotFoundError(f"no trained agent at {args.trained_agent}")
    if args.surgery and exp.normalize is not None:
        raise ConfigError(f"{exp.name} normalises its observations: --surgery cannot widen them")
    run_dir = make_run_dir(Path(args.folder), args.algo, exp.name)
    params_dir = run_dir / exp.name
    write_yaml_atomic(params_dir / "config.yml", {**exp.raw, "n_timesteps": n_timesteps})
    write_yaml_atomic(params_dir / "args.yml", vars(args))

    venv = make_vec_env(
        exp.env_id, exp.env_kwargs, exp.n_envs, args.seed, args.vec_env_cpus, monitor_dir=run_dir
    )
    eval_env = make_vec_env(exp.env_id, exp.env_kwargs, 1, args.seed + EVAL_SEED_OFFSET)
    if exp.normalize is not None:
        stats = normalizer_path(Path(args.trained_agent)) if args.trained_agent else None
        if stats is not None and stats.is_file():
            venv = VecNormalize.load(str(stats), venv)
        else:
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
    wall_clock = None
    if args.max_wall_time > 0:
        wall_clock = StopTrainingOnWallTime(args.max_wall_time)
        callbacks.append(wall_clock)
    tb_log = args.tensorboard_log or None
    if args.trained_agent and not args.surgery:
        model = _resume(args, exp, venv, tb_log)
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
        if args.surgery:
            transplant(model, Path(args.trained_agent))
    if not tb_log and hasattr(model, "set_logger"):  # SB3 CSV logger: <run>/progress.csv
        model.set_logger(configure(str(run_dir), ["csv", *(["stdout"] if args.verbose else [])]))
    start, stopped_by = time.time(), "an interruption"
    try:
        with interrupted_by_signals():
            model.learn(
                n_timesteps,
                callback=callbacks,
                progress_bar=not args.no_progress,
                tb_log_name=exp.name,
                reset_num_timesteps=not args.trained_agent,
            )
        stopped_by = None
        if wall_clock is not None and wall_clock.reached:
            stopped_by = f"the wall-clock limit of {args.max_wall_time:g} s"
    except BaseException as exc:  # saved below all the same, so that -i can resume it
        stopped_by = f"{type(exc).__name__}: {exc}"
        raise
    finally:
        save_model_atomic(model, run_dir / f"{exp.name}.zip")
        keep_buffer = stopped_by or args.save_replay_buffer
        if keep_buffer and getattr(model, "replay_buffer", None) is not None:
            save_replay_buffer_atomic(model, run_dir / REPLAY_BUFFER)
        if exp.normalize is not None:
            save_normalizer_atomic(venv, params_dir / "vecnormalize.pkl")
        write_yaml_atomic(
            run_dir / "train_info.yml",
            {
                "experiment": exp.name,
                "algo": args.algo,
                "env": exp.env_id,
                "seed": args.seed,
                "n_timesteps": int(model.num_timesteps),
                "wall_time_s": round(time.time() - start, 1),
                "torch_threads": args.num_threads,
                "cpu": platform.processor() or platform.machine(),
                "resumed_from": repo_relative(args.trained_agent),
                **({"surgery": True} if args.surgery else {}),
                "completed": stopped_by is None,
                **({"stopped_by": stopped_by} if stopped_by else {}),
            },
        )
        venv.close()
        eval_env.close()
    return run_dir


@contextmanager
def interrupted_by_signals() -> Iterator[None]:
    """Inside, SIGTERM and SIGINT raise ``KeyboardInterrupt`` (named by the signal), whatever
    handler or ignore flag the process started with; the previous handlers come back after,
    so a second signal during the save that follows acts as it did before. Python lets only
    its main thread set handlers; elsewhere nothing changes."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum: int, frame) -> None:
        raise KeyboardInterrupt(signal.Signals(signum).name)

    previous = {s: signal.signal(s, interrupt) for s in (signal.SIGTERM, signal.SIGINT)}
    try:
        yield
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)


def repo_relative(path: str | None) -> str | None:
    """``path`` relative to the checkout when inside it, so a shipped run's record of what it
    resumed from holds in any clone (reproduce follows it to sum the training time)."""
    if not path:
        return None
    resolved = Path(path).resolve()
    return str(resolved.relative_to(ROOT)) if resolved.is_relative_to(ROOT) else path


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
