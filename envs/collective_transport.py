"""``collective_transport_v0``: four robots carry a heavy object past a V-shaped trap (seed 002).

"Multi-agent reinforcement learning for non-convex obstacle navigation in collective
transport" (seed 002), set up after the authors' public ARGoS code (docs/sources/seed002.md):
a 20 x 10 m arena (walls at +-9.9 / +-4.9 m), 10 ticks/s, at most 4500 ticks; four
robots of radius 0.085 m gripping an object (r 0.5 m, 100 kg) 0.6 m from its centre,
evenly spaced and facing it; the object starts at x in [-9.1, -5.9] and must come
within 2 m of the goal (4.5, 0). The physics (one compound body, wheel traction,
ground friction) is :mod:`envs.core.assembly`.

Per robot and tick:
- action: one of 9 wheel-speed increments, {-dv, 0, +dv} for each wheel (``3 i + j``: left
  ``i``, right ``j``), the speeds clipped to [-v_max, v_max]; with messages the action is
  ``MultiDiscrete([9, 4])``, the second part the symbol it sends;
- observation (the authors' list): goal distance and angle (robot frame), left and right
  wheel speeds, object distance and angle, object-to-goal distance, 24 proximity readings
  (range 1 m, 1 = nothing seen), then the symbols received at t-1, one-hot (zeros before
  the first). Distances are divided by the arena's diagonal, angles by pi, speeds by v_max;
  with ``goal_cos`` (beyond the paper) cos(goal angle) follows as the last component;
- reward, shared by the team (the authors' code): ``r = -2 + cos(alpha)``, alpha the angle
  between the object's displacement this tick and its direction to the goal (a still
  object, moving less than 1e-6 m, counts cos = 0), and ``0`` on the tick of success (a
  timeout's last tick pays the normal reward: it is a truncation, bootstrapped by the
  learners, so a 0 there would be a spurious +2).

Our choices where seed and code are silent or cannot hold:
- wheel speeds in [-0.1, 0.1] m/s with increments 0.001 m/s (the summary's "0 to 10" and
  "+-0.1" read as ARGoS's cm/s), reverse allowed: with speeds >= 0 the robot opposite the
  pusher could only brake, and the gripped team could not move along any robot's axis;
- messages: robot i's clockwise neighbour is robot i - 1 (robots are numbered
  counter-clockwise); ``directed``: robot i hears robot i + 1, ``undirected``: i - 1 and
  i + 1; a message sent at tick t is read at t + 1;
- ``message_bonus`` (0: the paper) adds the seed's future work, a reward for messages tied
  to the receiver's next action: the sender gets ``message_bonus * log(p(a'|m) / p(a'))``,
  the pointwise mutual information between its symbol and the receiver's next motion
  action, from counts that decay with a half-life of 1000 ticks;
- the assembly starts turned by a random angle in [-45, 45] degrees (the code's start pose
  is not published), y in [-4, 4] ([-1.6, 1.6] on the narrow arena);
- ``shaping`` (0: the paper) adds potential-based shaping to the learners' reward, beyond
  the paper: Phi is minus the object's path to the goal round the V in ticks at v_max
  (:func:`path_to_goal`), so a team carrying the object home at full speed earns about
  -1 + 1 = 0 a tick; the infos' ``team_reward`` stays the paper's reward.

Layouts: ``baseline`` (no obstacles), ``obstacles`` (2 cylinders r 0.5 m at x in [-5, 0]),
``nonconvex`` (the V: two 2 m walls at (0, +-0.7) turned -+45 degrees, apex towards the
goal, open towards the start), ``nonconvex_random`` (the V moved onto the start-goal line,
facing the start, at a random point of it), ``nonconvex_narrow`` (the V in an arena
5 m wide north-south).
"""

import math
from dataclasses import dataclass

import gymnasium
import numpy as np
from gymnasium.utils import seeding
from numba import njit

