"""RGB frames of a scene, drawn with Pillow in world coordinates (no display needed).

:class:`Canvas` draws primitives (polygons, circles, lines, text) given in
metres with y up; :func:`draw_scene` composes the usual frame of robots among
obstacles, their goals and their sensor beams, so that every env draws the
same way without knowing the robot kind.
"""

import numpy as np
from PIL import Image, ImageDraw

from envs.core.robots import Robot
from envs.core.sensors import RayScanner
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


class Canvas:
    """A frame of a ``size`` = (width, height) [m] arena.

    :param size: the arena's extent [m]; the frame's longest side is :data:`MAX_SIDE` pixels.
    :param origin: world coordinates of the frame's lower left corner [m].
    """

    def __init__(self, size: tuple[float, float], origin: tuple[float, float] = (0.0, 0.0)):
        w, h = size
        self.scale = MAX_SIDE / max(w, h)
        self.origin = np.asarray(origin, dtype=float)
        self.pixels = (int(round(w * self.scale)), int(round(h * self.scale)))
        self.image = Image.new("RGB", self.pixels, COLOURS["background"])
        self.draw = ImageDraw.Draw(self.image)

    def to_px(self, points: np.ndarray) -> list[tuple[float, float]]:
        """World points (k, 2) [m] as pixel coordinates, y pointing down."""
        p = (np.atleast_2d(points) - self.origin) * self.scale
        return [(float(x), float(self.pixels[1] - y)) for x, y in p]

    def polygon(self, vertices: np.ndarray, fill) -> None:
        self.draw.polygon(self.to_px(vertices), fill=fill)

    def circle(self, centre, radius: float, fill=None, outline=None, width: int = 1) -> None:
        ((cx, cy),) = self.to_px(np.asarray(centre, dtype=float))
        r = radius * self.scale
        self.draw.ellipse((cx - r, cy - r, cx + r, cy + r), fill=fill, outline=outline, width=width)

    def line(self, start, end, fill, width: int = 1) -> None:
        self.draw.line(self.to_px(np.stack([start, end])), fill=fill, width=width)

    def text(self, at, text: str, fill) -> None:
        self.draw.text(self.to_px(np.asarray(at, dtype=float))[0], text, fill=fill)

    def obstacles(self, world: World) -> None:
        """The world's static polygons and circles."""
        for polygon in world.obstacles:
            self.polygon(polygon, COLOURS["obstacle"])
        for x, y, r in world.obstacle_circles:
            self.circle((x, y), r, fill=COLOURS["obstacle"])

    def robots(self, robot: Robot, pose: np.ndarray, active: np.ndarray) -> None:
        """Each robot's outline (grey once stopped), a heading line and its index."""
        for i, (circle, polygon) in enumerate(
            zip(_rows(robot.circles(pose), len(pose)), robot.polygons(pose), strict=True)
        ):
            colour = COLOURS["robot"] if active[i] else COLOURS["stopped"]
            if len(polygon):
                self.polygon(polygon, colour)
            if circle is not None:
                self.circle(circle[:2], circle[2], fill=colour)
            x, y, phi = pose[i]
            nose = np.array([x, y]) + robot.bounding_radius * 0.9 * np.array(
                [np.cos(phi), np.sin(phi)]
            )
            self.line([x, y], nose, (0, 0, 0), width=2)
            self.text([x, y], str(i), (255, 255, 255))

    def rays(self, scanner: RayScanner, pose: np.ndarray, readings: np.ndarray, active) -> None:
        """Every active robot's beams from their mounts to what they read."""
        for i, (x, y, phi) in enumerate(pose):
            if not active[i]:
                continue
            c, s = np.cos(phi), np.sin(phi)
            for angle, (mx, my), dist in zip(
                scanner.beam_angles, scanner.mounts, readings[i], strict=True
            ):
                origin = np.array([x + c * mx - s * my, y + s * mx + c * my])
                end = origin + dist * np.array([np.cos(phi + angle), np.sin(phi + angle)])
                self.line(origin, end, COLOURS["laser"])

    def array(self) -> np.ndarray:
        """The frame as an (h, w, 3) uint8 array."""
        return np.asarray(self.image)


def _rows(circles: np.ndarray, n: int) -> list:
    return list(circles) if len(circles) else [None] * n


def draw_scene(
    size: tuple[float, float],
    world: World,
    pose: np.ndarray,
    goals: np.ndarray,
    goal_radius: float,
    active: np.ndarray,
    scanner: RayScanner,
    readings: np.ndarray,
) -> np.ndarray:
    """Robots among obstacles with their numbered goals and beams, as an (h, w, 3) uint8 array.

    :param size: arena width and height [m].
    :param world: the pymunk world (its obstacles and robot kind).
    :param pose: robot poses (n, 3) [m, rad].
    :param goals: goals (n, 2) [m].
    :param goal_radius: radius of the circle drawn around each goal [m].
    :param active: which robots still move; the others are drawn grey.
    :param scanner: the robots' range sensor (its beams and mounts).
    :param readings: the newest readings (n, beams) [m].
    """
    canvas = Canvas(size)
    canvas.obstacles(world)
    for i, goal in enumerate(goals):
        canvas.circle(goal, goal_radius, outline=COLOURS["goal"], width=2)
        canvas.text(goal + goal_radius, str(i), COLOURS["goal"])
    canvas.rays(scanner, pose, readings, active)
    canvas.robots(world.robot, pose, active)
    return canvas.array()


class HumanWindow:
    """A pygame window showing frames at the env's ``render_fps`` (``render_mode="human"``).

    pygame is imported on first use, so envs that never show a window do not need it;
    headless machines set ``SDL_VIDEODRIVER=dummy``.

    :param title: the window's caption.
    :param fps: frames per second the window is held to.
    """

    def __init__(self, title: str, fps: int) -> None:
        self.title, self.fps = title, fps
        self.screen = None
        self.clock = None

    def show(self, frame: np.ndarray) -> None:
        import pygame

        if self.screen is None:
            pygame.init()
            pygame.display.init()
            pygame.display.set_caption(self.title)
            self.screen = pygame.display.set_mode(frame.shape[1::-1])
            self.clock = pygame.time.Clock()
        pygame.event.pump()
        surface = pygame.surfarray.make_surface(np.transpose(frame, (1, 0, 2)))
        self.screen.blit(surface, (0, 0))
        pygame.display.flip()
        self.clock.tick(self.fps)

    def close(self) -> None:
        if self.screen is not None:
            import pygame

            pygame.display.quit()
            pygame.quit()
            self.screen = None
