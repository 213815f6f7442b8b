"""Run a trained agent for one seeded episode and write a GIF of it.

python -m experiments.enjoy --env nav_circle3_fig6_1        # the shipped agent
python -m experiments.enjoy --env nav_car1_corridor -f logs --exp-id 2
"""

import argparse
import os
import sys
import tempfile
from pathlib import Path

import imageio.v2 as imageio
import numpy as np
import torch

from experiments.agents import load_model, next_run_dir
from experiments.config import get_experiment
from experiments.evaluate import TEST_SEED
from experiments.vectorize import make_parallel_env

ROOT = Path(__file__).resolve().parent.parent


def record_episode(model, env_id: str, env_kwargs: dict, seed: int) -> tuple[list, dict]:
    """Frames of one deterministic episode and each robot's final info."""
    env = make_parallel_env(env_id, {**env_kwargs, "render_mode": "rgb_array"})
    obs, _ = env.reset(seed=seed)
    frames, finals = [env.render()], {}
    while env.agents:
        agents = list(obs)
        actions, _ = model.predict(np.stack([obs[a] for a in agents]), deterministic=True)
        obs, _, terms, truncs, infos = env.step(dict(zip(agents, actions.tolist(), strict=True)))
        finals.update({a: infos[a] for a in agents if terms[a] or truncs[a]})
        obs = {a: o for a, o in obs.items() if a in env.agents}
        frames.append(env.render())
    env.close()
    return frames, finals


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--algo", default="ppo")
    p.add_argument("--env", "--exp", dest="exp", required=True, help="experiment in the config")
    p.add_argument("-f", "--folder", default=str(ROOT / "results" / "trained_agents"))
    p.add_argument("--exp-id", type=int, default=0, help="run N of <exp>_<N>; 0: the latest")
    p.add_argument("--seed", type=int, default=TEST_SEED, help="episode seed")
    p.add_argument("-o", "--output", default=None, help="GIF path (default results/figures/)")
    args = p.parse_args(argv)
    torch.set_num_threads(1)  # batches are small: threads only contend
    exp_id = (
        args.exp_id
        or int(next_run_dir(Path(args.folder), args.algo, args.exp).name.rsplit("_", 1)[1]) - 1
    )
    model_path = Path(args.folder) / args.algo / f"{args.exp}_{exp_id}" / f"{args.exp}.zip"
    try:
        exp = get_experiment(args.algo, args.exp)
        model = load_model(args.algo, model_path)
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    frames, finals = record_episode(model, exp.env_id, exp.env_kwargs, args.seed)
    out = Path(args.output or ROOT / "results" / "figures" / f"{args.exp}.gif")
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=out.parent, suffix=".gif", delete=False) as f:
        imageio.mimsave(f.name, frames, format="GIF", duration=100, loop=0)
    os.chmod(f.name, 0o644)
    os.replace(f.name, out)
    print(
        f"wrote {out} ({len(frames)} frames); outcomes: "
        + ", ".join(f"{a}: {i['outcome']}" for a, i in sorted(finals.items()))
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
