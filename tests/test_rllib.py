"""RLlib: two PPO iterations on a local Ray, a checkpoint that restores, and our seeded
evaluation of it; and RLlib's wrapper through a mixed episode end. Runs where the
``rllib`` extra is installed (``make test-rllib``, which CI runs); skipped elsewhere."""

import numpy as np
import pytest
import yaml

ray = pytest.importorskip("ray")


def test_rllib_trains_saves_restores_and_is_evaluated_by_our_code(tmp_path):
    from experiments import rllib_train

    args = ["--exp", "nav_circle1_empty", "--iterations", "2", "--num-cpus", "2",
            "--train-batch", "256", "--eval-episodes", "3", "-f", str(tmp_path)]  # fmt: skip
    code = rllib_train.main(args)
    assert code == 0
    run = tmp_path / "ppo" / "nav_circle1_empty_1"
    info = yaml.safe_load((run / "train_info.yml").read_text())
    assert info["iterations"] == 2 and info["env_steps"] >= 512
    assert (run / "checkpoint").is_dir()
    assert set(info["evaluation"]) >= {"success", "timeout"} and info["eval_episodes"] == 3


def test_rllib_wrapper_through_a_mixed_episode_end():
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv

    import envs

    env = ParallelPettingZooEnv(
        envs.make("multi_robot_navigation_v0", map_name="fig6_1", max_steps=1)
    )
    poses = [[0.65, 6.0, np.pi], [3.0, 6.0, 0.0], [3.0, 8.0, 0.0]]  # robot 0 hits the wall
    env.reset(seed=0, options={"poses": poses, "goals": [[11, 3], [11, 6], [11, 9]]})
    _, _, term, trunc, _ = env.step({"circle_0": 1, "circle_1": 0, "circle_2": 0})
    assert term["circle_0"] and trunc["circle_1"] and not term["__all__"] and not trunc["__all__"]
    obs, rew, term, trunc, infos = env.step({})  # what RLlib does next
    assert obs == {} and rew == {} and term["__all__"] and trunc["__all__"]
