"""Robot kinds behind one small interface, in SI units.

A robot's pose is its body centre ``(x, y, phi)``. Every kind turns a
normalised control ``(u0, u1)`` in [-1, 1] into a new pose (:meth:`Robot.move`),
gives its outline to pymunk (:meth:`Robot.make_shape`), to the other robots'
sensors and to the renderer (:meth:`Robot.circles`, :meth:`Robot.polygons`),
and says where its sensor sits. Environments use only this interface, so
none of them asks which kind a robot is.

- :class:`CircleRobot`, :class:`CarRobot`: seed 001, Tables 3.2 and 3.3.
- :class:`DiffDriveRobot`: a differential-drive Pioneer P3-DX (seed 004).
"""

from abc import ABC, abstractmethod
from dataclasses import dataclass

import numpy as np
import pymunk

from envs.core.kinematics import bicycle_step, circle_step, diff_drive_step
from envs.core.units import DT, px

NO_CIRCLES = np.zeros((0, 3))


class Robot(ABC):
    """What every robot kind provides; concrete kinds are frozen dataclasses."""

    kind: str
    goal_tolerance: float

    @property
    def laser_offset(self) -> float:
        """Distance of the central laser's origin ahead of the body centre [m]."""
        return 0.0

    @property
    @abstractmethod
    def bounding_radius(self) -> float:
        """Radius of the smallest circle around the body centre holding the robot [m]."""

    @abstractmethod
    def move(
        self, x: np.ndarray, y: np.ndarray, phi: np.ndarray, u0: np.ndarray, u1: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The poses after one iteration of normalised controls ``u0, u1`` in [-1, 1]."""

    @abstractmethod
    def make_shape(self, body: pymunk.Body) -> pymunk.Shape:
        """The robot's collision shape attached to ``body``."""

    @abstractmethod
    def beam_extent(self, beam_angles: np.ndarray) -> np.ndarray:
        """Distance from the laser origin to the robot's own outline along each beam [m]."""

    def circles(self, pose: np.ndarray) -> np.ndarray:
        """The robots' circular outlines ``(x, y, r)``, shape (n, 3), or (0, 3) if not round."""
        return NO_CIRCLES

    def polygons(self, pose: np.ndarray) -> np.ndarray:
        """The robots' polygonal outlines, shape (n, k, 2) counter-clockwise; k = 0 if round."""
        return np.zeros((len(pose), 0, 2))


@dataclass(frozen=True)
class CircleRobot(Robot):
    """Table 3.2: r 30 px, v_max 5 px/it, w_max pi/6 rad/it; lasers from the centre."""

    radius: float = px(30)
    v_max: float = px(5) / DT
    w_max: float = (np.pi / 6) / DT
    goal_tolerance: float = px(25)
    kind: str = "circle"

    @property
    def bounding_radius(self) -> float:
        return self.radius

    def move(self, x, y, phi, u0, u1):
        """One iteration of the circle model for ``u0 = v / v_max``, ``u1 = w / w_max``."""
        return circle_step(x, y, phi, u0 * self.v_max, u1 * self.w_max, DT)

    def make_shape(self, body: pymunk.Body) -> pymunk.Shape:
        return pymunk.Circle(body, self.radius)

    def beam_extent(self, beam_angles: np.ndarray) -> np.ndarray:
        return np.full(beam_angles.shape, self.radius)

    def circles(self, pose: np.ndarray) -> np.ndarray:
        out = np.empty((len(pose), 3))
        out[:, :2] = pose[:, :2]
        out[:, 2] = self.radius
        return out


@dataclass(frozen=True)
class CarRobot(Robot):
    """Table 3.3: 93 x 223 px body, wheelbase 159 px, steering limit pi/6, v_max 10 px/it.

    The body centre lies midway between the axles; the laser origin is the
    front axle centre ("between the front wheels", 3.2.1).
    """

    length: float = px(223)
    width: float = px(93)
    wheelbase: float = px(159)
    v_max: float = px(10) / DT
    w_max: float = np.pi / 6
    goal_tolerance: float = px(50)
    kind: str = "car"

    @property
    def laser_offset(self) -> float:
        return self.wheelbase / 2

    @property
    def bounding_radius(self) -> float:
        return float(np.hypot(self.length, self.width) / 2)

    def move(self, x, y, phi, u0, u1):
        """One iteration of the bicycle model; ``u0 = v / v_max``, ``u1`` scales the steering."""
        half = self.wheelbase / 2
        rx, ry = x - half * np.cos(phi), y - half * np.sin(phi)
        rx, ry, phi = bicycle_step(
            rx, ry, phi, u0 * self.v_max, u1 * self.w_max, self.wheelbase, DT
        )
        return rx + half * np.cos(phi), ry + half * np.sin(phi), phi

    def make_shape(self, body: pymunk.Body) -> pymunk.Shape:
        """A box, its length along the heading."""
        return pymunk.Poly.create_box(body, (self.length, self.width))

    def corners(self, x: np.ndarray, y: np.ndarray, phi: np.ndarray) -> np.ndarray:
        """The body rectangle's corners in the world, shape (n, 4, 2), counter-clockwise."""
        hl, hw = self.length / 2, self.width / 2
        return _transform(np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]]), x, y, phi)

    def polygons(self, pose: np.ndarray) -> np.ndarray:
        return self.corners(pose[:, 0], pose[:, 1], pose[:, 2])

    def beam_extent(self, beam_angles: np.ndarray) -> np.ndarray:
        """From the front axle centre to the body rectangle."""
        ox = self.laser_offset
        hl, hw = self.length / 2, self.width / 2
        dx, dy = np.cos(beam_angles), np.sin(beam_angles)
        with np.errstate(divide="ignore"):
            tx = np.where(dx > 0, (hl - ox) / dx, np.where(dx < 0, (-hl - ox) / dx, np.inf))
            ty = np.where(dy != 0, hw / np.abs(dy), np.inf)
        return np.minimum(tx, ty)


