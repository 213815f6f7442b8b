"""``multi_robot_navigation_v0``: PPO navigation of circle and car-like robots (seed 001).

Bekbolinov, "Reinforcement learning for multi-robot navigation", bachelor
thesis, CTU Prague 2024, after Long et al. (ICRA 2018). Equation and table
numbers below are the thesis's. Every robot of an episode is of one kind
and all share one policy; a robot that reaches its goal or collides stops
and stays where it is, an obstacle for the others.

Choices where the thesis is silent (all in :class:`NavigationParams` or the map files):
- 16 beams spread evenly over 360 degrees, the first along the heading.
- Arrival: body centre within 25 px (circle) / 50 px (car) of the goal.
- Eq. 4.3 uses ``r_collision`` as a length: we read it as the robot's own
  extent along each beam (the radius for the circle; front axle to outline
  for the car), ``l_laser`` as a safety margin of 25 px, and lengths in metres:
  r_laser = -l_neg * (l_laser - min_b(l_b - e_b)) when that minimum is below l_laser.
- A robot touching another robot and a wall in one step counts as a
  collision with an agent (the worse one, eq. 4.6); a collision in the step
  that reaches the goal counts as a collision.
"""

from dataclasses import asdict, dataclass

import gymnasium
import numpy as np
from gymnasium.utils import seeding
from numba import njit

from envs.core.base import StudyParallelEnv, parallel_metadata
from envs.core.factories import pettingzoo_factories
from envs.core.maps import available_maps, draw_layout, load_map
from envs.core.metrics import Metric, outcome_rates
from envs.core.params import check_choice, check_ranges
from envs.core.render import draw_scene
from envs.core.robots import ROBOT_KINDS
from envs.core.sensors import LaserScanner, clearance
from envs.core.units import DT, px
from envs.core.world import World

ACTIONS = np.array(
    [
        [0.0, 0.0],  # a1
        [1.0, 0.0],  # a2
        [1.0, 0.25],  # a3
        [1.0, -0.25],  # a4
        [1.0, 0.5],  # a5
        [1.0, -0.5],  # a6
        [1.0, 0.75],  # a7
        [1.0, -0.75],  # a8
        [1.0, 1.0],  # a9
        [1.0, -1.0],  # a10, read as the mirror of a9 (the thesis prints (v_max, w_max))
    ]
)
"""Table 3.1: the 10 actions as (v / v_max, w / w_max)."""

OUTCOMES = ("success", "collision_world", "collision_agent", "timeout")
RUNNING, SUCCESS, COLLISION_WORLD, COLLISION_AGENT, TIMEOUT = range(5)
"""Outcome codes: 0 while a robot runs, else 1 + its index in OUTCOMES."""
METRICS = (
    *outcome_rates(OUTCOMES, higher=("success",)),
    Metric(
        "collision", kind="rate", higher_is_better=False,
        description="share of robots ending in any collision",
        outcomes=("collision_world", "collision_agent"),
    ),
    Metric(
        "navigation_time", kind="time", higher_is_better=False,
        description="time to the goal of the robots that arrive",
        outcomes=("success",), key="navigation_time",
    ),
)  # fmt: skip
"""Tables 6.2-6.4 count each robot's outcome; the thesis reports no times."""
DISTANCE_REWARDS = ("per_step", "progress")
ROBOTS = ("circle", "car")
"""The robot kinds of seed 001; maps of other robots belong to other envs."""
HEADING_RANGES = ("0_2pi", "pm_pi")
TIMEOUT_RULES = ("truncate", "terminate")


