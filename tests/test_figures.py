"""Training-curve figures: every run keeps its own colour, every robot its own line style."""

import json
from pathlib import Path

import matplotlib.pyplot as plt
import pytest

from experiments import figures


def write_monitor(run: Path, agents: list[str], episodes: int = 5) -> None:
    """A monitor file in SB3's format (a JSON comment line, then r, l, t and the robot)."""
    run.mkdir(parents=True)
    lines = ["#" + json.dumps({"t_start": 0.0, "env_id": "test"}), "r,l,t,agent"]
    for k in range(episodes):
        lines += [f"{k},10,{k + 0.1 * j},{a}" for j, a in enumerate(agents)]
    (run / "0.monitor.csv").write_text("\n".join(lines) + "\n")


@pytest.mark.parametrize("n", [3, 10, 12, 20, 25])
def test_run_colours_are_distinct(n):
    colours = figures.run_colours(n)
    assert len(colours) == n
    assert len(set(colours)) == n


def test_curves_colour_by_run_and_style_by_robot(tmp_path, monkeypatch):
    runs = []
    for k in range(12):  # more runs than matplotlib's default cycle of 10 colours
        write_monitor(tmp_path / f"run{k}", ["robot_0", "robot_1", "robot_2"])
        runs.append((f"run {k}", tmp_path / f"run{k}"))
    runs.append(("no log", tmp_path / "missing"))
    saved = []
    monkeypatch.setattr(figures, "save_figure_atomic", lambda fig, path: saved.append(fig))
    title = "a long title " * 12
    figures.plot_training_curves(runs, None, title, tmp_path / "c.png", by_agent=True)
    (ax,) = saved[0].axes
    lines = ax.get_lines()
    assert len(lines) == 36
    by_run: dict[str, set] = {}
    for line in lines:
        run, robot = line.get_label().split(": ")
        by_run.setdefault(run, set()).add(str(line.get_color()))
        assert line.get_linestyle() == {"robot_0": "-", "robot_1": "--", "robot_2": ":"}[robot]
    assert all(len(c) == 1 for c in by_run.values())  # one colour per run
    assert len({c for cs in by_run.values() for c in cs}) == 12  # and no two runs share one
    assert all(len(line) <= 80 for line in ax.get_title().splitlines())
    plt.close("all")
