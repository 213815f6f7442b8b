"""A dynamic body: robots rigidly gripping one object, driven by their wheels (seed 002).

The object and the robots are **one compound pymunk body** (a circle shape per part).
A rigid grip is then exact: no joint can stretch, drift or break under wall contacts,
and pymunk integrates and collides one body instead of five.

Each tick every robot's two wheels, the robots' sideways scrub and the object's
ground friction act on that body as 1-D velocity constraints, solved together by
projected Gauss-Seidel (:func:`drive_impulses`, compiled); pymunk then integrates the
body and resolves its contacts with walls and obstacles:

- wheel (two per robot, ``track / 2`` either side of its centre): the contact point's
  speed along the robot's heading is driven to the wheel's commanded speed, with at most
  ``wheel_force`` [N] (traction);
- sideways scrub (one per robot): viscous, ``lateral_damping`` [N s/m] against the
  robot's sideways speed (a wheel rolls, it does not slide; this is its sliding);
- ground friction of the object: Coulomb, at most ``ground_force`` [N] against its motion
  and ``ground_torque`` [N m] against its turning (pymunk's "top-down friction").

So four robots that disagree twist or stall the object, and one robot alone, whose
traction (2 x 10 N) is below the ground friction (25 N), cannot move it at all.

The sweeps are warm-started with the previous tick's impulses, as pymunk's (Chipmunk's)
own solver and Box2D do: from rest, 20 cold sweeps raise the wheels' impulses by about
``m_eff * v_wheel`` each, too little to reach the ground friction's 25 N when the wheels
ask for 0.001 m/s, so a slow but feasible push never moved the object (a dead zone); with
the warm start the impulses carry over and grow until the solve converges.
Why not pymunk's joints for the wheels: a ``PivotJoint`` to a control body constrains
both axes, and four inward-facing robots then lock the assembly in place; a
``GrooveJoint`` (one axis free) solves a 2-D impulse and projects it, which converges to
wrong speeds when the point slides fast along the groove (a pure turn settled at
1.86 rad/s where the wheels allow 1.43).
"""

import math
from dataclasses import dataclass

import numpy as np
import pymunk
from numba import njit


@dataclass(frozen=True)
class GripParams:
    """Geometry and drive of robots gripping an object (seed 002, docs/sources/seed002.md).

    :param n_robots: robots, evenly spaced round the object, facing its centre.
    :param robot_radius: a robot's radius [m] (0.085, the foot-bot).
    :param grip_radius: robot centres' distance from the object's centre [m] (0.6).
    :param object_radius: the object's radius [m] (0.5).
    :param object_mass: [kg] (100).
    :param robot_mass: [kg] (1.8, a foot-bot; our value).
    :param track: distance between a robot's wheels [m] (0.14; our value).
    :param wheel_force: traction limit of one wheel [N] (our value).
    :param lateral_damping: a robot's resistance to sliding sideways [N s/m] (our value).
    :param ground_force: the object's Coulomb ground friction [N] (our value).
    :param ground_torque: the object's Coulomb ground friction against turning [N m].
    """

    n_robots: int = 4
    robot_radius: float = 0.085
    grip_radius: float = 0.6
    object_radius: float = 0.5
    object_mass: float = 100.0
    robot_mass: float = 1.8
    track: float = 0.14
    wheel_force: float = 10.0
    lateral_damping: float = 20.0
    ground_force: float = 25.0
    ground_torque: float = 1.0


