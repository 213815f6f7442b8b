"""Optuna tuning of an experiment's reward weights and/or hyperparameters.

    python -m experiments.tune --exp nav_circle3_fig6_1 --n-trials 40 --n-timesteps 200000
    python -m experiments.tune --exp nav_circle3_fig6_1 --report      # best config + figures

The objective is one of the metrics the env declares (``--objective success``,
optionally a second one for a multi-objective study), in the direction the env
declares, measured on seeded episodes that are neither training nor test seeds,
never the return. Several workers (``--n-jobs``
processes here, or commands on other machines) given the same ``--storage``
and ``--study-name`` share one study; on an RDB storage a worker that dies
is found by its missing heartbeat and its trial re-queued.
"""

import argparse
import math
import multiprocessing
import os
import socket
import sys
import warnings
from pathlib import Path

import optuna
import sqlalchemy
import torch
from optuna.storages import RDBStorage, RetryHeartbeatStaleTrialCallback
from optuna.storages.journal import JournalFileBackend, JournalStorage
from optuna.trial import TrialState

import envs
from experiments import cli
from experiments.agents import write_yaml_atomic
from experiments.config import ConfigError, Experiment, get_experiment, with_overrides
from experiments.evaluate import run_episodes
from experiments.figures import save_figure_atomic
from experiments.metrics import lookup
from experiments.metrics import value as metric_value
from experiments.paths import ROOT
from experiments.registry import get_algo
from experiments.search_space import TUNE_MODES, load_search_space, sample
from experiments.vectorize import make_vec_env

OUT_DIR = ROOT / "results" / "optuna"
TUNE_SEED = 500_000
"""First seed of the tuning episodes: neither training (0...) nor test (1_000_000...) seeds."""
FINISHED = (TrialState.COMPLETE, TrialState.PRUNED)
warnings.filterwarnings("ignore", category=optuna.exceptions.ExperimentalWarning)
warnings.filterwarnings("ignore", category=FutureWarning, module="optuna")


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(
        description=__doc__,
        formatter_class=argparse.RawTextHelpFormatter,
        parents=[cli.experiment_parent(), cli.training_parent()],
    )
    p.set_defaults(n_timesteps=200_000)
    p.add_argument("--n-trials", type=int, default=40, help="trials this command runs")
    p.add_argument(
        "--storage",
        default=None,
        help="SQLAlchemy URL or a .log journal file (default: SQLite in results/optuna/)",
    )
    p.add_argument("--study-name", default=None, help="default: <exp>_<tune>")
    p.add_argument("--sampler", default="tpe", choices=["tpe", "random", "nsga2"])
    p.add_argument("--pruner", default="median", choices=["median", "halving", "none"])
    p.add_argument("--n-jobs", type=int, default=1, help="worker processes")
    p.add_argument("--n-evaluations", type=int, default=4, help="evaluations per trial (pruning)")
    p.add_argument("--eval-episodes", type=int, default=50, help="episodes per evaluation")
    p.add_argument("--tune", default="rewards", choices=TUNE_MODES)
    p.add_argument("--objective", nargs="+", default=["success"], help="metric(s) the env declares")
    p.add_argument(
        "--max-total-trials",
        type=int,
        default=None,
        help="stop once the study holds this many finished trials",
    )
    p.add_argument("--search-space", default=None, help="search space YAML")
    p.add_argument("--heartbeat-interval", type=int, default=60, help="seconds (RDB storages)")
    p.add_argument("--grace-period", type=int, default=180, help="seconds before a trial is stale")
    p.add_argument("--report", action="store_true", help="only write the report of the study")
    p.add_argument("--out", default=str(OUT_DIR), help="folder of the report")
    args = p.parse_args(argv)
    if len(args.objective) > 2 or len(set(args.objective)) != len(args.objective):
        p.error("--objective takes one metric, or two different ones")
    for name in ("n_trials", "n_timesteps", "n_jobs", "n_evaluations", "eval_episodes"):
        if getattr(args, name) < 1:
            p.error(f"--{name.replace('_', '-')} must be at least 1")
    args.study_name = args.study_name or f"{args.exp}_{args.tune}"
    args.storage = args.storage or f"sqlite:///{Path(args.out) / args.study_name}.db"
    return args


