"""``swarmzoo/ObstacleAvoidance-v0``: one P3-DX avoiding static obstacles on its way (seed 004).

"Autonomous mobile robot obstacle avoidance with reinforcement learning"
(seed 004): DDPG drives a differential-drive robot with ultrasonic sensors
from a start to a goal among static obstacles; HER is its named next step.
The paper's simulator (CoppeliaSim), scene and constants are not published;
every choice below is ours and sits in :class:`ObstacleAvoidanceParams`, the
robot (:class:`~envs.core.robots.DiffDriveRobot`) or the map file:

- the robot: a P3-DX octagon 455 x 381 mm, wheels r 0.0975 m, track 0.33 m,
  wheel speeds -6 to 12 rad/s (at most 1.17 m/s forwards, so it can turn on the
  spot); one step is 0.05 s;
- 16 sonars at the P3-DX's mounts and angles, one ray each, 0.02 to 2 m
  (gym-vrep's range, docs/sources/seed004.md);
- the arena ``p3dx_arena``: a 6 x 6 m room, three cylinders, two boxes and a
  wall stub; 15 fixed start/goal pairs; at most 400 steps (20 s);
- arrival within d_th = 0.25 m of the goal; a collision is a real contact of the
  robot's shape with an obstacle (pymunk), not a sonar reading below d_collision.

Observation (20): the 16 sonar readings / range, the goal's distance / the
arena's diagonal and bearing / pi in the robot frame, v / v_max, w / w_max
(the seed's state). Action: a ``Box`` in [-1, 1]^2, the left and right wheel
speeds scaled into their range.

**Eq. 8, our reading.** The printed cases are garbled (">1, d < d_th", "-1, exists
D < d_collision", "-V_L cos(theta), exists otherwise D < d_prox"); docs/sources/seed004.md's
closest public setup reads them as below, and so do we, the cases checked in
this order (a collision in the step that reaches the goal counts as a collision):

    R = -c_collision            on a collision (the episode ends)
        +r_goal                 if d < d_th (the episode ends)
        -c_prox                 if some sonar reads D < d_prox
        v_L cos(theta)          otherwise

with v_L the linear speed [m/s] and theta the angle between the heading and the
goal's direction. v_L cos(theta) is the rate at which the goal distance shrinks,
so over an episode it pays about the distance covered towards the goal / dt.

``swarmzoo/ObstacleAvoidanceGoal-v0`` is the goal variant for HER: a ``Dict``
observation (``observation``: sonars, heading as cos/sin, v, w and the robot's
position; ``achieved_goal``: the position; ``desired_goal``: the goal), the sparse
reward 0 at the goal and -1 otherwise, and :meth:`compute_reward` and
:meth:`compute_terminated` over batches (a relabelled goal reached ends the episode
there; ``experiments.algos.her.TerminalHerReplayBuffer`` reads it).
A collision pays -c_collision, whose default 50 is -1 a step for ever at gamma 0.98:
with -1, crashing at once would pay more than any detour of more than one step, and
HER would learn to crash. At 50 crashing costs exactly what never arriving costs, so
``collision`` (both variants, beyond the paper) says what a collision does:

- ``"end"`` (the paper's): the episode ends, outcome ``collision``;
- ``"stop"``: the robot's move is refused, a bumper stop: it stays where it was
  before the step, at rest, the step pays -c_collision (and nothing else), and the
  episode goes on. The episode then ends at the goal or at the timeout, and the final
  ``info``'s ``collisions`` counts the steps that hit something (under ``"end"``: 0 or 1).
"""

import math
from dataclasses import asdict, dataclass

import gymnasium
import numpy as np
import pymunk
from gymnasium.utils import EzPickle
from numba import njit

from envs.core.maps import available_maps, draw_layout, load_map
from envs.core.metrics import Metric, outcome_rates
from envs.core.params import check_choice, check_ranges, params_from_arguments
from envs.core.render import draw_scene
from envs.core.robots import ROBOT_KINDS, DiffDriveRobot
from envs.core.sensors import RayScanner
from envs.core.world import World

