import json

import pytest
import yaml

import envs
from experiments.bench import BENCH_FILE, ceiling_venv, job_key, merge_rows, step_split
from experiments.config import get_experiment, with_overrides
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


def test_a_full_bench_run_drops_envs_no_longer_benched_and_keeps_rllibs_measurement(tmp_path):
    out = tmp_path / "bench.json"
    out.write_text(json.dumps([{"env": "a", "x": 1, "rllib": {"r": 5}}, {"env": "gone", "x": 2}]))
    merged = merge_rows(out, [{"env": "a", "x": 3}, {"env": "c", "x": 4}], partial=False)
    assert merged == [{"env": "a", "x": 3, "rllib": {"r": 5}}, {"env": "c", "x": 4}]


def test_every_bench_job_resolves_and_is_compared_with_an_earlier_job():
    for entry in yaml.safe_load(BENCH_FILE.read_text()):
        keys = []
        for job in entry.get("train", []):
            exp = with_overrides(get_experiment(job["algo"], job["exp"]), job.get("params"))
            assert exp.env_id == entry["env"] or entry["env"] in exp.env_id, job
            if "against" in job:
                assert job["against"] in keys, f"{job}: no earlier job named {job['against']!r}"
            keys.append(job_key(job))
        assert len(keys) == len(set(keys)), f"{entry['env']}: two jobs share a name: {keys}"
    lstm = with_overrides(
        get_experiment("ppo_lstm", "nav_circle3_fig6_1_tuned_near"), ["policy:MlpLstmPolicy"]
    )
    assert lstm.policy == "MlpLstmPolicy"
