"""Maps as data: a YAML file per map in ``envs/core/maps/``, drawn into a layout per episode.

Coordinates in the files are thesis pixels (5 px : 100 mm) unless the file
says ``unit: m``; y points up, angles are in degrees; :func:`load_map` converts
them to SI once. A map lists its convex obstacle polygons and circles, its
start poses and goal points (paired one to one when ``paired: true``), how
starts are jittered, and optionally rectangles drawn at random for every
episode.
"""

from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

import numpy as np
import yaml

from envs.core.units import px

MAP_DIR = Path(__file__).parent / "maps"
WALL_PX = 10.0
"""Thickness of the arena's boundary walls [px]."""
UNITS = {"px": px(1.0), "m": 1.0}
"""Metres per unit of a map file."""


@dataclass(frozen=True)
class RandomObstacles:
    """Axis-aligned rectangles drawn anew every episode (the map family of Fig. 6.9).

    :param count: inclusive range of how many rectangles to draw.
    :param width: range of rectangle widths [m].
    :param height: range of rectangle heights [m].
    :param region: ``((x0, y0), (x1, y1))`` the rectangles' centres are drawn in [m].
    :param clearance: least distance from a rectangle to any start or goal [m].
    """

    count: tuple[int, int]
    width: tuple[float, float]
    height: tuple[float, float]
    region: tuple[tuple[float, float], tuple[float, float]]
    clearance: float


@dataclass(frozen=True)
class MapSpec:
    """One map, in SI units.

    :param name: the map's name (its file name without ``.yaml``).
    :param description: what the map reproduces.
    :param size: arena width and height [m]; walls bound it.
    :param robot: robot kind, ``circle`` or ``car``.
    :param n_robots: robots per episode.
    :param max_steps: episode length in iterations.
    :param starts: candidate start poses ``(x, y, phi)``, shape (k, 3), k >= n_robots.
    :param goals: candidate goals, shape (g, 2), g >= n_robots.
    :param shuffle_goals: assign goals to robots in random order each episode.
    :param start_jitter: starts move by up to this radius [m].
    :param heading_jitter: start headings turn by up to +- this [rad].
    :param obstacles: convex polygons [m], walls included.
    :param circles: round obstacles ``(x, y, r)``, shape (c, 3) [m].
    :param paired: start k always goes with goal k (seed 004's start/goal pairs).
    :param random_obstacles: rectangles drawn per episode, or None.
    """

    name: str
    description: str
    size: tuple[float, float]
    robot: str
    n_robots: int
    max_steps: int
    starts: np.ndarray
    goals: np.ndarray
    shuffle_goals: bool
    start_jitter: float
    heading_jitter: float
    obstacles: list[np.ndarray] = field(default_factory=list)
    circles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    paired: bool = False
    random_obstacles: RandomObstacles | None = None


@dataclass
class Layout:
    """One episode's scene: obstacles, circles (c, 3), start poses (n, 3) and goals (n, 2) [m]."""

    obstacles: list[np.ndarray]
    starts: np.ndarray
    goals: np.ndarray
    circles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))


def available_maps(robots: tuple[str, ...] | None = None) -> list[str]:
    """Names of every map file, or of those for the given robot kinds."""
    names = sorted(p.stem for p in MAP_DIR.glob("*.yaml"))
    if robots is None:
        return names
    return [n for n in names if load_map(n).robot in robots]


def _rectangle(x0: float, y0: float, x1: float, y1: float) -> np.ndarray:
    return np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=float)


def _boundary(w: float, h: float, t: float) -> list[np.ndarray]:
    return [
        _rectangle(-t, -t, w + t, 0),
        _rectangle(-t, h, w + t, h + t),
        _rectangle(-t, 0, 0, h),
        _rectangle(w, 0, w + t, h),
    ]


