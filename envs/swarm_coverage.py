"""``swarm_coverage_v0``: three robots covering every free cell of a 20 x 20 grid (seed 003).

Tan and Karaköse, "Proximal policy based deep reinforcement learning approach
for swarm robots" (seed 003): PPO with a CNN and parameter sharing; the robots
must visit every free cell of a grid with fixed obstacles, within 500 steps.
No physics engine: a grid needs none, and the step is one compiled kernel.

Actions: 0 wait, 1 up, 2 down, 3 left, 4 right. Rewards per robot and step
(the seed's list, every value a constructor argument):

    +r_new       (+1)     the robot entered a cell no robot had covered
    -c_move      (-0.05)  the robot moved
    -c_stay      (-0.1)   the robot waited
    -c_illegal   (-0.5)   the move was refused: off the grid, into an obstacle or into a
                          robot (an illegal move is not also charged c_stay: our reading)
    +r_complete  (+200)   to every robot, once, in the step the grid is fully covered

Choices where the seed is silent (all in :class:`CoverageParams`):
- moves are simultaneous. Two robots trying to enter one cell are both refused, as
  are two robots trying to swap cells; a robot may enter a cell another robot leaves
  in the same step, unless that robot's move is refused (resolved until nothing
  changes). No robot has priority, as suits a shared policy.
- robots start on distinct random free cells, which count as covered;
- observation per robot: four channels, obstacles, itself, the other robots, the
  covered cells; ``view="absolute"`` gives them as 20 x 20 images of the grid as it lies
  (the closest public setup's image, docs/sources/seed003.md), ``view="egocentric"``
  (the default, beyond the paper: issue 17) in a 25 x 25 window centred on the robot,
  cells beyond the grid marked as obstacles, so that one local pattern means one thing
  on every map (trained on fig4, 93-96% completion of the unseen test maps against the
  absolute view's 27-65%: results/tables/seed003_coverage_beyond.md);
- an episode ends on full coverage (terminated) or after 500 steps (truncated).

Maps: ``fig4`` (the training map), ``test1`` ... ``test9`` (random, drawn once from
fixed seeds and stored), ``test`` (episode k on test map k mod 9 + 1, for pooled
tables) and ``random`` (a new random map every episode, beyond the paper).
"""

from dataclasses import dataclass

import gymnasium
import numpy as np
from gymnasium.utils import seeding
from numba import njit

from envs.core.base import StudyParallelEnv, parallel_metadata
from envs.core.factories import pettingzoo_factories
from envs.core.grids import available_grids, load_grid, random_grid
from envs.core.metrics import Metric
from envs.core.params import check_choice, check_ranges

AGENTS = tuple(f"robot_{i}" for i in range(6))
"""Robot names; the seed calls the first three agents A, B and C."""
MOVES = np.array([[0, 0], [-1, 0], [1, 0], [0, -1], [0, 1]], dtype=np.int64)
"""(row, column) change of each action: wait, up, down, left, right."""
OUTCOMES = ("complete", "timeout")
VIEWS = ("absolute", "egocentric")
METRICS = (
    Metric("complete", kind="rate", higher_is_better=True,
           description="share of episodes covering every free cell",
           outcomes=("complete",)),
    Metric("completion", kind="mean", higher_is_better=True,
           description="share of the free cells covered at the end",
           key="completion", per_episode=True, percent=True),
    Metric("steps_to_full", kind="time", higher_is_better=False,
           description="steps to full coverage, of the episodes completed",
           key="steps", per_episode=True, outcomes=("complete",), unit_name="steps"),
    Metric("team_reward", kind="mean", higher_is_better=True,
           description="the robots' rewards summed over the episode",
           key="team_reward", per_episode=True),
    *(Metric(f"reward_{name}", kind="mean", higher_is_better=True,
             description=f"agent {name}'s total reward (seed Table 1)",
             key="episode_reward", agent=f"robot_{i}") for i, name in enumerate("ABC")),
)  # fmt: skip
TEST_MAPS = tuple(f"test{k}" for k in range(1, 10))
COLOURS = np.array([[220, 60, 60], [60, 90, 220], [40, 170, 70], [230, 160, 30],
                    [150, 70, 200], [30, 170, 190]], dtype=np.uint8)  # fmt: skip


