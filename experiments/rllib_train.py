"""Train a multi-robot experiment with RLlib's PPO, on this machine or a Ray cluster.

    pip install -e ".[rllib]"
    python -m experiments.rllib_train --exp nav_circle3_fig6_1            # a local Ray
    python -m experiments.rllib_train --exp nav_circle3_fig6_1 --address auto   # a cluster

The experiment comes from ``zoo_configs/ppo.yml`` (the same env and env arguments as
SB3's run); its PPO settings are mapped to RLlib's names (:data:`SB3_TO_RLLIB`) and
every robot acts with one shared policy. An experiment with a features extractor
(GridCNN, LaserCNN) trains it in :class:`~experiments.rllib_module.FeaturesExtractorModule`;
the others get RLlib's default MLP of the config's ``net_arch`` (or ``--hidden``). Each
env runner (:class:`~experiments.rllib_runner.CountOnceEnvRunner`, RLlib's multi-agent
runner logging its step counters once per ``sample()``, not at every step) steps
``--envs-per-runner`` env copies (default: the config's ``n_envs``) as one batch, in a
process of ``--torch-threads`` torch threads; these settings are what ``make bench``
measured to matter (``results/bench.json``).
Checkpoints go to ``logs/rllib/<exp>_<N>/``; the run ends with the seeded evaluation of
``experiments.evaluate`` (test seeds, deterministic actions), so an RLlib number and an
SB3 number mean the same thing.

RLlib's ``ParallelPettingZooEnv`` sets neither ``__all__`` flag when, on the last
step, some robots terminate and others are truncated, and then steps the env with no
actions; our envs answer that empty step with five empty dicts, which ends the episode.
"""

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

import gymnasium
import numpy as np
import torch

import envs
from experiments import cli
from experiments.agents import make_run_dir, write_yaml_atomic
from experiments.config import ConfigError, get_experiment, with_overrides
from experiments.evaluate import run_episodes

SB3_TO_RLLIB = {
    "learning_rate": "lr",
    "gamma": "gamma",
    "gae_lambda": "lambda_",
    "clip_range": "clip_param",
    "vf_coef": "vf_loss_coeff",
    "ent_coef": "entropy_coeff",
    "n_epochs": "num_epochs",
    "batch_size": "minibatch_size",
}
"""SB3's PPO argument names and RLlib's for the same settings."""
POLICY = "shared"


def ppo_config(
    exp, env_name: str, n_runners: int, seed: int, envs_per_runner: int = 0,
    hidden: list[int] | None = None,
):  # fmt: skip
    """RLlib's PPOConfig with the experiment's settings, one policy for every robot.

    :param exp: the PPO experiment (``zoo_configs/ppo.yml``).
    :param env_name: the name :func:`register` gave the env.
    :param n_runners: remote env runner processes (0: the driver samples).
    :param seed: seed of the run.
    :param envs_per_runner: env copies each runner steps as one batch (0: the config's
        ``n_envs``, as SB3 steps them).
    :param hidden: MLP sizes of RLlib's default module, for an experiment without a
        features extractor (None: the config's ``net_arch``, else 256, 256).
    """
    from ray.rllib.algorithms.ppo import PPOConfig

    from experiments.rllib_runner import CountOnceEnvRunner

    env = envs.make(exp.env_id, **exp.env_kwargs)
    n_agents = len(env.possible_agents)
    training = {
        SB3_TO_RLLIB[k]: v
        for k, v in exp.algo_kwargs.items()
        if k in SB3_TO_RLLIB and not callable(v)
    }
    n_steps = exp.algo_kwargs.get("n_steps", 128)
    training["train_batch_size_per_learner"] = n_steps * exp.n_envs * n_agents
    return (
        PPOConfig()
        .environment(env_name, env_config={"env_id": exp.env_id, **exp.env_kwargs})
        .env_runners(
            env_runner_cls=CountOnceEnvRunner,
            num_env_runners=n_runners,
            num_envs_per_env_runner=envs_per_runner or exp.n_envs,
            num_cpus_per_env_runner=1,
        )
        .multi_agent(policies={POLICY}, policy_mapping_fn=lambda agent_id, *a, **k: POLICY)
        .rl_module(**module_settings(exp.algo_kwargs.get("policy_kwargs", {}), hidden))
        .training(**training)
        .debugging(seed=seed)
    )


