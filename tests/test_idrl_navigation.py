"""Seed 000's env: obstacles clear of starts and targets, each reward term on a hand-built
situation, a target counting once, blocked moves, the global state."""

import numpy as np
import pytest

import envs

ENV = "idrl_navigation_v0"
FAR = [[25.0, 25.0], [28.0, 25.0], [25.0, 28.0]]  # targets out of the way


def hand_made(poses, targets=FAR, obstacles=(), **kwargs):
    env = envs.make(ENV, **kwargs)
    env.reset(seed=0, options={"poses": poses, "targets": targets, "obstacles": list(obstacles)})
    return env


@pytest.mark.parametrize("size", ["1-2", "3-4"])
def test_obstacles_never_overlap_starts_or_targets(size):
    env = envs.make(ENV, obstacle_size=size)
    lo, hi = (1.0, 2.0) if size == "1-2" else (3.0, 4.0)
    for seed in range(30):
        env.reset(seed=seed)
        keep = np.vstack([env.pose[:, :2], env.targets])
        for x, y, r in env.world.obstacle_circles:
            assert lo <= 2 * r <= hi
            assert np.hypot(*(keep - [x, y]).T).min() - r >= 1.5
        for polygon in env.world.obstacles[4:]:
            side = np.hypot(*(polygon[1] - polygon[0]))
            assert lo <= side <= hi
            assert np.hypot(*(keep[:, None] - polygon[None]).transpose(2, 0, 1)).min() >= 1.5


def test_time_cost_and_no_penalty_in_the_open():
    env = hand_made([[5, 5, 0], [5, 10, 0], [5, 15, 0]])
    _, rew, *_ = env.step({a: np.zeros(1) for a in env.agents})
    assert all(r == -1.0 for r in rew.values())


def test_robot_and_obstacle_penalties():
    env = hand_made(
        [[5, 5, 0], [5.8, 5, np.pi], [5, 15, 0]], obstacles=[("circle", 5.0, 16.9, 2.0)]
    )  # surface 0.9 m from robot 2 after its step
    _, rew, *_ = env.step({"robot_0": np.zeros(1), "robot_1": np.zeros(1), "robot_2": np.zeros(1)})
    # robots 0 and 1 are 0.6 m apart after moving 0.1 m towards each other: C2 each
    assert rew["robot_0"] == rew["robot_1"] == pytest.approx(-1.0 - 5.0)
    assert rew["robot_2"] == pytest.approx(-1.0 - 5.0)  # 0.9 m from the circle's surface: C3


def test_square_obstacle_penalty():
    env = hand_made(
        [[5, 5, 0], [5, 10, 0], [5, 20, 0]], obstacles=[("square", 7.0, 5.0, 2.0, 0.0)]
    )  # face at x = 6, 0.9 m ahead
    _, rew, *_ = env.step({a: np.zeros(1) for a in env.agents})
    assert rew["robot_0"] == pytest.approx(-6.0) and rew["robot_1"] == -1.0


def test_a_target_counts_once_and_completion_pays_c1():
    targets = [[5.5, 5.0], [5.0, 10.5], [20.0, 20.0]]
    env = hand_made([[5, 5, 0], [5, 10, np.pi / 2], [19.25, 20, 0]], targets=targets)
    _, rew, term, *_ = env.step({a: np.zeros(1) for a in env.agents})
    assert env.reached.tolist() == [True, True, False] and not any(term.values())
    env.step({a: np.zeros(1) for a in env.agents})  # robot 0 still near target 0: no second count
    assert env.reached.sum() == 2
    obs, rew, term, trunc, info = env.step({a: np.zeros(1) for a in env.agents})
    assert all(term.values()) and rew["robot_0"] == pytest.approx(-1.0 + 100.0)
    assert info["robot_0"]["arrival_rate"] == 1.0
    assert info["robot_0"]["max_navigation_time"] == pytest.approx(0.3)
    assert obs["robot_0"][env.obs_parts["targets"]][2] == 1.0  # target 0 is flagged reached


