import json

import pytest

import envs
from experiments.bench import ceiling_venv, merge_rows, step_split
from experiments.config import get_experiment
from experiments.vectorize import make_vec_env


def test_step_split_names_the_navigation_steps_parts_and_sums_to_one():
    env = envs.make("multi_robot_navigation_v0", map_name="fig6_1")
    split = step_split(env, True, 0.3)
    assert sum(split.values()) == pytest.approx(1.0, abs=0.01)
    assert {"multi_robot_navigation._scan", "multi_robot_navigation._contacts"} <= set(split)
    assert all(0.0 <= share <= 1.0 for share in split.values())


def test_step_split_profiles_a_gymnasium_env_through_its_wrappers():
    env = envs.make("swarmzoo/ObstacleAvoidance-v0")
    split = step_split(env, False, 0.3)
    assert "obstacle_avoidance._scan" in split


def test_the_ceiling_env_has_the_experiments_spaces_and_slots():
    exp = get_experiment("ppo", "cov_fig4")
    real = make_vec_env(exp.env_id, exp.env_kwargs, exp.n_envs, seed=0)
    zero = ceiling_venv(exp)
    assert zero.observation_space == real.observation_space
    assert zero.action_space == real.action_space
    assert zero.num_envs == real.num_envs
    real.close()


def test_a_partial_bench_run_replaces_its_envs_rows_and_keeps_the_others(tmp_path):
    out = tmp_path / "bench.json"
    out.write_text(json.dumps([{"env": "a", "x": 1}, {"env": "b", "x": 2}]))
    merged = merge_rows(out, [{"env": "b", "x": 3}, {"env": "c", "x": 4}])
    assert merged == [{"env": "a", "x": 1}, {"env": "b", "x": 3}, {"env": "c", "x": 4}]
    assert merge_rows(tmp_path / "missing.json", [{"env": "c"}]) == [{"env": "c"}]
