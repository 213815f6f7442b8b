import numpy as np
import pytest

from envs.core.kinematics import bicycle_step, circle_step
from envs.core.robots import CarRobot, CircleRobot
from envs.core.units import DT, px


def thesis_car_rk4(x, y, theta, v, w, L, t, n=2000):
    """Eqs. 3.1-3.3 as printed (theta from the y axis), integrated numerically."""

    def f(s):
        return np.array([v * np.sin(s[2]), v * np.cos(s[2]), v / L * np.tan(w)])

    s, h = np.array([x, y, theta], dtype=float), t / n
    for _ in range(n):
        k1 = f(s)
        k2 = f(s + h / 2 * k1)
        k3 = f(s + h / 2 * k2)
        k4 = f(s + h * k3)
        s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return s


@pytest.mark.parametrize("w", [0.0, 0.3, -0.5, np.pi / 6])
@pytest.mark.parametrize("theta", [0.0, 1.0, -2.0])
def test_bicycle_matches_eqs_3_1_to_3_3(w, theta):
    v, L, t = 2.0, 3.18, 0.1
    x, y, th = thesis_car_rk4(1.0, 2.0, theta, v, w, L, t)
    # same model with phi = pi/2 - theta and steering delta = -w
    xn, yn, phin = bicycle_step(
        np.array([1.0]),
        np.array([2.0]),
        np.array([np.pi / 2 - theta]),
        np.array([v]),
        np.array([-w]),
        L,
        t,
    )
    np.testing.assert_allclose([xn[0], yn[0]], [x, y], atol=1e-9)
    np.testing.assert_allclose(np.pi / 2 - phin[0], th, atol=1e-9)


def test_circle_rotates_then_advances():
    x, y, phi = circle_step(
        np.array([0.0]),
        np.array([0.0]),
        np.array([0.0]),
        np.array([1.0]),
        np.array([np.pi / 2]),
        1.0,
    )
    np.testing.assert_allclose([x[0], y[0], phi[0]], [0.0, 1.0, np.pi / 2], atol=1e-12)


def test_circle_robot_table_3_2():
    robot = CircleRobot()
    assert robot.radius == pytest.approx(0.6)  # 30 px at 5 px : 100 mm
    x, y, phi = robot.move(
        np.array([0.0]), np.array([0.0]), np.array([0.0]), np.array([1.0]), np.array([1.0])
    )
    assert phi[0] == pytest.approx(np.pi / 6)  # w_max = pi/6 per iteration
    assert np.hypot(x[0], y[0]) == pytest.approx(px(5))  # v_max = 5 px per iteration
    assert np.arctan2(y[0], x[0]) == pytest.approx(np.pi / 6)


def test_car_robot_rear_axle_follows_arc_of_wheelbase_radius():
    car = CarRobot()
    x0, y0, phi0 = np.array([3.0]), np.array([4.0]), np.array([0.4])
    x, y, phi = car.move(x0, y0, phi0, np.array([1.0]), np.array([1.0]))
    half = car.wheelbase / 2
    rear0 = np.array([x0[0] - half * np.cos(phi0[0]), y0[0] - half * np.sin(phi0[0])])
    rear1 = np.array([x[0] - half * np.cos(phi[0]), y[0] - half * np.sin(phi[0])])
    radius = car.wheelbase / np.tan(car.w_max)
    assert phi[0] - phi0[0] == pytest.approx(car.v_max * DT / radius)
    chord = 2 * radius * np.sin((phi[0] - phi0[0]) / 2)
    assert np.linalg.norm(rear1 - rear0) == pytest.approx(chord)
    assert car.v_max * DT == pytest.approx(px(10))


def test_env_step_moves_by_table_3_1(make_env):
    from tests.conftest import start_at

    env = make_env(map_name="empty")
    start_at(env, [[4.0, 4.0, 0.0]], [[10.0, 10.0]])
    env.step({"circle_0": 1})  # a2 = (v_max, 0)
    np.testing.assert_allclose(env.pose[0], [4.0 + px(5), 4.0, 0.0], atol=1e-12)
    env.step({"circle_0": 9})  # a10 = (v_max, -w_max)
    assert env.pose[0, 2] == pytest.approx(-np.pi / 6)


@pytest.mark.parametrize("v, w", [(1.0, 0.0), (0.8, 2.0), (0.5, -3.0), (0.0, 1.5)])
def test_unicycle_is_exact(v, w):
    from envs.core.kinematics import unicycle_step

    x, y, phi, t, n = 1.0, 2.0, 0.7, 0.05, 20_000
    h = t / n
    sx, sy, sp = x, y, phi
    for _ in range(n):  # midpoint rule on x' = v cos phi, y' = v sin phi, phi' = w
        mid = sp + w * h / 2
        sx, sy, sp = sx + h * v * np.cos(mid), sy + h * v * np.sin(mid), sp + w * h
    got = unicycle_step(np.array([x]), np.array([y]), np.array([phi]), np.array([v]),
                        np.array([w]), t)  # fmt: skip
    np.testing.assert_allclose([got[0][0], got[1][0], got[2][0]], [sx, sy, sp], atol=1e-10)


def test_p3dx_wheels():
    from envs.core.robots import DiffDriveRobot

    robot = DiffDriveRobot()
    v, w = robot.velocities(np.array([1.0]), np.array([1.0]))
    assert v[0] == pytest.approx(12 * 0.0975) and w[0] == pytest.approx(0.0)
    v, w = robot.velocities(np.array([-1.0]), np.array([1.0]))  # left -6 rad/s, right +12
    assert v[0] == pytest.approx(3 * 0.0975) and w[0] == pytest.approx(18 * 0.0975 / 0.33)
    angles, mounts = robot.sonars()
    assert len(angles) == 16 and mounts.shape == (16, 2)
    assert np.degrees(angles[:8]).round().tolist() == [-90, -50, -30, -10, 10, 30, 50, 90]
