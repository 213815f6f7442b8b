"""experiments/analysis/passages.py: rooms, routes, plan returns and beams on the difficult map."""

import numpy as np
import pytest

import envs
from envs.core.sensors import clearance
from experiments.analysis import passages
from experiments.cli import SHIPPED

FAR = np.array([[15.0, 15.0, 0.0], [15.0, 1.5, 0.0], [1.5, 15.0, 0.0]])
"""Three robots parked in the other corners, out of robot 0's way."""


@pytest.fixture(scope="module")
def difficult():
    env = envs.make("multi_robot_navigation_v0", map_name="difficult", distance_reward="progress")
    env.reset(seed=0)
    return env


def test_rooms_and_relations():
    size = (16.0, 16.0)
    rooms = passages.room(np.array([[1.0, 1.0], [9.0, 1.0], [1.0, 9.0], [9.0, 9.0]]), size)
    np.testing.assert_array_equal(rooms, [0, 1, 2, 3])
    assert passages.relation(0, 0) == "own room"
    assert passages.relation(0, 1) == passages.relation(2, 0) == "adjacent room"
    assert passages.relation(0, 3) == passages.relation(1, 2) == "opposite room"


def test_plan_return_by_hand():
    weights = dict(r_goal=2.0, c_world=1.2, r_dir_max=1.0, r_dist_max=0.75, v_step=0.1)
    goal = np.array([0.3, 0.0])
    points = np.array([[0.0, 0.0], [0.1, 0.0], [0.2, 0.0], [0.3, 0.0]])
    step = 1.0 + 0.75 * 0.1 / 0.3  # eq. 4.4's and eq. 4.5's change for 0.1 m of progress
    ret = passages.plan_return(points, goal, "arrival", weights, 0.9, 256)
    assert ret == pytest.approx(step + 0.9 * step + 0.81 * 2.0)
    crash = passages.plan_return(points, goal, "collision", weights, 0.9, 256)
    assert crash == pytest.approx(step + 0.9 * step - 0.81 * 1.2)
    assert passages.plan_return(points, goal, "arrival", weights, 0.9, 2) == pytest.approx(step)


def test_routes_go_through_the_passages(difficult):
    base = difficult.unwrapped
    routes = passages.Routes(base, 0.1)
    start, goal = np.array([1.8, 1.8]), np.array([10.0, 10.0])  # opposite rooms
    path = routes.route(start, goal)
    length = np.linalg.norm(np.diff(path, axis=0), axis=1).sum()
    assert length > np.linalg.norm(goal - start) + 0.5  # the centre is walled: a detour
    visited = passages.room(path, base.map.size)
    assert len(set(visited.tolist())) == 3  # through one adjacent room, not the centre
    segs, seg_owner, circles, circle_owner = base.world.sensing_scene(base.pose)
    walls, posts = seg_owner < 0, circle_owner < 0
    gap = clearance(
        path[1:-1], segs[walls], seg_owner[walls], circles[posts], circle_owner[posts],
        np.full(len(path) - 2, -2, dtype=np.int64),
    )  # fmt: skip
    assert gap.min() >= base.robot.bounding_radius
    straight, clear = passages.straight_until_wall(routes, start, goal, 0.1)
    assert not clear and np.linalg.norm(straight[-1] - goal) > 1.0
    inside, clear = passages.straight_until_wall(routes, start, np.array([6.0, 6.0]), 0.1)
    assert clear and np.allclose(inside[-1], [6.0, 6.0])


def test_beams_see_another_room_only_through_a_passage(difficult):
    base = difficult.unwrapped
    for pose, expected in (([7.4, 7.4, 0.0], False), ([3.0, 4.0, 0.0], True)):
        difficult.reset(seed=0, options={"poses": np.vstack([pose, FAR])})
        assert passages.sees_another_room(base, [0]).tolist() == [expected]


def test_cli_refuses_another_env(capsys):
    assert passages.main(["--algo", "td3", "--env", "oa_td3_fixed", "--n-episodes", "1"]) == 2
    assert "multi_robot_navigation_v0" in capsys.readouterr().err


def test_cli_writes_its_table(tmp_path):
    model = str(SHIPPED / "ppo/nav_circle4_difficult_2/nav_circle4_difficult.zip")
    args = ["--env", "nav_circle4_difficult", "--n-episodes", "2", "--out", str(tmp_path)]
    assert passages.main([*args, "--model", model]) == 0
    text = (tmp_path / "tables" / "passages_nav_circle4_difficult.md").read_text()
    assert "| goal in | robots |" in text and "2 test episodes" in text
    assert text.count("room |") >= 2
