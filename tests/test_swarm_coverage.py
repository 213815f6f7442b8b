"""Seed 003's grid: each reward term on a hand-built grid, illegal moves, no shared cells,
the completion bonus, and the stored test maps."""

import numpy as np
import pytest

import envs
from envs.core.grids import TEST_SEEDS, is_connected, load_grid, random_grid

WAIT, UP, DOWN, LEFT, RIGHT = range(5)
A, B, C = "robot_0", "robot_1", "robot_2"


def at(cells, covered=None, **kwargs):
    env = envs.make("swarm_coverage_v0", **kwargs)
    options = {"cells": cells} if covered is None else {"cells": cells, "covered": covered}
    env.reset(seed=0, options=options)
    return env


def test_each_reward_term():
    env = at([[19, 0], [19, 5], [19, 10]])  # bottom row of fig4, all free
    _, rew, *_ = env.step({A: UP, B: WAIT, C: DOWN})  # new cell / wait / off the grid
    assert rew[A] == pytest.approx(1.0 - 0.05)
    assert rew[B] == pytest.approx(-0.1)
    assert rew[C] == pytest.approx(-0.5)
    _, rew, *_ = env.step({A: DOWN, B: WAIT, C: WAIT})  # back to a covered cell: the move only
    assert rew[A] == pytest.approx(-0.05)


def test_illegal_moves_change_nothing():
    env = at([[2, 3], [0, 0], [19, 19]])  # A just above the obstacle block at rows 3-4
    before_pos, before_owner = env.pos.copy(), env.owner.copy()
    _, rew, *_ = env.step({A: DOWN, B: UP, C: RIGHT})  # obstacle, top edge, right edge
    assert all(r == pytest.approx(-0.5) for r in rew.values())
    np.testing.assert_array_equal(env.pos, before_pos)
    np.testing.assert_array_equal(env.owner, before_owner)


def test_two_robots_never_share_a_cell():
    env = at([[10, 0], [10, 2], [19, 19]])
    _, rew, *_ = env.step({A: RIGHT, B: LEFT, C: WAIT})  # both want (10, 1): both refused
    assert rew[A] == rew[B] == pytest.approx(-0.5)
    env = at([[10, 0], [10, 1], [19, 19]])
    _, rew, *_ = env.step({A: RIGHT, B: LEFT, C: WAIT})  # a swap: both refused
    assert rew[A] == rew[B] == pytest.approx(-0.5)
    env = at([[10, 0], [10, 1], [19, 19]])
    env.step({A: RIGHT, B: RIGHT, C: WAIT})  # B leaves, A follows into its cell: allowed
    assert env.pos.tolist()[:2] == [[10, 1], [10, 2]]
    rng = np.random.default_rng(0)
    env = envs.make("swarm_coverage_v0", map_name="random")
    for episode in range(20):
        env.reset(seed=episode)
        while env.agents:
            env.step({a: int(rng.integers(5)) for a in env.agents})
            assert len({tuple(p) for p in env.pos}) == 3
            assert not env.obstacles[tuple(env.pos.T)].any()


def test_full_coverage_ends_the_episode_and_pays_every_robot_once():
    env = envs.make("swarm_coverage_v0")
    env.reset(seed=0)
    covered = ~env.obstacles
    covered[19, 1] = False  # all but one cell
    env = at([[19, 0], [0, 0], [0, 19]], covered=covered)
    _, rew, term, trunc, info = env.step({A: RIGHT, B: WAIT, C: WAIT})
    assert rew[A] == pytest.approx(1.0 - 0.05 + 200)
    assert rew[B] == rew[C] == pytest.approx(-0.1 + 200)
    assert all(term.values()) and not any(trunc.values()) and env.agents == []
    assert info[A]["outcome"] == "complete" and info[A]["completion"] == 1.0
    assert info[B]["team_reward"] == pytest.approx(sum(rew.values()))
    assert env.step({}) == ({}, {}, {}, {}, {})


def test_timeout_after_max_steps():
    env = at([[19, 0], [19, 5], [19, 10]], max_steps=3)
    for _ in range(3):
        _, _, term, trunc, info = env.step({A: WAIT, B: WAIT, C: WAIT})
    assert all(trunc.values()) and not any(term.values())
    assert info[A]["outcome"] == "timeout" and info[A]["episode_reward"] == pytest.approx(-0.3)
    assert info[A]["steps"] == 3


def test_observation_channels_of_the_absolute_view():
    env = at([[19, 0], [19, 5], [19, 10]], view="absolute")
    obs, *_ = env.step({A: WAIT, B: WAIT, C: WAIT})
    o = obs[B]
    assert o.shape == (4, 20, 20)
    np.testing.assert_array_equal(o[0], env.obstacles)
    assert o[1].sum() == 1 and o[1, 19, 5] == 1
    assert o[2].sum() == 2 and o[2, 19, 0] == 1 and o[2, 19, 10] == 1
    assert o[3].sum() == 3


def test_stored_test_maps_are_the_seeded_draws_unchanged():
    for k, seed in enumerate(TEST_SEEDS, start=1):
        stored = load_grid(f"test{k}")
        np.testing.assert_array_equal(stored, random_grid(np.random.default_rng(seed)))
        assert is_connected(stored) and 0.09 <= stored.mean() <= 0.15
    env = envs.make("swarm_coverage_v0", map_name="test")
    env.reset(seed=4)
    np.testing.assert_array_equal(env.obstacles, load_grid("test5"))


