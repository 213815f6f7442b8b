"""``idrl_navigation_v0``: robots reaching scattered targets among unknown obstacles (seed 000).

Jin, Zhang, Yuan and Zhang, "Efficient multi-agent cooperative navigation in unknown
environments with interlaced deep reinforcement learning", ICASSP 2019 (seed 000,
slides only). Every target must be reached by some robot, without collisions, as soon
as possible: the objective is the *maximum* navigation time over robots.

Per robot and step (the slides' formulation):
- state: 7 range beams over [-90, 90] degrees of the heading, the relative position of
  every target (robot frame) with whether it is reached yet, and of every other robot;
- action: a steering direction in [-pi/2, pi/2] relative to the heading (a ``Box`` in
  [-1, 1]); the robot turns by it and advances ``speed * dt``;
- reward (the slides' r_t):

      r = -1                                    a step's time cost
          + C1         once, in the step every target has been reached
          - C2 * #(other robots within d_r)     (centre to centre)
          - C3 * #(obstacles within d_r)        (centre to the obstacle's surface)

- a target counts once, when the first robot's centre comes within ``target_radius``;
  the episode ends when all are reached (terminated) or at ``max_time`` (truncated).

Whose episode ends when: the slides give the objective (each robot's navigation time,
the team's the maximum of them: min E[T_max]) but not the episode's bookkeeping. Two
readings, the constructor argument ``episode_end``:
- ``"team"``: every robot acts, and pays the time cost, until every target is reached;
  reaching a target changes nothing in a robot's own reward (only C1 at the end pays);
- ``"robot"``: a robot's own episode ends (PettingZoo's per-agent termination) in the
  step it reaches a target it may claim: under free assignment one no other robot
  reached before, under random assignment its own. It then stays where it is, an
  obstacle to the others, and its time cost stops; the team's episode ends as in
  ``"team"``, and C1 goes to the robots still driving in that step. A robot's final
  info then says ``outcome="arrived"``; the team's figures are in the last robot's.

A robot cannot enter an obstacle or another robot: a move that would overlap one is
refused (the robot stays where it was) and counted as a collision.

Not published, so ours (every value a field of :class:`IDRLParams`): a 30 x 30 m walled
arena, 3 robots of radius 0.3 m at 1 m/s, 3 targets of radius 0.5 m, dt 0.1 s, 60 s per
episode, 10 obstacles (circles and squares at random angles, size drawn from U(1, 2) or
U(3, 4) m), kept 1.5 m from every start and target; beams of 5 m; d_r = 1 m, d_e = 2 m;
C1 = 100, C2 = C3 = 5. With ``target_assignment="random"`` each robot is given one
target at the start and lists it first (the slides' DDPG baseline); ``share_choices``
adds the slides' future work, robots telling each other which target they chose: the
action gets a second component, the announced target, and each robot observes the
others' last announcements. ``switch_cost`` (beyond the slides: IDRL's choice flickers
between two targets, issue 16) charges a robot in a step where its announced target
changes while the target it announced before is still unreached; the action then has the
announcement as its second component, and each robot's state ends with its own last
announcement (one-hot), so that a stateless policy can learn to keep its choice.
``c_target`` (beyond the slides, issue 16) pays a robot on the step it reaches a target
nobody had reached: the team's -1 a step gives every robot the same reward whichever
target it chose, so a choice that duplicates another robot's costs the chooser nothing
of its own. ``shaping`` (beyond the slides, issue 16: the flat learners are paid nothing
for approaching a target) adds potential-based shaping to each robot's reward, Phi minus
the robot's distance to its target in steps at full speed (its assigned target under
``random`` assignment, else the nearest unreached one; 0 once there is none), so that
driving straight at it earns ``shaping`` times gamma a step more than standing still, and
the optimal policies stay the slides'.
"""

import math
from dataclasses import dataclass

import gymnasium
import numpy as np
from gymnasium.utils import seeding
from numba import njit

