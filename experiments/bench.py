"""Speed of the environments beside their raw physics cost and a peer, measured in one run.

    python -m experiments.bench            # writes results/bench.json

What is measured is data (``experiments/benches.yaml``): per env, agent-steps/s on
one core with random actions; the same scene's raw cost (the env's ``raw_step``:
physics plus every sensor ray, no env logic); a peer env measured in the same run;
where ``step``'s time goes (the share of each function it calls, from cProfile);
and the training throughput (agent-steps/s including updates) of the listed
configs (``against``: the ratio to another config measured in the same run), with
PPO's ceiling: the same config on a zero-cost env with the same spaces. Every figure
is the median of ``--rounds`` short runs, ours and the peer's interleaved, so that
load on a shared machine hits both alike.
"""

import argparse
import cProfile
import inspect
import json
import os
import pstats
import statistics
import tempfile
import time
from pathlib import Path

import gymnasium
import torch
import yaml

import envs
from experiments.config import get_experiment, with_overrides
from experiments.paths import ROOT
from experiments.registry import get_algo
from experiments.vectorize import make_vec_env

BENCH_FILE = Path(__file__).resolve().parent / "benches.yaml"


def _peer(name: str):
    """The peers we compare with: MPE simple_spread (mpe2) and Gymnasium's LunarLander."""
    if name == "mpe2 simple_spread_v3 (N=3)":
        from mpe2 import simple_spread_v3

        return simple_spread_v3.parallel_env(N=3), True
    if name == "gymnasium LunarLanderContinuous-v3":
        return gymnasium.make("LunarLanderContinuous-v3"), False
    raise ValueError(f"unknown peer {name!r}")


def _random_actions(space: gymnasium.Space, seed: int, k: int = 997) -> list:
    space.seed(seed)
    return [space.sample() for _ in range(k)]


def agent_steps_per_s(env, multi_agent: bool, seconds: float) -> float:
    """Random-action agent-steps per second (actions drawn beforehand, so both sides pay alike)."""
    if multi_agent:
        env.reset(seed=0)
        pools = {a: _random_actions(env.action_space(a), 0) for a in env.possible_agents}
    else:
        pools = {"robot": _random_actions(env.action_space, 0)}
    steps, episode, k, start = 0, 0, 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        if multi_agent:
            env.reset(seed=episode)
            while env.agents:
                steps += len(env.step({a: pools[a][k % 997] for a in env.agents})[0])
                k += 1
        else:
            env.reset(seed=episode)
            done = False
            while not done:
                _, _, term, trunc, _ = env.step(pools["robot"][k % 997])
                steps, k, done = steps + 1, k + 1, term or trunc
        episode += 1
    return steps / (time.perf_counter() - start)


def raw_agent_steps_per_s(env, n_agents: int, seconds: float) -> float:
    """The scene alone: the env's ``raw_step`` (physics plus every sensor ray)."""
    env.reset(seed=0)
    raw = env.unwrapped.raw_step if hasattr(env, "unwrapped") else env.raw_step
    iterations, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(100):
            raw()
        iterations += 100
    return iterations * n_agents / (time.perf_counter() - start)


STEP_HOOKS = ("_move", "_reward", "_outcomes", "_observe")
"""The env contract's hooks (``envs.core.base``), which ``step_split`` looks through."""


def step_split(env, multi_agent: bool, seconds: float, top: int = 6) -> dict[str, float]:
    """Where the env's ``step`` spends its time: the share of each function ``step`` calls,
    looking through the env contract's hooks (``_move``, ``_reward``, ``_outcomes``,
    ``_observe``: what they call counts, as if ``step`` called it), by cProfile's
    cumulative time on that call edge; the largest ``top`` by name, and ``step itself``
    for the rest (its own lines and the hooks': dict building, bookkeeping). cProfile's
    per-call overhead inflates the many small calls, so read the shares, not the times."""
    profiler = cProfile.Profile()
    profiler.enable()
    agent_steps_per_s(env, multi_agent, seconds)
    profiler.disable()
    table = pstats.Stats(profiler).stats  # (file, line, name) -> (cc, nc, tt, ct, callers)
    step_cls = type(env.unwrapped if hasattr(env, "unwrapped") else env)
    step_key = next(
        key for key in table
        if key[2] == "step" and key[0] == inspect.getsourcefile(step_cls.step)
    )  # fmt: skip
    total = table[step_key][3]
    hooks = {key for key, row in table.items() if key[2] in STEP_HOOKS and step_key in row[4]}
    parents = {step_key, *hooks}
    parts: dict[str, float] = {}
    for key, (*_, callers) in table.items():
        if key in hooks:
            continue
        for parent in parents & callers.keys():
            name = key[2].strip("<>") if key[0] == "~" else f"{Path(key[0]).stem}.{key[2]}"
            parts[name] = parts.get(name, 0.0) + callers[parent][3]
    largest = dict(sorted(parts.items(), key=lambda kv: -kv[1])[:top])
    largest["step itself and smaller calls"] = total - sum(largest.values())
    return {name: round(t / total, 3) for name, t in largest.items()}