@dataclass(frozen=True)
class CoverageParams:
    """The environment's parameters (grid cells, steps, the seed's rewards).

    :param map_name: ``fig4``, ``test1``-``test9``, ``test`` (cycling the nine by episode
        seed) or ``random`` (a new map each episode).
    :param n_robots: robots on the grid (3 in the seed).
    :param max_steps: steps per episode (500).
    :param r_new: reward for entering a cell nobody covered yet.
    :param c_move: cost of a move.
    :param c_stay: cost of waiting.
    :param c_illegal: cost of a refused move.
    :param r_complete: reward to every robot when the grid is fully covered.
    :param random_share: share of obstacle cells of ``random`` maps.
    :param view: ``egocentric``: a ``view_size`` x ``view_size`` window centred on the
        robot, cells beyond the grid marked as obstacles (beyond the paper, issue 17);
        ``absolute``: the whole grid as it lies (the closest public setup's image).
    :param view_size: the egocentric window's side [cells], odd; 25 sees a 20 x 20 grid
        whole from its centre, 39 from any cell.
    """

    map_name: str = "fig4"
    n_robots: int = 3
    max_steps: int = 500
    r_new: float = 1.0
    c_move: float = 0.05
    c_stay: float = 0.1
    c_illegal: float = 0.5
    r_complete: float = 200.0
    random_share: float = 0.1
    view: str = "egocentric"
    view_size: int = 25

    def __post_init__(self) -> None:
        maps = [*available_grids(), "test", "random"]
        check_choice("map_name", self.map_name, maps)
        check_choice("view", self.view, VIEWS)
        if isinstance(self.view_size, int) and self.view_size % 2 == 0:
            raise ValueError(f"view_size={self.view_size} must be odd (the robot at its centre)")
        ranges = {
            "n_robots": (1, len(AGENTS)), "max_steps": (1, 100_000), "r_new": (0.0, 1e4),
            "c_move": (0.0, 1e4), "c_stay": (0.0, 1e4), "c_illegal": (0.0, 1e4),
            "r_complete": (0.0, 1e6), "random_share": (0.0, 0.5), "view_size": (1, 201),
        }  # fmt: skip
        check_ranges(self, ranges, whole=("n_robots", "max_steps", "view_size"))


