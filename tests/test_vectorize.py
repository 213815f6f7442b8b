import numpy as np
import pytest
from stable_baselines3 import PPO
from supersuit.vector.vector_constructors import vec_env_args

import envs
from experiments.vectorize import PADDING, make_vec_env

ENV = "multi_robot_navigation_v0"


def test_timeouts_are_marked_truncated_with_terminal_observation():
    venv = make_vec_env(ENV, {"map_name": "empty", "max_steps": 3}, n_envs=2, seed=0)
    venv.reset()
    for _step in range(3):
        _, _, dones, infos = venv.step(np.zeros(2, dtype=int))  # a1: stand still
    assert dones.all()
    for info in infos:
        assert info["TimeLimit.truncated"] is True
        assert info["terminal_observation"].shape == (67,)
        assert info["outcome"] == "timeout"
    venv.close()


def test_finished_robot_slot_is_padded_until_the_episode_ends():
    venv = make_vec_env(ENV, {"map_name": "fig6_1", "max_steps": 40}, n_envs=1, seed=0)
    poses = [[3.0, 3.0 + 0.6 + 0.05, -np.pi / 2], [3.0, 6.0, 0.0], [3.0, 8.0, 0.0]]
    venv.set_options({"poses": poses, "goals": [[12.0, 6.0], [11, 6], [11, 9]]})
    venv.reset()  # robot 0 faces the corridor wall
    env = venv.unwrapped.vec_envs[0].par_env.env  # the raw env inside SuperSuit
    # robot 0 drives into the wall; the others stand still
    ended_at, padding_seen, episode_end = None, 0, None
    for t in range(40):
        obs, rew, dones, infos = venv.step(np.array([1, 0, 0]))
        if ended_at is None and dones[0]:
            ended_at = t
            assert infos[0]["outcome"] == "collision_world"
            assert infos[0]["TimeLimit.truncated"] is False
            assert not dones[1:].any()
        elif ended_at is not None and not dones.all():
            assert infos[0].get(PADDING) and rew[0] == 0 and not dones[0]
            assert not obs[0].any()
            padding_seen += 1
        if dones.all():
            episode_end = t
            break
    assert ended_at is not None and padding_seen > 0 and episode_end == 39
    assert infos[1]["TimeLimit.truncated"] and not infos[0]["TimeLimit.truncated"]
    # the monitor counted three robot episodes, not a padding one
    assert venv.episode_count == 3
    assert env.steps == 0  # reset for the next episode
    venv.close()


def test_seed_through_sb3_is_reproducible():
    def first_obs():
        venv = make_vec_env(ENV, {"map_name": "fig6_1"}, n_envs=2)
        model = PPO("MlpPolicy", venv, seed=11, n_steps=8, batch_size=16, device="cpu")
        obs = venv.reset()  # SB3 seeded the VecEnv through seed()
        model.set_random_seed(11)
        obs = venv.reset()
        venv.close()
        return obs

    a, b = first_obs(), first_obs()
    np.testing.assert_array_equal(a, b)


def test_vectorized_trajectory_is_bit_for_bit_reproducible():
    def trace(seed):
        venv = make_vec_env(ENV, {"map_name": "car2_random"}, n_envs=3, seed=seed)
        out = [venv.reset()]
        rng = np.random.default_rng(0)
        for _ in range(150):
            obs, rew, dones, _ = venv.step(rng.integers(10, size=venv.num_envs))
            out += [obs, rew, dones]
        venv.close()
        return out

    a, b, c = trace(5), trace(5), trace(6)
    assert all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))
    assert not all(np.array_equal(x, y) for x, y in zip(a, c, strict=True))


def test_multiprocess_matches_single_process():
    single = make_vec_env(ENV, {"map_name": "fig6_1"}, n_envs=2, seed=3)
    multi = make_vec_env(ENV, {"map_name": "fig6_1"}, n_envs=2, seed=3, num_cpus=2)
    try:
        np.testing.assert_array_equal(single.reset(), multi.reset())
        for _ in range(20):
            actions = np.ones(single.num_envs, dtype=int)
            a, b = single.step(actions), multi.step(actions)
            np.testing.assert_array_equal(a[0], b[0])
            np.testing.assert_array_equal(a[1], b[1])
    finally:
        single.close()
        multi.close()


def test_seeded_ppo_learns_the_same_weights_twice():
    def learn():
        venv = make_vec_env(ENV, {"map_name": "empty"}, n_envs=2)
        model = PPO("MlpPolicy", venv, seed=4, n_steps=32, batch_size=32, n_epochs=2, device="cpu")
        model.learn(64)
        venv.close()
        return [p.detach().clone() for p in model.policy.parameters()]

    for x, y in zip(learn(), learn(), strict=True):
        assert (x == y).all()


def test_bad_n_envs():
    with pytest.raises(ValueError, match="n_envs"):
        make_vec_env(ENV, {}, n_envs=0)


def test_render_mode_survives_vectorization():
    venv = make_vec_env(ENV, {"map_name": "empty", "render_mode": "rgb_array"}, n_envs=1, seed=0)
    assert venv.render_mode == "rgb_array"
    venv.reset()
    frame = venv.venv.venv.render()
    assert frame.ndim == 3
    venv.close()