def test_moves_into_obstacles_are_refused_and_counted():
    env = hand_made(
        [[5, 5, 0], [5, 10, 0], [5, 15, 0]], obstacles=[("square", 6.35, 5.0, 1.0, 0.0)]
    )  # face at x = 5.85
    before = env.pose[0, :2].copy()
    for _ in range(8):
        env.step({a: np.zeros(1) for a in env.agents})
    assert env.pose[0, 0] < 5.85 - 0.3 + 1e-9 and env.collisions >= 1
    assert env.pose[0, 0] >= before[0]


def test_moves_into_another_robot_are_refused_for_both():
    env = hand_made([[5, 5, 0], [5.8, 5, np.pi], [5, 15, 0]])  # 0.8 m apart, facing
    for _ in range(4):
        env.step({a: np.zeros(1) for a in env.agents})
    gap = env.pose[1, 0] - env.pose[0, 0]
    assert gap >= 2 * env.robot.radius - 1e-9 and env.collisions >= 2
    assert env.pose[2, 0] == pytest.approx(5.4)  # the third robot drove on, 0.1 m a step


def test_timeout_reports_the_limit_as_maximum_navigation_time():
    env = hand_made([[5, 5, 0], [5, 10, 0], [5, 15, 0]], max_time=0.3)
    for _ in range(3):
        *_, trunc, info = env.step({a: np.zeros(1) for a in env.agents})
    assert all(trunc.values()) and info["robot_1"]["max_navigation_time"] == 0.3
    assert info["robot_1"]["outcome"] == "timeout"


def test_collision_free_arrival_is_the_arrival_of_episodes_without_a_collision():
    """One target reached in a 0.3 s episode: arrival 1/3, collision-free arrival 1/3 in the
    open and 0 when another robot drives into an obstacle."""
    targets = [[5.5, 5.0], [25.0, 25.0], [28.0, 25.0]]
    for obstacles, free in (((), 1 / 3), ([("square", 6.35, 10.0, 1.0, 0.0)], 0.0)):
        env = hand_made([[5, 5, 0], [5.5, 10, 0], [5, 15, 0]], targets=targets,
                        obstacles=obstacles, max_time=0.3)  # fmt: skip
        for _ in range(3):
            *_, info = env.step({a: np.zeros(1) for a in env.agents})
        assert info["robot_0"]["arrival_rate"] == pytest.approx(1 / 3)
        assert info["robot_0"]["collided"] == float(free == 0.0)
        assert info["robot_0"]["arrival_collision_free"] == pytest.approx(free)


def test_state_is_every_observation_in_agent_order():
    env = envs.make(ENV)
    obs, _ = env.reset(seed=3)
    np.testing.assert_array_equal(
        env.state(), np.concatenate([obs[a] for a in env.possible_agents])
    )
    assert env.state_space.contains(env.state())


def test_random_assignment_lists_each_robots_target_first():
    env = envs.make(ENV, target_assignment="random")
    obs, _ = env.reset(seed=1)
    for i, a in enumerate(env.possible_agents):
        t = env.targets[env.assigned[i]] - env.pose[i, :2]
        c, s = np.cos(env.pose[i, 2]), np.sin(env.pose[i, 2])
        expected = np.array([c * t[0] + s * t[1], -s * t[0] + c * t[1]]) / env.scale
        first_target = obs[a][env.obs_parts["targets"]][:2]
        np.testing.assert_allclose(first_target, expected, atol=1e-6)


def test_shared_choices_are_heard():
    env = envs.make(ENV, share_choices=True)
    env.reset(seed=0)
    obs, *_ = env.step({"robot_0": np.array([0.0, -1.0]), "robot_1": np.array([0.0, 1.0]),
                        "robot_2": np.array([0.0, 0.0])})  # fmt: skip
    heard = obs["robot_2"][env.obs_parts["choices"]].reshape(2, 3)  # from robots 0 and 1
    assert heard.argmax(axis=1).tolist() == [0, 2] and heard.sum() == 2