from envs.core.base import StudyParallelEnv, parallel_metadata
from envs.core.factories import pettingzoo_factories
from envs.core.metrics import Metric
from envs.core.params import check_choice, check_flag, check_ranges
from envs.core.render import COLOURS, Canvas
from envs.core.robots import CircleRobot
from envs.core.sensors import RayScanner, clearance
from envs.core.shaping import shaping_term
from envs.core.units import DT
from envs.core.world import World

OBSTACLE_SIZES = {"1-2": (1.0, 2.0), "3-4": (3.0, 4.0)}
ASSIGNMENTS = ("free", "random")
EPISODE_ENDS = ("team", "robot")
OUTCOMES = ("complete", "timeout", "arrived")
METRICS = (
    Metric("arrival", kind="mean", higher_is_better=True,
           description="share of the targets reached (the slides' arrival rate)",
           key="arrival_rate", per_episode=True),
    Metric("max_time", kind="time", higher_is_better=False,
           description="time the last target was reached; the time limit when not all were",
           key="max_navigation_time", per_episode=True),
    Metric("max_time_complete", kind="time", higher_is_better=False,
           description="the same, of the episodes reaching every target",
           key="max_navigation_time", per_episode=True, outcomes=("complete",)),
    Metric("complete", kind="rate", higher_is_better=True,
           description="share of episodes reaching every target",
           outcomes=("complete",), per_episode=True),
    Metric("collision", kind="mean", higher_is_better=False,
           description="share of episodes with a collision", key="collided",
           per_episode=True, percent=True),
    Metric("arrival_collision_free", kind="mean", higher_is_better=True,
           description="arrival in the episodes without a collision, 0 in the others",
           key="arrival_collision_free", per_episode=True),
)  # fmt: skip


@dataclass(frozen=True)
class IDRLParams:
    """The environment's parameters (SI units); none is published, all are ours.

    :param n_robots: robots.
    :param n_targets: targets (as many as robots in the slides).
    :param obstacle_size: ``"1-2"`` or ``"3-4"``: diameters / sides drawn from U(1, 2) or
        U(3, 4) m, the two rows of the slides' table.
    :param n_obstacles: obstacles per episode.
    :param arena: side of the square arena [m].
    :param speed: every robot's speed [m/s].
    :param max_time: episode length [s] (``max_time / 0.1`` steps).
    :param robot_radius: [m].
    :param target_radius: a target is reached within this of a robot's centre [m].
    :param n_beams: range beams, spread evenly over [-90, 90] degrees.
    :param beam_range: [m].
    :param d_r: the penalty distance of C2 and C3 [m].
    :param d_e: IDRL's switch: an obstacle this close in the target's direction [m].
    :param c1: the team's reward once every target is reached.
    :param c2: cost per step of each other robot within d_r.
    :param c3: cost per step of each obstacle within d_r.
    :param clearance: obstacles keep this far from starts and targets [m].
    :param target_assignment: ``free`` (IDRL, MADDPG) or ``random`` (one target each, first).
    :param share_choices: robots announce a target and hear the others' announcements.
    :param switch_cost: cost of changing one's announced target while the old one is
        unreached (0: none, the slides; > 0 adds the announcement to the action and one's
        own last announcement to the state).
    :param episode_end: ``"team"`` or ``"robot"``: whose episode a reached target ends (the
        module docstring).
    :param c_target: reward to a robot on the step it reaches a target nobody had reached
        (0: none, the slides).
    :param shaping: weight of the potential-based shaping term (module docstring; 0: none,
        the slides).
    :param shaping_gamma: the discount of the shaping term; set it to the learner's gamma.
    """

    n_robots: int = 3
    n_targets: int = 3
    obstacle_size: str = "1-2"
    n_obstacles: int = 10
    arena: float = 30.0
    speed: float = 1.0
    max_time: float = 60.0
    robot_radius: float = 0.3
    target_radius: float = 0.5
    n_beams: int = 7
    beam_range: float = 5.0
    d_r: float = 1.0
    d_e: float = 2.0
    c1: float = 100.0
    c2: float = 5.0
    c3: float = 5.0
    clearance: float = 1.5
    target_assignment: str = "free"
    share_choices: bool = False
    switch_cost: float = 0.0
    episode_end: str = "team"
    c_target: float = 0.0
    shaping: float = 0.0
    shaping_gamma: float = 0.99

    def __post_init__(self) -> None:
        check_choice("obstacle_size", self.obstacle_size, sorted(OBSTACLE_SIZES))
        check_choice("episode_end", self.episode_end, EPISODE_ENDS)
        check_choice("target_assignment", self.target_assignment, ASSIGNMENTS)
        check_flag("share_choices", self.share_choices)
        ranges = {
            "n_robots": (1, 20), "n_targets": (1, 20), "n_obstacles": (0, 100),
            "arena": (5.0, 1000.0), "speed": (0.01, 100.0), "max_time": (0.1, 1e5),
            "robot_radius": (0.01, 5.0), "target_radius": (0.01, 5.0), "n_beams": (1, 360),
            "beam_range": (0.1, 100.0), "d_r": (0.0, 100.0), "d_e": (0.0, 100.0),
            "c1": (0.0, 1e6), "c2": (0.0, 1e6), "c3": (0.0, 1e6), "clearance": (0.0, 50.0),
            "switch_cost": (0.0, 1e6), "c_target": (0.0, 1e6), "shaping": (0.0, 100.0),
            "shaping_gamma": (0.0, 1.0),
        }  # fmt: skip
        check_ranges(self, ranges, whole=("n_robots", "n_targets", "n_obstacles", "n_beams"))
        if self.target_assignment == "random" and self.n_targets != self.n_robots:
            raise ValueError("target_assignment='random' needs as many targets as robots")
        if self.episode_end == "robot" and self.n_targets > self.n_robots:
            raise ValueError("episode_end='robot' needs n_targets <= n_robots (each ends at one)")


