"""Why does a transport learner stand still, or move? Numbers for issue 15's diagnosis.

    python -m experiments.analysis.transport --algo dqn --env ct_dqn_baseline \\
        --model results/trained_agents/dqn/ct_dqn_baseline_1/ct_dqn_baseline.zip \\
        [--run logs/dqn/ct_dqn_baseline_1]

Five measurements on seed 002's env, written to
``results/tables/transport_diagnosis_<experiment>.md`` (another agent than the first run's
final model: ``transport_diagnosis_<run folder>_<file>.md``):

- *exploration reach*: how far the object moves in an episode, and how much of that
  towards the goal, under uniform random actions, random actions held 1-100 ticks, and
  the agent's epsilon-greedy policy at a few epsilons;
- *held actions*: what the team earns over 100 ticks from rest when every robot holds
  one of the 9 actions, and when each robot holds the action its role asks for (the
  wheels towards ``v_max cos(goal angle)``: the rear robot forwards, the front one back);
- *Q-values at the start state*: per robot, the spread (max - min) of the agent's 9
  Q-values, their mean, and its greedy action; with ``--run``, at every checkpoint of
  that training run (``rl_model_<steps>_steps.zip``) as well;
- *action gaps*: along the agent's greedy test episode, the gap between each robot's best
  and second-best Q-value beside the best one's size, and how often the greedy action
  changes from one tick to the next;
- *the discount*: per gamma, the horizon ``1 / (1 - gamma)`` and what arriving 100 ticks
  earlier is worth at the start, for an episode of the scripted team's length;
- *training by tenths*: with the agent's training log (``monitor.csv`` in its folder or in
  ``--run``), per tenth of the training episodes the share that arrived, their length and
  the team's reward a tick. Under the paper's reward (``-2 + cos(alpha)`` a tick) a timeout
  whose reward a tick is well above -2 still carried the object towards the goal, too
  slowly: the mark of a policy that lost its speed, not its direction.
"""

import re
import sys
from pathlib import Path

import numpy as np
import torch as th

import envs
from envs.collective_transport import GOAL_ANGLE, WHEEL_LEFT, WHEEL_RIGHT
from experiments import cli
from experiments.agents import load_model, write_text_atomic
from experiments.config import ConfigError
from experiments.figures import team_rows, training_log

HOLD_TICKS = 100
"""Ticks a held action lasts in the held-actions measurement."""
EPSILONS = (1.0, 0.3, 0.1, 0.01)
"""Exploration rates of the agent's epsilon-greedy policy in the reach measurement."""
GAMMAS = (0.995, 0.999, 0.99997)
"""Ours, the middle way, the paper's."""
MAX_CHECKPOINTS = 10
"""Checkpoints of a run shown in the Q-value table."""


def role_action(obs: np.ndarray, deadband: float = 0.05) -> np.ndarray:
    """Per robot, the increments steering both wheels towards ``v_max cos(goal angle)``.

    :param obs: the team's observations (n, d) (:mod:`envs.collective_transport`'s order).
    :param deadband: no change within this share of v_max of the target speed.
    """
    target = np.cos(obs[:, GOAL_ANGLE] * np.pi)[:, None]
    wheels = obs[:, [WHEEL_LEFT, WHEEL_RIGHT]]
    step = np.where(wheels < target - deadband, 2, np.where(wheels > target + deadband, 0, 1))
    return 3 * step[:, 0] + step[:, 1]


def play(env, choose, seed: int, ticks: int) -> dict:
    """One episode (at most ``ticks``) under ``choose(obs (n, d), rng) -> actions (n,)``."""
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    start, team_return, t = env.assembly.centre, 0.0, 0
    while env.agents and t < ticks:
        acts = choose(np.stack([obs[a] for a in env.possible_agents]), rng)
        obs, rew, *_ = env.step(dict(zip(env.possible_agents, acts.tolist(), strict=True)))
        team_return, t = team_return + rew[env.possible_agents[0]], t + 1
    moved = env.assembly.centre - start
    towards = (env.goal - start) / np.linalg.norm(env.goal - start)
    return {
        "moved": float(np.hypot(*moved)),
        "towards": float(moved @ towards),
        "return": team_return,
        "ticks": t,
    }


def uniform(obs, rng):
    return rng.integers(9, size=len(obs))


def held(max_hold: int):
    """Random actions, each held 1..``max_hold`` ticks (the policy keeps its own state)."""
    state = {"left": None, "act": None}

    def choose(obs, rng):
        if state["left"] is None:
            state["left"], state["act"] = np.zeros(len(obs), int), np.zeros(len(obs), int)
        new = state["left"] == 0
        state["act"][new] = rng.integers(9, size=new.sum())
        state["left"][new] = rng.integers(1, max_hold + 1, size=new.sum())
        state["left"] -= 1
        return state["act"].copy()

    return choose