def _transform(local: np.ndarray, x: np.ndarray, y: np.ndarray, phi: np.ndarray) -> np.ndarray:
    """Points ``local`` (k, 2) of the robot frame in the world for each pose: (n, k, 2)."""
    c, s = np.cos(phi)[:, None], np.sin(phi)[:, None]
    wx = x[:, None] + c * local[:, 0] - s * local[:, 1]
    wy = y[:, None] + s * local[:, 0] + c * local[:, 1]
    return np.stack([wx, wy], axis=-1)


def _p3dx_outline() -> np.ndarray:
    """The P3-DX body seen from above: 455 x 381 mm, corners cut by 80 mm (our octagon)."""
    hl, hw, cut = 0.2275, 0.1905, 0.08
    return np.array(
        [
            [hl, -hw + cut], [hl, hw - cut], [hl - cut, hw], [-hl + cut, hw],
            [-hl, hw - cut], [-hl, -hw + cut], [-hl + cut, -hw], [hl - cut, -hw],
        ]
    )  # fmt: skip


def _p3dx_sonars() -> tuple[np.ndarray, np.ndarray]:
    """The 16 sonars of the P3-DX (Pioneer 3 operations manual, Fig. 5): angles and mounts.

    Front ring at -90, -50, -30, -10, 10, 30, 50, 90 degrees, rear ring at 90, 130,
    150, 170, -170, -150, -130, -90 degrees. The manual's mounts (relative to the
    turning centre, x from -255 to 166 mm) are shifted by 44.5 mm so that they sit
    symmetric about our body centre.
    """
    front = [(69, -136, -90), (114, -119, -50), (148, -78, -30), (166, -27, -10)]
    front += [(x, -y, -a) for x, y, a in reversed(front)]
    rear = [(-157, 136, 90), (-203, 119, 130), (-237, 78, 150), (-255, 27, 170)]
    rear += [(x, -y, -a) for x, y, a in reversed(rear)]
    table = np.array(front + rear, dtype=float)
    mounts = (table[:, :2] + [44.5, 0.0]) / 1000.0
    return np.radians(table[:, 2]), mounts