from envs.core.assembly import GripParams, GrippedAssembly
from envs.core.base import StudyParallelEnv, parallel_metadata
from envs.core.factories import pettingzoo_factories
from envs.core.metrics import Metric
from envs.core.params import check_choice, check_flag, check_ranges
from envs.core.render import COLOURS, Canvas
from envs.core.sensors import RayScanner
from envs.core.shaping import shaping_term
from envs.core.world import World

LAYOUTS = ("baseline", "obstacles", "nonconvex", "nonconvex_random", "nonconvex_narrow")
COMMS = ("none", "directed", "undirected")
OUTCOMES = ("success", "timeout")
METRICS = (
    Metric("failure", kind="rate", higher_is_better=False,
           description="share of episodes that time out (Table I)",
           outcomes=("timeout",), per_episode=True),
    Metric("success", kind="rate", higher_is_better=True,
           description="share of episodes bringing the object home",
           outcomes=("success",), per_episode=True),
    Metric("team_reward", kind="mean", higher_is_better=True,
           description="the team's reward over the episode (Table I)",
           key="team_reward", per_episode=True),
    Metric("ticks", kind="time", higher_is_better=False,
           description="ticks to the goal, of the episodes that arrive",
           key="steps", per_episode=True, outcomes=("success",), unit_name="ticks"),
    Metric("entered_v", kind="mean", higher_is_better=False,
           description="share of episodes whose object entered the V's "
           "pocket (the triangle of its walls)", key="entered_v", per_episode=True, percent=True),
    Metric("entered_v_arrivals", kind="mean", higher_is_better=False,
           description="share of the arriving episodes whose object entered the V's pocket "
           "(went in and out, not round)", key="entered_v", per_episode=True, percent=True,
           outcomes=("success",)),
)  # fmt: skip
DT = 0.1
"""One tick [s] (10 ticks/s, the authors' ARGoS setup)."""
# the observation's components, in order (the module doc says how each is normalised)
GOAL_DISTANCE, GOAL_ANGLE, WHEEL_LEFT, WHEEL_RIGHT = 0, 1, 2, 3
OBJECT_DISTANCE, OBJECT_ANGLE, OBJECT_TO_GOAL = 4, 5, 6
PROXIMITY = 7
"""The first proximity reading; ``n_proximity`` of them, then the symbols heard."""
SIGNED = (GOAL_ANGLE, WHEEL_LEFT, WHEEL_RIGHT, OBJECT_ANGLE)
"""Components in [-1, 1]; the others are in [0, 1]."""
N_SYMBOLS = 4
WALL = 0.1


@dataclass(frozen=True)
class TransportParams:
    """The environment's parameters (SI units).

    :param layout: one of :data:`LAYOUTS`.
    :param comm: ``none``, ``directed`` or ``undirected`` messages.
    :param max_steps: ticks per episode (4500 = 450 s).
    :param goal_radius: success when the object's centre is this close to the goal [m].
    :param v_max: the wheel speed limit [m/s].
    :param dv: a wheel action's speed increment [m/s].
    :param n_proximity: proximity rays per robot (24).
    :param proximity_range: [m] (1).
    :param r_tick: the per-tick constant of the reward (-2).
    :param w_align: the weight of cos(alpha) (1).
    :param message_bonus: weight of the sender's mutual-information reward (0: none).
    :param hold: ticks each action is held, its wheel increment applied every tick (1: the
        paper, a decision every tick; k > 1, beyond the paper: a decision every k ticks,
        whose reward is the sum of its ticks' rewards, as frame skipping does in Atari).
    :param shaping: weight of a potential-based shaping term in the learners' reward
        (beyond the paper; 0: the paper's reward). The potential is minus the object's
        path length to the goal round the V (:func:`path_to_goal`), in ticks at ``v_max``,
        times ``shaping``: carrying the object towards the goal at ``v_max`` earns
        ``shaping`` a tick. The infos' ``team_reward`` stays the paper's reward.
    :param shaping_gamma: the discount of the shaping term, per decision; set it to the
        learner's gamma, so the shaped task has the paper's optimal policies.
    :param goal_cos: append cos(goal angle) to the observation (beyond the paper; False: the
        paper's list). The front robot's goal angle sits at the +-pi wrap, where it flips
        sign under the slightest turn while its role (reverse) does not; a wheel speed of
        ``v_max cos(goal angle)`` is the scripted team's whole policy.
    """

    layout: str = "baseline"
    comm: str = "none"
    max_steps: int = 4500
    goal_radius: float = 2.0
    v_max: float = 0.1
    dv: float = 0.001
    n_proximity: int = 24
    proximity_range: float = 1.0
    r_tick: float = -2.0
    w_align: float = 1.0
    message_bonus: float = 0.0
    hold: int = 1
    shaping: float = 0.0
    shaping_gamma: float = 0.99997
    goal_cos: bool = False

    def __post_init__(self) -> None:
        check_choice("layout", self.layout, LAYOUTS)
        check_choice("comm", self.comm, COMMS)
        ranges = {
            "max_steps": (1, 1_000_000), "goal_radius": (0.1, 10.0), "v_max": (1e-3, 10.0),
            "dv": (1e-5, 1.0), "n_proximity": (1, 360), "proximity_range": (0.01, 10.0),
            "r_tick": (-1e3, 1e3), "w_align": (0.0, 1e3), "message_bonus": (0.0, 1e3),
            "hold": (1, 100), "shaping": (0.0, 100.0), "shaping_gamma": (0.0, 1.0),
        }  # fmt: skip
        check_ranges(self, ranges, whole=("max_steps", "n_proximity", "hold"))
        check_flag("goal_cos", self.goal_cos)