def make_storage(
    url: str, heartbeat_interval: int, grace_period: int
) -> optuna.storages.BaseStorage:
    """RDB storage with heartbeats (a dead worker's trial is re-queued), or a journal file."""
    if url.endswith(".log"):
        Path(url).parent.mkdir(parents=True, exist_ok=True)
        return JournalStorage(JournalFileBackend(url))  # optuna 5: no heartbeat for journals
    if url.startswith("sqlite:///"):
        Path(url[len("sqlite:///") :]).parent.mkdir(parents=True, exist_ok=True)
    engine_kwargs = {"connect_args": {"timeout": 60}} if url.startswith("sqlite") else {}
    storage = RDBStorage(
        url,
        engine_kwargs=engine_kwargs,
        heartbeat_interval=heartbeat_interval,
        grace_period=grace_period,
        heartbeat_stale_trial_callback=RetryHeartbeatStaleTrialCallback(max_retry=3),
    )
    if url.startswith("sqlite"):
        lock_sqlite_transactions(storage.engine)
    return storage


def lock_sqlite_transactions(engine: sqlalchemy.engine.Engine) -> None:
    """Start every SQLite transaction with ``BEGIN IMMEDIATE``, so that a read-then-write is atomic.

    SQLite ignores the ``SELECT ... FOR UPDATE`` with which optuna's RDB storage claims a
    waiting trial, and pysqlite begins transactions lazily: two workers both read an
    enqueued trial as WAITING and both run it ("Cannot tell a COMPLETE trial"; optuna
    issue #4002; seen again with optuna 5.0). Taking SQLite's write lock at BEGIN
    serialises the claims. This is SQLAlchemy's documented pysqlite recipe.
    """

    @sqlalchemy.event.listens_for(engine, "connect")
    def _no_pysqlite_begin(dbapi_connection, _record) -> None:
        dbapi_connection.isolation_level = None  # SQLAlchemy emits BEGIN, not pysqlite

    @sqlalchemy.event.listens_for(engine, "begin")
    def _begin_immediate(connection) -> None:
        connection.exec_driver_sql("BEGIN IMMEDIATE")

    engine.dispose()  # connections opened before the listeners are dropped


def make_sampler(name: str, seed: int) -> optuna.samplers.BaseSampler:
    if name == "random":
        return optuna.samplers.RandomSampler(seed=seed)
    if name == "nsga2":
        return optuna.samplers.NSGAIISampler(seed=seed)
    return optuna.samplers.TPESampler(seed=seed, n_startup_trials=8, multivariate=True)