@dataclass(frozen=True)
class NavigationParams:
    """The environment's parameters; lengths in thesis pixels as the thesis gives them.

    :param map_name: one of the map files in ``envs/core/maps``.
    :param max_steps: iterations per episode; None takes the map's (126, or 256 for ``difficult``).
    :param n_beams: laser beams per robot (3.2).
    :param n_frames: laser frames stacked in the observation (eq. 3.4).
    :param laser_range_px: beam length l_max [px] (3.2).
    :param r_goal: reward on arrival (eq. 4.2, Table 6.1).
    :param c_world: penalty for a collision with the world (eq. 4.6, Table 6.1).
    :param c_agent: penalty for a collision with another robot (eq. 4.6, Table 6.1).
    :param r_dir_max: scale of the direction reward (eq. 4.4, Table 6.1).
    :param r_dist_max: scale of the distance reward (eq. 4.5, Table 6.1).
    :param l_neg: scale of the laser penalty (eq. 4.3, Table 6.1).
    :param l_laser_px: safety margin of the laser penalty [px] (eq. 4.3; our choice).
    :param distance_reward: ``"per_step"`` pays eq. 4.5 as printed at every step (so
        hovering near the goal pays more than arriving); ``"progress"`` pays its
        change since the last step, r_dist_max (d^{t-1} - d^t) / d^0 (potential-based
        shaping, which leaves the best policy unchanged).
    :param heading_range: the range eq. 3.7's angle is wrapped to before dividing by 2 pi:
        ``"0_2pi"`` gives [0, 1), jumping at heading 0; ``"pm_pi"`` gives [-0.5, 0.5),
        jumping at heading pi (the thesis does not say which).
    :param timeout: how ``max_steps`` ends a robot's episode, one of :data:`TIMEOUT_RULES`:
        ``"truncate"`` (a truncation, so learners bootstrap from where the robot stands, and
        the step limit is not part of the return they maximise), or ``"terminate"`` (beyond
        the thesis: a termination, worth nothing after it, so arriving within the limit is
        what pays; a policy must then be able to tell the time, as a recurrent one can from
        its episode start; Pardo et al. 2018, Time Limits in Reinforcement Learning).
    :param observe_time: beyond the thesis, the share of the episode's steps left,
        1 - steps / max_steps, appended to eq. 3.4's observation (Pardo et al. 2018's
        time-awareness): with ``timeout="terminate"`` the step limit is part of the task,
        and a policy without memory needs the clock for its observation to say where it is.
    :param observe_index: beyond the thesis, the robot's one-hot index appended last (after
        the clock, if any): one shared policy can then act differently for each robot, so
        two robots facing each other symmetrically need not swerve alike (what SuperSuit's
        ``agent_indicator_v0`` adds as a wrapper; an env argument here, so that training,
        every evaluation path and the analyses see the same observation; Terry et al. 2020,
        Revisiting Parameter Sharing in Multi-Agent Deep RL).
    :param random_starts: beyond the thesis, each robot starts anywhere free in the arena,
        heading anywhere, instead of at the map's start (a start curriculum's first stage:
        routes of every length to the same goals).
    """

    map_name: str = "fig6_1"
    max_steps: int | None = None
    n_beams: int = 16
    n_frames: int = 4
    laser_range_px: float = 500.0
    r_goal: float = 2.0
    c_world: float = 1.2
    c_agent: float = 1.5
    r_dir_max: float = 1.0
    r_dist_max: float = 0.75
    l_neg: float = 0.2
    l_laser_px: float = 25.0
    distance_reward: str = "per_step"
    heading_range: str = "0_2pi"
    timeout: str = "truncate"
    observe_time: bool = False
    observe_index: bool = False
    random_starts: bool = False

    def __post_init__(self) -> None:
        check_choice("heading_range", self.heading_range, HEADING_RANGES)
        check_choice("timeout", self.timeout, TIMEOUT_RULES)
        check_choice("distance_reward", self.distance_reward, DISTANCE_REWARDS)
        check_choice("map_name", self.map_name, available_maps(ROBOTS))
        ranges = {
            "max_steps": (1, 10_000),
            "n_beams": (1, 1024),
            "n_frames": (1, 64),
            "laser_range_px": (1.0, 1e5),
            "r_goal": (0.0, 1e3),
            "c_world": (0.0, 1e3),
            "c_agent": (0.0, 1e3),
            "r_dir_max": (0.0, 1e3),
            "r_dist_max": (0.0, 1e3),
            "l_neg": (0.0, 1e3),
            "l_laser_px": (0.0, 1e4),
        }
        check_ranges(self, ranges, whole=("max_steps", "n_beams", "n_frames"))


