"""The pymunk scene: static obstacles, kinematic robots, collision bookkeeping, sensing geometry.

Robots are kinematic bodies: their poses come from the kinematic models
(exact over one iteration, so they are set, not integrated), ``Space.step``
brings pymunk's spatial index up to date, and ``Space.shape_query`` reports
which shapes overlap, so a collision is a real shape intersection.
:meth:`World.sensing_scene` gives the sensors every obstacle edge and circle
and every robot's outline, each marked with its owner.
"""

import numpy as np
import pymunk

from envs.core.robots import Robot

PARKED = (-1e6, -1e6)
"""Where a robot waits, far from everything, until it is placed."""
NO_SEGMENTS = np.zeros((0, 2, 2))
NO_CIRCLES = np.zeros((0, 3))


def polygon_edges(polygons: list[np.ndarray] | np.ndarray) -> np.ndarray:
    """Every edge of every polygon as segments, shape (s, 2, 2)."""
    if len(polygons) == 0:
        return NO_SEGMENTS
    if isinstance(polygons, np.ndarray):  # (n, k, 2): n polygons of k vertices
        k = polygons.shape[1]
        ends = np.stack([np.arange(k), (np.arange(k) + 1) % k], axis=1)
        return polygons[:, ends].reshape(-1, 2, 2)
    return np.concatenate([np.stack([p, np.roll(p, -1, axis=0)], axis=1) for p in polygons])


class World:
    """A pymunk space holding the map's obstacles and ``n_robots`` robots of one kind.

    :param robot: the robot kind (all robots of a world share it); None for a world of
        dynamic bodies only (added to ``space`` by their owners, e.g. a gripped assembly).
    :param n_robots: how many kinematic robots the world holds.
    :param dt: the time step handed to ``Space.step`` [s].
    """

    def __init__(self, robot: Robot | None, n_robots: int, dt: float) -> None:
        self.robot = robot
        self.dt = dt
        self.space = pymunk.Space()
        self.space.collision_slop = 1e-3  # pymunk's default, 0.1, is 10 cm in our SI world
        self.bodies: list[pymunk.Body] = []
        self.shapes: list[pymunk.Shape] = []
        self.robot_of_shape: dict[pymunk.Shape, int] = {}
        for i in range(n_robots):
            body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            body.position = PARKED
            shape = robot.make_shape(body)
            self.space.add(body, shape)
            self.bodies.append(body)
            self.shapes.append(shape)
            self.robot_of_shape[shape] = i
        self.obstacle_shapes: list[pymunk.Shape] = []
        self.obstacles: list[np.ndarray] = []
        self.obstacle_circles = NO_CIRCLES
        self.obstacle_segments = NO_SEGMENTS
        self._pending: list = []
        self.set_obstacles([])

    def set_obstacles(self, polygons: list[np.ndarray], circles: np.ndarray | None = None) -> None:
        """Replace the static obstacles by convex ``polygons`` and ``circles`` (x, y, r) [m]."""
        if self.obstacle_shapes:
            self.space.remove(*self.obstacle_shapes)
        circles = NO_CIRCLES if circles is None or len(circles) == 0 else np.asarray(circles)
        static = self.space.static_body
        self.obstacle_shapes = [pymunk.Poly(static, [tuple(v) for v in p]) for p in polygons]
        self.obstacle_shapes += [pymunk.Circle(static, r, (x, y)) for x, y, r in circles]
        if self.obstacle_shapes:
            self.space.add(*self.obstacle_shapes)
        self.obstacles = list(polygons)
        self.obstacle_circles = circles.astype(float)
        self.obstacle_segments = polygon_edges(self.obstacles)
        # a robot's rays ignore its own outline, so a lone robot's outline is never needed
        n = len(self.bodies) if len(self.bodies) > 1 else 0
        k = self.robot.polygons(np.zeros((1, 3))).shape[1] if n else 0
        c = len(self.robot.circles(np.zeros((1, 3)))) if n else 0
        static_s, static_c = len(self.obstacle_segments), len(circles)
        self._segments = np.concatenate([self.obstacle_segments, np.zeros((n * k, 2, 2))])
        self._circles = np.concatenate([self.obstacle_circles, np.zeros((n * c, 3))])
        self._robot_segments = self._segments[static_s:]
        self._robot_circles = self._circles[static_c:]
        self._segment_owner = np.concatenate(
            [np.full(static_s, -1), np.repeat(np.arange(n), k)]
        ).astype(np.int64)
        self._circle_owner = np.concatenate([np.full(static_c, -1), np.arange(n * c)]).astype(
            np.int64
        )

    def scene(self, size) -> dict:
        """The arena for figures: ``size`` [m], ``polygons`` and ``circles`` (c, 3)."""
        return {
            "size": size,
            "polygons": [p.copy() for p in self.obstacles],
            "circles": self.obstacle_circles.copy(),
        }

    def sensing_scene(self, pose: np.ndarray) -> tuple[np.ndarray, ...]:
        """What range sensors see: ``segments, segment_owner, circles, circle_owner``.

        :param pose: every robot's pose (n, 3), placed or not (robots that stopped
            still block beams).
        """
        if len(self._robot_segments):
            self._robot_segments[:] = polygon_edges(self.robot.polygons(pose))
        if len(self._robot_circles):
            self._robot_circles[:] = self.robot.circles(pose)
        return self._segments, self._segment_owner, self._circles, self._circle_owner

    def place(self, i: int, x: float, y: float, phi: float) -> None:
        """Put robot ``i`` at a pose at once (no motion, no collision check)."""
        self.sync()
        body = self.bodies[i]
        body.position = (float(x), float(y))
        body.angle = float(phi)
        self.space.reindex_shapes_for_body(body)

    def park(self, i: int) -> None:
        """Move robot ``i`` out of the scene."""
        self.place(i, *PARKED, 0.0)

    def move(self, moving: list[int], new_pose: list[list[float]]) -> None:
        """Put the ``moving`` robots at ``new_pose`` (rows ``x, y, phi``).

        The poses reach pymunk (bodies moved, one ``Space.step`` to re-index them) when a
        contact is next asked for: an env that asks only of robots near something (see
        :func:`~envs.core.sensors.clearance`) skips pymunk in the steps where none is.
        """
        self._pending.extend(zip(moving, new_pose, strict=True))

    def sync(self) -> None:
        """Hand the moves since the last query to pymunk."""
        if self._pending:
            for i, (x, y, phi) in self._pending:
                body = self.bodies[i]
                body.position = (x, y)
                body.angle = phi
            self._pending.clear()
            self.space.step(self.dt)

    def contacts(self, i: int) -> tuple[bool, list[int]]:
        """Whether robot ``i`` overlaps the world, and the robots it overlaps."""
        self.sync()
        hit_world, hit_robots = False, []
        for info in self.space.shape_query(self.shapes[i]):
            other = self.robot_of_shape.get(info.shape)
            if other is None:
                hit_world = True
            else:
                hit_robots.append(other)
        return hit_world, hit_robots
