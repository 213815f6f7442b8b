"""A 2-D laser scanner vectorised over every beam of every robot (3.2.1).

All beams of all robots are intersected with all segments and circles in a
few NumPy operations: one pymunk ``segment_query_first`` per beam costs
about as much as intersecting a whole scan here. A beam ignores the shapes
of the robot that casts it, marked by an owner index (-1 for the world).
"""

import numpy as np


class LaserScanner:
    """Equally spaced beams over the full circle, the first along the heading.

    :param n_beams: beams per robot (16 in the thesis).
    :param max_range: the beam length l_max [m]; a beam that hits nothing reads this.
    """

    def __init__(self, n_beams: int, max_range: float) -> None:
        self.n_beams = n_beams
        self.max_range = max_range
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

        :param origins: laser origins, shape (n, 2) [m].
        :param headings: robot headings, shape (n,) [rad].
        :param segments: segments, shape (s, 2, 2): start and end points [m].
        :param segment_owner: robot index owning each segment, -1 for the world, shape (s,).
        :param circles: circles as ``(x, y, r)``, shape (c, 3) [m].
        :param circle_owner: robot index owning each circle, shape (c,).
        :param ray_owner: robot index of each origin, shape (n,).
        :return: distances, shape (n, n_beams) [m].
        """
        n = len(origins)
        ang = headings[:, None] + self.beam_angles[None, :]
        dx = np.cos(ang).reshape(-1, 1)
        dy = np.sin(ang).reshape(-1, 1)
        ox = np.repeat(origins[:, 0], self.n_beams)[:, None]
        oy = np.repeat(origins[:, 1], self.n_beams)[:, None]
        owner = np.repeat(ray_owner, self.n_beams)[:, None]
        best = np.full(n * self.n_beams, self.max_range)

        if len(segments):
            ax, ay = segments[:, 0, 0], segments[:, 0, 1]
            ex, ey = segments[:, 1, 0] - ax, segments[:, 1, 1] - ay
            aox, aoy = ax - ox, ay - oy
            denom = dx * ey - dy * ex
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (aox * ey - aoy * ex) / denom
                u = (aox * dy - aoy * dx) / denom
            hit = (t >= 0) & (u >= 0) & (u <= 1) & (segment_owner != owner)
            best = np.minimum(best, np.where(hit, t, np.inf).min(axis=1))

        if len(circles):
            cx, cy, r = circles[:, 0], circles[:, 1], circles[:, 2]
            ocx, ocy = ox - cx, oy - cy
            b = dx * ocx + dy * ocy
            disc = b * b - (ocx * ocx + ocy * ocy - r * r)
            with np.errstate(invalid="ignore"):
                t = -b - np.sqrt(disc)
            hit = (disc >= 0) & (t >= 0) & (circle_owner != owner)
            best = np.minimum(best, np.where(hit, t, np.inf).min(axis=1))

        return best.reshape(n, self.n_beams)