def q_values(model, obs: np.ndarray) -> np.ndarray:
    """The motion Q-values (n, 9) of a DQN-family agent."""
    with th.no_grad():
        q = model.q_net(th.as_tensor(obs, dtype=th.float32)).numpy()
    return q[:, :9]


def epsilon_greedy(model, eps: float):
    def choose(obs, rng):
        greedy = q_values(model, obs).argmax(axis=1)
        explore = rng.random(len(obs)) < eps
        return np.where(explore, rng.integers(9, size=len(obs)), greedy)

    return choose


def reach_rows(env, model, n_episodes: int, seed: int) -> list[str]:
    policies = [("uniform random", uniform), ("random, held 1-100 ticks", None)]
    policies += [(f"agent, epsilon {e:g}", epsilon_greedy(model, e)) for e in EPSILONS]
    lines = [
        "| policy | moved [m] | towards the goal [m] | team return | ticks |",
        "|---|---|---|---|---|",
    ]
    for name, policy in policies:
        runs = [
            play(env, policy or held(HOLD_TICKS), seed + k, env.max_steps)
            for k in range(n_episodes)
        ]
        mean = {k: np.mean([r[k] for r in runs]) for k in runs[0]}
        lines.append(
            f"| {name} | {mean['moved']:.2f} | {mean['towards']:.2f} | "
            f"{mean['return']:.0f} | {mean['ticks']:.0f} |"
        )
    return lines


def held_rows(env, seed: int) -> list[str]:
    lines = [
        "| every robot holds | moved [m] | towards the goal [m] | reward over the ticks |",
        "|---|---|---|---|",
    ]
    for a in range(9):
        r = play(env, lambda obs, rng, a=a: np.full(len(obs), a), seed, HOLD_TICKS)
        lines.append(f"| action {a} | {r['moved']:.3f} | {r['towards']:.3f} | {r['return']:.1f} |")
    r = play(env, lambda obs, rng: role_action(obs), seed, HOLD_TICKS)
    lines.append(
        f"| its role's action | {r['moved']:.3f} | {r['towards']:.3f} | {r['return']:.1f} |"
    )
    return lines


def checkpoints(run: Path, most: int = MAX_CHECKPOINTS) -> list[tuple[int, Path]]:
    """At most ``most`` of the run's checkpoints ``(steps, path)``, evenly spaced, the last kept."""
    pattern = re.compile(r"rl_model_(\d+)_steps\.zip")
    found = sorted(
        (int(m.group(1)), f)
        for f in run.glob("rl_model_*_steps.zip")
        if (m := pattern.fullmatch(f.name))
    )
    if len(found) <= most:
        return found
    return [found[k] for k in np.linspace(0, len(found) - 1, most).round().astype(int)]


def q_rows(algo: str, agents: list[tuple[str, object]], start_obs: np.ndarray) -> list[str]:
    lines = [
        "| agent | Q spread per robot | mean Q | greedy action per robot |",
        "|---|---|---|---|",
    ]
    for name, model in agents:
        q = q_values(model, start_obs)
        spread = " / ".join(f"{s:.2f}" for s in q.max(axis=1) - q.min(axis=1))
        greedy = " / ".join(str(int(a)) for a in q.argmax(axis=1))
        lines.append(f"| {name} | {spread} | {q.mean():.1f} | {greedy} |")
    return lines


def gap_rows(env, model, seed: int) -> list[str]:
    """The action gaps of ``model``'s greedy episode from ``seed`` (every robot, every tick)."""
    obs, _ = env.reset(seed=seed)
    gaps, best, changes, previous = [], [], [], None
    while env.agents:
        names = list(env.agents)
        values = q_values(model, np.stack([obs[a] for a in names]))
        greedy, q = values.argmax(axis=1), np.sort(values, axis=1)
        gaps.append(q[:, -1] - q[:, -2])
        best.append(q[:, -1])
        if previous is not None and len(previous) == len(greedy):
            changes.append(greedy != previous)
        previous = greedy
        obs, *_ = env.step({a: int(greedy[i]) for i, a in enumerate(names)})
    gaps, best = np.concatenate(gaps), np.concatenate(best)
    return [
        "| ticks | mean best Q | median gap | 90th percentile gap | median gap / abs(best Q) | "
        "ticks the greedy action changes |",
        "|---|---|---|---|---|---|",
        f"| {len(changes) + 1} | {best.mean():.1f} | {np.median(gaps):.4f} | "
        f"{np.percentile(gaps, 90):.4f} | {np.median(gaps / np.abs(best)):.1e} | "
        f"{np.mean(changes):.0%} |",
    ]