class SwarmCoverageEnv(StudyParallelEnv):
    """Robots on a grid covering every free cell (seed 003).

    Each robot's final ``info`` holds ``outcome`` (``complete`` or ``timeout``),
    ``completion`` (share of free cells covered), ``steps``, its ``episode_reward``
    and the ``team_reward``.

    Constructor arguments: :class:`~envs.core.base.StudyParallelEnv`'s, and the fields
    of :class:`CoverageParams`.
    """

    metadata = parallel_metadata("swarm_coverage_v0", render_fps=10)
    params_class = CoverageParams
    outcomes = OUTCOMES
    metrics = METRICS

    @classmethod
    def variants(cls) -> list[dict]:
        """One constructor argument set per distinct setting, for conformance tests."""
        return [
            {"map_name": "fig4"}, {"map_name": "test3"}, {"map_name": "random"},
            {"map_name": "fig4", "view": "egocentric", "view_size": 9}, {"view": "absolute"},
        ]  # fmt: skip

    def setup(self) -> None:
        self.max_steps = self.params.max_steps
        fixed = self.params.map_name not in ("test", "random")
        self.obstacles = load_grid(self.params.map_name if fixed else "fig4").copy()
        self.shape = self.obstacles.shape
        n = self.params.n_robots
        self.possible_agents = list(AGENTS[:n])
        side = self.params.view_size
        image = self.shape if self.params.view == "absolute" else (side, side)
        self._observation_space = gymnasium.spaces.Box(0.0, 1.0, (4, *image), np.float32)
        self._action_space = gymnasium.spaces.Discrete(len(MOVES))
        self.np_random, _ = seeding.np_random(None)
        self.pos = np.zeros((n, 2), dtype=np.int64)
        self.owner = np.zeros(self.shape, dtype=np.int8)  # 0 free, i + 1 covered first by i
        self.returns = np.zeros(n)
        self.steps, self.n_covered, self.n_free = 0, 0, 1
        self.paths: list[list] = [[] for _ in range(n)]

    def observation_space(self, agent: str) -> gymnasium.spaces.Box:
        return self._observation_space

    def action_space(self, agent: str) -> gymnasium.spaces.Discrete:
        return self._action_space

    # --- reset -------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        """Start an episode. ``options={"cells": (n, 2) rows and columns}`` puts the robots
        there (hand-made situations); ``options={"covered": (rows, cols) bool}`` marks cells
        covered (robot A's) before the start."""
        if seed is not None:
            self.np_random, _ = seeding.np_random(seed)
        self._draw_map(seed)
        n = self.params.n_robots
        options = options or {}
        free_cells = np.argwhere(~self.obstacles)
        if "cells" in options:
            self.pos[:] = np.asarray(options["cells"], dtype=np.int64).reshape(n, 2)
            if len({tuple(p) for p in self.pos}) < n or self.obstacles[tuple(self.pos.T)].any():
                raise ValueError("options['cells'] must be distinct free cells")
        else:
            self.pos[:] = free_cells[self.np_random.choice(len(free_cells), n, replace=False)]
        self.owner[:] = 0
        if "covered" in options:
            self.owner[np.asarray(options["covered"], dtype=bool) & ~self.obstacles] = 1
        for i in range(n):
            if self.owner[tuple(self.pos[i])] == 0:
                self.owner[tuple(self.pos[i])] = i + 1
        self.n_free, self.n_covered = int((~self.obstacles).sum()), int((self.owner > 0).sum())
        self.returns[:] = 0.0
        self.steps = 0
        self.agents = self.possible_agents[:]
        self._was_reset = True
        self.paths = [[self._xy(i)] for i in range(n)] if self.record_trajectories else []
        if self.render_mode == "human":
            self.render()
        obs = self._observe(list(range(len(self.agents))))
        return dict(zip(self.agents, obs, strict=True)), {a: {} for a in self.agents}

    def _draw_map(self, seed: int | None) -> None:
        name = self.params.map_name
        if name == "random":
            self.obstacles = random_grid(self.np_random, self.shape, self.params.random_share)
        elif name == "test":  # a seed picks its map; an unseeded reset (a VecEnv's) draws one
            n = len(TEST_MAPS)
            k = int(self.np_random.integers(n)) if seed is None else seed % n
            self.obstacles = load_grid(TEST_MAPS[k]).copy()

    # --- step: the contract's hooks (envs.core.base) -----------------------------------------
    def _move(self, live: list[int], actions: list) -> None:
        """Every robot's move at once, refused into walls, obstacles and robots; the
        kernel also scores each robot's move (``_reward``)."""
        p = self.params
        acts = np.array([int(a) for a in actions], dtype=np.int64)
        self._rewards, self.n_covered = coverage_step(
            self.pos, acts, self.obstacles, self.owner, self.n_covered,
            p.r_new, p.c_move, p.c_stay, p.c_illegal,
        )  # fmt: skip
        self.steps += 1
        if self.record_trajectories:
            for i in live:
                self.paths[i].append(self._xy(i))

    def _reward(self, live: list[int]) -> np.ndarray:
        """The seed's reward list (module docstring): r_new, c_move, c_stay or c_illegal
        from ``coverage_step``, plus r_complete to every robot once the grid is covered."""
        rewards = self._rewards
        if self.n_covered == self.n_free:
            rewards += self.params.r_complete
        self.returns += rewards
        return rewards

    def _outcomes(self, live: list[int]) -> list[str | None]:
        complete = self.n_covered == self.n_free
        timeout = not complete and self.steps >= self.max_steps
        outcome = "complete" if complete else "timeout" if timeout else None
        return [outcome] * len(live)

    def action_masks(self) -> dict[str, np.ndarray]:
        """Per live robot, the actions not refused for sure: waiting, and every move that
        stays on the grid and out of obstacles (a move into a robot may still be refused:
        it depends on that robot's move). sb3-contrib's MaskablePPO reads these, one slot a
        robot, through :class:`experiments.vectorize.SeededSB3VecEnv`."""
        target = self.pos[:, None, :] + MOVES[None]  # (robot, action, 2)
        rows, cols = self.obstacles.shape
        inside = (target[..., 0] >= 0) & (target[..., 0] < rows)
        inside &= (target[..., 1] >= 0) & (target[..., 1] < cols)
        clipped = np.clip(target, 0, [rows - 1, cols - 1])
        free = inside & ~self.obstacles[clipped[..., 0], clipped[..., 1]]
        return {a: free[i] for i, a in enumerate(self.agents)}

    def _final_info(self, i: int, outcome: str) -> dict:
        info = {
            "outcome": outcome,
            "is_success": outcome == "complete",
            "completion": self.n_covered / self.n_free,
            "steps": self.steps,
            "episode_reward": float(self.returns[i]),
            "team_reward": float(self.returns.sum()),
        }
        if self.record_trajectories:
            info.update(trajectory=np.array(self.paths[i], dtype=float), scene=self.scene())
        return info

    def _xy(self, i: int) -> tuple[float, float]:
        """Robot i's cell centre in plot coordinates (x right, y up) [cells]."""
        r, c = self.pos[i]
        return (c + 0.5, self.shape[0] - r - 0.5)

    def scene(self) -> dict:
        """The grid for figures: ``size`` [cells] and the coverage ``image`` (rows from the top)."""
        return {"size": (self.shape[1], self.shape[0]), "image": self.coverage_image()}

    def _observe(self, live: list[int]) -> np.ndarray:
        if self.params.view == "egocentric":
            return egocentric_channels(self.pos, self.obstacles, self.owner, self.params.view_size)
        return observation_channels(self.pos, self.obstacles, self.owner)

    # --- rendering ---------------------------------------------------------------------------
    def coverage_image(self) -> np.ndarray:
        """Cells coloured by the robot that covered them first; obstacles black (rows, cols, 3)."""
        image = np.full((*self.shape, 3), 255, dtype=np.uint8)
        covered = self.owner > 0
        tint = COLOURS[self.owner[covered] - 1].astype(np.int16)
        image[covered] = (255 - (255 - tint) * 0.45).astype(np.uint8)
        image[self.obstacles] = 0
        return image

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        cell = 24
        image = np.kron(self.coverage_image(), np.ones((cell, cell, 1), dtype=np.uint8))
        yy, xx = np.mgrid[:cell, :cell]
        disc = (yy - cell / 2 + 0.5) ** 2 + (xx - cell / 2 + 0.5) ** 2 <= (cell * 0.4) ** 2
        for i, (r, c) in enumerate(self.pos):
            image[r * cell : (r + 1) * cell, c * cell : (c + 1) * cell][disc] = COLOURS[i]
        if self.render_mode == "human":
            self.window.show(image)
            return None
        return image

    def raw_step(self) -> None:
        """The grid logic alone (one :func:`coverage_step`, no observation, no dicts)."""
        acts = self.np_random.integers(0, len(MOVES), len(self.pos))
        p = self.params
        coverage_step(self.pos, acts, self.obstacles, self.owner, self.n_covered,
                      p.r_new, p.c_move, p.c_stay, p.c_illegal)  # fmt: skip


@njit(cache=True)
def coverage_step(pos, actions, obstacles, owner, n_covered, r_new, c_move, c_stay, c_illegal):
    """Move the robots at once, in place (module docstring's rules): their rewards and the
    new count of covered cells. ``pos`` (n, 2) rows/columns, ``owner`` the coverage map."""
    n = pos.shape[0]
    rows, cols = obstacles.shape
    target = pos.copy()
    legal = np.ones(n, dtype=np.bool_)
    for i in range(n):
        target[i, 0] += MOVES[actions[i], 0]
        target[i, 1] += MOVES[actions[i], 1]
        r, c = target[i, 0], target[i, 1]
        if r < 0 or r >= rows or c < 0 or c >= cols or obstacles[r, c]:
            legal[i] = False
    for i in range(n):  # one cell, two robots; or two robots swapping: both refused
        for j in range(i + 1, n):
            same = target[i, 0] == target[j, 0] and target[i, 1] == target[j, 1]
            swap = (target[i, 0] == pos[j, 0] and target[i, 1] == pos[j, 1]
                    and target[j, 0] == pos[i, 0] and target[j, 1] == pos[i, 1])  # fmt: skip
            moving = actions[i] != 0 and actions[j] != 0
            if (same or swap) and (moving or same):
                if actions[i] != 0:
                    legal[i] = False
                if actions[j] != 0:
                    legal[j] = False
    changed = True
    while changed:  # entering a cell whose robot stays (waits or is refused): refused
        changed = False
        for i in range(n):
            if not legal[i] or actions[i] == 0:
                continue
            for j in range(n):
                stays = actions[j] == 0 or not legal[j]
                if j != i and stays and target[i, 0] == pos[j, 0] and target[i, 1] == pos[j, 1]:
                    legal[i] = False
                    changed = True
    rewards = np.zeros(n)
    for i in range(n):
        if actions[i] == 0:
            rewards[i] = -c_stay
        elif not legal[i]:
            rewards[i] = -c_illegal
        else:
            pos[i, 0], pos[i, 1] = target[i, 0], target[i, 1]
            rewards[i] = -c_move
            if owner[pos[i, 0], pos[i, 1]] == 0:
                owner[pos[i, 0], pos[i, 1]] = i + 1
                rewards[i] += r_new
                n_covered += 1
    return rewards, n_covered


@njit(cache=True)
def observation_channels(pos, obstacles, owner):
    """Every robot's image (n, 4, rows, cols): obstacles, itself, the others, covered cells."""
    n = pos.shape[0]
    rows, cols = obstacles.shape
    obs = np.zeros((n, 4, rows, cols), dtype=np.float32)
    for r in range(rows):
        for c in range(cols):
            o = 1.0 if obstacles[r, c] else 0.0
            v = 1.0 if owner[r, c] > 0 else 0.0
            for i in range(n):
                obs[i, 0, r, c] = o
                obs[i, 3, r, c] = v
    for i in range(n):
        for j in range(n):
            obs[i, 1 if i == j else 2, pos[j, 0], pos[j, 1]] = 1.0
    return obs


raw_env = SwarmCoverageEnv
env, parallel_env = pettingzoo_factories(raw_env)


@njit(cache=True)
def egocentric_channels(pos, obstacles, owner, size):
    """Every robot's window (n, 4, size, size) centred on its cell: obstacles (and every
    cell beyond the grid), itself (the centre), the others, covered cells."""
    n = pos.shape[0]
    rows, cols = obstacles.shape
    half = size // 2
    obs = np.zeros((n, 4, size, size), dtype=np.float32)
    for i in range(n):
        for u in range(size):
            r = pos[i, 0] + u - half
            for v in range(size):
                c = pos[i, 1] + v - half
                if r < 0 or r >= rows or c < 0 or c >= cols:
                    obs[i, 0, u, v] = 1.0
                    continue
                if obstacles[r, c]:
                    obs[i, 0, u, v] = 1.0
                if owner[r, c] > 0:
                    obs[i, 3, u, v] = 1.0
        obs[i, 1, half, half] = 1.0
        for j in range(n):
            u, v = pos[j, 0] - pos[i, 0] + half, pos[j, 1] - pos[i, 1] + half
            if j != i and 0 <= u < size and 0 <= v < size:
                obs[i, 2, u, v] = 1.0
    return obs