OUTCOMES = ("success", "collision", "timeout")
METRICS = (
    *outcome_rates(OUTCOMES, higher=("success",)),
    Metric(
        "time_to_goal", kind="time", higher_is_better=False,
        description="time to the goal of the episodes that arrive",
        outcomes=("success",), key="navigation_time",
    ),
    Metric(
        "time_to_collision", kind="time", higher_is_better=True,
        description="time to the collision of the episodes a collision ends",
        outcomes=("collision",), key="navigation_time",
    ),
    Metric(
        "reach_at_collision", kind="mean", higher_is_better=True, unit_name="m",
        description="the robot's straight-line distance from its start when a collision "
        "ends the episode",
        outcomes=("collision",), key="distance_from_start",
    ),
    Metric(
        "progress_at_collision", kind="mean", higher_is_better=True, percent=True,
        description="the share of the start's distance to the goal closed when a "
        "collision ends the episode",
        outcomes=("collision",), key="goal_progress",
    ),
    Metric(
        "progress_at_timeout", kind="mean", higher_is_better=True, percent=True,
        description="the share of the start's distance to the goal closed when the step "
        "limit ends the episode (near 100%: the robot parks next to its goal)",
        outcomes=("timeout",), key="goal_progress",
    ),
)  # fmt: skip
PAIRS = ("fixed", "random")
OUTCOME_OF_CODE = (None, "success", "collision")
COLLISION_RULES = ("end", "stop")
GOAL_HEADING = slice(-6, -4)
"""Where cos and sin of the heading sit in the goal variant's ``observation`` (its last six
components: cos, sin, v, w, then the room-frame position x, y)."""
GOAL_POSITION = slice(-2, None)
"""The room-frame position [m] in the goal variant's ``observation``."""


@dataclass(frozen=True)
class ObstacleAvoidanceParams:
    """The environment's parameters, in SI units.

    :param map_name: a map file of ``envs/core/maps`` for a ``p3dx`` robot.
    :param pairs: ``fixed``: one of the map's start/goal pairs (jittered) each episode;
        ``random``: a start and a goal drawn anywhere free.
    :param max_steps: steps per episode; None takes the map's (400 = 20 s).
    :param sonar_range: the sonars' longest reading [m] (gym-vrep: 2 m).
    :param sonar_min_range: the sonars' blind zone [m] (gym-vrep: 0.02 m).
    :param d_th: the goal is reached within this distance [m] (eq. 8).
    :param d_prox: a sonar reading below this costs c_prox [m] (eq. 8).
    :param r_goal: reward on arrival (eq. 8).
    :param c_collision: penalty for a collision (eq. 8).
    :param c_prox: penalty for being within d_prox of an obstacle (eq. 8).
    :param clearance: random pairs keep this far from every obstacle [m].
    :param min_separation: random pairs lie at least this far apart [m].
    :param collision: what a collision does, one of :data:`COLLISION_RULES`: ``end`` the
        episode (the paper's) or ``stop`` the robot where it was, the episode going on.
    """

    map_name: str = "p3dx_arena"
    pairs: str = "fixed"
    max_steps: int | None = None
    sonar_range: float = 2.0
    sonar_min_range: float = 0.02
    d_th: float = 0.25
    d_prox: float = 0.1
    r_goal: float = 1.0
    c_collision: float = 1.0
    c_prox: float = 0.1
    clearance: float = 0.45
    min_separation: float = 2.0
    collision: str = "end"

    def __post_init__(self) -> None:
        check_choice("pairs", self.pairs, PAIRS)
        check_choice("collision", self.collision, COLLISION_RULES)
        check_choice("map_name", self.map_name, available_maps(("p3dx",)))
        ranges = {
            "max_steps": (1, 100_000),
            "sonar_range": (0.05, 100.0),
            "sonar_min_range": (0.0, 1.0),
            "d_th": (0.01, 10.0),
            "d_prox": (0.0, 10.0),
            "r_goal": (0.0, 1e4),
            "c_collision": (0.0, 1e4),
            "c_prox": (0.0, 1e4),
            "clearance": (0.0, 5.0),
            "min_separation": (0.0, 50.0),
        }
        check_ranges(self, ranges, whole=("max_steps",))
        if self.sonar_min_range >= self.sonar_range:
            raise ValueError("sonar_min_range must be below sonar_range")


