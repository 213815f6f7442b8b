"""One command-line vocabulary for train, enjoy, evaluate, tune and reproduce (RL Zoo's names).

Each command builds its parser from these parents, so a flag means the same
thing everywhere:

- ``--algo``, ``--env``/``--exp``, ``-conf``, ``--env-kwargs``: which experiment;
- ``-f``/``--folder``, ``--exp-id``, ``--model``: which trained agent (read);
- ``--stochastic``: the agent samples its actions instead of taking the deterministic ones;
- ``-n``/``--n-timesteps``, ``-params``, ``--num-threads``, ``--vec-env-cpus``: training;
- ``--n-episodes``, ``--seed``: seeded episodes (``--seed`` is always the run's first seed:
  the training seed for train and tune, episode k's ``seed + k`` for evaluate and enjoy).
"""

import argparse
import sys
from pathlib import Path

from experiments.agents import find_agent, load_agent
from experiments.config import ConfigError, Experiment, get_experiment, with_overrides
from experiments.paths import ROOT
from experiments.registry import ALGOS

SHIPPED = ROOT / "results" / "trained_agents"
TEST_SEED = 1_000_000
"""First seed of the tables' test episodes: far from training (0...) and tuning (500_000...)."""


def experiment_parent() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(add_help=False)
    p.add_argument("--algo", default="ppo", choices=sorted(ALGOS), help="algorithm")
    p.add_argument(
        "--env", "--exp", dest="exp", required=True, help="experiment (or env id) in the config"
    )
    p.add_argument("-conf", "--conf-file", default=None, help="config file instead of zoo_configs/")
    p.add_argument(
        "--env-kwargs", nargs="+", default=None, metavar="KEY:VALUE",
        help="override env arguments, e.g. pairs:random",
    )  # fmt: skip
    return p


def agent_parent(default_folder: Path = SHIPPED) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(add_help=False)
    p.add_argument(
        "-f", "--folder", default=str(default_folder),
        help=f"folder of runs <algo>/<exp>_<N>/ (default {default_folder})",
    )  # fmt: skip
    p.add_argument("--exp-id", type=int, default=0, help="run N of <exp>_<N>; 0: the latest")
    p.add_argument("--model", default=None, help="the agent's .zip (instead of -f/--exp-id)")
    return p


def acting_parent() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(add_help=False)
    p.add_argument(
        "--stochastic", action="store_true",
        help="sample the policy's actions, not its deterministic ones (RL Zoo's flag)",
    )  # fmt: skip
    return p


def training_parent() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(add_help=False)
    p.add_argument("-n", "--n-timesteps", type=int, default=-1, help="override n_timesteps")
    p.add_argument("--seed", type=int, default=0, help="random seed of the run")
    p.add_argument(
        "-params", "--hyperparams", nargs="+", default=None, metavar="KEY:VALUE",
        help="override config entries, e.g. n_envs:4 learning_rate:1e-4",
    )  # fmt: skip
    p.add_argument("--num-threads", type=int, default=1, help="torch threads")
    p.add_argument("--vec-env-cpus", type=int, default=0, help="env worker processes")
    return p


def episodes_parent(default_episodes: int) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(add_help=False)
    p.add_argument(
        "--n-episodes", type=int, default=default_episodes, help="seeded episodes to play"
    )
    p.add_argument("--seed", type=int, default=TEST_SEED, help="episode k is seeded seed + k")
    return p


def check_positive(p: argparse.ArgumentParser, args: argparse.Namespace, *names: str) -> None:
    """``p.error`` for any of ``names`` below 1."""
    for name in names:
        if getattr(args, name) < 1:
            p.error(f"--{name.replace('_', '-')} must be at least 1")


def agent_path(args: argparse.Namespace) -> Path:
    """The agent the ``agent_parent`` flags point at."""
    if args.model:
        return Path(args.model)
    return find_agent(Path(args.folder), args.algo, args.exp, args.exp_id)


def analysis_parser(description: str, default_episodes: int) -> argparse.ArgumentParser:
    """The parser of a command that plays one agent's seeded episodes and writes a file."""
    p = argparse.ArgumentParser(
        description=description, formatter_class=argparse.RawTextHelpFormatter,
        parents=[experiment_parent(), agent_parent(), episodes_parent(default_episodes)],
    )  # fmt: skip
    p.add_argument("--out", default=str(ROOT / "results"), help="results folder")
    p.add_argument(
        "--name", default=None,
        help="the written files' name after their prefix (default: the experiment's; give "
        "one when two agents of one experiment are analysed, e.g. a chosen checkpoint)",
    )  # fmt: skip
    return p


def output_name(args: argparse.Namespace, exp: Experiment) -> str:
    """The name an analysis's files carry: ``--name``, else the experiment's."""
    return args.name or exp.name


def experiment_and_agent(args: argparse.Namespace) -> tuple[Experiment, Path, object, object]:
    """The experiment the flags name (env overrides applied) and its agent, with its
    VecNormalize statistics when it trained with them: ``(exp, path, model, normalizer)``.
    Raises ``ConfigError``, ``ValueError`` or ``FileNotFoundError`` naming the problem."""
    exp = with_overrides(get_experiment(args.algo, args.exp, args.conf_file), None, args.env_kwargs)
    path = agent_path(args)
    model, normalizer = load_agent(
        args.algo, path, exp.normalize is not None, exp.env_id, exp.env_kwargs
    )
    return exp, path, model, normalizer


def analysis_agent(
    args: argparse.Namespace, env_id: str | None = None
) -> tuple[Experiment, Path, object, object] | None:
    """:func:`experiment_and_agent` for a command that reads one env: None, after printing
    the problem to stderr, when the flags name no agent it can load or (given ``env_id``)
    an experiment on another env."""
    try:
        exp, path, model, normalizer = experiment_and_agent(args)
        if env_id is not None and exp.env_id != env_id:
            raise ConfigError(f"{exp.name} runs on {exp.env_id}; this analysis reads {env_id}")
    except (ConfigError, ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return None
    return exp, path, model, normalizer