def module_settings(policy_kwargs: dict, hidden: list[int] | None) -> dict:
    """``PPOConfig.rl_module`` arguments for SB3's ``policy_kwargs``: our features extractor
    in :class:`~experiments.rllib_module.FeaturesExtractorModule`, or RLlib's MLP."""
    from ray.rllib.core.rl_module.default_model_config import DefaultModelConfig
    from ray.rllib.core.rl_module.multi_rl_module import MultiRLModuleSpec
    from ray.rllib.core.rl_module.rl_module import RLModuleSpec

    net_arch = policy_kwargs.get("net_arch", [])
    if isinstance(net_arch, dict):  # SB3's separate pi/vf sizes: RLlib shares one
        net_arch = net_arch.get("pi", [])
    if "features_extractor_class" not in policy_kwargs:
        return {"model_config": DefaultModelConfig(fcnet_hiddens=hidden or net_arch or [256, 256])}
    from experiments.rllib_module import FeaturesExtractorModule

    spec = RLModuleSpec(
        module_class=FeaturesExtractorModule,
        model_config={
            "features_extractor_class": policy_kwargs["features_extractor_class"],
            "features_extractor_kwargs": policy_kwargs.get("features_extractor_kwargs", {}),
            "net_arch": list(net_arch),
        },
    )
    return {"rl_module_spec": MultiRLModuleSpec(rl_module_specs={POLICY: spec})}


def register(env_name: str) -> None:
    """Make our PettingZoo envs known to Ray under ``env_name``."""
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv
    from ray.tune.registry import register_env

    def build(config: dict):
        config = dict(config)
        return ParallelPettingZooEnv(envs.make(config.pop("env_id"), **config))

    register_env(env_name, build)