@dataclass(frozen=True)
class ObstacleAvoidanceGoalParams(ObstacleAvoidanceParams):
    """The goal variant's parameters: as above, a collision costing 50 (see the module)."""

    c_collision: float = 50.0


class ObstacleAvoidanceEnv(gymnasium.Env, EzPickle):
    """One P3-DX driving from a start to a goal among static obstacles (seed 004).

    The final ``info`` holds ``outcome`` (one of :data:`OUTCOMES`), ``is_success``,
    ``steps``, ``navigation_time`` [s], ``collisions``, ``distance_from_start`` [m] (a
    straight line) and ``goal_progress`` (the share of the start's distance to the goal
    closed; 1 at the goal, negative further away than the start).

    :param render_mode: None or ``"rgb_array"``.
    :param record_trajectories: put the path (k, 2) [m], the goal and the arena
        (``scene``) in the final ``info``.
    :param kwargs: the fields of :class:`ObstacleAvoidanceParams`.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}
    params_class = ObstacleAvoidanceParams
    outcomes = OUTCOMES
    metrics = METRICS

    @classmethod
    def variants(cls) -> list[dict]:
        """One constructor argument set per distinct setting, for conformance tests."""
        return [{"pairs": p} for p in PAIRS] + [{"collision": "stop"}]

    def __init__(
        self, render_mode: str | None = None, record_trajectories: bool = False, **kwargs
    ) -> None:
        EzPickle.__init__(
            self, render_mode=render_mode, record_trajectories=record_trajectories, **kwargs
        )
        self.params = params_from_arguments(
            self.params_class,
            type(self).__name__,
            kwargs,
            render_mode,
            self.metadata["render_modes"],
        )
        self.map = load_map(self.params.map_name)
        self.robot: DiffDriveRobot = ROBOT_KINDS[self.map.robot]
        self.max_steps = self.params.max_steps or self.map.max_steps
        self.render_mode = render_mode
        self.record_trajectories = record_trajectories
        self.dt = self.robot.dt
        self.metadata = {**self.metadata, "render_fps": int(round(1 / self.dt))}

        angles, mounts = self.robot.sonars()
        self.scanner = RayScanner(
            angles, mounts, self.params.sonar_range, self.params.sonar_min_range
        )
        self.sensor_angles = angles
        self.world = World(self.robot, 1, self.dt)
        self.world.set_obstacles(self.map.obstacles, self.map.circles)
        self.d_max = float(np.hypot(*self.map.size))
        self.observation_space = self._make_observation_space()
        self.action_space = gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32)

        self.pose = np.zeros((1, 3))
        self.goal = np.zeros(2)
        self.velocity = np.zeros(2)  # v [m/s], w [rad/s] of the last step
        self.sonar = np.full(self.scanner.n_beams, self.params.sonar_range)
        self.steps = 0
        self.collisions = 0
        self.path: list[np.ndarray] = []
        self._owner = np.zeros(1, dtype=np.int64)
        self._robot = [0]

    # --- spaces ------------------------------------------------------------------------------
    def _velocity_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = self.robot.wheel_speed_range
        v_lo, v_hi = self.robot.wheel_radius * lo, self.robot.wheel_radius * hi
        return np.array([v_lo / self.robot.v_max, -1.0]), np.array([v_hi / self.robot.v_max, 1.0])

    def _make_observation_space(self) -> gymnasium.spaces.Space:
        v_lo, v_hi = self._velocity_bounds()
        low = np.concatenate([np.zeros(self.scanner.n_beams), [0.0, -1.0], v_lo])
        high = np.concatenate([np.ones(self.scanner.n_beams), [1.0, 1.0], v_hi])
        return gymnasium.spaces.Box(low.astype(np.float32), high.astype(np.float32))

    # --- reset -------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        """Start an episode; ``options={"start": (x, y, phi), "goal": (x, y)}`` sets both."""
        super().reset(seed=seed)
        options = options or {}
        if "start" in options or "goal" in options:
            start, goal = self._given_pair(options)
        elif self.params.pairs == "fixed":
            start, goal = self._fixed_pair()
        else:
            start, goal = self._random_pair()
        self.pose[0] = start
        self.world.place(0, *start)
        self.start = self.pose[0, :2].copy()
        self.goal = np.asarray(goal, dtype=float)
        self.velocity[:] = 0.0
        self.steps = 0
        self.collisions = 0
        self.sonar = self._scan()
        self.path = [self.pose[0, :2].copy()]
        return self._observe(), {}

    def _given_pair(self, options: dict) -> tuple[np.ndarray, np.ndarray]:
        start = np.asarray(options.get("start", self.map.starts[0]), dtype=float)
        goal = np.asarray(options.get("goal", self.map.goals[0]), dtype=float)
        if start.shape != (3,) or goal.shape != (2,):
            raise ValueError("options: start is (x, y, phi) and goal is (x, y)")
        return start, goal

    def _fixed_pair(self) -> tuple[np.ndarray, np.ndarray]:
        """One of the map's pairs; the start moved by up to ``start_jitter`` where free."""
        layout = draw_layout(self.map, self.np_random)
        start, goal = layout.starts[0], layout.goals[0]
        for _ in range(100):
            r = self.map.start_jitter * np.sqrt(self.np_random.uniform())
            a = self.np_random.uniform(-np.pi, np.pi)
            dphi = self.np_random.uniform(-self.map.heading_jitter, self.map.heading_jitter)
            pose = start + np.array([r * np.cos(a), r * np.sin(a), dphi])
            if self.is_free(pose[:2], self.robot.bounding_radius):
                return pose, goal
        return start.copy(), goal

    def _random_pair(self) -> tuple[np.ndarray, np.ndarray]:
        """A start and a goal anywhere ``clearance`` from obstacles, ``min_separation`` apart."""
        (w, h), c = self.map.size, self.params.clearance
        for _ in range(1000):
            a = self.np_random.uniform((c, c), (w - c, h - c))
            b = self.np_random.uniform((c, c), (w - c, h - c))
            if np.hypot(*(b - a)) < self.params.min_separation:
                continue
            if self.is_free(a, c) and self.is_free(b, c):
                heading = self.np_random.uniform(-np.pi, np.pi)
                return np.array([a[0], a[1], heading]), b
        raise RuntimeError(f"no free start/goal pair found on map {self.map.name!r}")

    def is_free(self, point: np.ndarray, clearance: float) -> bool:
        """No obstacle within ``clearance`` of ``point`` (pymunk's nearest-point query). It
        parks the robot's body out of the way: between episodes only (``reset`` uses it)."""
        self.world.park(0)
        hit = self.world.space.point_query_nearest(
            (float(point[0]), float(point[1])), clearance, pymunk.ShapeFilter()
        )
        return hit is None

    # --- step --------------------------------------------------------------------------------
    def step(self, action):
        u = np.asarray(action, dtype=float).reshape(2)
        if not np.isfinite(u).all():
            raise ValueError(f"action {u} is not finite")
        before = self.pose[0].copy()
        self._move(u)
        hit_world, _ = self.world.contacts(0)
        reward, outcome = self._reward(hit_world)
        self.collisions += hit_world
        if hit_world and self.params.collision == "stop":
            self._stop_at(before)
            outcome = None
        truncated = outcome is None and self.steps >= self.max_steps
        if truncated:
            outcome = "timeout"
        info = {"collision": hit_world}
        if outcome is not None:
            info.update(self._final_info(outcome))
        terminated = outcome in ("success", "collision")
        return self._observe(), reward, terminated, truncated, info

    def _move(self, u: np.ndarray) -> None:
        """One step of the robot's dynamics under the command ``u`` (v, w), then its sonar."""
        x, y, phi, v, w = self.robot.drive(
            self.pose[:, 0], self.pose[:, 1], self.pose[:, 2], u[:1], u[1:]
        )
        self.pose[0] = (x[0], y[0], phi[0])
        self.world.move(self._robot, [(x[0], y[0], phi[0])])
        self.velocity[:] = (v[0], w[0])
        self.steps += 1
        self.sonar = self._scan()
        if self.record_trajectories:
            self.path.append(self.pose[0, :2].copy())

    def _stop_at(self, pose: np.ndarray) -> None:
        """The ``stop`` rule: the robot back at ``pose`` (where the step began), at rest."""
        self.pose[0] = pose
        self.world.move(self._robot, [pose.tolist()])
        self.velocity[:] = 0.0
        self.sonar = self._scan()
        if self.record_trajectories:
            self.path[-1] = pose[:2].copy()

    def _reward(self, collision: bool) -> tuple[float, str | None]:
        """Eq. 8 (our reading, module docstring): the reward and the outcome, if any (the
        one-robot form of the contract's ``_reward`` and ``_outcomes``: eq. 8 decides both)."""
        p = self.params
        reward, code = reward_eq_8(
            self.pose[0], self.goal, self.sonar, self.velocity[0], collision,
            p.d_th, p.d_prox, p.r_goal, p.c_collision, p.c_prox,
        )  # fmt: skip
        return reward, OUTCOME_OF_CODE[code]

    def _final_info(self, outcome: str) -> dict:
        here, start_gap = self.pose[0, :2], np.hypot(*(self.goal - self.start))
        info = {
            "outcome": outcome,
            "is_success": outcome == "success",
            "steps": self.steps,
            "navigation_time": self.steps * self.dt,
            "collisions": self.collisions,
            "distance_from_start": float(np.hypot(*(here - self.start))),
            "goal_progress": 1.0 - float(np.hypot(*(self.goal - here)) / max(start_gap, 1e-9)),
        }
        if self.record_trajectories:
            info.update(trajectory=np.array(self.path), goal=self.goal.copy(), scene=self.scene())
        return info

    def scene(self) -> dict:
        """The arena for figures: ``size`` [m], ``polygons`` and ``circles`` (c, 3)."""
        return self.world.scene(self.map.size)

    # --- observation -------------------------------------------------------------------------
    def _scan(self) -> np.ndarray:
        return self.scanner.scan(self.pose, *self.world.sensing_scene(self.pose), self._owner)[0]

    def _observe(self) -> np.ndarray:
        return observation(
            self.pose[0], self.goal, self.sonar, self.velocity, self.params.sonar_range,
            self.d_max, self.robot.v_max, self.robot.w_max,
        )  # fmt: skip

    # --- rendering, benchmarking -------------------------------------------------------------
    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array":
            return None
        return draw_scene(
            self.map.size, self.world, self.pose, self.goal[None], self.params.d_th,
            np.ones(1, dtype=bool), self.scanner, self.sonar[None],
        )  # fmt: skip

    def raw_step(self) -> None:
        """The scene's cost alone: move the robot, step pymunk, cast the 16 sonar rays."""
        self.pose[0, 2] += 0.01
        self.world.move(self._robot, self.pose.tolist())
        self._scan()

    def describe(self) -> dict:
        """The parameters in force, for configs and result files."""
        return {**asdict(self.params), "max_steps": self.max_steps}