def test_rgb_frame_paints_cells_by_robot():
    env = envs.make("swarm_coverage_v0", render_mode="rgb_array")
    env.reset(seed=1)
    env.step({A: UP, B: UP, C: UP})
    image = env.coverage_image()
    owners = env.owner[env.owner > 0]
    assert len(set(owners.tolist())) == 3
    assert (image[env.obstacles] == 0).all()
    assert env.render().shape == (480, 480, 3)


def test_the_egocentric_view_centres_the_robot_and_walls_off_the_grid():
    env = envs.make("swarm_coverage_v0", view="egocentric", view_size=5)
    obs, _ = env.reset(seed=0, options={"cells": [[0, 0], [0, 2], [2, 5]]})
    window = obs["robot_0"]
    assert window.shape == (4, 5, 5) and env.observation_space("robot_0").contains(window)
    assert window[1, 2, 2] == 1.0 and window[1].sum() == 1.0  # itself, at the centre
    np.testing.assert_array_equal(window[0, :2, :], 1.0)  # the rows above row 0: off the grid
    np.testing.assert_array_equal(window[0, :, :2], 1.0)  # the columns left of column 0
    assert window[2, 2, 4] == 1.0 and window[2].sum() == 1.0  # robot 1, two cells right
    assert window[3, 2, 2] == 1.0  # its own start cell is covered
    # the same neighbourhood in the absolute view
    absolute = envs.make("swarm_coverage_v0", view="absolute")
    full, _ = absolute.reset(seed=0, options={"cells": [[0, 0], [0, 2], [2, 5]]})
    np.testing.assert_array_equal(window[0, 2:, 2:], full["robot_0"][0, :3, :3])
    np.testing.assert_array_equal(window[3, 2:, 2:], full["robot_0"][3, :3, :3])


def test_an_even_view_size_is_refused_by_name():
    with pytest.raises(ValueError, match="view_size"):
        envs.make("swarm_coverage_v0", view="egocentric", view_size=8)


def test_action_masks_allow_waiting_and_every_move_that_stays_on_the_grid_and_off_obstacles():
    env = at([[2, 3], [0, 0], [19, 19]])  # A above an obstacle; B, C in corners
    masks = env.action_masks()
    assert masks[A].tolist() == [True, True, False, True, True]  # down: the obstacle
    assert masks[B].tolist() == [True, False, True, False, True]  # up, left: off the grid
    assert masks[C].tolist() == [True, True, False, True, False]  # down, right: off the grid
    for name, mask in masks.items():  # what the mask allows is never refused by the grid
        for action in np.flatnonzero(~mask):
            probe = at([[2, 3], [0, 0], [19, 19]])
            _, rew, *_ = probe.step({a: (action if a == name else WAIT) for a in probe.agents})
            assert rew[name] == pytest.approx(-0.5)


def test_maskable_ppo_gets_each_slots_mask_in_training_and_evaluation():
    from sb3_contrib import MaskablePPO
    from sb3_contrib.common.maskable.utils import get_action_masks

    from experiments.evaluate import run_episodes
    from experiments.vectorize import make_vec_env

    venv = make_vec_env("swarm_coverage_v0", {"max_steps": 20}, 2, seed=0)
    venv.reset()
    masks = get_action_masks(venv)
    assert masks.shape == (6, 5) and masks[:, WAIT].all() and not masks.all()
    model = MaskablePPO("MlpPolicy", venv, n_steps=16, batch_size=32, seed=0, device="cpu")
    model.learn(96)
    venv.close()

    class Recorder:  # the trained policy, checking that every chosen action was allowed
        def predict(self, observation, state=None, episode_start=None, deterministic=True,
                    action_masks=None):  # fmt: skip
            actions, state = model.predict(observation, state, episode_start, deterministic,
                                           action_masks=action_masks)  # fmt: skip
            assert action_masks[np.arange(len(actions)), actions].all()
            self.calls = getattr(self, "calls", 0) + 1
            return actions, state

    recorder = Recorder()
    run_episodes(recorder, "swarm_coverage_v0", {"map_name": "test1", "max_steps": 20}, 3)
    assert recorder.calls == 20
    with pytest.raises(ValueError, match="action masks"):
        run_episodes(recorder, "multi_robot_navigation_v0", {"map_name": "empty"}, 1)


def test_unseeded_resets_on_the_test_maps_draw_every_map():
    """A VecEnv resets without a seed after the first episode: each of those resets draws a
    test map from the env's generator (not test1 every time), reproducibly."""

    def maps_seen(first_seed: int) -> list[int]:
        env = envs.make("swarm_coverage_v0", map_name="test")
        env.reset(seed=first_seed)
        stored = [load_grid(f"test{k}") for k in range(1, 10)]
        seen = []
        for _ in range(60):
            env.reset()
            seen.append(next(k for k, grid in enumerate(stored) if (env.obstacles == grid).all()))
        return seen

    seen = maps_seen(0)
    assert set(seen) == set(range(9))
    assert seen == maps_seen(0)
