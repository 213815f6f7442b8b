"""The two robot kinds of seed 001 (Tables 3.2 and 3.3), in SI units.

A robot's pose is its body centre ``(x, y, phi)``. Each kind turns a
normalised action ``(v_frac, w_frac)`` in [-1, 1] into a new pose, gives its
outline (for pymunk and for the other robots' lasers) and its laser origin.
"""

from dataclasses import dataclass

import numpy as np
import pymunk

from envs.core.kinematics import bicycle_step, circle_step
from envs.core.units import DT, px


@dataclass(frozen=True)
class CircleRobot:
    """Table 3.2: r 30 px, v_max 5 px/it, w_max pi/6 rad/it; lasers from the centre."""

    radius: float = px(30)
    v_max: float = px(5) / DT
    w_max: float = (np.pi / 6) / DT
    goal_tolerance: float = px(25)
    kind: str = "circle"

    @property
    def laser_offset(self) -> float:
        """Distance of the laser origin ahead of the body centre [m]."""
        return 0.0

    @property
    def bounding_radius(self) -> float:
        """Radius of the smallest circle around the body centre holding the robot [m]."""
        return self.radius

    def move(
        self, x: np.ndarray, y: np.ndarray, phi: np.ndarray, v_frac: np.ndarray, w_frac: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One iteration of the circle model for actions given as fractions of v_max, w_max."""
        return circle_step(x, y, phi, v_frac * self.v_max, w_frac * self.w_max, DT)

    def make_shape(self, body: pymunk.Body) -> pymunk.Shape:
        """The robot's collision shape attached to ``body``."""
        return pymunk.Circle(body, self.radius)

    def beam_extent(self, beam_angles: np.ndarray) -> np.ndarray:
        """Distance from the laser origin to the robot's own outline along each beam [m]."""
        return np.full(beam_angles.shape, self.radius)


@dataclass(frozen=True)
class CarRobot:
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
        """Distance of the laser origin ahead of the body centre [m]."""
        return self.wheelbase / 2

    @property
    def bounding_radius(self) -> float:
        """Radius of the smallest circle around the body centre holding the robot [m]."""
        return float(np.hypot(self.length, self.width) / 2)

    def move(
        self, x: np.ndarray, y: np.ndarray, phi: np.ndarray, v_frac: np.ndarray, w_frac: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """One iteration of the bicycle model; ``w_frac`` scales the steering angle."""
        half = self.wheelbase / 2
        rx, ry = x - half * np.cos(phi), y - half * np.sin(phi)
        rx, ry, phi = bicycle_step(
            rx, ry, phi, v_frac * self.v_max, w_frac * self.w_max, self.wheelbase, DT
        )
        return rx + half * np.cos(phi), ry + half * np.sin(phi), phi

    def make_shape(self, body: pymunk.Body) -> pymunk.Shape:
        """The robot's collision shape attached to ``body`` (length along the heading)."""
        return pymunk.Poly.create_box(body, (self.length, self.width))

    def corners(self, x: np.ndarray, y: np.ndarray, phi: np.ndarray) -> np.ndarray:
        """The body rectangle's corners in the world, shape (n, 4, 2), counter-clockwise."""
        hl, hw = self.length / 2, self.width / 2
        local = np.array([[hl, hw], [-hl, hw], [-hl, -hw], [hl, -hw]])
        c, s = np.cos(phi)[:, None], np.sin(phi)[:, None]
        wx = x[:, None] + c * local[:, 0] - s * local[:, 1]
        wy = y[:, None] + s * local[:, 0] + c * local[:, 1]
        return np.stack([wx, wy], axis=-1)

    def beam_extent(self, beam_angles: np.ndarray) -> np.ndarray:
        """Distance from the front axle centre to the body outline along each beam [m]."""
        ox = self.laser_offset
        hl, hw = self.length / 2, self.width / 2
        dx, dy = np.cos(beam_angles), np.sin(beam_angles)
        with np.errstate(divide="ignore"):
            tx = np.where(dx > 0, (hl - ox) / dx, np.where(dx < 0, (-hl - ox) / dx, np.inf))
            ty = np.where(dy != 0, hw / np.abs(dy), np.inf)
        return np.minimum(tx, ty)


ROBOT_KINDS: dict[str, CircleRobot | CarRobot] = {"circle": CircleRobot(), "car": CarRobot()}