def v_pocket(centre: np.ndarray, facing: float) -> np.ndarray:
    """The V's pocket, the triangle of its apex and its two walls' open ends (3, 2)."""
    rot = np.array([[math.cos(facing), -math.sin(facing)], [math.sin(facing), math.cos(facing)]])
    h = math.sqrt(0.5)  # a wall's half-length (1 m) along +-45 degrees
    corners = np.array([[h, 0.0], [-h, 0.7 + h], [-h, -0.7 - h]])
    return centre + corners @ rot.T


def v_walls(centre: np.ndarray, facing: float) -> list[np.ndarray]:
    """The V: two 0.1 x 2 m walls, apex towards ``facing`` [rad], mouth the other way.

    In its own frame (apex along +x) the walls are centred at (0, +-0.7) and turned by
    -+45 degrees, as in the authors' commented-out geometry.
    """
    polygons = []
    for side in (1, -1):
        c0 = np.array([0.0, 0.7 * side])
        along = np.array([math.cos(-side * math.pi / 4), math.sin(-side * math.pi / 4)])
        across = np.array([-along[1], along[0]])
        corners = [
            c0 + a * along + b * across for a, b in ((-1, -0.05), (1, -0.05), (1, 0.05), (-1, 0.05))
        ]
        rot = np.array(
            [[math.cos(facing), -math.sin(facing)], [math.sin(facing), math.cos(facing)]]
        )
        polygons.append(np.array([centre + rot @ p for p in corners]))
    return polygons


