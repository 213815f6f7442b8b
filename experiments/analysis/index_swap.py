"""Does a policy that observes its robot's index act on it? Its test episodes played twice.

    python -m experiments.analysis.index_swap --env nav_car2_random_index \
        --model results/trained_agents/ppo/nav_car2_random_index_1/nav_car2_random_index.zip

With ``observe_index`` (``multi_robot_navigation_v0``) each robot's observation ends with its
one-hot index. The agent plays the same seeded test episodes once as given and once with
every index moved on by one (robot i is handed robot i+1's, mod n: for two cars, each the
other's). Everything else a robot observes is unchanged, so a robot whose episode ends
otherwise ended otherwise because of its index. Written to
``results/tables/index_swap_<experiment>.md``: the outcomes of both runs and of each robot,
the robots whose outcome changed and from what to what.
"""

import sys
from collections import Counter
from pathlib import Path

import numpy as np

import envs
from experiments import cli
from experiments.agents import write_text_atomic
from experiments.evaluate import run_episodes
from experiments.paths import ROOT


class ShiftedIndex:
    """A policy that sees robot i+1's one-hot index (mod ``n_robots``) where robot i's is.

    :param model: anything with SB3's ``predict``.
    :param n_robots: the length of the one-hot index, the observation's last entries.
    """

    def __init__(self, model, n_robots: int) -> None:
        self.model, self.n_robots = model, n_robots

    def predict(self, observation, state=None, episode_start=None, deterministic=False):
        obs = np.array(observation, copy=True)
        obs[..., -self.n_robots :] = np.roll(obs[..., -self.n_robots :], 1, axis=-1)
        return self.model.predict(
            obs, state=state, episode_start=episode_start, deterministic=deterministic
        )


def outcomes(episodes: list[dict]) -> dict[tuple[int, str], str]:
    """Each robot's outcome, keyed by (episode seed, robot)."""
    return {
        (e["seed"], agent): info["outcome"] for e in episodes for agent, info in e["robots"].items()
    }


def compare(given: dict, shifted: dict) -> dict:
    """Outcome counts of both runs and the (given, shifted) pairs of the robots that differ."""
    if given.keys() != shifted.keys():
        raise ValueError("the two runs played different robots")
    return {
        "by_robot": Counter((k[1], o) for k, o in given.items()),
        "given": Counter(given.values()),
        "shifted": Counter(shifted.values()),
        "changed": Counter((given[k], shifted[k]) for k in given if given[k] != shifted[k]),
        "robots": len(given),
    }


def report(result: dict, exp_name: str, agent: Path, n_episodes: int, seed: int) -> str:
    n = result["robots"]
    changed = sum(result["changed"].values())
    names = sorted(set(result["given"]) | set(result["shifted"]))
    lines = [
        f"# Does the policy act on its index? `{exp_name}`",
        "",
        "Written by `make index-swap` (`python -m experiments.analysis.index_swap`): agent "
        f"`{agent.relative_to(ROOT) if agent.is_relative_to(ROOT) else agent}`, "
        f"{n_episodes} test episodes (seeds {seed}...) played twice, with each robot's "
        "one-hot index as given and with robot i handed robot i+1's (mod n); nothing else "
        "in the observations differs.",
        "",
        "| outcome | robots, index as given | robots, index shifted |",
        "|---|---|---|",
    ]
    lines += [f"| {o} | {result['given'][o]} | {result['shifted'][o]} |" for o in names]
    robots = sorted({agent for agent, _ in result["by_robot"]})
    lines += [
        "",
        "Outcomes by robot, index as given (which of them yields, if one does):",
        "",
        "| robot | " + " | ".join(names) + " |",
        "|---|" + "---|" * len(names),
    ]
    lines += [
        f"| {r} | " + " | ".join(str(result["by_robot"][r, o]) for o in names) + " |"
        for r in robots
    ]
    lines += [
        "",
        f"Robots whose outcome changed: {changed} of {n} ({changed / n:.1%}).",
        "",
        "| as given | shifted | robots |",
        "|---|---|---|",
    ]
    lines += [f"| {a} | {b} | {c} |" for (a, b), c in sorted(result["changed"].items())]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    p = cli.analysis_parser(__doc__, 200)
    args = p.parse_args(argv)
    cli.check_positive(p, args, "n_episodes")
    loaded = cli.analysis_agent(args, "multi_robot_navigation_v0")
    if loaded is None:
        return 2
    exp, agent, model, normalizer = loaded
    if not exp.env_kwargs.get("observe_index"):
        print(f"error: {exp.name} has no observe_index: true", file=sys.stderr)
        return 2
    if normalizer is not None:  # the shift would move normalised entries of other columns
        print(f"error: {exp.name} normalises its observations; not supported", file=sys.stderr)
        return 2
    n_robots = len(envs.make(exp.env_id, **exp.env_kwargs).possible_agents)
    runs = [
        outcomes(run_episodes(m, exp.env_id, exp.env_kwargs, args.n_episodes, args.seed))
        for m in (model, ShiftedIndex(model, n_robots))
    ]
    result = compare(*runs)
    text = report(result, exp.name, agent, args.n_episodes, args.seed)
    write_text_atomic(
        Path(args.out) / "tables" / f"index_swap_{cli.output_name(args, exp)}.md", text
    )
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