def test_per_robot_reading_ends_a_robots_episode_at_its_target():
    """episode_end="robot": robot 0 reaches target 0 in step 1 and is done there (its slot
    leaves env.agents, it stays put); the team's episode ends when robot 2 reaches the
    last target, and C1 goes to the robots still driving."""
    targets = [[5.5, 5.0], [5.0, 10.5], [20.0, 20.0]]
    env = hand_made(
        [[5, 5, 0], [5, 10, np.pi / 2], [19.25, 20, 0]], targets=targets, episode_end="robot"
    )
    _, rew, term, trunc, info = env.step({a: np.zeros(1) for a in env.agents})
    assert term == {"robot_0": True, "robot_1": True, "robot_2": False}
    assert not any(trunc.values()) and rew["robot_0"] == -1.0
    assert info["robot_0"]["outcome"] == info["robot_1"]["outcome"] == "arrived"
    assert env.agents == ["robot_2"]
    parked = env.pose[:2].copy()
    for _ in range(3):
        obs, rew, term, trunc, info = env.step({"robot_2": np.zeros(1)})
        if not env.agents:
            break
    assert set(obs) == {"robot_2"} and term["robot_2"]
    np.testing.assert_array_equal(env.pose[:2], parked)
    assert rew["robot_2"] == pytest.approx(-1.0 + 100.0)
    assert info["robot_2"]["outcome"] == "complete" and info["robot_2"]["arrival_rate"] == 1.0


def test_per_robot_reading_one_target_ends_one_robot():
    """Two robots within reach of the same free target in one step: only the first is done."""
    env = hand_made(
        [[5, 5, 0], [5.5, 5.45, -np.pi / 2], [15, 15, 0]],
        targets=[[5.25, 5.2], [20, 20], [25, 25]], episode_end="robot",
    )  # fmt: skip
    _, _, term, *_ = env.step({a: np.zeros(1) for a in env.agents})
    assert term == {"robot_0": True, "robot_1": False, "robot_2": False}


def test_per_robot_reading_with_random_assignment_ends_at_the_robots_own_target():
    targets = [[5.5, 5.0], [20, 20], [25, 25]]
    poses = [[5, 5, 0], [5, 10, 0], [5, 15, 0]]
    env = hand_made(poses, targets, episode_end="robot", target_assignment="random")
    owner = int(np.flatnonzero(env.assigned == 0)[0])  # whose target is target 0
    _, _, term, *_ = env.step({a: np.zeros(1) for a in env.agents})
    assert term["robot_0"] == (owner == 0)
    assert env.reached[0]  # reached all the same: a target counts for whoever comes first


def test_per_robot_reading_needs_no_more_targets_than_robots():
    with pytest.raises(ValueError, match="episode_end"):
        envs.make(ENV, episode_end="robot", n_targets=4)
    with pytest.raises(ValueError, match="episode_end"):
        envs.make(ENV, episode_end="both")


ANNOUNCE = {0: -1.0, 1: 0.0, 2: 1.0}  # the action's second component naming target k


def test_switching_ones_target_costs_switch_cost_and_ones_choice_is_in_the_state():
    """switch_cost (beyond the slides): the first announcement is free, keeping it is free,
    changing it while the old target is unreached costs switch_cost; the robot's own last
    announcement ends its state, one-hot."""
    env = hand_made([[5, 5, 0], [5, 10, 0], [5, 15, 0]], switch_cost=2.0)
    assert env.action_space("robot_0").shape == (2,)

    def step(choice_0):
        acts = {a: np.array([0.0, ANNOUNCE[0]]) for a in env.agents}
        acts["robot_0"] = np.array([0.0, ANNOUNCE[choice_0]])
        return env.step(acts)

    obs, rew, *_ = step(1)
    assert rew["robot_0"] == rew["robot_1"] == -1.0  # first announcements: free
    own = env.obs_parts["own_choice"]
    assert obs["robot_0"][own].tolist() == [0.0, 1.0, 0.0]
    obs, rew, *_ = step(1)
    assert rew["robot_0"] == -1.0
    obs, rew, *_ = step(2)
    assert rew["robot_0"] == pytest.approx(-1.0 - 2.0) and rew["robot_1"] == -1.0
    assert obs["robot_0"][own].tolist() == [0.0, 0.0, 1.0]