class IDRLNavigationEnv(StudyParallelEnv):
    """Robots reaching scattered targets among random obstacles (seed 000).

    Every robot's final ``info`` holds the episode's ``outcome`` (``complete`` or
    ``timeout``), ``targets_reached``, ``arrival_rate``, ``max_navigation_time`` [s] (the
    time limit when not every target was reached), ``collisions``, ``collided`` and
    ``arrival_collision_free`` (the arrival rate, 0 when the episode had a collision).

    Constructor arguments: :class:`~envs.core.base.StudyParallelEnv`'s, and the fields
    of :class:`IDRLParams`.
    """

    metadata = parallel_metadata("idrl_navigation_v0", render_fps=int(1 / DT))
    step_seconds = DT
    params_class = IDRLParams
    outcomes = OUTCOMES
    metrics = METRICS

    @classmethod
    def variants(cls) -> list[dict]:
        """One constructor argument set per distinct setting, for conformance tests."""
        return [
            {"obstacle_size": "1-2"}, {"obstacle_size": "3-4"},
            {"target_assignment": "random"}, {"share_choices": True},
            {"episode_end": "robot"}, {"episode_end": "robot", "target_assignment": "random"},
            {"switch_cost": 1.0}, {"c_target": 10.0},
            {"target_assignment": "random", "shaping": 1.0},
        ]  # fmt: skip

    def setup(self) -> None:
        p = self.params
        self.max_steps = int(round(p.max_time / DT))
        n, m = p.n_robots, p.n_targets
        self.possible_agents = [f"robot_{i}" for i in range(n)]
        self.robot = CircleRobot(
            radius=p.robot_radius, v_max=p.speed, w_max=(np.pi / 2) / DT,
            goal_tolerance=p.target_radius,
        )  # fmt: skip
        self.world = World(self.robot, n, DT)
        angles = np.linspace(-np.pi / 2, np.pi / 2, p.n_beams) if p.n_beams > 1 else np.zeros(1)
        self.scanner = RayScanner(angles, np.zeros((p.n_beams, 2)), p.beam_range)
        self.scale = p.arena * math.sqrt(2)
        widths = {"beams": p.n_beams, "targets": 3 * m, "robots": 2 * (n - 1),
                  "choices": (n - 1) * m if p.share_choices else 0,
                  "own_choice": m if p.switch_cost > 0 else 0}  # fmt: skip
        ends = np.cumsum(list(widths.values())).tolist()
        self.obs_parts = {
            k: slice(e - w, e) for (k, w), e in zip(widths.items(), ends, strict=True)
        }
        """Where each part of a robot's state lies: ``beams``, ``targets`` (x, y, reached per
        target), ``robots`` (x, y per other robot), ``choices``, ``own_choice``."""
        self.announces = p.share_choices or p.switch_cost > 0
        extra = widths["choices"] + widths["own_choice"]
        dim = ends[-1]
        low = np.concatenate(
            [np.zeros(p.n_beams), np.tile([-1, -1, 0], m), -np.ones(2 * (n - 1)),
             np.zeros(extra)]
        )  # fmt: skip
        self._observation_space = gymnasium.spaces.Box(
            low.astype(np.float32), np.ones(dim, np.float32)
        )
        self._action_space = gymnasium.spaces.Box(
            -1.0, 1.0, (2 if self.announces else 1,), np.float32
        )
        self.state_space = gymnasium.spaces.Box(
            np.tile(self._observation_space.low, n), np.tile(self._observation_space.high, n)
        )
        self.np_random, _ = seeding.np_random(None)
        self.pose = np.zeros((n, 3))
        self.targets = np.zeros((m, 2))
        self.reached = np.zeros(m, dtype=bool)
        self.assigned = np.arange(n) % m
        self.choices = np.full(n, -1)
        self.beams = np.full((n, p.n_beams), p.beam_range)
        self.steps, self.collisions, self.last_arrival = 0, 0, 0.0
        self.paths: list[list] = []
        self._owner = np.arange(n, dtype=np.int64)
        self._obs = np.zeros((n, dim), np.float32)

    def observation_space(self, agent: str) -> gymnasium.spaces.Box:
        return self._observation_space

    def action_space(self, agent: str) -> gymnasium.spaces.Box:
        return self._action_space

    def state(self) -> np.ndarray:
        """PettingZoo's global state: every robot's observation, in agent order (MADDPG's view)."""
        return self._obs.ravel().copy()

    # --- reset -------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        """Start an episode. ``options`` may fix ``poses`` (n, 3), ``targets`` (m, 2) and
        ``obstacles``: a list of ``("circle", x, y, diameter)`` / ``("square", x, y, side,
        angle)`` (hand-made situations); what is not given is drawn from the seed."""
        if seed is not None:
            self.np_random, _ = seeding.np_random(seed)
        p, rng, options = self.params, self.np_random, options or {}
        n, m = p.n_robots, p.n_targets
        for i in range(n):
            self.world.park(i)
        self.world.set_obstacles([])
        points = self._free_points(n + m, 2 * p.robot_radius + 1.0)
        self.pose[:, :2] = points[:n]
        self.pose[:, 2] = rng.uniform(-np.pi, np.pi, n)
        self.targets[:] = points[n:]
        if "poses" in options:
            self.pose[:] = np.asarray(options["poses"], dtype=float).reshape(n, 3)
        if "targets" in options:
            self.targets[:] = np.asarray(options["targets"], dtype=float).reshape(m, 2)
        polygons, circles = self._obstacles(options.get("obstacles"))
        walls = self._walls()
        self.world.set_obstacles(walls + polygons, circles)
        for i in range(n):
            self.world.place(i, *self.pose[i])
        self.n_walls = len(walls)
        self.reached[:] = False
        self.assigned = (
            rng.permutation(m)[:n] if p.target_assignment == "random" else np.arange(n) % m
        )
        self.order = np.tile(np.arange(m), (n, 1))  # the targets' order in each robot's state
        if p.target_assignment == "random":  # each robot lists its own target first
            self.order = np.array([[a] + [k for k in range(m) if k != a] for a in self.assigned])
        self.choices[:] = -1
        self.steps, self.collisions, self.last_arrival = 0, 0, 0.0
        self.agents = self.possible_agents[:]
        self._was_reset = True
        self._phi = self._potential()
        obs = self._observe(list(range(n)))
        if self.record_trajectories:
            self.paths = [[self.pose[i, :2].copy()] for i in range(n)]
        if self.render_mode == "human":
            self.render()
        return dict(zip(self.agents, obs, strict=True)), {a: {} for a in self.agents}

    def _free_points(self, k: int, spacing: float) -> np.ndarray:
        """``k`` points inside the arena, ``spacing`` apart (starts, then targets)."""
        p, rng = self.params, self.np_random
        margin = p.robot_radius + 0.5
        points: list[np.ndarray] = []
        for _ in range(100_000):
            q = rng.uniform(margin, p.arena - margin, 2)
            if all(np.hypot(*(q - r)) >= spacing for r in points):
                points.append(q)
                if len(points) == k:
                    return np.array(points)
        raise RuntimeError("no room for the starts and targets")

    def _walls(self) -> list[np.ndarray]:
        a, t = self.params.arena, 0.5
        box = lambda x0, y0, x1, y1: np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])  # noqa: E731
        return [
            box(-t, -t, a + t, 0),
            box(-t, a, a + t, a + t),
            box(-t, 0, 0, a),
            box(a, 0, a + t, a),
        ]

    def _obstacles(self, given) -> tuple[list[np.ndarray], np.ndarray]:
        """Circles and squares at random angles, sizes from U(lo, hi), clear of starts/targets."""
        p, rng = self.params, self.np_random
        lo, hi = OBSTACLE_SIZES[p.obstacle_size]
        keep = np.vstack([self.pose[:, :2], self.targets])
        polygons, circles = [], []
        specs = given
        if specs is None:
            specs = []
            for k in range(p.n_obstacles):
                for _ in range(200):
                    size = rng.uniform(lo, hi)
                    x, y = rng.uniform(0, p.arena, 2)
                    kind = ("circle", "square")[k % 2]
                    reach = size / 2 * (1 if kind == "circle" else math.sqrt(2))
                    if np.hypot(*(keep - [x, y]).T).min() >= reach + p.clearance:
                        specs.append((kind, x, y, size, rng.uniform(0, np.pi / 2)))
                        break
        for kind, x, y, size, *rest in specs:
            if kind == "circle":
                circles.append((x, y, size / 2))
            else:
                a = rest[0] if rest else 0.0
                c, s = math.cos(a), math.sin(a)
                h = size / 2
                corners = ((-h, -h), (h, -h), (h, h), (-h, h))
                polygons.append(
                    np.array([[x + c * u - s * v, y + s * u + c * v] for u, v in corners])
                )
        return polygons, np.array(circles, dtype=float).reshape(-1, 3)

    # --- step: the contract's hooks (envs.core.base) -----------------------------------------
    def _move(self, live: list[int], actions: list) -> None:
        """The robots ``live`` drive one step at 1 m/s under their steering (the others
        stay where they are); a move into a wall, an obstacle or a robot is refused."""
        p, n = self.params, self.params.n_robots
        live = np.array(live)
        moving = np.zeros(n, dtype=bool)
        moving[live] = True
        acts = np.array([np.ravel(a) for a in actions], dtype=float)
        steer = np.zeros(n)
        steer[live] = np.clip(acts[:, 0], -1.0, 1.0)
        self._switched = np.zeros(len(live), dtype=bool)
        if self.announces:
            share = (np.clip(acts[:, 1], -1, 1) + 1) / 2 * p.n_targets
            chosen = np.minimum(share.astype(int), p.n_targets - 1)
            before = self.choices[live]
            kept = before < 0  # no announcement yet
            kept |= self.reached[np.maximum(before, 0)]  # the old target is reached: free
            self._switched = (chosen != before) & ~kept
            self.choices[live] = chosen
        old = self.pose.copy()
        x, y, phi = self.robot.move(old[:, 0], old[:, 1], old[:, 2], moving.astype(float), steer)
        self.pose[:, 0], self.pose[:, 1], self.pose[:, 2] = x, y, phi
        self.world.move(list(range(n)), self.pose.tolist())
        # pymunk's exact shape queries, asked only of robots within reach of something
        reach = clearance(self.pose[:, :2], *self.world.sensing_scene(self.pose), self._owner)
        blocked = np.zeros(n, dtype=bool)
        for i in np.flatnonzero((reach < self.robot.bounding_radius) & moving):
            blocked[i] = self._overlaps(i)
        if blocked.any():  # refused moves: back to where they were (heading kept)
            self.pose[blocked, :2] = old[blocked, :2]
            for i in np.flatnonzero(blocked):
                self.world.place(i, *self.pose[i])
            self.collisions += int(blocked.sum())
        self.steps += 1
        before = self.reached.copy()
        self._arrived = self._arrivals(before, moving)[live]
        if p.c_target:
            self._first = first_reachers(self.pose, self.targets, before, p.target_radius)[live]
        self.reached |= targets_reached(self.pose, self.targets, p.target_radius)
        if self.reached.any() and not np.array_equal(before, self.reached):
            self.last_arrival = self.steps * DT
        if self.record_trajectories:
            for i in range(n):
                self.paths[i].append(self.pose[i, :2].copy())

    def _reward(self, live: list[int]) -> np.ndarray:
        """The slides' r_t (module docstring): -1 - C2 (robots within d_r) - C3 (obstacles
        within d_r), -switch_cost for a changed announcement, +c_target to a robot reaching
        a target first, +C1 when every target is reached."""
        p = self.params
        near_robots, near_obstacles = near_counts(
            self.pose,
            self.world.obstacle_circles,
            self.world.obstacle_segments[4 * self.n_walls :],
            p.d_r,
        )
        rewards = (-1.0 - p.c2 * near_robots - p.c3 * near_obstacles)[live]
        rewards -= p.switch_cost * self._switched
        if p.c_target:
            rewards += p.c_target * self._first
        if p.shaping:
            after = np.zeros(p.n_robots) if self.reached.all() else self._potential()
            rewards += shaping_term(self._phi, after, p.shaping_gamma)[live]
            self._phi = after
        if self.reached.all():
            rewards += p.c1
        return rewards

    def _potential(self) -> np.ndarray:
        """Per robot, Phi of the shaping term: minus ``shaping`` times its distance to its
        target in steps at full speed (0 without a target)."""
        p = self.params
        if not p.shaping:
            return np.zeros(p.n_robots)
        d = np.hypot(*(self.pose[:, None, :2] - self.targets[None]).transpose(2, 0, 1))
        done = self.reached[None, :]
        if p.target_assignment == "random":
            d = d[np.arange(p.n_robots), self.assigned][:, None]
            done = self.reached[self.assigned][:, None]
        d = np.where(done, np.inf, d).min(axis=1)
        return -p.shaping * np.where(np.isfinite(d), d, 0.0) / (p.speed * DT)

    def _outcomes(self, live: list[int]) -> list[str | None]:
        complete = bool(self.reached.all())
        timeout = not complete and self.steps >= self.max_steps
        return [
            "complete" if complete else "arrived" if here else "timeout" if timeout else None
            for here in self._arrived
        ]

    def _arrivals(self, reached_before: np.ndarray, moving: np.ndarray) -> np.ndarray:
        """Per robot: does its episode end by reaching a target this step (the ``"robot"``
        reading; always False under ``"team"``).

        :param reached_before: the targets reached before this step.
        :param moving: the robots still driving this step.
        """
        p = self.params
        if p.episode_end == "team":
            return np.zeros(p.n_robots, dtype=bool)
        d = np.hypot(*(self.pose[:, None, :2] - self.targets[None]).transpose(2, 0, 1))
        within = d < p.target_radius  # (robot, target)
        if p.target_assignment == "random":
            return within[np.arange(p.n_robots), self.assigned]
        arrived, claimed = np.zeros(p.n_robots, dtype=bool), reached_before.copy()
        for i in np.flatnonzero(moving):  # a target ends one robot's episode, the first's
            free = np.flatnonzero(within[i] & ~claimed)
            if free.size:
                arrived[i], claimed[free[0]] = True, True
        return arrived

    def _overlaps(self, i: int) -> bool:
        hit_world, hit_robots = self.world.contacts(i)
        return hit_world or bool(hit_robots)

    def _final_info(self, i: int, outcome: str) -> dict:
        info = {
            "outcome": outcome,
            "is_success": outcome == "complete",
            "steps": self.steps,
            "targets_reached": int(self.reached.sum()),
            "arrival_rate": float(self.reached.mean()),
            "max_navigation_time": self.last_arrival
            if outcome == "complete"
            else self.params.max_time,
            "collisions": self.collisions,
            "collided": float(self.collisions > 0),
            "arrival_collision_free": float(self.reached.mean()) * (self.collisions == 0),
        }
        if self.record_trajectories:
            info.update(trajectory=np.array(self.paths[i]), scene=self.scene())
        return info

    def scene(self) -> dict:
        """The arena for figures: ``size``, obstacle ``polygons`` and ``circles``, ``targets``."""
        return {
            "size": (self.params.arena, self.params.arena),
            "polygons": [q.copy() for q in self.world.obstacles[self.n_walls :]],
            "circles": self.world.obstacle_circles.copy(),
            "targets": self.targets.copy(),
        }

    # --- observation -------------------------------------------------------------------------
    def _scan(self) -> np.ndarray:
        scene = self.world.sensing_scene(self.pose)
        return self.scanner.scan(self.pose, *scene, self._owner)

    def _observe(self, live: list[int]) -> np.ndarray:
        """Every robot's state (kept for ``state()``) from fresh beams; the rows of ``live``."""
        p = self.params
        self.beams = self._scan()
        self._obs = observation(
            self.pose, self.targets, self.reached, self.order, self.beams, self.choices,
            p.beam_range, self.scale, p.share_choices, p.switch_cost > 0, p.n_targets,
        )  # fmt: skip
        return self._obs[live]

    # --- rendering, benchmarking -------------------------------------------------------------
    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        canvas = Canvas((self.params.arena, self.params.arena))
        canvas.obstacles(self.world)
        for k, t in enumerate(self.targets):
            colour = (150, 150, 150) if self.reached[k] else COLOURS["goal"]
            canvas.circle(t, self.params.target_radius, outline=colour, width=2)
            canvas.text(t + self.params.target_radius, str(k), colour)
        canvas.rays(self.scanner, self.pose, self.beams, np.ones(self.params.n_robots, bool))
        canvas.robots(self.robot, self.pose, np.ones(self.params.n_robots, bool))
        frame = canvas.array()
        if self.render_mode == "human":
            self.window.show(frame)
            return None
        return frame

    def raw_step(self) -> None:
        """The scene's cost alone: every robot moved a little, one pymunk step, every beam cast."""
        self.pose[:, 2] += 0.01
        self.world.move(list(range(self.params.n_robots)), self.pose.tolist())
        self._scan()