class ObstacleAvoidanceGoalEnv(ObstacleAvoidanceEnv):
    """The goal variant for HER: Dict observation, sparse reward, :meth:`compute_reward`."""

    params_class = ObstacleAvoidanceGoalParams

    def _make_observation_space(self) -> gymnasium.spaces.Dict:
        (w, h) = self.map.size
        v_lo, v_hi = self._velocity_bounds()
        low = np.concatenate([np.zeros(self.scanner.n_beams), [-1.0, -1.0], v_lo, [0.0, 0.0]])
        high = np.concatenate([np.ones(self.scanner.n_beams), [1.0, 1.0], v_hi, [w, h]])
        position = gymnasium.spaces.Box(np.zeros(2, np.float32), np.array([w, h], np.float32))
        return gymnasium.spaces.Dict(
            {
                "observation": gymnasium.spaces.Box(
                    low.astype(np.float32), high.astype(np.float32)
                ),
                "achieved_goal": position,
                "desired_goal": position,
            }
        )

    def _observe(self) -> dict:
        x, y, phi = self.pose[0]
        obs = np.concatenate(
            [
                self.sonar / self.params.sonar_range,
                [np.cos(phi), np.sin(phi)],
                [self.velocity[0] / self.robot.v_max, self.velocity[1] / self.robot.w_max],
                [x, y],
            ]
        ).astype(np.float32)
        return {
            "observation": obs,
            "achieved_goal": np.array([x, y], dtype=np.float32),
            "desired_goal": self.goal.astype(np.float32),
        }

    def _reward(self, collision: bool) -> tuple[float, str | None]:
        """The goal variant's sparse reward (``compute_reward``) and the outcome, if any."""
        achieved = self.pose[0, :2]
        reward = float(self.compute_reward(achieved, self.goal, {"collision": collision}))
        if collision:
            return reward, "collision"
        d = math.hypot(*(self.goal - achieved))
        return reward, ("success" if d < self.params.d_th else None)

    def _reached_and_collided(self, achieved_goal, desired_goal, info):
        """Per batch entry: the goal within d_th, and the info's collision flag."""
        gap = np.asarray(achieved_goal, dtype=float) - np.asarray(desired_goal, dtype=float)
        d = np.linalg.norm(gap, axis=-1)
        infos = np.ravel([info] if isinstance(info, dict) else info)
        collided = np.array([i.get("collision", False) for i in infos], dtype=bool).reshape(d.shape)
        return d < self.params.d_th, collided

    def compute_reward(self, achieved_goal, desired_goal, info) -> np.ndarray | float:
        """0 within d_th of the goal, -1 otherwise, -c_collision on a collision; batched.

        :param achieved_goal: positions reached, shape (2,) or (batch, 2) [m].
        :param desired_goal: goals, the same shape [m].
        :param info: the step's info dict, or one per batch entry (HER passes an array).
        """
        reached, collided = self._reached_and_collided(achieved_goal, desired_goal, info)
        reward = np.where(collided, -self.params.c_collision, np.where(reached, 0.0, -1.0))
        return reward.astype(np.float32) if reward.ndim else float(reward)

    def compute_terminated(self, achieved_goal, desired_goal, info) -> np.ndarray | bool:
        """Whether the step ended the episode (Gymnasium-Robotics' ``GoalEnv`` method): the
        goal reached (within d_th), or a collision under ``collision="end"``; batched.

        :param achieved_goal: positions reached, shape (2,) or (batch, 2) [m].
        :param desired_goal: goals, the same shape [m].
        :param info: the step's info dict, or one per batch entry.
        """
        reached, collided = self._reached_and_collided(achieved_goal, desired_goal, info)
        ended = reached | (collided & (self.params.collision == "end"))
        return ended if ended.ndim else bool(ended)