class GrippedAssembly:
    """The object and its robots as one dynamic pymunk body in ``space``.

    Robot i sits at angle ``2 pi i / n`` round the object (counter-clockwise, in the
    body frame), facing the centre; its wheels are ``track / 2`` to its left and right.

    :param space: the pymunk space (walls and obstacles already in it).
    :param params: geometry and drive.
    """

    def __init__(self, space: pymunk.Space, params: GripParams) -> None:
        self.params, self.space = params, space
        p = params
        self.body = pymunk.Body()
        object_shape = pymunk.Circle(self.body, p.object_radius)
        object_shape.mass = p.object_mass
        angles = 2 * np.pi * np.arange(p.n_robots) / p.n_robots
        self.robot_offsets = p.grip_radius * np.column_stack([np.cos(angles), np.sin(angles)])
        self.robot_headings = angles + np.pi
        self.shapes = [object_shape]
        for offset in self.robot_offsets:
            shape = pymunk.Circle(self.body, p.robot_radius, tuple(offset))
            shape.mass = p.robot_mass
            self.shapes.append(shape)
        for shape in self.shapes:
            shape.friction = 0.5
        space.add(self.body, *self.shapes)
        left = np.column_stack([-np.sin(self.robot_headings), np.cos(self.robot_headings)])
        wheels = [(o + left[i] * p.track / 2, o - left[i] * p.track / 2)
                  for i, o in enumerate(self.robot_offsets)]  # fmt: skip
        self.wheel_offsets = np.array(wheels).reshape(-1, 2)  # (2n, 2): left, right of each
        self.wheel_headings = np.repeat(self.robot_headings, 2)
        self.impulses = np.zeros(len(self.wheel_offsets) + p.n_robots + 3)
        """The last tick's impulses (wheels, sideways scrub, ground x, y, turn): the warm start."""
        self.poses = np.zeros((p.n_robots, 3))
        """Every robot's world pose ``(x, y, heading)`` (n, 3), as of the last :meth:`sync`."""
        self.team_circles = np.zeros((p.n_robots + 1, 3))
        """The object (first) and the robots as circles ``(x, y, r)``, as of :meth:`sync`."""
        self.sync()

    def sync(self) -> None:
        """Read the body's pose from pymunk into :attr:`poses` and :attr:`team_circles`."""
        x, y = self.body.position
        place_team(x, y, self.body.angle, self.robot_offsets, self.robot_headings,
                   self.params.object_radius, self.params.robot_radius, self.poses,
                   self.team_circles)  # fmt: skip

    def place(self, x: float, y: float, angle: float) -> None:
        """Put the assembly at rest with its centre at (x, y), turned by ``angle``."""
        self.body.position = (float(x), float(y))
        self.body.angle = float(angle)
        self.body.velocity = (0.0, 0.0)
        self.body.angular_velocity = 0.0
        self.impulses[:] = 0.0
        self.space.reindex_shapes_for_body(self.body)
        self.sync()

    @property
    def centre(self) -> np.ndarray:
        """The object's centre [m], as of the last :meth:`sync`."""
        return self.team_circles[0, :2].copy()

    def drive(self, wheel_speeds: np.ndarray, dt: float, iterations: int = 20) -> None:
        """Apply one tick of wheel traction, sideways scrub and ground friction (module doc).

        :param wheel_speeds: commanded speeds (n, 2), left and right [m/s].
        :param dt: the tick [s].
        :param iterations: Gauss-Seidel sweeps.
        """
        p, b = self.params, self.body
        velocity = b.velocity
        v, w = drive_impulses(
            velocity=(velocity.x, velocity.y), omega=b.angular_velocity, angle=b.angle,
            mass=b.mass, moment=b.moment, wheel_offsets=self.wheel_offsets,
            wheel_headings=self.wheel_headings, wheel_speeds=np.ravel(wheel_speeds),
            robot_offsets=self.robot_offsets, robot_headings=self.robot_headings,
            wheel_force=p.wheel_force, lateral_damping=p.lateral_damping,
            ground_force=p.ground_force, ground_torque=p.ground_torque, dt=dt,
            iterations=iterations, impulses=self.impulses,
        )  # fmt: skip
        b.velocity = (v[0], v[1])
        b.angular_velocity = w

    def step(self, wheel_speeds: np.ndarray, dt: float) -> None:
        """One tick: :meth:`drive`, pymunk's step (integration, contacts), :meth:`sync`."""
        self.drive(wheel_speeds, dt)
        self.space.step(dt)
        self.sync()


@njit(cache=True)
def place_team(x, y, angle, offsets, headings, object_radius, robot_radius, poses, circles):
    """Robot poses and the team's circles for the body at ``(x, y, angle)``, in place."""
    c, s = math.cos(angle), math.sin(angle)
    circles[0, 0], circles[0, 1], circles[0, 2] = x, y, object_radius
    for i in range(offsets.shape[0]):
        poses[i, 0] = x + c * offsets[i, 0] - s * offsets[i, 1]
        poses[i, 1] = y + s * offsets[i, 0] + c * offsets[i, 1]
        poses[i, 2] = angle + headings[i]
        circles[i + 1, 0], circles[i + 1, 1], circles[i + 1, 2] = (
            poses[i, 0],
            poses[i, 1],
            robot_radius,
        )