def make_pruner(name: str, n_evaluations: int) -> optuna.pruners.BasePruner:
    if name == "median":
        return optuna.pruners.MedianPruner(n_startup_trials=5, n_warmup_steps=n_evaluations // 2)
    if name == "halving":
        return optuna.pruners.SuccessiveHalvingPruner()
    return optuna.pruners.NopPruner()


def direction(env_id: str, name: str) -> str:
    """``maximize`` or ``minimize``, as the env declares the metric."""
    return "maximize" if lookup(env_id, name).higher_is_better else "minimize"


def metric_values(env_id: str, episodes: list[dict]) -> dict[str, float]:
    """Every metric the env declares over ``episodes``; undefined ones (a mean time with no
    arrivals) count as the worst value, so a trial is never lost to a NaN."""
    out = {}
    for metric in envs.env_class(env_id).metrics:
        v = metric_value(env_id, metric.name, episodes)
        out[metric.name] = (
            v if not math.isnan(v) else (-math.inf if metric.higher_is_better else math.inf)
        )
    return out


class Objective:
    """Train at a fixed budget with sampled weights, report evaluations, return the metric(s)."""

    def __init__(self, exp: Experiment, space: dict, args: argparse.Namespace) -> None:
        self.exp, self.space, self.args = exp, space, args

    def __call__(self, trial: optuna.Trial) -> float | tuple[float, float]:
        exp, args = self.exp, self.args
        env_over, algo_over = sample(trial, self.space)
        env_kwargs = {**exp.env_kwargs, **env_over}
        trial.set_user_attr("worker", f"{socket.gethostname()}:{os.getpid()}")
        venv = make_vec_env(exp.env_id, env_kwargs, exp.n_envs, args.seed, args.vec_env_cpus)
        try:
            model = get_algo(exp.algo)(
                exp.policy,
                venv,
                seed=args.seed,
                device="cpu",
                verbose=0,
                **{**exp.algo_kwargs, **algo_over},
            )
            chunk = max(args.n_timesteps // args.n_evaluations, 1)
            for k in range(args.n_evaluations):
                model.learn(chunk, reset_num_timesteps=k == 0)
                if not all(torch.isfinite(p).all() for p in model.policy.parameters()):
                    raise FloatingPointError("the policy's weights became NaN or infinite")
                episodes = run_episodes(
                    model, exp.env_id, env_kwargs, args.eval_episodes, TUNE_SEED
                )
                values = metric_values(exp.env_id, episodes)
                if len(args.objective) == 1:
                    trial.report(values[args.objective[0]], k)
                    if "reference" not in trial.user_attrs and trial.should_prune():
                        raise optuna.TrialPruned()
        finally:
            venv.close()
        for name, value in values.items():
            trial.set_user_attr(name, value)
        result = tuple(values[name] for name in args.objective)
        return result[0] if len(result) == 1 else result


def run_worker(args: argparse.Namespace, worker: int, n_trials: int) -> None:
    """One worker: load the study and run ``n_trials`` trials (fewer if the cap is reached)."""
    torch.set_num_threads(args.num_threads)
    exp = load_experiment(args)
    space = load_search_space(exp, args.tune, args.search_space)
    storage = make_storage(args.storage, args.heartbeat_interval, args.grace_period)
    study = optuna.load_study(
        study_name=args.study_name,
        storage=storage,
        sampler=make_sampler(args.sampler, args.seed + worker),
        pruner=make_pruner(args.pruner, args.n_evaluations),
    )
    callbacks = []
    if args.max_total_trials:
        if len(study.get_trials(deepcopy=False, states=FINISHED)) >= args.max_total_trials:
            return
        callbacks.append(optuna.study.MaxTrialsCallback(args.max_total_trials, states=FINISHED))
    study.optimize(
        Objective(exp, space, args),
        n_trials=n_trials,
        catch=(Exception,),
        callbacks=callbacks,
        gc_after_trial=True,
    )


def load_experiment(args: argparse.Namespace) -> Experiment:
    """The experiment to tune, with the command line's overrides, every objective checked."""
    exp = get_experiment(args.algo, args.exp, args.conf_file)
    exp = with_overrides(exp, args.hyperparams, args.env_kwargs)
    for name in args.objective:
        lookup(exp.env_id, name)
    return exp


def enqueue_reference(study: optuna.Study, exp: Experiment, space: dict) -> None:
    """Queue the experiment's own values (e.g. the paper's weights) once, as a reference trial."""
    defaults = envs.default_arguments(exp.env_id)
    params = {}
    for key, spec in space.items():
        kind, name = key.split(":", 1)
        if kind == "env":
            current = exp.env_kwargs.get(name, defaults[name])
        else:
            current = exp.algo_kwargs.get(name)
        inside = (
            current in spec["choices"]
            if "choices" in spec
            else (isinstance(current, int | float) and spec["low"] <= current <= spec["high"])
        )
        if not inside:
            return  # the reference lies outside the search space: nothing to queue
        params[key] = current
    queued = (
        t.system_attrs.get("fixed_params", t.params) for t in study.get_trials(deepcopy=False)
    )
    if params not in queued:
        study.enqueue_trial(params, user_attrs={"reference": "the experiment's own values"})


def create_study(args: argparse.Namespace) -> tuple[optuna.Study, Experiment]:
    """Check everything, then create (or load) the study; errors come before any trial."""
    exp = load_experiment(args)
    space = load_search_space(exp, args.tune, args.search_space)
    storage = make_storage(args.storage, args.heartbeat_interval, args.grace_period)
    directions = [direction(exp.env_id, name) for name in args.objective]
    study = optuna.create_study(
        study_name=args.study_name, storage=storage, directions=directions, load_if_exists=True
    )
    if [d.name.lower() for d in study.directions] != directions:
        raise ConfigError(
            f"study {args.study_name!r} exists with other objectives; choose another --study-name"
        )
    if not args.report:
        enqueue_reference(study, exp, space)
    for key, value in {
        "experiment": exp.name,
        "algo": exp.algo,
        "tune": args.tune,
        "n_timesteps": args.n_timesteps,
        "objective": args.objective,
    }.items():
        study.set_user_attr(key, value)
    return study, exp


def write_report(study: optuna.Study, exp: Experiment, out: Path, storage_url: str) -> Path | None:
    """Best config (RL Zoo YAML), figures, and how to watch the study live."""
    import optuna.visualization.matplotlib as ovm
    from optuna.importance import PedAnovaImportanceEvaluator

    complete = study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    print(f"study {study.study_name}: {len(study.trials)} trials, {len(complete)} complete")
    print(f"watch it live: optuna-dashboard {storage_url}   (pip install -e '.[dashboard]')")
    if not complete:
        return None
    objectives = study.user_attrs.get("objective", ["success"])
    if len(study.directions) == 1:
        best = study.best_trial
    else:
        sign = 1 if study.directions[0] == optuna.study.StudyDirection.MAXIMIZE else -1
        best = max(study.best_trials, key=lambda t: sign * t.values[0])
    env_kwargs = dict(exp.env_kwargs)
    entry = dict(exp.raw)
    for key, value in best.params.items():
        kind, name = key.split(":", 1)
        if kind == "env":
            env_kwargs[name] = value
        else:
            entry[name] = value
    entry["env_kwargs"] = env_kwargs
    entry["n_timesteps"] = exp.n_timesteps  # the experiment's full budget, not the tuning one
    path = out / f"{study.study_name}_best.yml"
    mode = study.user_attrs.get("tune", "rewards")  # a reward study's entry keeps the old name
    write_yaml_atomic(
        path, {exp.name + ("_tuned" if mode == "rewards" else f"_{mode}_tuned"): entry}
    )
    if len(study.directions) == 2:
        print("Pareto front (" + ", ".join(objectives) + "):")
        for t in sorted(study.best_trials, key=lambda t: t.values):
            print(f"  trial {t.number}: {t.values}")
    print(f"best trial {best.number}: {dict(zip(objectives, best.values, strict=True))}")
    print(f"  params {best.params}\n  config {path}")

    targets = (
        [(None, objectives[0])]
        if len(study.directions) == 1
        else [(lambda t, i=i: t.values[i], name) for i, name in enumerate(objectives)]
    )
    figures = {}
    for target, name in targets:
        figures[f"history_{name}"] = ovm.plot_optimization_history(
            study, target=target, target_name=name
        )
        if len(complete) >= 2:
            figures[f"importances_{name}"] = ovm.plot_param_importances(
                study, target=target, target_name=name, evaluator=PedAnovaImportanceEvaluator()
            )
            figures[f"parallel_{name}"] = ovm.plot_parallel_coordinate(
                study, target=target, target_name=name
            )
    if len(study.directions) == 2:
        figures["pareto_front"] = ovm.plot_pareto_front(study, target_names=objectives)
    for key, ax in figures.items():
        fig = ax.figure if hasattr(ax, "figure") else ax.flat[0].figure
        fig.set_size_inches(9, 5)
        fig.tight_layout()
        save_figure_atomic(fig, out / f"{study.study_name}_{key}.png")
    return path


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        study, exp = create_study(args)
    except (ConfigError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    if not args.report:
        shares = [
            args.n_trials // args.n_jobs + (k < args.n_trials % args.n_jobs)
            for k in range(args.n_jobs)
        ]
        if args.n_jobs == 1:
            run_worker(args, 0, args.n_trials)
        else:
            ctx = multiprocessing.get_context("spawn")
            workers = [
                ctx.Process(target=run_worker, args=(args, k, n)) for k, n in enumerate(shares) if n
            ]
            for w in workers:
                w.start()
            for w in workers:
                w.join()
    storage = make_storage(args.storage, args.heartbeat_interval, args.grace_period)
    study = optuna.load_study(study_name=args.study_name, storage=storage)
    write_report(study, exp, Path(args.out), args.storage)
    return 0


if __name__ == "__main__":
    sys.exit(main())