@njit(cache=True)
def goal_bearing(pose, goal) -> float:
    """The goal's direction relative to the heading ``pose[2]``, in [-pi, pi) [rad]."""
    angle = math.atan2(goal[1] - pose[1], goal[0] - pose[0]) - pose[2]
    return (angle + math.pi) % (2 * math.pi) - math.pi


@njit(cache=True)
def reward_eq_8(pose, goal, sonar, v, collision, d_th, d_prox, r_goal, c_collision, c_prox):
    """Eq. 8, our reading (module docstring), compiled: ``(reward, code)``, the code 0 while
    running, 1 at the goal, 2 on a collision. ``pose`` (3,) and ``goal`` (2,) [m], ``sonar``
    the readings [m], ``v`` the linear speed [m/s], then the constants of eq. 8."""
    if collision:
        return -c_collision, 2
    if math.hypot(goal[0] - pose[0], goal[1] - pose[1]) < d_th:
        return r_goal, 1
    if sonar.min() < d_prox:
        return -c_prox, 0
    return v * math.cos(goal_bearing(pose, goal)), 0  # v_L cos(theta)


@njit(cache=True)
def observation(pose, goal, sonar, velocity, sonar_range, d_max, v_max, w_max):
    """The seed's state: sonars / range, goal distance / d_max and bearing / pi, v / v_max,
    w / w_max (float32)."""
    n = sonar.shape[0]
    obs = np.empty(n + 4, dtype=np.float32)
    for k in range(n):
        obs[k] = sonar[k] / sonar_range
    d = math.hypot(goal[0] - pose[0], goal[1] - pose[1])
    obs[n] = min(d / d_max, 1.0)
    obs[n + 1] = goal_bearing(pose, goal) / math.pi
    obs[n + 2] = velocity[0] / v_max
    obs[n + 3] = velocity[1] / w_max
    return obs
