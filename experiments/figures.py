"""Figures from recorded episodes: trajectories like the thesis's Fig. 6.3."""

import os
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from envs.core.maps import load_map  # noqa: E402

OUTCOME_STYLE = {
    "success": ("tab:green", "-"),
    "collision_world": ("tab:red", "-"),
    "collision_agent": ("tab:purple", "-"),
    "timeout": ("tab:orange", "--"),
}


def save_figure_atomic(fig: plt.Figure, path: Path) -> None:
    """Save through a temporary file and a rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=path.parent, suffix=path.suffix, delete=False) as f:
        fig.savefig(f, dpi=100, metadata={"Software": None})
    os.chmod(f.name, 0o644)
    os.replace(f.name, path)
    plt.close(fig)


def plot_trajectories(map_name: str, episodes: list[dict], title: str, path: Path) -> None:
    """One panel per episode: the static map, each robot's path coloured by outcome, its goal.

    :param map_name: the map the episodes ran on (its fixed obstacles are drawn).
    :param episodes: entries of :func:`experiments.evaluate.run_episodes` with trajectories.
    :param title: the figure's title.
    :param path: the PNG to write.
    """
    spec = load_map(map_name)
    cols = min(len(episodes), 3)
    rows = -(-len(episodes) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 4 * rows * spec.size[1] / spec.size[0]))
    axes = [axes] if len(episodes) == 1 else list(getattr(axes, "flat", axes))
    for ax, ep in zip(axes, episodes, strict=False):
        for poly in spec.obstacles:
            ax.add_patch(Polygon(poly, closed=True, color="0.25"))
        for _agent, info in sorted(ep["robots"].items()):
            colour, style = OUTCOME_STYLE[info["outcome"]]
            xy = info["trajectory"]
            ax.plot(xy[:, 0], xy[:, 1], style, color=colour, lw=1.5)
            ax.plot(*xy[0], "o", color=colour, ms=4)
            ax.plot(*info["goal"], "x", color="black", ms=6)
        ax.set_xlim(0, spec.size[0])
        ax.set_ylim(0, spec.size[1])
        ax.set_aspect("equal")
        ax.set_title(f"seed {ep['seed']}", fontsize=8)
        ax.tick_params(labelsize=6)
    for ax in axes[len(episodes) :]:
        ax.axis("off")
    handles = [plt.Line2D([], [], color=c, ls=s, label=k) for k, (c, s) in OUTCOME_STYLE.items()]
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8)
    fig.suptitle(title, fontsize=10)
    save_figure_atomic(fig, path)
