"""A 2-D laser scanner over every beam of every robot at once (3.2.1).

The beams are cast by one compiled loop (numba) against all segments and
circles of the scene: one pymunk ``segment_query_first`` per beam would cost
about 2.3 us each, NumPy broadcasting about 1 us a beam, this loop a few
tens of nanoseconds. A beam ignores the shapes of the robot that casts it,
marked by an owner index (-1 for the world).
"""

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _cast(origins, headings, beam_angles, max_range, seg, seg_owner, circ, circ_owner, ray_owner):
    n, n_beams = origins.shape[0], beam_angles.shape[0]
    out = np.empty((n, n_beams))
    for i in range(n):
        ox, oy, own = origins[i, 0], origins[i, 1], ray_owner[i]
        for b in range(n_beams):
            angle = headings[i] + beam_angles[b]
            dx, dy = math.cos(angle), math.sin(angle)
            best = max_range
            for s in range(seg.shape[0]):
                if seg_owner[s] == own:
                    continue
                ax, ay = seg[s, 0, 0], seg[s, 0, 1]
                ex, ey = seg[s, 1, 0] - ax, seg[s, 1, 1] - ay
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
            for c in range(circ.shape[0]):
                if circ_owner[c] == own:
                    continue
                ocx, ocy = ox - circ[c, 0], oy - circ[c, 1]
                half_b = dx * ocx + dy * ocy
                disc = half_b * half_b - (ocx * ocx + ocy * ocy - circ[c, 2] * circ[c, 2])
                if disc < 0.0:
                    continue
                t = -half_b - math.sqrt(disc)
                if 0.0 <= t < best:
                    best = t
            out[i, b] = best
    return out


class LaserScanner:
    """Equally spaced beams over the full circle, the first along the heading.

    :param n_beams: beams per robot (16 in the thesis).
    :param max_range: the beam length l_max [m]; a beam that hits nothing reads this.
    """

    def __init__(self, n_beams: int, max_range: float) -> None:
        self.n_beams = n_beams
        self.max_range = float(max_range)
        self.beam_angles = 2 * np.pi * np.arange(n_beams) / n_beams

    def scan(
        self,
        origins: np.ndarray,
        headings: np.ndarray,
        segments: np.ndarray,
        segment_owner: np.ndarray,
        circles: np.ndarray,
        circle_owner: np.ndarray,
        ray_owner: np.ndarray,
    ) -> np.ndarray:
        """Distance along every beam to the closest hit, capped at ``max_range``.

        All arrays are float64, owners int64 (the compiled loop takes them as they are).

        :param origins: laser origins, shape (n, 2) [m].
        :param headings: robot headings, shape (n,) [rad].
        :param segments: segments, shape (s, 2, 2): start and end points [m].
        :param segment_owner: robot index owning each segment, -1 for the world, shape (s,).
        :param circles: circles as ``(x, y, r)``, shape (c, 3) [m].
        :param circle_owner: robot index owning each circle, shape (c,).
        :param ray_owner: robot index of each origin, shape (n,).
        :return: distances, shape (n, n_beams) [m].
        """
        return _cast(
            origins, headings, self.beam_angles, self.max_range, segments, segment_owner,
            circles, circle_owner, ray_owner,
        )  # fmt: skip