@cache
def load_map(name: str) -> MapSpec:
    """Read ``envs/core/maps/<name>.yaml`` into a :class:`MapSpec` (SI units)."""
    path = MAP_DIR / f"{name}.yaml"
    if not path.is_file():
        raise ValueError(f"map_name={name!r} is unknown; known maps: {available_maps()}")
    raw = yaml.safe_load(path.read_text())
    unit = raw.get("unit", "px")
    if unit not in UNITS:
        raise ValueError(f"map {name!r}: unit={unit!r} must be one of {sorted(UNITS)}")
    scale, tag = UNITS[unit], "_px" if unit == "px" else ""
    w, h = raw[f"size{tag}"]
    wall = WALL_PX if unit == "px" else WALL_PX * UNITS["px"]
    obstacles = [np.asarray(p, dtype=float) for p in _boundary(w, h, wall)]
    obstacles += [np.asarray(p, dtype=float) for p in raw.get("obstacles", [])]
    starts = np.array([[scale * x, scale * y, np.radians(a)] for x, y, a in raw["starts"]])
    rnd = raw.get("random_obstacles")
    spec = MapSpec(
        name=name,
        description=raw["description"],
        size=(scale * w, scale * h),
        robot=raw["robot"],
        n_robots=int(raw["n_robots"]),
        max_steps=int(raw["max_steps"]),
        starts=starts,
        goals=scale * np.asarray(raw["goals"], dtype=float),
        shuffle_goals=bool(raw["shuffle_goals"]),
        start_jitter=scale * raw[f"start_jitter{tag}"],
        heading_jitter=np.radians(raw["heading_jitter_deg"]),
        obstacles=[scale * p for p in obstacles],
        circles=scale * np.asarray(raw.get("circles") or np.zeros((0, 3)), dtype=float),
        paired=bool(raw.get("paired", False)),
        random_obstacles=None
        if rnd is None
        else RandomObstacles(
            count=tuple(rnd["count"]),
            width=tuple(scale * np.asarray(rnd[f"width{tag}"], dtype=float)),
            height=tuple(scale * np.asarray(rnd[f"height{tag}"], dtype=float)),
            region=tuple(map(tuple, scale * np.asarray(rnd[f"region{tag}"], dtype=float))),
            clearance=scale * rnd[f"clearance{tag}"],
        ),
    )
    if len(spec.starts) < spec.n_robots or len(spec.goals) < spec.n_robots:
        raise ValueError(f"map {name!r} needs at least n_robots={spec.n_robots} starts and goals")
    if spec.paired and len(spec.starts) != len(spec.goals):
        raise ValueError(f"map {name!r} pairs starts with goals, so it needs as many of each")
    return spec


def _distance_to_rectangle(points: np.ndarray, rect: np.ndarray) -> np.ndarray:
    lo, hi = rect.min(axis=0), rect.max(axis=0)
    gap = np.maximum(np.maximum(lo - points, points - hi), 0.0)
    return np.hypot(gap[:, 0], gap[:, 1])


def draw_layout(spec: MapSpec, rng: np.random.Generator) -> Layout:
    """Choose this episode's starts, goals and random obstacles (before jitter)."""
    start_idx = np.sort(rng.permutation(len(spec.starts))[: spec.n_robots])
    goal_idx = start_idx if spec.paired else np.arange(spec.n_robots)
    if spec.shuffle_goals:
        goal_idx = rng.permutation(len(spec.goals))[: spec.n_robots]
    starts, goals = spec.starts[start_idx], spec.goals[goal_idx]
    obstacles = list(spec.obstacles)
    rnd = spec.random_obstacles
    if rnd is not None:
        keep_clear = np.concatenate([spec.starts[:, :2], spec.goals])
        (x0, y0), (x1, y1) = rnd.region
        for _ in range(int(rng.integers(rnd.count[0], rnd.count[1] + 1))):
            for _attempt in range(50):
                cx, cy = rng.uniform(x0, x1), rng.uniform(y0, y1)
                hw, hh = rng.uniform(*rnd.width) / 2, rng.uniform(*rnd.height) / 2
                rect = _rectangle(cx - hw, cy - hh, cx + hw, cy + hh)
                if _distance_to_rectangle(keep_clear, rect).min() >= rnd.clearance:
                    obstacles.append(rect)
                    break
    return Layout(obstacles, starts.copy(), goals.copy(), spec.circles)