class CollectiveTransportEnv(StudyParallelEnv):
    """Four robots gripping an object and carrying it to a goal (seed 002).

    Every robot's final ``info`` holds ``outcome`` (``success`` or ``timeout``),
    ``steps`` (ticks), ``team_reward``, ``contact_ticks`` (ticks the assembly touched
    a wall or an obstacle) and ``entered_v`` (1 when the object's centre was ever inside
    the V's pocket, :func:`v_pocket`; 0 without a V).

    Constructor arguments: :class:`~envs.core.base.StudyParallelEnv`'s, and the fields
    of :class:`TransportParams`.
    """

    metadata = parallel_metadata("collective_transport_v0", render_fps=int(1 / DT))
    params_class = TransportParams
    outcomes = OUTCOMES
    metrics = METRICS

    @classmethod
    def variants(cls) -> list[dict]:
        """One constructor argument set per distinct setting, for conformance tests."""
        return [{"layout": layout} for layout in LAYOUTS] + [
            {"layout": "obstacles", "comm": c} for c in COMMS[1:]
        ]

    def setup(self) -> None:
        p = self.params
        self.grip = GripParams()
        self.max_steps = p.max_steps
        n = self.grip.n_robots
        self.possible_agents = [f"robot_{i}" for i in range(n)]
        self.half = (9.9, 2.4 if p.layout == "nonconvex_narrow" else 4.9)
        self.goal = np.array([4.5, 0.0])
        self.world = World(None, 0, DT)
        self.assembly = GrippedAssembly(self.world.space, self.grip)
        angles = 2 * np.pi * np.arange(p.n_proximity) / p.n_proximity
        self.scanner = RayScanner(angles, np.zeros((p.n_proximity, 2)), p.proximity_range)
        self.d_norm = float(np.hypot(2 * self.half[0], 2 * self.half[1]))
        self.n_heard = {"none": 0, "directed": 1, "undirected": 2}[p.comm]
        self.heard_at = PROXIMITY + p.n_proximity
        """Where the symbols heard start in the observation."""
        obs_dim = self.heard_at + N_SYMBOLS * self.n_heard + p.goal_cos
        low = np.full(obs_dim, 0.0, np.float32)
        low[list(SIGNED)] = -1.0
        if p.goal_cos:
            low[-1] = -1.0
        self._observation_space = gymnasium.spaces.Box(low, np.ones(obs_dim, np.float32))
        self._action_space = (
            gymnasium.spaces.Discrete(9)
            if p.comm == "none"
            else gymnasium.spaces.MultiDiscrete([9, N_SYMBOLS])
        )
        self.np_random, _ = seeding.np_random(None)
        self.wheels = np.zeros((n, 2))
        self.heard = np.zeros((n, N_SYMBOLS * max(self.n_heard, 1)), np.float32)
        self.sent = np.full(n, -1)
        self.last_motion = np.zeros(n, dtype=np.int64)
        self.mi_counts = np.full((N_SYMBOLS, 9), 1.0)  # (symbol, receiver's next action)
        self.steps, self.team_return, self.contact_ticks = 0, 0.0, 0
        self.pocket: np.ndarray | None = None
        self.detour = np.zeros((0, 2, 2))
        self._phi = 0.0  # the shaping potential of the current state
        self.entered_v = False
        self.paths: list[list] = []
        self.proximity = np.ones((n, p.n_proximity))
        self._owner = np.arange(n, dtype=np.int64)
        self._no_pose = np.zeros((0, 3))
        self._circle_owner = self._owner

    def observation_space(self, agent: str) -> gymnasium.spaces.Box:
        return self._observation_space

    def action_space(self, agent: str) -> gymnasium.spaces.Space:
        return self._action_space

    # --- reset -------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None):
        """Start an episode. ``options={"start": (x, y, angle)}`` places the assembly
        exactly; ``options={"v": (x, y, facing)}`` puts the V there (hand-made situations)."""
        if seed is not None:
            self.np_random, _ = seeding.np_random(seed)
        options = options or {}
        rng, hy = self.np_random, self.half[1]
        y_span = hy - 0.9 if self.params.layout != "nonconvex_narrow" else hy - 0.8
        start = np.array([rng.uniform(-9.1, -5.9), rng.uniform(-y_span, y_span),
                          rng.uniform(-np.pi / 4, np.pi / 4)])  # fmt: skip
        if "start" in options:
            start = np.asarray(options["start"], dtype=float)
        polygons, circles = self._layout(start, options)
        self.detour = detour_points(self.pocket, self.grip.grip_radius + self.grip.robot_radius)
        # a new pymunk space each episode: the old one's state (its trees, caches and the
        # body's history) would make an episode depend on the one played before it
        self.world = World(None, 0, DT)
        self.assembly = GrippedAssembly(self.world.space, self.grip)
        self.world.set_obstacles(self._arena() + polygons, circles)
        # the circles the rays see: obstacles and the object (owner -1), robot i (owner i)
        self._circle_owner = np.concatenate([np.full(len(circles) + 1, -1), self._owner])
        self.assembly.place(*start)
        self._phi = self._potential()
        self.wheels[:] = 0.0
        self.heard[:] = 0.0
        self.sent[:] = -1
        self.last_motion[:] = 4  # "no change"
        self.steps, self.team_return, self.contact_ticks = 0, 0.0, 0
        self.entered_v = self.pocket is not None and in_triangle(self.assembly.centre, self.pocket)
        self.agents = self.possible_agents[:]
        self._was_reset = True
        self.proximity = self._scan()
        if self.record_trajectories:
            poses = self.assembly.poses
            self.paths = [[self.assembly.centre]] + [[q[:2].copy()] for q in poses]
        if self.render_mode == "human":
            self.render()
        obs = self._observe(list(range(len(self.agents))))
        return dict(zip(self.agents, obs, strict=True)), {a: {} for a in self.agents}

    def _arena(self) -> list[np.ndarray]:
        hx, hy, t = self.half[0], self.half[1], WALL
        box = lambda x0, y0, x1, y1: np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])  # noqa: E731
        return [box(-hx - t, -hy - t, hx + t, -hy), box(-hx - t, hy, hx + t, hy + t),
                box(-hx - t, -hy, -hx, hy), box(hx, -hy, hx + t, hy)]  # fmt: skip

    def _layout(self, start: np.ndarray, options: dict) -> tuple[list, np.ndarray]:
        layout, rng = self.params.layout, self.np_random
        self.pocket = None
        if "v" in options:
            x, y, facing = options["v"]
            self.pocket = v_pocket(np.array([x, y]), facing)
            return v_walls(np.array([x, y]), facing), np.zeros((0, 3))
        if layout == "baseline":
            return [], np.zeros((0, 3))
        if layout == "obstacles":
            return [], np.array([[rng.uniform(-5, 0), rng.uniform(-4, 4), 0.5] for _ in range(2)])
        if layout in ("nonconvex", "nonconvex_narrow"):
            self.pocket = v_pocket(np.zeros(2), 0.0)
            return v_walls(np.zeros(2), 0.0), np.zeros((0, 3))
        # nonconvex_random: on the start-goal line, 40 % to 75 % of the way, facing the start
        towards = self.goal - start[:2]
        centre = start[:2] + rng.uniform(0.4, 0.75) * towards
        self.pocket = v_pocket(centre, math.atan2(towards[1], towards[0]))
        return v_walls(centre, math.atan2(towards[1], towards[0])), np.zeros((0, 3))

    # --- step: the contract's hooks (envs.core.base) -----------------------------------------
    def _move(self, live: list[int], actions: list) -> None:
        """``hold`` ticks of the physics (fewer if the episode ends), summing the team's
        tick rewards (the authors' ``reward_tick``) in ``self._team_reward``."""
        if self.n_heard:
            pairs = np.array([np.ravel(a)[:2] for a in actions], dtype=np.int64)
            motion, symbols = pairs[:, 0], pairs[:, 1]
            self._bonus = self._message_bonus(motion)
        else:
            motion, symbols = np.array([int(a) for a in actions], dtype=np.int64), None
        reward, self._success, self._timeout = 0.0, False, False
        for _ in range(self.params.hold):
            tick_reward, self._success, self._timeout = self._tick(motion)
            reward += tick_reward
            if self._success or self._timeout:
                break
        if self.params.shaping:
            after = 0.0 if self._success else self._potential()
            reward += float(shaping_term(self._phi, after, self.params.shaping_gamma))
            self._phi = after
        self._team_reward = reward
        if self.n_heard:
            self.heard[:] = heard_messages(symbols, self.n_heard, N_SYMBOLS)
            self.sent, self.last_motion = symbols, motion
        self.proximity = self._scan()

    def _reward(self, live: list[int]):
        """The team's reward of the step, each robot's; with messages, plus its sender's
        mutual-information bonus (beyond the paper, ``message_bonus``)."""
        if self.n_heard:
            return self._team_reward + self._bonus
        return [self._team_reward] * len(live)

    def _potential(self) -> float:
        """Phi of the shaping term: minus ``shaping`` times the object's path to the goal
        round the V, in ticks at ``v_max``."""
        if not self.params.shaping:
            return 0.0
        length = path_to_goal(self.assembly.centre, self.goal, self.detour)
        return -self.params.shaping * length / (self.params.v_max * DT)

    def _outcomes(self, live: list[int]) -> list[str | None]:
        outcome = "success" if self._success else "timeout" if self._timeout else None
        return [outcome] * len(live)

    def _tick(self, motion: np.ndarray) -> tuple[float, bool, bool]:
        """One tick of the physics under the wheel actions ``motion``: reward, success, timeout."""
        p = self.params
        wheel_increments(self.wheels, motion, p.dv, p.v_max)
        before = self.assembly.centre
        self.assembly.step(self.wheels, DT)
        after = self.assembly.centre
        self.steps += 1
        if self._touching():
            self.contact_ticks += 1
        if self.pocket is not None and not self.entered_v:
            self.entered_v = in_triangle(after, self.pocket)
        success = bool(np.hypot(*(after - self.goal)) < p.goal_radius)
        timeout = not success and self.steps >= self.max_steps
        reward = 0.0 if success else reward_tick(before, after, self.goal, p.r_tick, p.w_align)
        self.team_return += reward
        if self.record_trajectories:
            self.paths[0].append(after.copy())
            for i, pose in enumerate(self.assembly.poses):
                self.paths[i + 1].append(pose[:2].copy())
        return reward, success, timeout

    def _message_bonus(self, motion: np.ndarray) -> np.ndarray:
        """The senders' pointwise mutual information with their receivers' action now."""
        bonus = np.zeros(len(motion))
        if self.params.message_bonus == 0.0 or self.sent[0] < 0:
            return bonus
        n = len(motion)
        self.mi_counts *= 0.5 ** (1 / 1000)
        for i in range(n):
            for j in self._receivers(i):
                self.mi_counts[self.sent[i], motion[j]] += 1.0
                joint = self.mi_counts[self.sent[i], motion[j]] / self.mi_counts.sum()
                p_m = self.mi_counts[self.sent[i]].sum() / self.mi_counts.sum()
                p_a = self.mi_counts[:, motion[j]].sum() / self.mi_counts.sum()
                bonus[i] += self.params.message_bonus * math.log(joint / (p_m * p_a))
        return bonus

    def _receivers(self, i: int) -> list[int]:
        n = len(self.possible_agents)
        return [(i - 1) % n] if self.n_heard == 1 else [(i - 1) % n, (i + 1) % n]

    def _touching(self) -> bool:
        """Whether the assembly touches a wall or an obstacle (pymunk's arbiters of the step)."""
        touching = []
        self.assembly.body.each_arbiter(lambda arbiter: touching.append(True))
        return bool(touching)

    def _final_info(self, i: int, outcome: str) -> dict:
        info = {
            "outcome": outcome,
            "is_success": outcome == "success",
            "steps": self.steps,
            "team_reward": self.team_return,
            "contact_ticks": self.contact_ticks,
            "entered_v": float(self.entered_v),
        }
        if self.record_trajectories:
            info.update(
                trajectory=np.array(self.paths[i + 1]),
                scene=self.scene(),
                object_trajectory=np.array(self.paths[0]),
                goal=self.goal.copy(),
            )
        return info

    def scene(self) -> dict:
        """The arena for figures: ``size``, ``origin``, ``polygons``, ``circles``, the goal zone."""
        return {
            "size": (2 * self.half[0], 2 * self.half[1]),
            "origin": (-self.half[0], -self.half[1]),
            "polygons": [q.copy() for q in self.world.obstacles[4:]],
            "circles": self.world.obstacle_circles.copy(),
            "goal_zone": (*self.goal, self.params.goal_radius),
        }

    # --- observation -------------------------------------------------------------------------
    def _scan(self) -> np.ndarray:
        segments, seg_owner, circles, _ = self.world.sensing_scene(self._no_pose)
        team = self.assembly.team_circles
        all_circles = np.concatenate([circles, team]) if len(circles) else team
        owners = self._circle_owner
        return self.scanner.scan(
            self.assembly.poses, segments, seg_owner, all_circles, owners, self._owner
        )

    def _observe(self, live: list[int]) -> np.ndarray:
        p = self.params
        obs = observation(
            self.assembly.poses, self.assembly.team_circles[0, :2], self.goal, self.wheels,
            self.proximity, self.heard, self.n_heard, p.v_max, p.proximity_range, self.d_norm,
        )  # fmt: skip
        if not p.goal_cos:
            return obs
        goal_cos = np.cos(np.pi * obs[:, GOAL_ANGLE : GOAL_ANGLE + 1])
        return np.concatenate([obs, goal_cos.astype(np.float32)], axis=1)

    # --- rendering, benchmarking -------------------------------------------------------------
    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            return None
        canvas = Canvas((2 * self.half[0], 2 * self.half[1]), (-self.half[0], -self.half[1]))
        canvas.obstacles(self.world)
        canvas.circle(self.goal, self.params.goal_radius, outline=COLOURS["goal"], width=2)
        centre = self.assembly.centre
        canvas.circle(centre, self.grip.object_radius, fill=(80, 180, 90))
        poses = self.assembly.poses
        canvas.rays(self.scanner, poses, self.proximity, np.ones(len(poses), bool))
        for i, (x, y, phi) in enumerate(poses):
            canvas.circle((x, y), self.grip.robot_radius, fill=(50, 90, 220))
            nose = np.array([x, y]) + 0.15 * np.array([math.cos(phi), math.sin(phi)])
            canvas.line([x, y], nose, (0, 0, 0), width=2)
            canvas.text([x, y], str(i), (0, 0, 0))
        frame = canvas.array()
        if self.render_mode == "human":
            self.window.show(frame)
            return None
        return frame

    def raw_step(self) -> None:
        """The scene's cost alone: the drive solve, one pymunk step, the 96 proximity rays."""
        self.wheels[:] = self.params.v_max
        self.wheels[0] = -self.params.v_max
        self.assembly.step(self.wheels, DT)
        self._scan()


