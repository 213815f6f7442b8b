"""RLlib: two PPO iterations on a local Ray, a checkpoint that restores, and our seeded
evaluation of it; and RLlib's wrapper through a mixed episode end. Runs where the
``rllib`` extra is installed (``make test-rllib``, which CI runs); skipped elsewhere."""

import numpy as np
import pytest
import yaml

ray = pytest.importorskip("ray")


# One experiment per multi-robot env: its action space and RLlib module in the id.
RLLIB_EXPERIMENTS = [
    ("nav_circle1_empty", [], "Discrete, LaserCNN"),
    ("ct_ppo_msg_nonconvex", ["max_steps:40"], "MultiDiscrete([9, 4]), MLP"),
    ("cov_fig4", ["max_steps:40"], "Discrete, GridCNN"),
    ("idrl_ppo_small", [], "Box, MLP"),
]


@pytest.mark.parametrize(
    ("exp", "env_kwargs"), [e[:2] for e in RLLIB_EXPERIMENTS], ids=[e[2] for e in RLLIB_EXPERIMENTS]
)
def test_rllib_trains_saves_restores_and_is_evaluated_by_our_code(tmp_path, exp, env_kwargs):
    from experiments import rllib_train

    args = ["--exp", exp, "--iterations", "2", "--num-cpus", "2", "--envs-per-runner", "2",
            "--train-batch", "256", "--eval-episodes", "2", "-f", str(tmp_path)]  # fmt: skip
    code = rllib_train.main(args + (["--env-kwargs", *env_kwargs] if env_kwargs else []))
    assert code == 0
    run = tmp_path / "ppo" / f"{exp}_1"
    info = yaml.safe_load((run / "train_info.yml").read_text())
    assert info["iterations"] == 2 and info["env_steps"] >= 2 * 256 // 4
    assert (run / "checkpoint").is_dir()
    assert info["eval_episodes"] == 2 and info["evaluation"]


def test_the_features_extractor_module_runs_our_cnn():
    import gymnasium
    import torch
    from ray.rllib.core.rl_module.rl_module import RLModuleSpec

    from experiments.policies.grid_cnn import GridCNN
    from experiments.rllib_module import FeaturesExtractorModule

    obs_space = gymnasium.spaces.Box(0.0, 1.0, (4, 20, 20))
    module = RLModuleSpec(
        module_class=FeaturesExtractorModule, observation_space=obs_space,
        action_space=gymnasium.spaces.Discrete(5),
        model_config={"features_extractor_class": GridCNN, "net_arch": [32]},
    ).build()  # fmt: skip
    assert isinstance(module.features, GridCNN)
    batch = {"obs": torch.rand(7, 4, 20, 20)}
    out = module.forward_train(batch)
    assert out["action_dist_inputs"].shape == (7, 5)
    assert module.compute_values(batch, out["embeddings"]).shape == (7,)


def test_rllib_train_names_a_bad_argument(capsys):
    from experiments import rllib_train

    assert rllib_train.main(["--exp", "nav_circle1_empty", "--envs-per-runner", "-1"]) == 2
    assert "--envs-per-runner" in capsys.readouterr().err
    assert rllib_train.main(["--exp", "oa_ppo_fixed"]) == 2
    assert "single-robot" in capsys.readouterr().err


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


def test_bench_puts_rllib_beside_sb3_in_one_unit():
    from experiments.bench_rllib import bench_rllib
    from experiments.config import get_experiment

    row = bench_rllib(get_experiment("ppo", "nav_circle1_empty"), rounds=1, steps=100, iterations=1)
    assert row["unit"].startswith("env-steps/s")
    rates = [*row["sampling"].values(), *row["training"].values()]
    rates += list(row["rllib_sampling_by_env_runners"].values())
    assert all(rate > 0 for rate in rates), row
    ratio, (low, high) = row["sampling_rllib_over_sb3"], row["sampling_rllib_over_sb3_range"]
    assert low <= ratio <= high
    assert ratio == pytest.approx(row["sampling"]["rllib"] / row["sampling"]["sb3"], rel=0.05)


def test_the_count_once_runner_reports_rllibs_sampling_counts():
    from ray.rllib.env.multi_agent_env_runner import MultiAgentEnvRunner

    from experiments import rllib_train
    from experiments.config import get_experiment, with_overrides
    from experiments.rllib_runner import CountOnceEnvRunner

    exp = with_overrides(get_experiment("ppo", "nav_circle3_fig6_1"), None, ["max_steps:15"])
    name = f"swarmzoo_{exp.env_id}"
    rllib_train.register(name)
    config = rllib_train.ppo_config(exp, name, 0, seed=0, envs_per_runner=2)
    assert config.env_runner_cls is CountOnceEnvRunner

    def counts(runner_cls) -> dict:
        runner = runner_cls(config=config)
        try:
            steps = sum(e.env_steps() for _ in range(2) for e in runner.sample(num_timesteps=60))
            metrics = runner.get_metrics()
        finally:
            runner.stop()

        def peek(value):
            if isinstance(value, dict):
                return {k: peek(v) for k, v in value.items()}
            return value.peek()

        return {"steps": steps} | {k: peek(v) for k, v in metrics.items() if k.startswith("num_")}

    ours, rllibs = counts(CountOnceEnvRunner), counts(MultiAgentEnvRunner)
    assert ours["num_episodes"] > 0 and ours["num_env_steps_sampled"] == ours["steps"]
    assert ours == rllibs
