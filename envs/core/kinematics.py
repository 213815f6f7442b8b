"""Kinematic models of the two robots of seed 001 (chapter 3.1).

Both are integrated exactly over one iteration for constant inputs, so a
step is the closed-form solution of the model's ODE, not an Euler guess.
Headings ``phi`` are measured from the world x axis, counter-clockwise.
Both are compiled (numba): they run for every robot at every step.
"""

import numpy as np
from numba import njit


@njit(cache=True)
def circle_step(
    x: np.ndarray, y: np.ndarray, phi: np.ndarray, v: np.ndarray, w: np.ndarray, dt: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Circle robot (3.1.1): rotate by ``w * dt`` first, then advance ``v * dt``.

    :param x: centre x [m], one entry per robot.
    :param y: centre y [m].
    :param phi: heading [rad].
    :param v: linear speed [m/s].
    :param w: angular speed [rad/s].
    :param dt: duration of the iteration [s].
    :return: the new ``(x, y, phi)``.
    """
    phi_new = phi + w * dt
    return x + v * dt * np.cos(phi_new), y + v * dt * np.sin(phi_new), phi_new


@njit(cache=True)
def bicycle_step(
    x: np.ndarray,
    y: np.ndarray,
    phi: np.ndarray,
    v: np.ndarray,
    steer: np.ndarray,
    wheelbase: float,
    dt: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Car-like robot, the bicycle model of eqs. 3.1-3.3, for the rear axle centre.

    The thesis writes x' = v sin(theta), y' = v cos(theta),
    theta' = v tan(w) / L with theta measured from the y axis. With
    phi = pi/2 - theta and steering angle delta = -w this is the same model
    in the usual form x' = v cos(phi), y' = v sin(phi), phi' = v tan(delta) / L,
    solved here exactly for constant v and delta (an arc of radius
    L / tan(delta), or a straight line when delta = 0).

    :param x: rear axle centre x [m].
    :param y: rear axle centre y [m].
    :param phi: heading [rad].
    :param v: speed of the rear axle centre [m/s].
    :param steer: steering angle delta [rad], |delta| < pi/2.
    :param wheelbase: distance L between the axles [m].
    :param dt: duration of the iteration [s].
    :return: the new ``(x, y, phi)``.
    """
    curvature = np.tan(steer) / wheelbase
    dphi = v * dt * curvature
    phi_new = phi + dphi
    straight = np.abs(dphi) < 1e-12
    safe_k = np.where(straight, 1.0, curvature)
    x_arc = x + (np.sin(phi_new) - np.sin(phi)) / safe_k
    y_arc = y - (np.cos(phi_new) - np.cos(phi)) / safe_k
    x_new = np.where(straight, x + v * dt * np.cos(phi), x_arc)
    y_new = np.where(straight, y + v * dt * np.sin(phi), y_arc)
    return x_new, y_new, phi_new


@njit(cache=True)
def unicycle_step(
    x: np.ndarray, y: np.ndarray, phi: np.ndarray, v: np.ndarray, w: np.ndarray, dt: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Differential drive: x' = v cos(phi), y' = v sin(phi), phi' = w, exact for constant v, w.

    The body follows an arc of radius v / w (a straight line when w = 0).

    :param x: axle centre x [m].
    :param y: axle centre y [m].
    :param phi: heading [rad].
    :param v: linear speed [m/s].
    :param w: angular speed [rad/s].
    :param dt: duration of the iteration [s].
    :return: the new ``(x, y, phi)``.
    """
    dphi = w * dt
    phi_new = phi + dphi
    straight = np.abs(dphi) < 1e-12
    safe_w = np.where(straight, 1.0, w)
    x_new = np.where(
        straight, x + v * dt * np.cos(phi), x + v / safe_w * (np.sin(phi_new) - np.sin(phi))
    )
    y_new = np.where(
        straight, y + v * dt * np.sin(phi), y - v / safe_w * (np.cos(phi_new) - np.cos(phi))
    )
    return x_new, y_new, phi_new


@njit(cache=True)
def diff_drive_step(
    x: np.ndarray,
    y: np.ndarray,
    phi: np.ndarray,
    u_left: np.ndarray,
    u_right: np.ndarray,
    wheel_lo: float,
    wheel_hi: float,
    wheel_radius: float,
    track: float,
    dt: float,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Differential drive for controls in [-1, 1]: wheel speeds, body speeds, then the exact arc.

    Each control maps linearly onto [wheel_lo, wheel_hi] [rad/s]; v = r (w_l + w_r) / 2,
    w = r (w_r - w_l) / track; the pose follows :func:`unicycle_step`.

    :return: the new ``(x, y, phi)`` and the body's ``(v, w)`` [m/s, rad/s].
    """
    half_span = (wheel_hi - wheel_lo) / 2
    left = wheel_lo + (np.minimum(np.maximum(u_left, -1.0), 1.0) + 1.0) * half_span
    right = wheel_lo + (np.minimum(np.maximum(u_right, -1.0), 1.0) + 1.0) * half_span
    v = wheel_radius * (left + right) / 2
    w = wheel_radius * (right - left) / track
    x_new, y_new, phi_new = unicycle_step(x, y, phi, v, w, dt)
    return x_new, y_new, phi_new, v, w