@dataclass(frozen=True)
class DiffDriveRobot(Robot):
    """A differential-drive Pioneer P3-DX: two driven wheels on one axle at the body centre.

    ``u0, u1`` in [-1, 1] set the left and right wheel speeds linearly within
    ``wheel_speed_range``; the pose then follows the unicycle model exactly
    (an arc) for the iteration.

    :param wheel_radius: 0.0975 m (the P3-DX's 195 mm wheels).
    :param track: distance between the wheels, 0.33 m.
    :param wheel_speed_range: wheel speeds [rad/s] at u = -1 and u = +1. (-6, 12): forward
        at most 1.17 m/s (the P3-DX's top speed is 1.2 m/s), backwards at half that, so
        the robot can turn on the spot (gym-vrep used 0 to 15, forwards only; then a robot
        facing away from its goal cannot turn without driving away from it, and learned
        policies park instead).
    :param dt: duration of one iteration [s] (seed 004: 0.05 s, after gym-vrep).
    """

    wheel_radius: float = 0.0975
    track: float = 0.33
    wheel_speed_range: tuple[float, float] = (-6.0, 12.0)
    dt: float = 0.05
    goal_tolerance: float = 0.25
    kind: str = "p3dx"

    @property
    def bounding_radius(self) -> float:
        return float(np.max(np.hypot(*_p3dx_outline().T)))

    @property
    def v_max(self) -> float:
        """Top linear speed [m/s], both wheels at the fast end of their range."""
        return self.wheel_radius * max(abs(w) for w in self.wheel_speed_range)

    @property
    def w_max(self) -> float:
        """Top turning rate [rad/s], the wheels at opposite ends of their range."""
        lo, hi = self.wheel_speed_range
        return self.wheel_radius * (hi - lo) / self.track

    def drive(self, x, y, phi, u0, u1) -> tuple[np.ndarray, ...]:
        """One iteration for left/right controls ``u0, u1``: the new ``(x, y, phi)`` and the
        body's linear and angular speed ``(v, w)`` [m/s, rad/s] (a compiled kernel)."""
        lo, hi = self.wheel_speed_range
        return diff_drive_step(
            x, y, phi, u0, u1, lo, hi, self.wheel_radius, self.track, self.dt
        )  # fmt: skip

    def velocities(self, u0: np.ndarray, u1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Linear [m/s] and angular [rad/s] speed of the body for controls in [-1, 1]."""
        zero = np.zeros(np.shape(u0))
        return self.drive(zero, zero, zero, np.asarray(u0, float), np.asarray(u1, float))[3:]

    def move(self, x, y, phi, u0, u1):
        return self.drive(x, y, phi, u0, u1)[:3]

    def make_shape(self, body: pymunk.Body) -> pymunk.Shape:
        return pymunk.Poly(body, [tuple(p) for p in _p3dx_outline()])

    def polygons(self, pose: np.ndarray) -> np.ndarray:
        return _transform(_p3dx_outline(), pose[:, 0], pose[:, 1], pose[:, 2])

    def beam_extent(self, beam_angles: np.ndarray) -> np.ndarray:
        """Sonars sit on the body, so their readings start at the outline: zero."""
        return np.zeros(beam_angles.shape)

    def sonars(self) -> tuple[np.ndarray, np.ndarray]:
        """The sonar ring: beam angles (16,) [rad] and mounts (16, 2) [m] in the robot frame."""
        return _p3dx_sonars()


ROBOT_KINDS: dict[str, Robot] = {
    "circle": CircleRobot(),
    "car": CarRobot(),
    "p3dx": DiffDriveRobot(),
}