@njit(cache=True)
def reward_tick(before, after, goal, r_tick, w_align) -> float:
    """The authors' reward: r_tick + w_align cos(angle between the displacement and the goal)."""
    dx, dy = after[0] - before[0], after[1] - before[1]
    gx, gy = goal[0] - before[0], goal[1] - before[1]
    moved, away = math.hypot(dx, dy), math.hypot(gx, gy)
    if moved < 1e-6 or away < 1e-12:
        return r_tick
    return r_tick + w_align * (dx * gx + dy * gy) / (moved * away)


def detour_points(pocket: np.ndarray | None, clearance: float) -> np.ndarray:
    """The V's walls as barriers for :func:`path_to_goal`, (2, 2, 2): each wall from its
    apex to its open end, both ends moved ``clearance`` (the assembly's reach) further
    along it, so that the two barriers cross beyond the apex; none without a V."""
    if pocket is None:
        return np.zeros((0, 2, 2))
    apex, ends = pocket[0], pocket[1:]
    along = (ends - apex) / np.hypot(*(ends - apex).T)[:, None]
    return np.stack([apex - clearance * along, ends + clearance * along], axis=1)


def path_to_goal(point: np.ndarray, goal: np.ndarray, walls: np.ndarray) -> float:
    """The length of the object's path to the goal: straight when no wall of ``walls``
    (:func:`detour_points`) crosses the line, else round the nearer open end. The walls
    reach past their ends by the assembly's reach, so the two lengths agree where the
    line just grazes an end."""
    straight = float(np.hypot(*(goal - point)))
    if not any(segments_cross(point, goal, a, b) for a, b in walls):
        return straight
    return min(float(np.hypot(*(end - point)) + np.hypot(*(goal - end))) for _, end in walls)