@njit(cache=True)
def near_counts(pose, circles, segments, d_r):
    """Per robot: other robots with centres within ``d_r``, and obstacles (circles; convex
    polygons given by their edges, four per square) whose surface is within ``d_r``."""
    n = pose.shape[0]
    robots = np.zeros(n)
    obstacles = np.zeros(n)
    for i in range(n):
        x, y = pose[i, 0], pose[i, 1]
        for j in range(n):
            if j != i and math.hypot(pose[j, 0] - x, pose[j, 1] - y) < d_r:
                robots[i] += 1
        for k in range(circles.shape[0]):
            if math.hypot(circles[k, 0] - x, circles[k, 1] - y) - circles[k, 2] < d_r:
                obstacles[i] += 1
        for q in range(segments.shape[0] // 4):
            best = 1e18
            for e in range(4 * q, 4 * q + 4):
                ax, ay = segments[e, 0, 0], segments[e, 0, 1]
                ex, ey = segments[e, 1, 0] - ax, segments[e, 1, 1] - ay
                t = min(max(((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey), 0.0), 1.0)
                best = min(best, math.hypot(x - ax - t * ex, y - ay - t * ey))
            if best < d_r:
                obstacles[i] += 1
    return robots, obstacles


@njit(cache=True)
def targets_reached(pose, targets, radius):
    """Targets with some robot's centre within ``radius``."""
    hit = np.zeros(targets.shape[0], dtype=np.bool_)
    for k in range(targets.shape[0]):
        for i in range(pose.shape[0]):
            if math.hypot(targets[k, 0] - pose[i, 0], targets[k, 1] - pose[i, 1]) < radius:
                hit[k] = True
    return hit


@njit(cache=True)
def first_reachers(pose, targets, reached_before, radius):
    """Robots whose centre is within ``radius`` of a target not in ``reached_before``."""
    first = np.zeros(pose.shape[0], dtype=np.bool_)
    for k in range(targets.shape[0]):
        if reached_before[k]:
            continue
        for i in range(pose.shape[0]):
            if math.hypot(targets[k, 0] - pose[i, 0], targets[k, 1] - pose[i, 1]) < radius:
                first[i] = True
    return first


@njit(cache=True)
def observation(pose, targets, reached, order, beams, choices, beam_range, scale, share, own, m):
    """Per robot: beams / range, then per target (in ``order``) its relative (x, y) in the
    robot frame / scale and whether it is reached, then every other robot's relative (x, y),
    then (``share``) the others' announced targets, one-hot, then (``own``) its own."""
    n, b = pose.shape[0], beams.shape[1]
    dim = b + 3 * m + 2 * (n - 1) + ((n - 1) * m if share else 0) + (m if own else 0)
    obs = np.zeros((n, dim), dtype=np.float32)
    for i in range(n):
        c, s = math.cos(pose[i, 2]), math.sin(pose[i, 2])
        for k in range(b):
            obs[i, k] = beams[i, k] / beam_range
        for j in range(m):
            t = order[i, j]
            dx, dy = targets[t, 0] - pose[i, 0], targets[t, 1] - pose[i, 1]
            obs[i, b + 3 * j] = (c * dx + s * dy) / scale
            obs[i, b + 3 * j + 1] = (-s * dx + c * dy) / scale
            obs[i, b + 3 * j + 2] = 1.0 if reached[t] else 0.0
        col = b + 3 * m
        for j in range(n):
            if j == i:
                continue
            dx, dy = pose[j, 0] - pose[i, 0], pose[j, 1] - pose[i, 1]
            obs[i, col] = (c * dx + s * dy) / scale
            obs[i, col + 1] = (-s * dx + c * dy) / scale
            col += 2
        if share:
            for j in range(n):
                if j != i:
                    if choices[j] >= 0:
                        obs[i, col + choices[j]] = 1.0
                    col += m
        if own and choices[i] >= 0:
            obs[i, col + choices[i]] = 1.0
    return obs


raw_env = IDRLNavigationEnv
env, parallel_env = pettingzoo_factories(raw_env)
