"""RGB frames of a navigation scene, drawn with Pillow (no display needed)."""

import numpy as np
from PIL import Image, ImageDraw

from envs.core.maps import MapSpec
from envs.core.robots import CarRobot, CircleRobot
from envs.core.sensors import LaserScanner
from envs.core.world import World

MAX_SIDE = 640
"""Longest side of a frame [pixels]."""

COLOURS = {
    "background": (255, 255, 255),
    "obstacle": (40, 40, 40),
    "goal": (220, 50, 50),
    "robot": (40, 160, 70),
    "stopped": (150, 150, 150),
    "laser": (120, 170, 255),
}


def draw_frame(
    spec: MapSpec,
    world: World,
    robot: CircleRobot | CarRobot,
    pose: np.ndarray,
    goals: np.ndarray,
    active: np.ndarray,
    lasers: np.ndarray,
    scanner: LaserScanner,
) -> np.ndarray:
    """The scene as an (h, w, 3) uint8 array, y pointing up.

    :param spec: the map (its size).
    :param world: the pymunk world (its obstacles).
    :param robot: the robot kind.
    :param pose: robot poses (n, 3) [m, rad].
    :param goals: goals (n, 2) [m].
    :param active: which robots still move; the others are drawn grey.
    :param lasers: the newest laser distances (n, n_beams) [m].
    :param scanner: the scanner (its beam angles).
    """
    w, h = spec.size
    scale = MAX_SIDE / max(w, h)
    size = (int(round(w * scale)), int(round(h * scale)))
    img = Image.new("RGB", size, COLOURS["background"])
    draw = ImageDraw.Draw(img)

    def to_px(points: np.ndarray) -> list[tuple[float, float]]:
        points = np.atleast_2d(points)
        return [(float(x * scale), float(size[1] - y * scale)) for x, y in points]

    for polygon in world.obstacles:
        draw.polygon(to_px(polygon), fill=COLOURS["obstacle"])
    for i, (gx, gy) in enumerate(goals):
        r = robot.goal_tolerance * scale
        ((cx, cy),) = to_px(np.array([gx, gy]))
        draw.ellipse((cx - r, cy - r, cx + r, cy + r), outline=COLOURS["goal"], width=2)
        draw.text((cx + r, cy - r), str(i), fill=COLOURS["goal"])
    for i, (x, y, phi) in enumerate(pose):
        heading = np.array([np.cos(phi), np.sin(phi)])
        origin = np.array([x, y]) + robot.laser_offset * heading
        if active[i]:
            for angle, dist in zip(scanner.beam_angles, lasers[i], strict=True):
                end = origin + dist * np.array([np.cos(phi + angle), np.sin(phi + angle)])
                draw.line(to_px(np.stack([origin, end])), fill=COLOURS["laser"], width=1)
        colour = COLOURS["robot"] if active[i] else COLOURS["stopped"]
        if isinstance(robot, CircleRobot):
            r = robot.radius * scale
            ((cx, cy),) = to_px(np.array([x, y]))
            draw.ellipse((cx - r, cy - r, cx + r, cy + r), fill=colour)
        else:
            corners = robot.corners(np.array([x]), np.array([y]), np.array([phi]))[0]
            draw.polygon(to_px(corners), fill=colour)
        nose = np.array([x, y]) + robot.bounding_radius * 0.9 * heading
        draw.line(to_px(np.stack([[x, y], nose])), fill=(0, 0, 0), width=2)
        draw.text(to_px(np.array([x, y]))[0], str(i), fill=(255, 255, 255))
    return np.asarray(img)
