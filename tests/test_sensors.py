import numpy as np
import pytest

from envs.core.robots import CarRobot
from envs.core.sensors import LaserScanner
from envs.core.units import px
from envs.core.world import polygon_edges

WALL = polygon_edges([np.array([[5.0, -20.0], [6.0, -20.0], [6.0, 20.0], [5.0, 20.0]])])


def scan(scanner, origins, headings, segments=WALL, circles=None, owner=None):
    circles = np.zeros((0, 3)) if circles is None else circles
    owner = np.arange(len(origins)) if owner is None else owner
    pose = np.column_stack([np.asarray(origins, float), np.asarray(headings, float)])
    return scanner.scan(
        pose,
        segments,
        np.full(len(segments), -1),
        circles,
        np.arange(len(circles)),
        owner,
    )


def test_laser_reads_analytic_distance_to_a_wall():
    scanner = LaserScanner(16, 10.0)
    d = scan(scanner, [[1.0, 0.5]], [0.0])[0]
    assert d[0] == pytest.approx(4.0)  # beam 0 along the heading, wall at x = 5
    for k, angle in enumerate(scanner.beam_angles):
        expected = 4.0 / np.cos(angle) if np.cos(angle) > 0 else 10.0
        assert d[k] == pytest.approx(min(expected, 10.0))


def test_laser_turns_with_the_heading():
    scanner = LaserScanner(16, 10.0)
    d = scan(scanner, [[1.0, 0.0]], [np.pi / 2])[0]
    assert d[12] == pytest.approx(4.0)  # beam at -90 deg from a heading of +90 deg points along +x


def test_laser_reads_analytic_distance_to_a_circle():
    scanner = LaserScanner(16, 10.0)
    circles = np.array([[0.0, 0.0, 0.6], [3.0, 0.0, 0.5]])
    d = scan(scanner, [[0.0, 0.0]], [0.0], np.zeros((0, 2, 2)), circles, owner=np.array([0]))[0]
    assert d[0] == pytest.approx(2.5)  # 3 m to the centre minus the 0.5 m radius
    assert d[8] == pytest.approx(10.0)  # behind: nothing; its own circle is ignored


def test_laser_is_capped_at_l_max():
    scanner = LaserScanner(16, px(500))
    d = scan(scanner, [[-100.0, 0.0]], [0.0])[0]
    np.testing.assert_allclose(d, px(500))


def test_car_laser_origin_is_between_the_front_wheels():
    car = CarRobot()
    angles = LaserScanner(16, 10.0).beam_angles
    extent = car.beam_extent(angles)
    assert extent[0] == pytest.approx(px((223 - 159) / 2))  # front axle to front bumper
    assert extent[4] == pytest.approx(px(93 / 2))  # sideways to the flank
    assert extent[8] == pytest.approx(px(159 + (223 - 159) / 2))  # to the rear bumper
