"""Figures from recorded episodes and training logs, for any env.

- :func:`plot_trajectories`: one panel per episode, the episode's own arena (its
  ``scene``: polygons, circles, or an image), each robot's path coloured by its
  outcome (in the order the env declares its outcomes) and its goal.
- :func:`plot_training_curves`: a metric per training episode (rolling mean),
  or the episode reward against environment steps, read from the monitor files.
"""

import os
import tempfile
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402
from stable_baselines3.common.monitor import load_results  # noqa: E402

from envs.core.metrics import Metric  # noqa: E402

PALETTE = ["tab:green", "tab:red", "tab:purple", "tab:orange", "tab:blue", "tab:brown"]
AGENT_STYLES = ["-", "--", ":", "-."]
"""A robot's line style in a per-robot training figure; the run gives the colour."""


def run_colours(n: int) -> list:
    """``n`` distinct colours: matplotlib's tab10 up to 10 runs, tab20 up to 20, then a ramp."""
    if n <= 10:
        return [plt.get_cmap("tab10")(k) for k in range(n)]
    if n <= 20:
        return [plt.get_cmap("tab20")(k) for k in range(n)]
    return [plt.get_cmap("turbo")(k / (n - 1)) for k in range(n)]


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
    (x0, y0), (w, h) = scene.get("origin", (0.0, 0.0)), scene["size"]
    if "image" in scene:
        ax.imshow(scene["image"], extent=(x0, x0 + w, y0, y0 + h), origin="upper",
                  interpolation="nearest")  # fmt: skip
    for poly in scene.get("polygons", []):
        ax.add_patch(Polygon(poly, closed=True, color="0.25"))
    for x, y, r in scene.get("circles", np.zeros((0, 3))):
        ax.add_patch(Circle((x, y), r, color="0.25"))
    for k, (x, y) in enumerate(np.asarray(scene.get("targets", np.zeros((0, 2))))[:, :2]):
        ax.plot(x, y, "*", color="gold", mec="black", ms=11, zorder=3)
        ax.annotate(f"T{k}", (x, y), xytext=(4, 4), textcoords="offset points", fontsize=7)
    if "goal_zone" in scene:
        gx, gy, r = scene["goal_zone"]
        ax.add_patch(Circle((gx, gy), r, fill=False, ls=":", color="black"))
    ax.set_xlim(x0, x0 + w)
    ax.set_ylim(y0, y0 + h)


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
        if "object_trajectory" in infos[0]:  # a carried object: its path in black
            xy = infos[0]["object_trajectory"]
            ax.plot(xy[:, 0], xy[:, 1], "-", color="black", lw=2.5)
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


def team_rows(log):
    """One monitor row per env episode: the row of the robot whose episode ended last,
    which carries the team's figures (the rule of ``experiments.metrics``). Within one env
    copy (column ``copy``) every robot ends once per team episode; logs written before that
    column hold robot 0's rows (the same figures while the team ends together)."""
    if "copy" not in log or log["copy"].isna().all():
        return log[log["agent"] == log["agent"].iloc[0]]
    n_robots, keep = log["agent"].nunique(), []
    for _, part in log.groupby("copy", sort=False):
        ended: set = set()
        for row, agent in zip(part.index, part["agent"], strict=True):
            ended.add(agent)
            if len(ended) == n_robots:
                keep.append(row)
                ended = set()
    return log.loc[sorted(keep)]


def training_spread(run_dir: Path) -> float:
    """The std of the episode reward over the second half of a run's training episodes
    (one row per robot-episode in the monitor), NaN without a log: how steady learning is."""
    try:
        log = training_log(run_dir)
    except Exception:  # noqa: BLE001 - SB3 raises LoadMonitorResultsError or pandas errors
        return float("nan")
    rewards = log["r"].to_numpy(dtype=float)
    return float(np.std(rewards[len(rewards) // 2 :])) if len(rewards) > 1 else float("nan")


def plot_training_curves(
    runs: list[tuple[str, Path]],
    metric: Metric | None,
    title: str,
    path: Path,
    window: int = 100,
    x: str = "episodes",
    by_agent: bool = False,
) -> None:
    """Training curves of several runs in one panel, rolling means of ``window`` episodes.

    :param runs: ``(label, run folder)`` pairs; runs without monitored episodes are skipped.
    :param metric: a declared metric (a rate: its share of episodes; a mean or time: the
        value of its info key), or None for the episode reward.
    :param title: the figure's title.
    :param path: the PNG to write.
    :param window: episodes in each rolling mean.
    :param x: ``episodes`` (training episodes; for a per-episode metric each env episode
        once) or ``steps`` (environment agent-steps).
    :param by_agent: one curve per robot (the monitor's ``agent`` column).
    """
    fig, ax = plt.subplots(figsize=(7, 4))
    logs = []
    for label, run in runs:
        try:
            log = training_log(run)
        except Exception:  # noqa: BLE001 - SB3 raises LoadMonitorResultsError or pandas errors
            continue
        if not log.empty:  # a scripted controller's run has no training episodes to plot
            logs.append((label, log))
    for (label, log), colour in zip(logs, run_colours(len(logs)), strict=True):
        groups = [(label, log)]
        if by_agent and "agent" in log:
            groups = [(f"{label}: {a}", part) for a, part in log.groupby("agent", sort=True)]
        elif metric is not None and metric.per_episode and "agent" in log:
            groups = [(label, team_rows(log))]
        for k, (name, part) in enumerate(groups):
            if metric is None:
                values = part["r"]
            elif metric.kind == "rate":
                values = part["outcome"].isin(metric.outcomes).astype(float)
            else:
                values = part[metric.key].astype(float)
            scale = 100.0 if metric is not None and metric.shown_as_percent else 1.0
            xs = part["l"].cumsum() if x == "steps" else np.arange(1, len(part) + 1)
            mean = scale * values.rolling(window, min_periods=1).mean()
            style = AGENT_STYLES[k % len(AGENT_STYLES)]
            ax.plot(xs, mean, style, color=colour, label=name)
    ylabel = "episode reward" if metric is None else metric.name
    unit = "%" if metric is not None and metric.shown_as_percent else ""
    ax.set_xlabel("agent-steps" if x == "steps" else "training episodes")
    ax.set_ylabel(f"{ylabel} {unit}(mean of {window})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=1 + len(ax.get_lines()) // 13)
    ax.set_title("\n".join(textwrap.wrap(title, 80)), fontsize=10)
    fig.tight_layout()
    save_figure_atomic(fig, path)
