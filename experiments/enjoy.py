"""Run a trained agent for one seeded episode and write a GIF of it.

python -m experiments.enjoy --env nav_circle3_fig6_1            # the shipped agent
python -m experiments.enjoy --algo ddpg --env oa_ddpg_fixed -f logs --exp-id 2
python -m experiments.enjoy --env cov_fig4 --stochastic         # sample the actions
python -m experiments.enjoy --env nav_circle3_fig6_1_tuned \
    -conf results/optuna/nav_circle3_fig6_1_rewards_best.yml
"""

import argparse
import os
import sys
import tempfile
from pathlib import Path

import imageio.v2 as imageio
import numpy as np
import torch
from gymnasium import spaces

from experiments import cli
from experiments.agents import load_agent
from experiments.config import ConfigError, get_experiment, with_overrides
from experiments.evaluate import make_episode_env, stack, torch_threads
from experiments.paths import ROOT
from experiments.policy_memory import PolicyMemory, takes_action_masks


def record_episode(
    model, env_id: str, env_kwargs: dict, seed: int, normalizer=None, deterministic: bool = True
):
    """Frames of one seeded episode, each robot's final info and the frame rate.

    :param deterministic: the policy's deterministic actions; False samples them (torch's
        generator seeded with ``seed``, so the GIF is reproducible).
    """
    env = make_episode_env(env_id, {**env_kwargs, "render_mode": "rgb_array"})
    obs, _ = env.reset(seed=seed)
    frames, finals = [env.render()], {}
    memory = PolicyMemory()  # a recurrent policy's state per robot
    with torch_threads(1), torch.random.fork_rng():
        torch.manual_seed(seed)
        while env.agents:
            agents = list(obs)
            batch = stack([obs[a] for a in agents])
            if normalizer is not None:
                batch = normalizer.normalize_obs(batch)
            masks = None
            if takes_action_masks(model):
                live = env.action_masks()
                masks = np.stack([live[a] for a in agents])
            actions = memory.predict(model, batch, agents, deterministic, masks)
            discrete = isinstance(env.action_space(agents[0]), spaces.Discrete)
            acts = {a: (int(x) if discrete else x) for a, x in zip(agents, actions, strict=True)}
            obs, _, terms, truncs, infos = env.step(acts)
            finals.update({a: infos[a] for a in agents if terms[a] or truncs[a]})
            obs = {a: o for a, o in obs.items() if a in env.agents}
            frames.append(env.render())
    fps = env.metadata.get("render_fps", 10)
    env.close()
    return frames, finals, fps


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(
        description=__doc__,
        formatter_class=argparse.RawTextHelpFormatter,
        parents=[cli.experiment_parent(), cli.agent_parent(), cli.acting_parent()],
    )
    p.add_argument("--seed", type=int, default=cli.TEST_SEED, help="the episode's seed")
    p.add_argument("-o", "--output", default=None, help="GIF path (default results/figures/)")
    p.add_argument(
        "--every", type=int, default=1,
        help="keep every Nth frame, played N times faster (long episodes stay small)",
    )  # fmt: skip
    args = p.parse_args(argv)
    cli.check_positive(p, args, "every")
    try:
        exp = get_experiment(args.algo, args.exp, args.conf_file)
        exp = with_overrides(exp, None, args.env_kwargs)
        model, normalizer = load_agent(
            args.algo, cli.agent_path(args), exp.normalize is not None, exp.env_id, exp.env_kwargs
        )
    except (ConfigError, ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    frames, finals, fps = record_episode(
        model, exp.env_id, exp.env_kwargs, args.seed, normalizer, not args.stochastic
    )
    out = Path(args.output or ROOT / "results" / "figures" / f"{args.exp}.gif")
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=out.parent, suffix=".gif", delete=False) as f:
        kept = frames[:: args.every] + ([frames[-1]] if (len(frames) - 1) % args.every else [])
        imageio.mimsave(f.name, kept, format="GIF", duration=1000 * args.every / fps, loop=0)
    os.chmod(f.name, 0o644)
    os.replace(f.name, out)
    print(
        f"wrote {out} ({len(kept)} of {len(frames)} frames); outcomes: "
        + ", ".join(f"{a}: {i['outcome']}" for a, i in sorted(finals.items()))
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