def segments_cross(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray) -> bool:
    """Whether the segments ab and cd cross (touching ends do not count)."""
    cross = lambda o, p, q: (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])  # noqa: E731
    d1, d2 = cross(c, d, a), cross(c, d, b)
    d3, d4 = cross(a, b, c), cross(a, b, d)
    return d1 * d2 < 0 and d3 * d4 < 0


@njit(cache=True)
def heard_messages(symbols, n_heard, n_symbols):
    """One-hot symbols each robot hears: from i + 1 (directed), or i - 1 and i + 1."""
    n = symbols.shape[0]
    out = np.zeros((n, n_symbols * n_heard), dtype=np.float32)
    for i in range(n):
        for k in range(n_heard):
            source = (i + 1) % n if n_heard == 1 or k == 1 else (i - 1) % n
            out[i, k * n_symbols + symbols[source]] = 1.0
    return out


@njit(cache=True)
def in_triangle(point: np.ndarray, triangle: np.ndarray) -> bool:
    """Whether ``point`` lies inside ``triangle`` (3, 2), either orientation (its edges
    count as inside), compiled: it runs every tick on the V's layouts."""
    left = right = False
    for k in range(3):
        j = (k + 1) % 3
        ax, ay = triangle[j, 0] - triangle[k, 0], triangle[j, 1] - triangle[k, 1]
        bx, by = point[0] - triangle[k, 0], point[1] - triangle[k, 1]
        cross = ax * by - ay * bx
        left, right = left or cross > 0, right or cross < 0
    return not (left and right)


