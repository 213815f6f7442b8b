"""Range sensors: rays cast from mounts on each robot, every beam of every robot at once.

The beams are cast by one compiled loop (numba) against all segments and
circles of the scene: one pymunk ``segment_query_first`` per beam would cost
about 2.3 us each, NumPy broadcasting about 1 us a beam, this loop a few
tens of nanoseconds. A beam ignores the shapes of the robot that casts it,
marked by an owner index (-1 for the world).

- :class:`LaserScanner`: seed 001's laser, equally spaced beams over the full circle
  from one origin (3.2.1).
- :class:`RayScanner`: any beams from any mounts, e.g. the P3-DX's 16 sonars (seed 004).
"""

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _cast(
    pose, beam_angles, mounts, min_range, max_range, seg, seg_owner, circ, circ_owner, ray_owner
):
    n, n_beams = pose.shape[0], beam_angles.shape[0]
    out = np.empty((n, n_beams))
    for i in range(n):
        own, heading = ray_owner[i], pose[i, 2]
        c, s = math.cos(heading), math.sin(heading)
        for b in range(n_beams):
            ox = pose[i, 0] + (c * mounts[b, 0] - s * mounts[b, 1])
            oy = pose[i, 1] + (s * mounts[b, 0] + c * mounts[b, 1])
            angle = heading + beam_angles[b]
            dx, dy = math.cos(angle), math.sin(angle)
            best = max_range
            for k in range(seg.shape[0]):
                if seg_owner[k] == own:
                    continue
                ax, ay = seg[k, 0, 0], seg[k, 0, 1]
                ex, ey = seg[k, 1, 0] - ax, seg[k, 1, 1] - ay
                denom = dx * ey - dy * ex
                if denom == 0.0:
                    continue
                aox, aoy = ax - ox, ay - oy
                t = (aox * ey - aoy * ex) / denom
                if t < 0.0 or t >= best:
                    continue
                u = (aox * dy - aoy * dx) / denom
                if 0.0 <= u <= 1.0:
                    best = t
            for k in range(circ.shape[0]):
                if circ_owner[k] == own:
                    continue
                ocx, ocy = ox - circ[k, 0], oy - circ[k, 1]
                half_b = dx * ocx + dy * ocy
                disc = half_b * half_b - (ocx * ocx + ocy * ocy - circ[k, 2] * circ[k, 2])
                if disc < 0.0:
                    continue
                t = -half_b - math.sqrt(disc)
                if 0.0 <= t < best:
                    best = t
            out[i, b] = max(best, min_range)
    return out


class RayScanner:
    """Beams in fixed directions from fixed mounts on the robot.

    :param beam_angles: each beam's direction relative to the heading, shape (b,) [rad].
    :param mounts: each beam's origin in the robot frame (x ahead, y left), shape (b, 2) [m].
    :param max_range: a beam that hits nothing within this reads it [m].
    :param min_range: readings closer than this read it (a sonar's blind zone) [m].
    """

    def __init__(
        self, beam_angles: np.ndarray, mounts: np.ndarray, max_range: float, min_range: float = 0.0
    ) -> None:
        self.beam_angles = np.asarray(beam_angles, dtype=float)
        self.mounts = np.ascontiguousarray(mounts, dtype=float).reshape(len(self.beam_angles), 2)
        self.n_beams = len(self.beam_angles)
        self.max_range = float(max_range)
        self.min_range = float(min_range)

    def scan(
        self,
        pose: np.ndarray,
        segments: np.ndarray,
        segment_owner: np.ndarray,
        circles: np.ndarray,
        circle_owner: np.ndarray,
        ray_owner: np.ndarray,
    ) -> np.ndarray:
        """Distance along every beam to the closest hit, within [min_range, max_range].

        All arrays are float64, owners int64 (the compiled loop takes them as they are).

        :param pose: the scanning robots' poses ``(x, y, phi)``, shape (n, 3) [m, rad].
        :param segments: segments, shape (s, 2, 2): start and end points [m].
        :param segment_owner: robot index owning each segment, -1 for the world, shape (s,).
        :param circles: circles as ``(x, y, r)``, shape (c, 3) [m].
        :param circle_owner: robot index owning each circle, -1 for the world, shape (c,).
        :param ray_owner: robot index of each scanning robot, shape (n,).
        :return: distances, shape (n, n_beams) [m].
        """
        return _cast(
            pose, self.beam_angles, self.mounts, self.min_range, self.max_range, segments,
            segment_owner, circles, circle_owner, ray_owner,
        )  # fmt: skip


class LaserScanner(RayScanner):
    """Equally spaced beams over the full circle from one origin, the first along the heading.

    :param n_beams: beams per robot (16 in the thesis).
    :param max_range: the beam length l_max [m]; a beam that hits nothing reads this.
    :param offset: the origin's distance ahead of the body centre [m].
    """

    def __init__(self, n_beams: int, max_range: float, offset: float = 0.0) -> None:
        angles = 2 * np.pi * np.arange(n_beams) / n_beams
        super().__init__(angles, np.tile([offset, 0.0], (n_beams, 1)), max_range)


@njit(cache=True)
def clearance(points, segments, segment_owner, circles, circle_owner, point_owner):
    """Distance from each point to the nearest segment or circle surface it does not own.

    A cheap bound before exact collision queries: a robot whose centre is farther than its
    bounding radius from everything cannot touch anything.
    """
    n = points.shape[0]
    out = np.full(n, np.inf)
    for i in range(n):
        px, py, own = points[i, 0], points[i, 1], point_owner[i]
        best = np.inf
        for k in range(segments.shape[0]):
            if segment_owner[k] == own:
                continue
            ax, ay = segments[k, 0, 0], segments[k, 0, 1]
            ex, ey = segments[k, 1, 0] - ax, segments[k, 1, 1] - ay
            length2 = ex * ex + ey * ey
            t = 0.0 if length2 == 0.0 else ((px - ax) * ex + (py - ay) * ey) / length2
            t = min(max(t, 0.0), 1.0)
            best = min(best, math.hypot(px - ax - t * ex, py - ay - t * ey))
        for k in range(circles.shape[0]):
            if circle_owner[k] == own:
                continue
            best = min(best, math.hypot(px - circles[k, 0], py - circles[k, 1]) - circles[k, 2])
        out[i] = best
    return out