class ZeroCostEnv(gymnasium.Env):
    """An env with given spaces that costs nothing: one observation, episodes of fixed length."""

    def __init__(self, observation_space, action_space, episode_length: int) -> None:
        self.observation_space, self.action_space = observation_space, action_space
        self.episode_length, self.t = episode_length, 0
        self._obs = observation_space.sample()

    def reset(self, seed=None, options=None):
        super().reset(seed=seed)
        self.t = 0
        return self._obs, {}

    def step(self, action):
        self.t += 1
        return self._obs, 0.0, False, self.t >= self.episode_length, {}


def train_agent_steps_per_s(exp, venv, rollouts: int = 2) -> float:
    """The algorithm learning on ``venv`` with the experiment's config, after a warm-up."""
    model = get_algo(exp.algo)(exp.policy, venv, seed=0, device="cpu", verbose=0, **exp.algo_kwargs)
    per_rollout = getattr(model, "n_steps", 1000) * venv.num_envs
    warmup = max(per_rollout, int(getattr(model, "learning_starts", 0)) + venv.num_envs)
    model.learn(warmup)
    start = time.perf_counter()
    model.learn(rollouts * per_rollout, reset_num_timesteps=False)
    return rollouts * per_rollout / (time.perf_counter() - start)


def ceiling_venv(exp):
    """A VecEnv of zero-cost envs with the experiment's spaces and as many slots."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    real = make_vec_env(exp.env_id, exp.env_kwargs, exp.n_envs, seed=0)
    obs_space, act_space, slots = real.observation_space, real.action_space, real.num_envs
    real.close()
    length = envs.make(exp.env_id, **exp.env_kwargs)
    steps = getattr(length, "max_steps", None) or getattr(length.unwrapped, "max_steps", 100)
    return DummyVecEnv([lambda: ZeroCostEnv(obs_space, act_space, steps)] * slots)


def sb3_sampling_env_steps_per_s(exp, steps: int = 2000) -> float:
    """SB3's sampling alone: the policy's ``predict`` and the VecEnv's step, no learning."""
    venv = make_vec_env(exp.env_id, exp.env_kwargs, exp.n_envs, seed=0)
    model = get_algo(exp.algo)(exp.policy, venv, seed=0, device="cpu", verbose=0, **exp.algo_kwargs)
    obs = venv.reset()
    start = time.perf_counter()
    for _ in range(steps // exp.n_envs):
        obs, *_ = venv.step(model.predict(obs)[0])
    elapsed = time.perf_counter() - start
    venv.close()
    return (steps // exp.n_envs) * exp.n_envs / elapsed


def job_key(job: dict) -> str:
    """A training job's name in the bench row: the algorithm for a ceiling job, else with its
    config's name or ``label``; an ``against`` names an earlier job of the same env this way."""
    return job["algo"] if job.get("ceiling") else f"{job['algo']} {job.get('label', job['exp'])}"


def bench_env(
    entry: dict, seconds: float, rounds: int, rollouts: int, train_rounds: int = 3
) -> dict:
    env_id, kwargs = entry["env"], entry.get("env_kwargs", {})
    multi = envs.is_multi_agent(env_id)
    env = envs.make(env_id, **kwargs)
    n_agents = len(env.possible_agents) if multi else 1
    peer, peer_multi = _peer(entry["peer"])
    agent_steps_per_s(env, multi, 0.2)  # warm-up: compiled kernels, caches
    agent_steps_per_s(peer, peer_multi, 0.2)
    ours, theirs, raw = [], [], []
    for _ in range(rounds):  # interleaved: load on the machine hits both alike
        ours.append(agent_steps_per_s(env, multi, seconds))
        theirs.append(agent_steps_per_s(peer, peer_multi, seconds))
        raw.append(raw_agent_steps_per_s(env, n_agents, seconds))
    ratios = [a / b for a, b in zip(ours, theirs, strict=True)]
    row = {
        "env": f"{env_id}({', '.join(f'{k}={v}' for k, v in kwargs.items())})",
        "agents": n_agents,
        "agent_steps_per_s": round(statistics.median(ours)),
        "raw_agent_steps_per_s": round(statistics.median(raw)),
        "peer": entry["peer"],
        "peer_agent_steps_per_s": round(statistics.median(theirs)),
        "ratio_to_peer": round(statistics.median(ratios), 2),
        "ratio_to_peer_range": [round(min(ratios), 2), round(max(ratios), 2)],
        "rounds": rounds,
        "step_split": step_split(env, multi, seconds),
        "train": {},
    }
    for job in entry.get("train", []):
        exp = with_overrides(get_experiment(job["algo"], job["exp"]), job.get("params"))
        real, zero = [], []
        for _ in range(train_rounds if job.get("ceiling") else 1):  # interleaved, as above
            venv = make_vec_env(exp.env_id, exp.env_kwargs, exp.n_envs, seed=0)
            real.append(train_agent_steps_per_s(exp, venv, rollouts))
            venv.close()
            if job.get("ceiling"):
                zero.append(train_agent_steps_per_s(exp, ceiling_venv(exp), rollouts))
        key = job_key(job)
        row["train"][key] = round(statistics.median(real))
        if job.get("against"):  # the same algorithm's other config, measured in this run
            peer = row["train"][job["against"]]
            row.setdefault("train_ratio", {})[f"{key} / {job['against']}"] = round(
                row["train"][key] / peer, 2
            )
        if zero:
            row["train"][f"{job['algo']}_zero_cost_env"] = round(statistics.median(zero))
            shares = [a / b for a, b in zip(real, zero, strict=True)]
            row["train_share_of_ceiling"] = round(statistics.median(shares), 2)
            row["train_share_of_ceiling_range"] = [round(min(shares), 2), round(max(shares), 2)]
        if job.get("sampling"):
            row["sampling_env_steps_per_s"] = {"sb3": round(sb3_sampling_env_steps_per_s(exp))}
    if row["train"]:
        row["train_agent_steps_per_s"] = next(iter(row["train"].values()))
    return row


def add_rllib(entries: list[dict], out: Path) -> int:
    """RLlib beside SB3 (``experiments.bench_rllib``), merged into an existing bench file."""
    from experiments.bench_rllib import bench_rllib

    rows = json.loads(out.read_text())
    for entry, row in zip(entries, rows, strict=False):
        for job in entry.get("train", []):
            if job.get("sampling"):
                row["rllib"] = bench_rllib(get_experiment(job["algo"], job["exp"]))
                print(f"{row['env']}: RLlib beside SB3 {json.dumps(row['rllib'])}")
    write_json_atomic(out, rows)
    return 0


def write_json_atomic(out: Path, rows: list) -> None:
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile("w", dir=out.parent, suffix=".tmp", delete=False) as f:
        json.dump(rows, f, indent=2)
        f.write("\n")
    os.chmod(f.name, 0o644)
    os.replace(f.name, out)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--seconds", type=float, default=1.0, help="time per measurement")
    p.add_argument("--rounds", type=int, default=5, help="interleaved measurements per figure")
    p.add_argument("--train-rollouts", type=int, default=2, help="rollouts (or 1000 steps) timed")
    p.add_argument(
        "--train-rounds", type=int, default=3,
        help="interleaved measurements of training and its ceiling",
    )  # fmt: skip
    p.add_argument(
        "--envs", nargs="*", default=None,
        help="only these env ids (their rows replace theirs in --out, the rest are kept)",
    )  # fmt: skip
    p.add_argument("--out", default=str(ROOT / "results" / "bench.json"))
    p.add_argument(
        "--rllib", action="store_true",
        help="only add RLlib beside SB3 to --out (experiments.bench_rllib; the rllib extra)",
    )  # fmt: skip
    args = p.parse_args(argv)
    torch.set_num_threads(1)
    entries = yaml.safe_load(BENCH_FILE.read_text())
    if args.rllib:
        return add_rllib(entries, Path(args.out))
    rows = []
    for entry in entries:
        if args.envs and entry["env"] not in args.envs:
            continue
        row = bench_env(entry, args.seconds, args.rounds, args.train_rollouts, args.train_rounds)
        rows.append(row)
        print(
            f"{row['env']}: {row['agent_steps_per_s']:,} agent-steps/s = {row['ratio_to_peer']} x "
            f"{row['peer']} ({row['peer_agent_steps_per_s']:,}; rounds "
            f"{row['ratio_to_peer_range'][0]}-{row['ratio_to_peer_range'][1]} x), raw scene "
            f"{row['raw_agent_steps_per_s']:,}; training {row['train']}"
        )
    write_json_atomic(Path(args.out), merge_rows(Path(args.out), rows, partial=bool(args.envs)))
    return 0


def merge_rows(out: Path, rows: list[dict], partial: bool = True) -> list[dict]:
    """The rows just measured, in place of the same envs' rows of an existing ``out``.

    A row keeps the old row's ``rllib`` entry: ``--rllib`` measures RLlib beside its own SB3
    in a run of its own, so a new SB3 measurement leaves it valid.

    :param out: the bench file (may not exist yet).
    :param rows: the rows of this run.
    :param partial: whether this run measured only some envs (``--envs``): the other envs'
        rows are kept, in file order; a full run drops the rows of envs no longer benched.
    """
    if not out.exists():
        return rows
    old = {row["env"]: row for row in json.loads(out.read_text())}
    for row in rows:
        if "rllib" in old.get(row["env"], {}) and "rllib" not in row:
            row["rllib"] = old[row["env"]]["rllib"]
    if not partial:
        return rows
    new = {row["env"]: row for row in rows}
    merged = [new.pop(env, row) for env, row in old.items()]
    return merged + list(new.values())


if __name__ == "__main__":
    raise SystemExit(main())
