"""RLlib beside SB3 on one experiment, measured in one process (``make bench``, with the
``rllib`` extra; ``python -m experiments.bench --rllib``).

Every rate is in env-steps/s: one step of one env copy, all its robots. SB3's sampling
is the policy's ``predict`` and the VecEnv's step (``experiments.bench``); RLlib's is an
env runner's ``sample``, its PPO module exploring, each runner stepping the config's
``n_envs`` copies as one batch (``experiments.rllib_train``) with one torch thread.
Training is the whole loop, sampling and updates, of the config's PPO in both
libraries. SB3's and RLlib's sampling are measured in turns, ``rounds`` times, so that
load on the machine hits both alike. The scaling figure is RLlib's sampling with one
and with two remote env runners (one CPU each) on a local Ray.
"""

import statistics
import time

import envs
from experiments import rllib_train
from experiments.bench import sb3_sampling_env_steps_per_s, train_agent_steps_per_s
from experiments.vectorize import make_vec_env


def _algo(exp, n_runners: int):
    env_name = f"swarmzoo_{exp.env_id}"
    rllib_train.register(env_name)
    return rllib_train.ppo_config(exp, env_name, n_runners, seed=0).build_algo()


def rllib_sampling_env_steps_per_s(algo, n_runners: int, steps: int) -> float:
    """Env-steps/s of ``steps`` env steps per runner, the runners sampling in parallel
    (0: the driver's own env runner)."""

    def sample(runner) -> int:
        return sum(episode.env_steps() for episode in runner.sample(num_timesteps=steps))

    start = time.perf_counter()
    if n_runners:
        total = sum(algo.env_runner_group.foreach_env_runner(sample, local_env_runner=False))
    else:
        total = sample(algo.env_runner)
    return total / (time.perf_counter() - start)


def rllib_train_env_steps_per_s(algo, iterations: int) -> float:
    """Env-steps/s of ``iterations`` of ``algo.train()`` (sampling and PPO's update)."""
    before = rllib_train.env_steps_sampled(algo.train())
    start = time.perf_counter()
    for _ in range(iterations):
        after = rllib_train.env_steps_sampled(algo.train())
    return (after - before) / (time.perf_counter() - start)


def bench_rllib(exp, rounds: int = 3, steps: int = 3000, iterations: int = 2) -> dict:
    """SB3's and RLlib's sampling and training, and RLlib's scaling over env runners.

    :param exp: a multi-robot PPO experiment (``zoo_configs/ppo.yml``).
    :param rounds: measurements of each sampling rate (the median is reported).
    :param steps: env steps per sampling measurement (per runner for the scaling).
    :param iterations: training iterations timed, after one warm-up iteration.
    """
    import ray

    n_agents = len(envs.make(exp.env_id, **exp.env_kwargs).possible_agents)
    ray.init(num_cpus=2, include_dashboard=False, ignore_reinit_error=True, log_to_driver=False)
    try:
        algo = _algo(exp, 0)
        sb3_sampling_env_steps_per_s(exp, 200)  # warm-up of both sides
        rllib_sampling_env_steps_per_s(algo, 0, 200)
        sb3, rllib = [], []
        for _ in range(rounds):
            sb3.append(sb3_sampling_env_steps_per_s(exp, steps))
            rllib.append(rllib_sampling_env_steps_per_s(algo, 0, steps))
        venv = make_vec_env(exp.env_id, exp.env_kwargs, exp.n_envs, seed=0)
        sb3_train = train_agent_steps_per_s(exp, venv) / n_agents  # SB3 counts robot slots
        venv.close()
        rllib_train_rate = rllib_train_env_steps_per_s(algo, iterations)
        algo.stop()
        scaling = {}
        for n_runners in (1, 2):
            algo = _algo(exp, n_runners)
            rllib_sampling_env_steps_per_s(algo, n_runners, 200)
            scaling[n_runners] = statistics.median(
                rllib_sampling_env_steps_per_s(algo, n_runners, steps) for _ in range(rounds)
            )
            algo.stop()
    finally:
        ray.shutdown()
    ratios = [r / s for r, s in zip(rllib, sb3, strict=True)]
    return {
        "experiment": exp.name,
        "unit": "env-steps/s (one step of one env copy, all its robots)",
        "envs_per_runner": exp.n_envs,
        "sampling": {
            "sb3": round(statistics.median(sb3)),
            "rllib": round(statistics.median(rllib)),
        },
        "sampling_rllib_over_sb3": round(statistics.median(ratios), 2),
        "sampling_rllib_over_sb3_range": [round(min(ratios), 2), round(max(ratios), 2)],
        "training": {"sb3": round(sb3_train), "rllib": round(rllib_train_rate)},
        "training_rllib_over_sb3": round(rllib_train_rate / sb3_train, 2),
        "rllib_sampling_by_env_runners": {k: round(v) for k, v in scaling.items()},
        "rllib_two_runners_over_one": round(scaling[2] / scaling[1], 2),
    }