def test_leaving_a_reached_target_for_another_is_free():
    targets = [[5.5, 5.0], [20.0, 20.0], [25.0, 25.0]]
    env = hand_made([[5, 5, 0], [5, 10, 0], [5, 15, 0]], targets=targets, switch_cost=2.0)
    acts = {a: np.array([0.0, ANNOUNCE[0]]) for a in env.agents}
    env.step(acts)  # robot 0 announces target 0 and reaches it
    assert env.reached[0]
    _, rew, *_ = env.step({**acts, "robot_0": np.array([0.0, ANNOUNCE[1]])})
    assert rew["robot_0"] == -1.0


def test_c_target_pays_the_robot_reaching_a_target_first_and_only_once():
    targets = [[5.5, 5.0], [20.0, 20.0], [25.0, 25.0]]
    poses = [[5, 5, 0], [6, 5, np.pi], [12, 12, 0]]  # robots 0 and 1 both reach target 0
    env = hand_made(poses, targets=targets, c_target=10.0)
    plain = hand_made(poses, targets=targets)
    for step in range(2):
        _, rew, *_ = env.step({a: np.zeros(1) for a in env.agents})
        _, base, *_ = plain.step({a: np.zeros(1) for a in plain.agents})
        paid = [rew[a] - base[a] for a in env.agents]
        assert paid == pytest.approx([10.0, 10.0, 0.0] if step == 0 else [0.0, 0.0, 0.0])


def test_c_target_out_of_range_is_refused_by_name():
    with pytest.raises(ValueError, match="c_target"):
        envs.make(ENV, c_target=-1.0)


@pytest.mark.parametrize("assignment", ["free", "random"])
def test_shaping_adds_gamma_phi_next_minus_phi_of_the_distance_to_the_target(assignment):
    targets = [[10.0, 5.0], [5.0, 20.0], [25.0, 25.0]]
    poses = [[5, 5, 0], [5, 10, np.pi / 2], [20, 20, 0]]
    env = hand_made(poses, targets=targets, target_assignment=assignment, shaping=2.0,
                    shaping_gamma=0.9)  # fmt: skip
    plain = hand_made(poses, targets=targets, target_assignment=assignment)

    def phi(e):
        d = np.hypot(*(e.pose[:, None, :2] - e.targets[None]).transpose(2, 0, 1))
        if assignment == "random":
            return -2.0 * d[np.arange(3), e.assigned] / 0.1
        return -2.0 * np.where(e.reached[None], np.inf, d).min(axis=1) / 0.1

    before = phi(env)
    _, rew, *_ = env.step({a: np.zeros(1) for a in env.agents})
    _, base, *_ = plain.step({a: np.zeros(1) for a in plain.agents})
    np.testing.assert_array_equal(env.pose, plain.pose)  # the same physics
    extra = np.array([rew[a] - base[a] for a in env.agents])
    np.testing.assert_allclose(extra, 0.9 * phi(env) - before, atol=1e-9)
    if assignment == "free":  # robots 0 and 1 drive straight at their nearest target
        assert extra[0] == pytest.approx(0.9 * (-2.0 * 49) + 2.0 * 50)  # 5 m, then 4.9 m


def test_shaping_gamma_out_of_range_is_refused_by_name():
    with pytest.raises(ValueError, match="shaping_gamma"):
        envs.make(ENV, shaping=1.0, shaping_gamma=2.0)