def discount_rows(arrival_ticks: int) -> list[str]:
    lines = [
        "| gamma | horizon [ticks] | gamma^T | worth of arriving 100 ticks earlier |",
        "|---|---|---|---|",
    ]
    for g in GAMMAS:
        # -1 a tick while carrying, 0 from arrival on: V(T) = -(1 - g^T) / (1 - g)
        value = lambda t, g=g: -(1 - g**t) / (1 - g)  # noqa: E731
        lines.append(
            f"| {g:g} | {1 / (1 - g):.0f} | {g**arrival_ticks:.3f} | "
            f"{value(arrival_ticks - HOLD_TICKS) - value(arrival_ticks):.1f} |"
        )
    return lines


def tenth_rows(run: Path, parts: int = 10) -> list[str]:
    """The run's training episodes (one row per team episode) in ``parts`` equal parts."""
    log = team_rows(training_log(run))
    lines = [
        "| tenth | episodes | arrived | mean ticks | team reward a tick | "
        "timeouts' team reward a tick |",
        "|---|---|---|---|---|---|",
    ]
    for k, rows in enumerate(np.array_split(np.arange(len(log)), parts), start=1):
        part = log.iloc[rows]
        per_tick = part["team_reward"] / part["l"]
        timeouts = per_tick[part["outcome"] == "timeout"]
        lines.append(
            f"| {k} | {len(part)} | {(part['outcome'] == 'success').mean():.0%} | "
            f"{part['l'].mean():.0f} | {per_tick.mean():.2f} | "
            + (f"{timeouts.mean():.2f} |" if len(timeouts) else "none |")
        )
    return lines


def file_stem(experiment: str, agent: Path) -> str:
    """The output's name: the experiment's for its first run's final model (make
    transport-diagnosis), else the agent's run folder and file, so that diagnoses of
    other agents of one experiment do not overwrite each other."""
    if agent.stem == experiment and agent.parent.name == f"{experiment}_1":
        return experiment
    return f"{agent.parent.name}_{agent.stem}"


def main(argv: list[str] | None = None) -> int:
    p = cli.analysis_parser(__doc__, 5)
    p.add_argument("--run", default=None, help="a training run: Q-values at its checkpoints")
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    try:
        exp, agent, model, _ = cli.experiment_and_agent(args)
        if exp.env_id != "collective_transport_v0" or not hasattr(model, "q_net"):
            raise ConfigError(
                f"{exp.name} ({args.algo} on {exp.env_id}): the diagnosis reads a DQN-family "
                "agent on collective_transport_v0"
            )
        run = Path(args.run) if args.run else None
        if run is not None and not checkpoints(run):
            raise FileNotFoundError(f"no rl_model_<steps>_steps.zip in {run}")
    except (ConfigError, ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    logged = next((d for d in (run, agent.parent) if d and any(d.glob("*monitor.csv"))), None)
    env = envs.make(exp.env_id, **exp.env_kwargs)
    obs, _ = env.reset(seed=args.seed)
    start_obs = np.stack([obs[a] for a in env.possible_agents])
    scripted = play(env, lambda o, rng: role_action(o), args.seed, env.max_steps)
    trained = (
        [(f"{s:,} steps", load_model(args.algo, f)) for s, f in checkpoints(run)] if run else []
    )
    text = "\n".join(
        [
            f"# Transport diagnosis: {exp.name}",
            "",
            "Written by `python -m experiments.analysis.transport "
            f"--algo {args.algo} --env {exp.name} --model {agent}"
            + (f" --run {run}" if run else "")
            + "` (make transport-diagnosis); "
            f"test episodes from seed {args.seed}.",
            "",
            f"## How far exploration moves the object ({args.n_episodes} episodes each)",
            "",
            *reach_rows(env, model, args.n_episodes, args.seed),
            "",
            f"## Every robot holding one action for {HOLD_TICKS} ticks from rest",
            "",
            *held_rows(env, args.seed),
            "",
            "## Q-values of the 9 actions at the start state (robots 0-3)",
            "",
            *q_rows(args.algo, [*trained, ("the agent", model)], start_obs),
            "",
            "## Action gaps along the agent's greedy episode (every robot and tick)",
            "",
            *gap_rows(env, model, args.seed),
            "",
            f"## The discount, for the scripted team's {scripted['ticks']} ticks to the goal",
            "",
            *discount_rows(scripted["ticks"]),
            "",
            *(
                [
                    f"## Training episodes by tenths ({logged}/monitor.csv)",
                    "",
                    *tenth_rows(logged),
                    "",
                ]
                if logged
                else []
            ),
        ]
    )
    write_text_atomic(
        Path(args.out) / "tables" / f"transport_diagnosis_{file_stem(exp.name, agent)}.md", text
    )
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