@njit(cache=True)
def wrap(angle: float) -> float:
    """The angle in [-pi, pi)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi


@njit(cache=True)
def observation(poses, centre, goal, wheels, proximity, heard, n_heard, v_max, prox_range, d_norm):
    """Per robot: goal distance and angle, wheels, object distance and angle, object-to-goal
    distance, proximity, messages (float32, normalised as the module says)."""
    n, n_prox = proximity.shape
    obs = np.empty((n, PROXIMITY + n_prox + heard.shape[1] * (n_heard > 0)), dtype=np.float32)
    object_goal = math.hypot(goal[0] - centre[0], goal[1] - centre[1])
    for i in range(n):
        x, y, phi = poses[i, 0], poses[i, 1], poses[i, 2]
        gx, gy, ox, oy = goal[0] - x, goal[1] - y, centre[0] - x, centre[1] - y
        obs[i, GOAL_DISTANCE] = min(math.hypot(gx, gy) / d_norm, 1.0)
        obs[i, GOAL_ANGLE] = wrap(math.atan2(gy, gx) - phi) / math.pi
        obs[i, WHEEL_LEFT] = wheels[i, 0] / v_max
        obs[i, WHEEL_RIGHT] = wheels[i, 1] / v_max
        obs[i, OBJECT_DISTANCE] = min(math.hypot(ox, oy) / d_norm, 1.0)
        obs[i, OBJECT_ANGLE] = wrap(math.atan2(oy, ox) - phi) / math.pi
        obs[i, OBJECT_TO_GOAL] = min(object_goal / d_norm, 1.0)
        for k in range(n_prox):
            obs[i, PROXIMITY + k] = proximity[i, k] / prox_range
        if n_heard > 0:
            for k in range(heard.shape[1]):
                obs[i, PROXIMITY + n_prox + k] = heard[i, k]
    return obs


raw_env = CollectiveTransportEnv
env, parallel_env = pettingzoo_factories(raw_env)


@njit(cache=True)
def wheel_increments(wheels, motion, dv, v_max):
    """Action ``3 i + j``: the left wheel changes by (i - 1) dv, the right by (j - 1) dv."""
    for k in range(motion.shape[0]):
        wheels[k, 0] = min(max(wheels[k, 0] + (motion[k] // 3 - 1) * dv, -v_max), v_max)
        wheels[k, 1] = min(max(wheels[k, 1] + (motion[k] % 3 - 1) * dv, -v_max), v_max)