class MultiRobotNavigationEnv(StudyParallelEnv):
    """Circle or car-like robots driving to their goals past obstacles and each other.

    Observation per robot (eqs. 3.4-3.7): the last ``n_frames`` laser scans
    divided by l_max, newest first, then the unit vector to the goal and the
    heading / 2 pi. Actions: Table 3.1. Each robot's last ``info`` holds its
    ``outcome`` (one of :data:`OUTCOMES`), ``steps`` and ``navigation_time`` [s].

    Constructor arguments: :class:`~envs.core.base.StudyParallelEnv`'s, and the fields
    of :class:`NavigationParams`.
    """

    metadata = parallel_metadata("multi_robot_navigation_v0", render_fps=int(1 / DT))
    params_class = NavigationParams
    outcomes = OUTCOMES
    metrics = METRICS

    @classmethod
    def variants(cls) -> list[dict]:
        """One constructor argument set per distinct setting (map, and the longer
        observations of the clock and the index), for conformance tests."""
        clock = {"map_name": "fig6_1", "observe_time": True, "timeout": "terminate"}
        index = {"map_name": "car2_random", "observe_index": True}
        return [{"map_name": m} for m in available_maps(ROBOTS)] + [clock, index]

    def setup(self) -> None:
        self.map = load_map(self.params.map_name)
        self.robot = ROBOT_KINDS[self.map.robot]
        self.max_steps = self.params.max_steps or self.map.max_steps
        self.truncations = ("timeout",) if self.params.timeout == "truncate" else ()

        n = self.map.n_robots
        self.possible_agents = [f"{self.robot.kind}_{i}" for i in range(n)]
        self.scanner = LaserScanner(
            self.params.n_beams, px(self.params.laser_range_px), self.robot.laser_offset
        )
        self.beam_extent = self.robot.beam_extent(self.scanner.beam_angles)
        self.l_laser = px(self.params.l_laser_px)
        self.world = World(self.robot, n, DT)
        self._observation_space = self._make_observation_space()
        self._action_space = gymnasium.spaces.Discrete(len(ACTIONS))
        self.np_random, _ = seeding.np_random(None)

        self.pose = np.zeros((n, 3))
        self.goals = np.zeros((n, 2))
        self.active = np.zeros(n, dtype=bool)
        self.frames = np.zeros((n, self.params.n_frames, self.params.n_beams))
        self.d0 = np.ones(n)
        self.d_prev = np.ones(n)
        self.steps = 0
        self._live: list[int] = []
        self._live_array = np.zeros(0, dtype=np.int64)
        self.paths: list[list[np.ndarray]] = [[] for _ in range(n)]
        self.world.set_obstacles(self.map.obstacles, self.map.circles)
        self._one_hot = np.eye(n, dtype=np.float32)  # observe_index's rows, one per robot

    def _make_observation_space(self) -> gymnasium.spaces.Box:
        """Eq. 3.4's true bounds: lasers / l_max in [0, 1], the goal's unit vector in
        [-1, 1], heading / 2 pi in [0, 1) (or [-0.5, 0.5) for ``heading_range="pm_pi"``);
        then, with ``observe_time``, the share of steps left in [0, 1], and with
        ``observe_index`` the robot's one-hot index."""
        n_laser = self.params.n_frames * self.params.n_beams
        heading = (-0.5, 0.5) if self.params.heading_range == "pm_pi" else (0.0, 1.0)
        clock = ([0.0], [1.0]) if self.params.observe_time else ([], [])
        index = self.map.n_robots if self.params.observe_index else 0
        low = np.concatenate(
            [np.zeros(n_laser), [-1.0, -1.0, heading[0]], clock[0], np.zeros(index)]
        )
        high = np.concatenate([np.ones(n_laser), [1.0, 1.0, heading[1]], clock[1], np.ones(index)])
        return gymnasium.spaces.Box(low.astype(np.float32), high.astype(np.float32))

    def observation_space(self, agent: str) -> gymnasium.spaces.Box:
        return self._observation_space

    def action_space(self, agent: str) -> gymnasium.spaces.Discrete:
        return self._action_space

    # --- reset -------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        """Start an episode. ``options={"poses": (n, 3), "goals": (n, 2)}`` puts the robots
        at exactly these poses [m, rad] with these goals [m] (hand-made situations)."""
        if seed is not None:
            self.np_random, _ = seeding.np_random(seed)
        layout = draw_layout(self.map, self.np_random)
        if self.map.random_obstacles is not None:
            self.world.set_obstacles(layout.obstacles, layout.circles)
        n = self.map.n_robots
        poses, goals = self._options(options, layout.goals)
        for i in range(n):
            self.world.park(i)
        for i in range(n):
            if poses is not None:
                self.pose[i] = poses[i]
                self.world.place(i, *poses[i])
            elif self.params.random_starts:
                self.pose[i] = self._place_anywhere(i, layout.starts[i])
            else:
                self.pose[i] = self._place_jittered(i, layout.starts[i])
        self.goals[:] = goals
        self.d0 = np.linalg.norm(self.goals - self.pose[:, :2], axis=1)
        self.d_prev = self.d0.copy()
        self.active[:] = True
        self.steps = 0
        self.agents = self.possible_agents[:]
        self._was_reset = True
        self._live_array = np.arange(n)
        self._live = self._live_array.tolist()
        self.frames[:] = self._scan(slice(None), self._live)[:, None, :]
        if self.record_trajectories:
            self.paths = [[self.pose[i, :2].copy()] for i in range(n)]
        obs = self._observation_eq_3_4(slice(None))
        if self.render_mode == "human":
            self.render()
        return dict(zip(self.agents, obs, strict=True)), {a: {} for a in self.agents}

    def _options(self, options: dict | None, goals: np.ndarray) -> tuple:
        """The ``poses`` and ``goals`` of ``reset(options=...)``, checked; None where not given.
        Other keys are ignored, as PettingZoo's API test expects."""
        options = options or {}
        n = self.map.n_robots
        poses = options.get("poses")
        if poses is not None:
            poses = np.asarray(poses, dtype=float)
            if poses.shape != (n, 3):
                raise ValueError(f"options['poses'] must have shape ({n}, 3), not {poses.shape}")
        if "goals" in options:
            goals = np.asarray(options["goals"], dtype=float)
            if goals.shape != (n, 2):
                raise ValueError(f"options['goals'] must have shape ({n}, 2), not {goals.shape}")
        return poses, goals

    def _place_jittered(self, i: int, start: np.ndarray, tries: int = 100) -> np.ndarray:
        """A start pose jittered within the map's radius and heading range, free of overlaps."""
        for _ in range(tries):
            r = self.map.start_jitter * np.sqrt(self.np_random.uniform())
            a = self.np_random.uniform(-np.pi, np.pi)
            dphi = self.np_random.uniform(-self.map.heading_jitter, self.map.heading_jitter)
            pose = start + np.array([r * np.cos(a), r * np.sin(a), dphi])
            self.world.place(i, *pose)
            hit_world, hit_robots = self.world.contacts(i)
            if not hit_world and not hit_robots:
                return pose
        self.world.place(i, *start)
        return start.copy()

    def _place_anywhere(self, i: int, fallback: np.ndarray, tries: int = 1000) -> np.ndarray:
        """A pose drawn uniformly over the arena and the headings, free of overlaps.

        :param i: the robot.
        :param fallback: the map's start, jittered as usual if ``tries`` draws all overlap.
        :param tries: draws before the fallback.
        """
        w, h = self.map.size
        for _ in range(tries):
            pose = self.np_random.uniform((0.0, 0.0, -np.pi), (w, h, np.pi))
            self.world.place(i, *pose)
            hit_world, hit_robots = self.world.contacts(i)
            if not hit_world and not hit_robots:
                return pose
        return self._place_jittered(i, fallback)

    # --- step: the contract's hooks (envs.core.base) -----------------------------------------
    def _move(self, live: list[int], actions: list) -> None:
        self._idx = idx = slice(None) if len(live) == len(self.possible_agents) else np.array(live)
        frac = ACTIONS[actions]
        pose = self.pose[idx]
        x, y, phi = self.robot.move(pose[:, 0], pose[:, 1], pose[:, 2], frac[:, 0], frac[:, 1])
        pose[:, 0], pose[:, 1], pose[:, 2] = x, y, phi
        self.pose[idx] = pose
        self.world.move(live, pose.tolist())
        self.steps += 1
        if self.record_trajectories:
            for i in live:
                self.paths[i].append(self.pose[i, :2].copy())
        scene = self.world.sensing_scene(self.pose)
        self._hits = self._contacts(idx, live, scene)
        self._lasers = self._scan(idx, live, scene)

    def _outcomes(self, live: list[int]) -> list[str | None]:
        """The outcomes eq. 4.2's kernel found (``_reward``); the robots that ended stop."""
        codes = self._outcome_codes
        if codes.any():
            self.active[[live[k] for k in np.flatnonzero(codes)]] = False
            self._live_array = np.flatnonzero(self.active)
            self._live = self._live_array.tolist()
        return [OUTCOMES[code - 1] if code != RUNNING else None for code in codes]

    def _contacts(self, idx, live: list[int], scene: tuple) -> tuple[np.ndarray, np.ndarray]:
        """Which live robots touch the world and which touch another robot: pymunk's exact
        shape queries, asked only of robots within reach of something (a cheap bound on
        ``scene``, the world's ``sensing_scene`` at the robots' poses)."""
        near = clearance(self.pose[idx, :2], *scene, self._live_array) < self.robot.bounding_radius
        hit_world, hit_agent = np.zeros(len(live), bool), np.zeros(len(live), bool)
        for k in np.flatnonzero(near):
            world, robots = self.world.contacts(live[k])
            hit_world[k], hit_agent[k] = world, bool(robots)
        return hit_world, hit_agent

    def _final_info(self, i: int, outcome: str) -> dict:
        info = {
            "outcome": outcome,
            "is_success": outcome == "success",
            "steps": self.steps,
            "navigation_time": self.steps * DT,
        }
        if self.record_trajectories:
            info["trajectory"] = np.array(self.paths[i])
            info["goal"] = self.goals[i].copy()
            info["scene"] = self.scene()
        return info

    def scene(self) -> dict:
        """This episode's arena for figures: ``size`` [m], ``polygons`` and ``circles`` (c, 3)."""
        return self.world.scene(self.map.size)

    # --- reward: eqs. 4.2-4.6 ----------------------------------------------------------------
    def _reward(self, live: list[int]) -> np.ndarray:
        """Eq. 4.2 of the robots ``live``; its kernel also finds their outcomes (eq. 4.3's
        arrival, the collisions of eqs. 4.4-4.5, the timeout), kept for ``_outcomes``."""
        p, idx = self.params, self._idx
        hit_world, hit_agent = self._hits
        reward, d, self._outcome_codes = reward_eq_4_2(
            self.pose[idx], self.goals[idx], self.d_prev[idx], self.d0[idx], self._lasers,
            self.beam_extent, hit_world, hit_agent, self.robot.goal_tolerance,
            self.steps >= self.max_steps, p.distance_reward == "per_step", self.robot.v_max * DT,
            p.r_goal, p.c_world, p.c_agent, p.r_dir_max, p.r_dist_max, p.l_neg, self.l_laser,
        )  # fmt: skip
        self.d_prev[idx] = d
        return reward

    # --- observation: eqs. 3.4-3.7 -----------------------------------------------------------
    def _scan(self, idx, live: list[int], scene: tuple | None = None) -> np.ndarray:
        """Laser distances [m] of robots ``live`` (indexed by ``idx``), seeing everything
        (``scene``: the world's ``sensing_scene`` at the robots' poses, if already built)."""
        scene = scene or self.world.sensing_scene(self.pose)
        return self.scanner.scan(self.pose[idx], *scene, self._live_array)

    def _observe(self, live: list[int]) -> np.ndarray:
        """Eq. 3.4 of the robots ``live``, this step's lasers pushed as the newest frame."""
        return self._observation_eq_3_4(self._idx, self._lasers)

    def _observation_eq_3_4(self, idx, lasers: np.ndarray | None = None) -> np.ndarray:
        """Push ``lasers`` as the newest frame of robots ``idx`` (none at reset), then eq. 3.4
        (and the clock, with ``observe_time``; the index, with ``observe_index``)."""
        frames = self.frames[idx]
        obs = observation_eq_3_4(
            frames, lasers if lasers is not None else frames[:, 0], lasers is not None,
            self.goals[idx], self.pose[idx], self.scanner.max_range,
            self.params.heading_range == "pm_pi",
        )  # fmt: skip
        if not isinstance(idx, slice):
            self.frames[idx] = frames
        if self.params.observe_time:
            left = np.float32(1.0 - self.steps / self.max_steps)
            obs = np.concatenate([obs, np.full((len(obs), 1), left, dtype=np.float32)], axis=1)
        if self.params.observe_index:
            obs = np.concatenate([obs, self._one_hot[idx]], axis=1)
        return obs

    # --- rendering ---------------------------------------------------------------------------
    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        frame = draw_scene(
            self.map.size, self.world, self.pose, self.goals, self.robot.goal_tolerance,
            self.active, self.scanner, self.frames[:, 0],
        )  # fmt: skip
        if self.render_mode == "human":
            self.window.show(frame)
            return None
        return frame

    def raw_step(self) -> None:
        """The scene's cost alone: every robot moved a little, one pymunk step, every laser cast.

        ``make bench`` times this beside :meth:`step` to show what the env adds to physics
        and sensing. Call it on a reset env; it leaves the episode's state unusable.
        """
        self.pose[:, 0] += 1e-3 if self.steps % 2 else -1e-3
        self.steps += 1
        self.world.move(self._live, self.pose[self._live_array].tolist())
        self._scan(slice(None), self._live)

    def describe(self) -> dict:
        """The parameters in force, with the map's episode length."""
        return {**asdict(self.params), "max_steps": self.max_steps}


