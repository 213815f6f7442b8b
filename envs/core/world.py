"""The pymunk scene: static obstacles, kinematic robots, collision bookkeeping.

Robots are kinematic bodies: their poses come from the kinematic models
(exact over one iteration, so they are set, not integrated), ``Space.step``
brings pymunk's spatial index up to date, and ``Space.shape_query`` reports
which shapes overlap, so a collision is a real shape intersection.
"""

import numpy as np
import pymunk

from envs.core.robots import CarRobot, CircleRobot
from envs.core.units import DT

PARKED = (-1e6, -1e6)
"""Where a robot waits, far from everything, until it is placed."""


def polygon_edges(polygons: list[np.ndarray]) -> np.ndarray:
    """Every edge of every polygon as segments, shape (s, 2, 2)."""
    if not polygons:
        return np.zeros((0, 2, 2))
    return np.concatenate([np.stack([p, np.roll(p, -1, axis=0)], axis=1) for p in polygons])


class World:
    """A pymunk space holding the map's obstacles and ``n_robots`` robots of one kind.

    :param robot: the robot kind (all robots of a world share it).
    :param n_robots: how many robots the world holds.
    """

    def __init__(self, robot: CircleRobot | CarRobot, n_robots: int) -> None:
        self.robot = robot
        self.space = pymunk.Space()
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
        self.obstacle_segments = np.zeros((0, 2, 2))

    def set_obstacles(self, polygons: list[np.ndarray]) -> None:
        """Replace the static obstacles by convex ``polygons`` (vertices in metres)."""
        if self.obstacle_shapes:
            self.space.remove(*self.obstacle_shapes)
        self.obstacle_shapes = [
            pymunk.Poly(self.space.static_body, [tuple(v) for v in p]) for p in polygons
        ]
        self.space.add(*self.obstacle_shapes)
        self.obstacles = list(polygons)
        self.obstacle_segments = polygon_edges(polygons)

    def place(self, i: int, x: float, y: float, phi: float) -> None:
        """Put robot ``i`` at a pose at once (no motion, no collision check)."""
        body = self.bodies[i]
        body.position = (float(x), float(y))
        body.angle = float(phi)
        self.space.reindex_shapes_for_body(body)

    def park(self, i: int) -> None:
        """Move robot ``i`` out of the scene."""
        self.place(i, *PARKED, 0.0)

    def move(self, moving: list[int], new_pose: list[list[float]]) -> None:
        """Put the ``moving`` robots at ``new_pose`` (rows ``x, y, phi``) and step the space."""
        for i, (x, y, phi) in zip(moving, new_pose, strict=True):
            body = self.bodies[i]
            body.position = (x, y)
            body.angle = phi
        self.space.step(DT)

    def contacts(self, i: int) -> tuple[bool, list[int]]:
        """Whether robot ``i`` overlaps the world, and the robots it overlaps."""
        hit_world, hit_robots = False, []
        for info in self.space.shape_query(self.shapes[i]):
            other = self.robot_of_shape.get(info.shape)
            if other is None:
                hit_world = True
            else:
                hit_robots.append(other)
        return hit_world, hit_robots
