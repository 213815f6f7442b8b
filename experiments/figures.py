"""Figures from recorded episodes and training logs, for any env.

- :func:`plot_trajectories`: one panel per episode, the episode's own arena (its
  ``scene``: polygons, circles, or an image), each robot's path coloured by its
  outcome (in the order the env declares its outcomes) and its goal.
- :func:`plot_training_curves`: a metric per training episode (rolling mean),
  or the episode reward against environment steps, read from the monitor files.
"""

import os
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402
from stable_baselines3.common.monitor import load_results  # noqa: E402

PALETTE = ["tab:green", "tab:red", "tab:purple", "tab:orange", "tab:blue", "tab:brown"]


def save_figure_atomic(fig: plt.Figure, path: Path) -> None:
    """Save through a temporary file and a rename."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=path.parent, suffix=path.suffix, delete=False) as f:
        fig.savefig(f, dpi=100, metadata={"Software": None})
    os.chmod(f.name, 0o644)
    os.replace(f.name, path)
    plt.close(fig)


def outcome_styles(outcomes: tuple[str, ...]) -> dict[str, tuple[str, str]]:
    """A colour and line style per declared outcome; the last one (a timeout) dashed."""
    return {
        o: (PALETTE[k % len(PALETTE)], "--" if k == len(outcomes) - 1 else "-")
        for k, o in enumerate(outcomes)
    }


def _draw_scene(ax, scene: dict) -> None:
    if "image" in scene:
        w, h = scene["size"]
        ax.imshow(scene["image"], extent=(0, w, 0, h), origin="upper", interpolation="nearest")
    for poly in scene.get("polygons", []):
        ax.add_patch(Polygon(poly, closed=True, color="0.25"))
    for x, y, r in scene.get("circles", np.zeros((0, 3))):
        ax.add_patch(Circle((x, y), r, color="0.25"))


def plot_trajectories(
    episodes: list[dict], outcomes: tuple[str, ...], title: str, path: Path
) -> None:
    """One panel per episode recorded with ``record_trajectories=True``.

    :param episodes: entries of :func:`experiments.evaluate.run_episodes`.
    :param outcomes: the env's declared outcomes (they choose the colours).
    :param title: the figure's title.
    :param path: the PNG to write.
    """
    styles = outcome_styles(outcomes)
    first = next(iter(episodes[0]["robots"].values()))
    w, h = first["scene"]["size"]
    cols = min(len(episodes), 3)
    rows = -(-len(episodes) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 4 * rows * h / w), squeeze=False)
    axes = list(axes.flat)
    for ax, ep in zip(axes, episodes, strict=False):
        infos = [info for _, info in sorted(ep["robots"].items())]
        _draw_scene(ax, infos[0]["scene"])
        for info in infos:
            colour, style = styles[info["outcome"]]
            xy = info["trajectory"]
            ax.plot(xy[:, 0], xy[:, 1], style, color=colour, lw=1.5)
            ax.plot(*xy[0], "o", color=colour, ms=4)
            if "goal" in info:
                ax.plot(*info["goal"], "x", color="black", ms=6)
        ax.set_xlim(0, w)
        ax.set_ylim(0, h)
        ax.set_aspect("equal")
        ax.set_title(f"seed {ep['seed']}", fontsize=8)
        ax.tick_params(labelsize=6)
    for ax in axes[len(episodes) :]:
        ax.axis("off")
    handles = [plt.Line2D([], [], color=c, ls=s, label=k) for k, (c, s) in styles.items()]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle(title, fontsize=10)
    save_figure_atomic(fig, path)


def training_log(run_dir: Path):
    """The run's monitor files as one table (SB3's ``load_results``), episodes in time order."""
    frame = load_results(str(run_dir))
    return frame.sort_values("t", kind="stable").reset_index(drop=True)


def plot_training_curves(
    runs: list[tuple[str, Path]],
    y: str,
    title: str,
    path: Path,
    outcomes: tuple[str, ...] = (),
    window: int = 100,
) -> None:
    """Training curves of several runs in one panel.

    :param runs: ``(label, run folder)`` pairs; runs without monitor files are skipped.
    :param y: ``"reward"`` (episode reward against environment steps) or a rate's name,
        its share of the last ``window`` episodes against training episodes.
    :param title: the figure's title.
    :param path: the PNG to write.
    :param outcomes: for a rate, the outcomes it counts.
    :param window: episodes in each rolling mean.
    """
    fig, ax = plt.subplots(figsize=(7, 4))
    for label, run in runs:
        try:
            log = training_log(run)
        except Exception:  # noqa: BLE001 - SB3 raises LoadMonitorResultsError or pandas errors
            continue
        if y == "reward":
            ax.plot(log["l"].cumsum(), log["r"].rolling(window, min_periods=1).mean(), label=label)
        else:
            hit = log["outcome"].isin(outcomes).astype(float)
            ax.plot(
                np.arange(1, len(log) + 1), hit.rolling(window, min_periods=1).mean(), label=label
            )
    ax.set_xlabel("environment steps" if y == "reward" else "training episodes")
    ax.set_ylabel(f"episode reward (mean of {window})" if y == "reward" else f"{y} (last {window})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    save_figure_atomic(fig, path)