@njit(cache=True)
def reward_eq_4_2(
    pose, goals, d_prev, d0, lasers, beam_extent, hit_world, hit_agent, goal_tolerance,
    last_step, per_step, v_step, r_goal, c_world, c_agent, r_dir_max, r_dist_max, l_neg, l_laser,
):  # fmt: skip
    """Each robot's outcome and its reward by eqs. 4.2-4.6 (a compiled loop: the hot path).

    ``pose`` (n, 3) and ``goals`` (n, 2) after the move; ``d_prev``, ``d0``: goal distances
    one step ago and at the start [m]; ``lasers`` (n, beams) [m] and ``beam_extent`` the
    robot's own extent along each beam [m]; ``hit_world``/``hit_agent`` the contacts;
    ``last_step`` whether the episode's time is up; ``per_step`` chooses eq. 4.5 as printed
    over its change; ``v_step`` is v_max per iteration [m]; then Table 6.1's weights and
    the laser margin l_laser [m]. Returns the rewards, the distances and outcome codes
    (0 running, else 1 + the index in :data:`OUTCOMES`).
    """
    n = pose.shape[0]
    reward, d = np.empty(n), np.empty(n)
    outcome = np.zeros(n, dtype=np.int64)
    for k in range(n):
        d[k] = np.hypot(goals[k, 0] - pose[k, 0], goals[k, 1] - pose[k, 1])
        if hit_agent[k]:
            outcome[k], reward[k] = COLLISION_AGENT, -c_agent  # eq. 4.6, the worse one wins
        elif hit_world[k]:
            outcome[k], reward[k] = COLLISION_WORLD, -c_world  # eq. 4.6
        elif d[k] < goal_tolerance:
            outcome[k], reward[k] = SUCCESS, r_goal  # eq. 4.2
        elif last_step:
            outcome[k], reward[k] = TIMEOUT, 0.0  # eq. 4.2
        else:
            l_min = np.min(lasers[k] - beam_extent)  # l_min - r_collision, per beam
            r_laser = -l_neg * (l_laser - l_min) if l_min < l_laser else 0.0  # eq. 4.3
            r_direction = r_dir_max * (d_prev[k] - d[k]) / v_step  # eq. 4.4
            if per_step:
                r_distance = r_dist_max * (d0[k] - d[k]) / d0[k]  # eq. 4.5
            else:
                r_distance = r_dist_max * (d_prev[k] - d[k]) / d0[k]  # change of eq. 4.5
            reward[k] = r_laser + r_direction + r_distance  # eq. 4.2
    return reward, d, outcome


