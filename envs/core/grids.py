"""Grid maps as data (``envs/core/grids/*.yaml``), and the random ones the coverage study draws.

A grid file gives ``size: [rows, cols]`` and ``grid``, one text line per row
from the top, ``#`` an obstacle and ``.`` a free cell. :func:`random_grid`
draws obstacle blocks until a share of the cells is blocked, keeping every
free cell reachable from every other (else full coverage could not be
reached); the seed 003 test maps are such grids drawn once from fixed seeds
and stored (:func:`make_test_grids` writes them, a test checks they match).
"""

from collections import deque
from functools import cache
from pathlib import Path

import numpy as np
import yaml

GRID_DIR = Path(__file__).parent / "grids"
TEST_SEEDS = tuple(range(3001, 3010))
"""The seeds of the nine seed 003 test maps, ``test1`` ... ``test9``."""


def available_grids() -> list[str]:
    """Names of every grid file."""
    return sorted(p.stem for p in GRID_DIR.glob("*.yaml"))


def parse_grid(text: str) -> np.ndarray:
    """``#``/``.`` lines as a boolean obstacle array (rows from the top)."""
    lines = [line.strip() for line in text.strip().splitlines()]
    if not lines or len({len(line) for line in lines}) != 1 or set("".join(lines)) - {"#", "."}:
        raise ValueError("a grid is equal-length lines of '#' (obstacle) and '.' (free)")
    return np.array([[c == "#" for c in line] for line in lines])


def grid_text(obstacles: np.ndarray) -> str:
    return "\n".join("".join("#" if b else "." for b in row) for row in obstacles)


@cache
def load_grid(name: str) -> np.ndarray:
    """The obstacle array of ``envs/core/grids/<name>.yaml`` (read-only)."""
    path = GRID_DIR / f"{name}.yaml"
    if not path.is_file():
        raise ValueError(f"grid {name!r} is unknown; known: {available_grids()}")
    raw = yaml.safe_load(path.read_text())
    obstacles = parse_grid(raw["grid"])
    if list(obstacles.shape) != list(raw["size"]):
        raise ValueError(f"grid {name!r}: size {raw['size']} but {obstacles.shape} cells")
    obstacles.setflags(write=False)
    return obstacles


def is_connected(obstacles: np.ndarray) -> bool:
    """Whether every free cell can be reached from every other by 4-neighbour moves."""
    free = ~obstacles
    cells = np.argwhere(free)
    if len(cells) == 0:
        return False
    seen = np.zeros_like(free)
    queue = deque([tuple(cells[0])])
    seen[tuple(cells[0])] = True
    while queue:
        r, c = queue.popleft()
        for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1)):
            rr, cc = r + dr, c + dc
            inside = 0 <= rr < free.shape[0] and 0 <= cc < free.shape[1]
            if inside and free[rr, cc] and not seen[rr, cc]:
                seen[rr, cc] = True
                queue.append((rr, cc))
    return bool(seen.sum() == free.sum())


def random_grid(
    rng: np.random.Generator, size: tuple[int, int] = (20, 20), share: float = 0.1
) -> np.ndarray:
    """Obstacle blocks (1-3 x 1-4 cells) dropped at random until ``share`` of the cells are
    blocked, each block kept only if the free cells stay connected."""
    obstacles = np.zeros(size, dtype=bool)
    target = int(round(share * size[0] * size[1]))
    for _ in range(1000):
        if obstacles.sum() >= target:
            break
        h, w = (int(rng.integers(1, 4)), int(rng.integers(1, 5)))
        if rng.uniform() < 0.5:
            h, w = w, h
        r, c = int(rng.integers(0, size[0] - h + 1)), int(rng.integers(0, size[1] - w + 1))
        trial = obstacles.copy()
        trial[r : r + h, c : c + w] = True
        if is_connected(trial):
            obstacles = trial
    return obstacles


def make_test_grids(folder: Path = GRID_DIR) -> list[Path]:
    """Draw the nine test maps from :data:`TEST_SEEDS` and write them (run once; stored)."""
    paths = []
    for k, seed in enumerate(TEST_SEEDS, start=1):
        obstacles = random_grid(np.random.default_rng(seed))
        text = "\n".join("  " + line for line in grid_text(obstacles).splitlines())
        path = folder / f"test{k}.yaml"
        path.write_text(
            f"description: >-\n  Seed 003 test map {k} of 9: random obstacle blocks, about 10 %"
            f" of the cells,\n  drawn by envs.core.grids.random_grid with seed {seed}.\n"
            f"size: [{obstacles.shape[0]}, {obstacles.shape[1]}]\ngrid: |\n{text}\n"
        )
        paths.append(path)
    return paths
