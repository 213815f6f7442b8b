"""Seed 002's env: the rigid grip, contacts, the drive, the reward, messages, the V."""

import math

import numpy as np
import pytest

import envs
from envs.collective_transport import (
    GOAL_ANGLE,
    detour_points,
    in_triangle,
    path_to_goal,
    v_pocket,
    v_walls,
)

STAY = 4  # both wheels unchanged
FORWARD, BACKWARD = 8, 0  # both wheels +dv, both -dv


def team_geometry(env):
    """Each robot's distance from the object's centre and its heading relative to the object."""
    body = env.assembly.body
    centre = np.array(body.local_to_world(env.assembly.shapes[0].offset))
    out = []
    for shape, heading in zip(env.assembly.shapes[1:], env.assembly.robot_headings, strict=True):
        p = np.array(body.local_to_world(shape.offset))
        bearing = math.atan2(*(centre - p)[::-1])
        out.append(
            (np.hypot(*(p - centre)), (body.angle + heading - bearing + np.pi) % (2 * np.pi))
        )
    return np.array(out)


def test_grip_stays_rigid_through_random_ticks_and_wall_contacts():
    env = envs.make("collective_transport_v0", layout="nonconvex", max_steps=10_000)
    env.reset(seed=0, options={"start": (-9.0, 4.0, 0.3)})  # next to two walls
    start = team_geometry(env)
    rng = np.random.default_rng(0)
    into_corner = {"robot_0": FORWARD, "robot_1": BACKWARD, "robot_2": BACKWARD, "robot_3": FORWARD}
    for t in range(10_000):  # towards the north-west corner, then at random, in bursts
        random = {a: int(rng.integers(9)) for a in env.agents}
        env.step(into_corner if (t // 500) % 2 == 0 else random)
        now = team_geometry(env)
        assert np.abs(now[:, 0] - start[:, 0]).max() < 1e-3
        assert np.abs(now[:, 1] - start[:, 1]).max() < 0.01
    assert env.contact_ticks > 100  # the ticks included contacts with walls


def test_nothing_tunnels_into_the_v():
    env = envs.make("collective_transport_v0", layout="nonconvex")
    env.reset(seed=0, options={"start": (-3.0, 0.0, math.pi / 4)})  # in the V's mouth
    walls = v_walls(np.zeros(2), 0.0)
    for _ in range(600):  # diagonal full push towards +x, into the apex
        env.step({"robot_0": BACKWARD, "robot_1": FORWARD, "robot_2": FORWARD, "robot_3": BACKWARD})
        for x, y, r in env.assembly.team_circles:
            for wall in walls:
                assert _circle_polygon_depth(np.array([x, y]), r, wall) < 0.01
    assert env.assembly.centre[0] < 0.5  # stopped by the V


def test_entering_the_vs_pocket_is_recorded_in_the_final_info():
    env = envs.make("collective_transport_v0", layout="nonconvex", max_steps=400)
    env.reset(seed=0, options={"start": (-3.0, 0.0, math.pi / 4)})  # in front of the mouth
    push = {"robot_0": BACKWARD, "robot_1": FORWARD, "robot_2": FORWARD, "robot_3": BACKWARD}
    while env.agents:
        *_, info = env.step(push)
    assert info["robot_0"]["entered_v"] == 1.0
    env.reset(seed=0, options={"start": (-3.0, 3.5, 0.0)})  # beside the V, standing still
    while env.agents:
        *_, info = env.step(dict.fromkeys(env.agents, STAY))
    assert info["robot_0"]["entered_v"] == 0.0
    baseline = envs.make("collective_transport_v0", max_steps=5)
    baseline.reset(seed=0)
    while baseline.agents:
        *_, info = baseline.step(dict.fromkeys(baseline.agents, FORWARD))
    assert info["robot_0"]["entered_v"] == 0.0


def _circle_polygon_depth(centre, r, polygon) -> float:
    """How deep a circle reaches into a convex polygon [m] (0 when apart)."""
    edges = np.roll(polygon, -1, axis=0) - polygon
    normals = np.stack([edges[:, 1], -edges[:, 0]], axis=1)
    normals /= np.linalg.norm(normals, axis=1, keepdims=True)
    if (np.sum((centre - polygon) * normals, axis=1) > 0).sum() == 0:
        return 1.0  # the centre is inside
    gaps = []
    for a, e in zip(polygon, edges, strict=True):
        t = np.clip(np.dot(centre - a, e) / np.dot(e, e), 0, 1)
        gaps.append(np.hypot(*(centre - (a + t * e))))
    inside = (np.sum((centre - polygon) * normals, axis=1) <= 0).all()
    return r + min(gaps) if inside else max(0.0, r - min(gaps))


def test_robots_driving_straight_move_the_object_straight_and_opposite_wheels_rotate_it():
    env = envs.make("collective_transport_v0")
    env.reset(seed=0, options={"start": (-7.0, 0.0, 0.0)})
    for _ in range(300):  # every robot's wheels equal: robot_2 (facing +x) forwards, robot_0 back
        env.step({"robot_0": BACKWARD, "robot_1": STAY, "robot_2": FORWARD, "robot_3": STAY})
    x, y = env.assembly.centre
    assert x > -5.0 and abs(y) < 1e-3 and abs(env.assembly.body.angle) < 1e-3
    env.reset(seed=0, options={"start": (-7.0, 0.0, 0.0)})
    for _ in range(300):  # left wheels back, right wheels forward, on every robot
        env.step(dict.fromkeys(env.agents, 2))
    assert env.assembly.body.angle > 1.0
    assert np.hypot(*(env.assembly.centre - [-7.0, 0.0])) < 1e-3
    env.reset(seed=0, options={"start": (-7.0, 0.0, 0.0)})
    for _ in range(300):  # one robot alone cannot move the object
        env.step({"robot_0": STAY, "robot_1": STAY, "robot_2": FORWARD, "robot_3": STAY})
    assert np.hypot(*(env.assembly.centre - [-7.0, 0.0])) < 1e-6


def test_reward_is_minus_two_plus_cos():
    env = envs.make("collective_transport_v0")
    env.reset(seed=0, options={"start": (-7.0, 0.0, 0.0)})
    _, rew, *_ = env.step(dict.fromkeys(env.agents, STAY))
    assert rew["robot_0"] == -2.0  # a still object
    for _ in range(50):
        _, rew, *_ = env.step(
            {"robot_0": BACKWARD, "robot_1": STAY, "robot_2": FORWARD, "robot_3": STAY}
        )
    assert rew["robot_0"] == pytest.approx(-1.0, abs=1e-6)  # straight at the goal (4.5, 0)
    assert len(set(rew.values())) == 1  # shared by the team


def test_success_pays_zero_and_ends_the_episode():
    env = envs.make("collective_transport_v0")
    env.reset(seed=0, options={"start": (2.6, 0.0, 0.0)})  # 1.9 m from the goal: done at once
    _, rew, term, trunc, info = env.step(dict.fromkeys(env.agents, STAY))
    assert rew["robot_0"] == 0.0 and all(term.values()) and not any(trunc.values())
    assert info["robot_0"]["outcome"] == "success" and info["robot_3"]["team_reward"] == 0.0


def test_timeout_tick_pays_the_normal_reward():
    env = envs.make("collective_transport_v0", max_steps=3)
    env.reset(seed=0, options={"start": (-7.0, 0.0, 0.0)})
    for _ in range(3):
        _, rew, term, trunc, info = env.step(dict.fromkeys(env.agents, STAY))
    assert all(trunc.values()) and not any(term.values())
    assert info["robot_0"]["outcome"] == "timeout"
    assert rew["robot_0"] == -2.0 and info["robot_0"]["team_reward"] == -6.0


def test_slowest_agreeing_push_moves_the_object_at_its_speed():
    """Rear robot +0.001 m/s, front robot -0.001 m/s (one increment each): 4 wheels of 10 N
    against 25 N of ground friction, so the object moves at 0.001 m/s (no dead zone)."""
    env = envs.make("collective_transport_v0")
    env.reset(seed=0, options={"start": (-7.0, 0.0, 0.0)})  # robot_2 behind, robot_0 in front
    env.step({"robot_0": BACKWARD, "robot_1": STAY, "robot_2": FORWARD, "robot_3": STAY})
    assert env.wheels[2].tolist() == [0.001, 0.001] and env.wheels[0].tolist() == [-0.001] * 2
    for _ in range(100):
        env.step(dict.fromkeys(env.agents, STAY))
    moved = env.assembly.centre - [-7.0, 0.0]
    assert moved[0] == pytest.approx(0.001 * 10.1, rel=0.05) and abs(moved[1]) < 1e-4
    env.reset(seed=0, options={"start": (-7.0, 0.0, 0.0)})  # warm start cleared by reset
    for _ in range(100):
        env.step(dict.fromkeys(env.agents, STAY))
    assert np.hypot(*(env.assembly.centre - [-7.0, 0.0])) < 1e-9


@pytest.mark.parametrize(
    "comm, heard",
    [
        ("directed", {0: [1], 1: [2], 2: [3], 3: [0]}),
        ("undirected", {0: [3, 1], 1: [0, 2], 2: [1, 3], 3: [2, 0]}),
    ],
)
def test_messages_reach_exactly_the_named_neighbours_one_tick_later(comm, heard):
    env = envs.make("collective_transport_v0", comm=comm)
    obs, _ = env.reset(seed=0)
    first = env.heard_at
    assert not obs["robot_0"][first:].any()  # silent before the first message
    symbols = {f"robot_{i}": i for i in range(4)}  # robot i sends symbol i
    obs, *_ = env.step({a: np.array([STAY, s]) for a, s in symbols.items()})
    for i, sources in heard.items():
        got = obs[f"robot_{i}"][first:].reshape(len(sources), 4)
        assert got.argmax(axis=1).tolist() == sources and got.sum() == len(sources)
    obs, *_ = env.step({a: np.array([STAY, 0]) for a in symbols})
    assert all(o[first:].reshape(-1, 4)[:, 0].all() for o in obs.values())


def test_message_bonus_rewards_symbols_that_predict_the_receivers_action():
    env = envs.make("collective_transport_v0", comm="directed", message_bonus=1.0)
    env.reset(seed=0)
    totals = np.zeros(4)
    for t in range(400):  # robot i + 1 repeats, one tick later, the motion robot i's symbol names
        s = t % 4
        acts = {"robot_0": np.array([s * 2, s])}
        acts.update(
            {f"robot_{i}": np.array([STAY if t == 0 else ((t - 1) % 4) * 2, 0]) for i in (1, 2, 3)}
        )
        _, rew, *_ = env.step(acts)
        totals += np.array([rew[f"robot_{i}"] for i in range(4)])
    assert totals[0] > totals[1]


def test_an_episode_does_not_depend_on_the_episode_before_it():
    """pymunk keeps contact caches and tree order in its space; reset starts a new one. The
    scripted field's test episode 1000002 ends pressed into the V; 1000005 touches it too."""
    from experiments.agents import load_model
    from experiments.cli import SHIPPED

    field = load_model(
        "transport_field", SHIPPED / "transport_field/ct_field_nonconvex_1/ct_field_nonconvex.zip"
    )

    def episode(env, seed):
        obs, _ = env.reset(seed=seed)
        while env.agents:
            names = list(env.agents)
            actions, _ = field.predict(np.stack([obs[a] for a in names]))
            obs, _, _, _, infos = env.step(dict(zip(names, actions, strict=True)))
        return infos[names[0]]["team_reward"], infos[names[0]]["contact_ticks"]

    used = envs.make("collective_transport_v0", layout="nonconvex")
    assert episode(used, 1_000_002)[1] > 1000  # it ended touching the V
    fresh = envs.make("collective_transport_v0", layout="nonconvex")
    assert episode(used, 1_000_005) == episode(fresh, 1_000_005)


@pytest.mark.parametrize("max_steps", [4500, 7])
def test_a_held_action_is_that_many_ticks_of_the_same_action(max_steps):
    """hold=k (beyond the paper) is k ticks of hold=1 under one action: the same state, the
    summed reward, and an episode end inside the k ticks ends the decision there."""
    start = {"start": (-7.0, 0.5, 0.3)}
    plan = [8, 8, 7, 5, 1]  # motion actions, one per decision
    held = envs.make("collective_transport_v0", hold=3, max_steps=max_steps)
    ticked = envs.make("collective_transport_v0", max_steps=max_steps)
    held.reset(seed=0, options=start)
    ticked.reset(seed=0, options=start)
    for action in plan:
        if not held.agents:
            break
        obs_h, rew_h, _, trunc_h, info_h = held.step(dict.fromkeys(held.agents, action))
        total = 0.0
        for _ in range(3):
            if not ticked.agents:
                break
            obs_t, rew_t, _, trunc_t, info_t = ticked.step(dict.fromkeys(ticked.agents, action))
            total += rew_t["robot_0"]
        assert rew_h["robot_0"] == pytest.approx(total)
        np.testing.assert_array_equal(obs_h["robot_2"], obs_t["robot_2"])
        assert trunc_h == trunc_t
    assert held.steps == ticked.steps == min(max_steps, 3 * len(plan))
    if max_steps == 7:
        assert info_h["robot_0"]["steps"] == 7 and info_h == info_t


def test_hold_out_of_range_is_refused_by_name():
    with pytest.raises(ValueError, match="hold"):
        envs.make("collective_transport_v0", hold=0)


def test_path_to_goal_is_straight_past_the_v_and_round_an_open_end_through_it():
    walls = detour_points(v_pocket(np.zeros(2), 0.0), clearance=0.685)
    goal = np.array([4.5, 0.0])
    beside = np.array([-7.0, 4.0])  # the line to the goal passes above the V
    assert path_to_goal(beside, goal, walls) == pytest.approx(np.hypot(*(goal - beside)))
    for blocked in ([-7.0, 0.0], [-0.2, 0.0], [-5.0, -1.0]):  # into the V, inside it
        point = np.array(blocked)
        ends = walls[:, 1]
        via = min(np.hypot(*(e - point)) + np.hypot(*(goal - e)) for e in ends)
        assert path_to_goal(point, goal, walls) == pytest.approx(via)
        assert via > np.hypot(*(goal - point)) + 0.3
    # where the line just grazes an open end, the two lengths agree (no jump in Phi)
    end = walls[0, 1]
    direction = (end - goal) / np.hypot(*(end - goal))
    normal = np.array([-direction[1], direction[0]])
    lengths = [path_to_goal(end + 6.0 * direction + s * normal, goal, walls) for s in (-1e-6, 1e-6)]
    assert abs(lengths[0] - lengths[1]) < 1e-4


def test_shaping_adds_gamma_phi_next_minus_phi_and_keeps_the_papers_team_reward():
    """shaping (beyond the paper): success 1.9 m from the goal pays 0 - Phi(s0) =
    1.9 m / (v_max * DT) = 190 ticks at v_max; the infos keep the paper's reward (0)."""
    env = envs.make("collective_transport_v0", shaping=1.0, shaping_gamma=0.99)
    env.reset(seed=0, options={"start": (2.6, 0.0, 0.0)})
    _, rew, term, _, info = env.step(dict.fromkeys(env.agents, STAY))
    assert all(term.values()) and rew["robot_0"] == pytest.approx(190.0)
    assert info["robot_0"]["team_reward"] == 0.0
    # an ongoing step: the paper's reward plus gamma Phi(s') - Phi(s), Phi = -2 * length/0.01
    start = {"start": (-7.0, 1.0, 0.2)}
    shaped = envs.make(
        "collective_transport_v0", layout="nonconvex", shaping=2.0, shaping_gamma=0.99
    )
    plain = envs.make("collective_transport_v0", layout="nonconvex")
    shaped.reset(seed=0, options=start)
    plain.reset(seed=0, options=start)
    goal, walls = shaped.goal, shaped.detour
    for _ in range(40):
        action = {"robot_0": BACKWARD, "robot_1": STAY, "robot_2": FORWARD, "robot_3": STAY}
        before = -2.0 * path_to_goal(shaped.assembly.centre, goal, walls) / 0.01
        obs_s, rew_s, *_ = shaped.step(action)
        obs_p, rew_p, *_ = plain.step(action)
        after = -2.0 * path_to_goal(shaped.assembly.centre, goal, walls) / 0.01
        np.testing.assert_array_equal(obs_s["robot_1"], obs_p["robot_1"])  # same physics
        assert rew_s["robot_0"] == pytest.approx(rew_p["robot_0"] + 0.99 * after - before)
    assert shaped.team_return == plain.team_return


def test_shaping_out_of_range_is_refused_by_name():
    with pytest.raises(ValueError, match="shaping_gamma"):
        envs.make("collective_transport_v0", shaping=1.0, shaping_gamma=1.5)


def test_in_triangle_agrees_with_barycentric_coordinates_either_orientation():
    rng = np.random.default_rng(0)
    triangle = v_pocket(np.array([0.3, -0.2]), 0.7)
    for tri in (triangle, triangle[::-1]):
        (ax, ay), (bx, by), (cx, cy) = tri
        det = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
        for point in rng.uniform(-2.5, 2.5, (2000, 2)):
            px, py = point
            l1 = ((by - cy) * (px - cx) + (cx - bx) * (py - cy)) / det
            l2 = ((cy - ay) * (px - cx) + (ax - cx) * (py - cy)) / det
            inside = min(l1, l2, 1 - l1 - l2) >= 0
            assert in_triangle(point, tri) == inside
    assert in_triangle(triangle[0], triangle)  # a corner counts as inside


def test_goal_cos_appends_the_cosine_of_the_goal_angle_and_leaves_the_rest_unchanged():
    plain = envs.make("collective_transport_v0")
    coded = envs.make("collective_transport_v0", goal_cos=True)
    # facing the goal: the robot behind the object sees cos 1, the one in front cos -1
    start = {"start": (-7.0, 0.0, 0.0)}
    obs_p, _ = plain.reset(seed=3, options=start)
    obs_c, _ = coded.reset(seed=3, options=start)
    for _ in range(5):
        actions = {a: FORWARD for a in plain.agents}
        obs_p, *_ = plain.step(actions)
        obs_c, *_ = coded.step(actions)
    cosines = []
    for agent in plain.agents:
        assert obs_c[agent].shape == (obs_p[agent].shape[0] + 1,)
        np.testing.assert_array_equal(obs_c[agent][:-1], obs_p[agent])
        angle = math.pi * obs_p[agent][GOAL_ANGLE]
        assert obs_c[agent][-1] == pytest.approx(math.cos(angle), abs=1e-6)
        assert coded.observation_space(agent).contains(obs_c[agent])
        cosines.append(obs_c[agent][-1])
    assert max(cosines) > 0.9 and min(cosines) < -0.9
    assert coded.observation_space("robot_0").low[-1] == -1.0


def test_goal_cos_must_be_a_bool():
    with pytest.raises(ValueError, match="goal_cos"):
        envs.make("collective_transport_v0", goal_cos=1)