@njit(cache=True)
def observation_eq_3_4(frames, lasers, push, goals, pose, l_max, centred):
    """Eq. 3.4 per robot: laser frames newest first / l_max (3.5), unit goal vector (3.6),
    heading / 2 pi (3.7), the heading in [-pi, pi) if ``centred`` else [0, 2 pi).

    ``frames`` (n, frames, beams) [m] get ``lasers`` (n, beams) pushed in front first
    when ``push``; ``goals`` (n, 2), ``pose`` (n, 3).
    """
    n, n_frames, n_beams = frames.shape
    n_laser = n_frames * n_beams
    obs = np.empty((n, n_laser + 3), dtype=np.float32)
    for k in range(n):
        if push:
            for f in range(n_frames - 1, 0, -1):
                frames[k, f] = frames[k, f - 1]
            frames[k, 0] = lasers[k]
        for f in range(n_frames):
            for b in range(n_beams):
                obs[k, f * n_beams + b] = frames[k, f, b] / l_max  # eq. 3.5
        gx, gy = goals[k, 0] - pose[k, 0], goals[k, 1] - pose[k, 1]
        norm = max(np.hypot(gx, gy), 1e-12)
        obs[k, n_laser] = gx / norm  # eq. 3.6
        obs[k, n_laser + 1] = gy / norm
        heading = (
            (pose[k, 2] + np.pi) % (2 * np.pi) - np.pi if centred else pose[k, 2] % (2 * np.pi)
        )
        obs[k, n_laser + 2] = heading / (2 * np.pi)  # eq. 3.7
    return obs


raw_env = MultiRobotNavigationEnv
env, parallel_env = pettingzoo_factories(raw_env)