def test_single_robot_env_goes_through_sb3_make_vec_env(tmp_path):
    from stable_baselines3.common.monitor import Monitor
    from stable_baselines3.common.vec_env import DummyVecEnv

    venv = make_vec_env("swarmzoo/ObstacleAvoidance-v0", {"max_steps": 5}, n_envs=2, seed=0,
                        monitor_dir=tmp_path)  # fmt: skip
    assert isinstance(venv, DummyVecEnv) and isinstance(venv.envs[0], Monitor)
    obs = venv.reset()
    assert obs.shape == (2, 20)
    for _ in range(5):
        _, _, dones, infos = venv.step(np.zeros((2, 2), dtype=np.float32))
    assert dones.all() and all(i["outcome"] == "timeout" for i in infos)
    assert all(i["TimeLimit.truncated"] for i in infos)
    venv.close()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["0.monitor.csv", "1.monitor.csv"]
    assert "outcome" in (tmp_path / "0.monitor.csv").read_text().splitlines()[1]


def test_single_robot_vec_env_is_seeded():
    def first(seed):
        venv = make_vec_env("swarmzoo/ObstacleAvoidance-v0", {"pairs": "random"}, 3, seed)
        obs = venv.reset()
        venv.close()
        return obs

    np.testing.assert_array_equal(first(4), first(4))
    assert not np.array_equal(first(4), first(5))


def test_masked_ppo_leaves_padding_out_of_its_batches():
    from experiments.algos.masked_ppo import MaskedPPO

    venv = make_vec_env(ENV, {"map_name": "fig6_1", "max_steps": 40}, n_envs=2, seed=0)
    model = MaskedPPO(
        "MlpPolicy", venv, n_steps=40, batch_size=16, n_epochs=1, seed=0, device="cpu"
    )
    model.learn(240)
    buffer = model.rollout_buffer
    kept = buffer.keep.sum()
    assert 0 < kept <= buffer.buffer_size * buffer.n_envs
    samples = sum(len(b.observations) for b in buffer.get(batch_size=16))
    assert samples == kept
    flat = buffer.swap_and_flatten(buffer.keep[..., None]).reshape(-1)
    padded_obs = buffer.observations[~flat]
    assert (padded_obs == 0).all()  # what was left out is exactly the zero padding
    venv.close()


@pytest.mark.parametrize(
    ("env_id", "kwargs"),
    [
        ("multi_robot_navigation_v0", {"map_name": "fig6_1", "max_steps": 40}),
        ("collective_transport_v0", {"comm": "undirected", "max_steps": 30}),
        ("swarm_coverage_v0", {"max_steps": 30}),
        ("idrl_navigation_v0", {"max_time": 3.0}),
    ],
)
def test_the_fast_array_path_steps_as_supersuit_does(env_id, kwargs):
    """BoxMarkovVectorEnv + BoxConcatVecEnv against SuperSuit's own MarkovVectorEnv +
    ConcatVecEnv on the same seeds and actions, across several episode ends."""
    import supersuit as ss
    from supersuit.vector.markov_vector_wrapper import MarkovVectorEnv

    from experiments.vectorize import BoxConcatVecEnv, BoxMarkovVectorEnv, PerAgentBlackDeath

    env = envs.make(env_id, **kwargs)
    fast = BoxConcatVecEnv(*vec_env_args(BoxMarkovVectorEnv(PerAgentBlackDeath(env), True), 3))
    slow = ss.concat_vec_envs_v1(MarkovVectorEnv(PerAgentBlackDeath(env), True), 3)
    assert fast._fast
    a, _ = fast.reset(seed=4)
    b, _ = slow.reset(seed=4)
    np.testing.assert_array_equal(a, b)
    space = fast.action_space
    space.seed(0)
    for _ in range(100):
        actions = np.stack([space.sample() for _ in range(fast.num_envs)])
        for x, y in zip(fast.step(actions), slow.step(actions), strict=True):
            if isinstance(x, list):
                assert [sorted(i) for i in x] == [sorted(i) for i in y]
            else:
                np.testing.assert_array_equal(x, y)


def test_team_rows_are_the_last_robot_of_each_env_episode(tmp_path):
    """Robots ending apart (the navigation env: robot 0 hits the wall at once in the first
    episode) log one row each, with their env copy; team_rows keeps one row per env
    episode, the last robot's."""
    from experiments.figures import team_rows, training_log

    venv = make_vec_env(ENV, {"map_name": "fig6_1", "max_steps": 40}, n_envs=2, seed=0,
                        monitor_dir=tmp_path)  # fmt: skip
    poses = [[3.0, 3.0 + 0.6 + 0.05, -np.pi / 2], [3.0, 6.0, 0.0], [3.0, 8.0, 0.0]]
    venv.set_options({"poses": poses, "goals": [[12.0, 6.0], [11, 6], [11, 9]]})
    venv.reset()
    for _ in range(80):  # two episodes of 40 steps in each copy
        venv.step(np.array([1, 0, 0] * 2))
    venv.close()
    log = training_log(tmp_path)
    assert len(log) == 12 and sorted(log["copy"].unique()) == [0, 1]
    team = team_rows(log)
    assert len(team) == 4  # two copies, two episodes each
    assert (team["outcome"] == "timeout").all() and (team["agent"] == "circle_2").all()
    assert list(log["outcome"][:2]) == ["collision_world"] * 2  # robot 0's, first
    assert list(team_rows(log)["l"]) == [40] * 4
    assert len(team_rows(log.drop(columns="copy"))) == 4  # old logs: robot 0's rows