class RLlibAgent:
    """A trained RLlib module seen through SB3's ``predict``, for our seeded evaluation."""

    def __init__(self, module, action_space) -> None:
        self.module, self.action_space = module, action_space

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = torch.as_tensor(np.asarray(observation, dtype=np.float32))
        single = tuple(obs.shape) == tuple(self.module.observation_space.shape)
        with torch.no_grad():
            out = self.module.forward_inference({"obs": obs[None] if single else obs})
        logits = out["action_dist_inputs"]
        if isinstance(self.action_space, gymnasium.spaces.MultiDiscrete):
            parts = torch.split(logits, [int(n) for n in self.action_space.nvec], dim=-1)
            action = torch.stack([part.argmax(dim=-1) for part in parts], dim=-1).numpy()
        elif isinstance(self.action_space, gymnasium.spaces.Discrete):
            action = logits.argmax(dim=-1).numpy()
        else:  # a Gaussian's mean, then its log-std: the mean is the deterministic action
            mean = logits[..., : self.action_space.shape[0]].numpy()
            action = np.clip(mean, self.action_space.low, self.action_space.high)
        return (action[0] if single else action), state


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawTextHelpFormatter,
        parents=[cli.experiment_parent()],
    )  # fmt: skip
    p.set_defaults(algo="ppo")
    p.add_argument(
        "-n", "--n-timesteps", type=int, default=-1, help="agent-steps (default: config's)"
    )
    p.add_argument("--iterations", type=int, default=0, help="stop after N training iterations")
    p.add_argument("--seed", type=int, default=0, help="random seed of the run")
    p.add_argument(
        "--address", default=None, help="a running Ray cluster (e.g. auto); default: local"
    )
    p.add_argument("--num-cpus", type=int, default=None, help="CPUs of a local Ray")
    p.add_argument(
        "--env-runners", type=int, default=0, help="RLlib env runner processes (0: sample here)"
    )
    p.add_argument(
        "--train-batch", type=int, default=0, help="agent-steps per iteration (0: the config's)"
    )
    p.add_argument(
        "--hidden", type=int, nargs="+", default=None,
        help="MLP sizes without a features extractor (default: the config's net_arch)",
    )  # fmt: skip
    p.add_argument(
        "--envs-per-runner", type=int, default=0,
        help="env copies each env runner steps in one batch (0: the config's n_envs)",
    )  # fmt: skip
    p.add_argument(
        "--torch-threads", type=int, default=1,
        help="torch threads of this process (more threads slow sampling on few cores)",
    )  # fmt: skip
    p.add_argument("-f", "--folder", default="logs/rllib", help="where checkpoints are written")
    p.add_argument("--eval-episodes", type=int, default=100, help="seeded test episodes at the end")
    args = p.parse_args(argv)
    try:
        exp = with_overrides(get_experiment("ppo", args.exp, args.conf_file), None, args.env_kwargs)
        if args.envs_per_runner < 0 or args.env_runners < 0 or args.torch_threads < 1:
            raise ValueError(
                "--envs-per-runner and --env-runners must be >= 0, --torch-threads >= 1"
            )
        if not envs.is_multi_agent(exp.env_id):
            raise ValueError(
                f"{exp.env_id} is a single-robot env; use the RL Zoo or experiments.train"
            )
    except (ConfigError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    import ray
    from ray.rllib.algorithms.algorithm import Algorithm

    ray.init(address=args.address, num_cpus=args.num_cpus, include_dashboard=False,
             ignore_reinit_error=True, log_to_driver=False)  # fmt: skip
    env_name = f"swarmzoo_{exp.env_id}"
    register(env_name)
    torch.set_num_threads(args.torch_threads)
    config = ppo_config(
        exp, env_name, args.env_runners, args.seed, args.envs_per_runner, args.hidden
    )
    if args.train_batch:
        config = config.training(
            train_batch_size_per_learner=args.train_batch,
            minibatch_size=min(args.train_batch, config.minibatch_size or args.train_batch),
        )
    algo = config.build_algo()
    budget = exp.n_timesteps if args.n_timesteps < 0 else args.n_timesteps
    run_dir = make_run_dir(Path(args.folder), "ppo", exp.name)
    iteration, steps, result = 0, 0, {}
    start = time.perf_counter()
    while (args.iterations and iteration < args.iterations) or (
        not args.iterations and steps < budget
    ):
        result = algo.train()
        iteration += 1
        steps = env_steps_sampled(result)
        print(f"iteration {iteration}: {steps} env steps", flush=True)
    wall_time = time.perf_counter() - start
    nodes = runner_nodes() if args.address and args.env_runners else None
    checkpoint = run_dir / "checkpoint"
    algo.save_to_path(str(checkpoint.resolve()))
    algo.stop()  # its env runners hold the CPUs the restored algorithm's runners need
    restored = Algorithm.from_checkpoint(str(checkpoint.resolve()))
    probe = envs.make(exp.env_id, **exp.env_kwargs)
    agent = RLlibAgent(restored.get_module(POLICY), probe.action_space(probe.possible_agents[0]))
    episodes = run_episodes(agent, exp.env_id, exp.env_kwargs, args.eval_episodes)
    summary = {m.name: float(np.nan_to_num(_value(exp.env_id, m.name, episodes), nan=-1.0))
               for m in envs.env_class(exp.env_id).metrics}  # fmt: skip
    write_yaml_atomic(run_dir / "train_info.yml", {
        "experiment": exp.name, "engine": "rllib", "iterations": iteration, "env_steps": steps,
        "wall_time_s": round(wall_time, 1), "env_runners": args.env_runners,
        "envs_per_runner": config.num_envs_per_env_runner, "env_runner_nodes": nodes,
        "checkpoint": str(checkpoint), "evaluation": summary, "eval_episodes": args.eval_episodes,
    })  # fmt: skip
    print(json.dumps(summary))
    restored.stop()
    ray.shutdown()
    return 0


def env_steps_sampled(result: dict) -> int:
    """Env steps sampled since the start, from a result of ``Algorithm.train``."""
    key = "num_env_steps_sampled_lifetime"
    return int(result.get(key, 0) or result.get("env_runners", {}).get(key, 0))


def runner_nodes() -> dict[str, int]:
    """Env runners alive on each node of the cluster (node id: count), from Ray's state
    API, which needs the cluster's dashboard (``ray[default]``, as ``ray start`` runs it)."""
    from ray.util.state import list_actors

    actors = list_actors(filters=[("state", "=", "ALIVE")], limit=10_000)
    return dict(Counter(a.node_id for a in actors if a.class_name.endswith("EnvRunner")))


def _value(env_id: str, name: str, episodes: list[dict]) -> float:
    from experiments.metrics import value

    return value(env_id, name, episodes)


if __name__ == "__main__":
    sys.exit(main())