@njit(cache=True)
def drive_impulses(
    velocity, omega, angle, mass, moment, wheel_offsets, wheel_headings, wheel_speeds,
    robot_offsets, robot_headings, wheel_force, lateral_damping, ground_force, ground_torque,
    dt, iterations, impulses,
):  # fmt: skip
    """The body's velocity after the tick's drive constraints (projected Gauss-Seidel).

    Offsets are in the body frame about its centre of mass; each point constraint has
    Jacobian ``(n, r x n)`` on ``(v, omega)`` and effective mass ``1 / (1/m + (r x n)^2 / I)``.
    ``impulses`` (wheels, scrub, ground x, y, turn) start the sweeps (the warm start) and
    are overwritten with this tick's. Returns the new ``(velocity (2,), omega)``.
    """
    c, s = math.cos(angle), math.sin(angle)
    vx, vy, w = velocity[0], velocity[1], omega
    n_w, n_r = wheel_offsets.shape[0], robot_offsets.shape[0]
    # each constraint's direction n, lever r x n and effective mass: fixed during the sweeps
    wheel = np.empty((n_w, 4))  # nx, ny, rn, m_eff
    for k in range(n_w):  # traction: speed along the heading -> the wheel's speed
        rx = c * wheel_offsets[k, 0] - s * wheel_offsets[k, 1]
        ry = s * wheel_offsets[k, 0] + c * wheel_offsets[k, 1]
        h = angle + wheel_headings[k]
        nx, ny = math.cos(h), math.sin(h)
        rn = rx * ny - ry * nx
        wheel[k, 0], wheel[k, 1], wheel[k, 2] = nx, ny, rn
        wheel[k, 3] = 1.0 / (1.0 / mass + rn * rn / moment)
    gamma = 1.0 / (lateral_damping * dt)  # softness of the viscous sideways constraint
    side = np.empty((n_r, 4))  # nx, ny, rn, 1 / (k_inv + gamma)
    for i in range(n_r):  # sideways scrub: viscous against the robot's sideways speed
        rx = c * robot_offsets[i, 0] - s * robot_offsets[i, 1]
        ry = s * robot_offsets[i, 0] + c * robot_offsets[i, 1]
        h = angle + robot_headings[i]
        nx, ny = -math.sin(h), math.cos(h)
        rn = rx * ny - ry * nx
        side[i, 0], side[i, 1], side[i, 2] = nx, ny, rn
        side[i, 3] = 1.0 / (1.0 / mass + rn * rn / moment + gamma)
    inv_mass, inv_moment = 1.0 / mass, 1.0 / moment
    wheel_limit, limit = wheel_force * dt, ground_force * dt
    wheel_acc = np.minimum(np.maximum(impulses[:n_w], -wheel_limit), wheel_limit)
    lateral_acc = impulses[n_w : n_w + n_r].copy()
    ground_x, ground_y = impulses[n_w + n_r], impulses[n_w + n_r + 1]
    norm = math.hypot(ground_x, ground_y)
    if norm > limit:
        ground_x, ground_y = ground_x * limit / norm, ground_y * limit / norm
    ground_w = min(max(impulses[n_w + n_r + 2], -ground_torque * dt), ground_torque * dt)
    for k in range(n_w):  # the warm start: last tick's impulses applied before the sweeps
        vx += wheel_acc[k] * wheel[k, 0] * inv_mass
        vy += wheel_acc[k] * wheel[k, 1] * inv_mass
        w += wheel_acc[k] * wheel[k, 2] * inv_moment
    for i in range(n_r):
        vx += lateral_acc[i] * side[i, 0] * inv_mass
        vy += lateral_acc[i] * side[i, 1] * inv_mass
        w += lateral_acc[i] * side[i, 2] * inv_moment
    vx += ground_x * inv_mass
    vy += ground_y * inv_mass
    w += ground_w * inv_moment
    for _ in range(iterations):
        for k in range(n_w):
            nx, ny, rn = wheel[k, 0], wheel[k, 1], wheel[k, 2]
            jv = nx * vx + ny * vy + rn * w
            old = wheel_acc[k]
            new = min(max(old + wheel[k, 3] * (wheel_speeds[k] - jv), -wheel_limit), wheel_limit)
            d = new - old
            wheel_acc[k] = new
            vx += d * nx * inv_mass
            vy += d * ny * inv_mass
            w += d * rn * inv_moment
        for i in range(n_r):
            nx, ny, rn = side[i, 0], side[i, 1], side[i, 2]
            jv = nx * vx + ny * vy + rn * w
            d = -(jv + gamma * lateral_acc[i]) * side[i, 3]
            lateral_acc[i] += d
            vx += d * nx * inv_mass
            vy += d * ny * inv_mass
            w += d * rn * inv_moment
        # ground friction of the object: Coulomb, at the centre of mass, and against turning
        gx, gy = ground_x - mass * vx, ground_y - mass * vy
        norm = math.hypot(gx, gy)
        if norm > limit:
            gx, gy = gx * limit / norm, gy * limit / norm
        vx += (gx - ground_x) / mass
        vy += (gy - ground_y) / mass
        ground_x, ground_y = gx, gy
        gw = min(max(ground_w - moment * w, -ground_torque * dt), ground_torque * dt)
        w += (gw - ground_w) / moment
        ground_w = gw
    impulses[:n_w] = wheel_acc
    impulses[n_w : n_w + n_r] = lateral_acc
    impulses[n_w + n_r], impulses[n_w + n_r + 1], impulses[n_w + n_r + 2] = (
        ground_x,
        ground_y,
        ground_w,
    )
    return np.array([vx, vy]), w
