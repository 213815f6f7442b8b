import numpy as np
import pytest
import yaml

import envs
from experiments import train
from experiments.agents import load_model, next_run_dir

EXP = ["--env", "nav_circle1_empty", "--no-progress", "-v", "0", "--eval-freq", "-1"]


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp("logs")
    assert train.main([*EXP, "-n", "200", "-f", str(folder), "--save-freq", "-1"]) == 0
    return folder / "ppo" / "nav_circle1_empty_1"


def test_rl_zoo_layout(run_dir):
    for name in (
        "nav_circle1_empty.zip",
        "nav_circle1_empty/config.yml",
        "nav_circle1_empty/args.yml",
        "monitor.csv",
        "train_info.yml",
    ):
        assert (run_dir / name).is_file(), name
    config = yaml.safe_load((run_dir / "nav_circle1_empty" / "config.yml").read_text())
    assert config["env_kwargs"]["map_name"] == "empty" and config["n_timesteps"] == 200


def test_save_load_gives_the_same_actions(run_dir):
    from stable_baselines3 import PPO

    model = PPO.load(run_dir / "nav_circle1_empty.zip", device="cpu")
    again = load_model("ppo", run_dir / "nav_circle1_empty.zip")
    env = envs.make("multi_robot_navigation_v0", map_name="empty")
    obs = np.stack([env.reset(seed=s)[0]["circle_0"] for s in range(32)])
    a, _ = model.predict(obs, deterministic=True)
    b, _ = again.predict(obs, deterministic=True)
    np.testing.assert_array_equal(a, b)


def test_resume_continues_the_step_count(run_dir, tmp_path):
    code = train.main(
        [*EXP, "-n", "100", "-f", str(tmp_path), "-i", str(run_dir / "nav_circle1_empty.zip")]
    )
    assert code == 0
    info = yaml.safe_load((tmp_path / "ppo" / "nav_circle1_empty_1" / "train_info.yml").read_text())
    assert info["n_timesteps"] > 2560  # the first run's rollout plus at least one more
    assert next_run_dir(tmp_path, "ppo", "nav_circle1_empty").name == "nav_circle1_empty_2"


def test_corrupt_model_gives_a_clear_error(tmp_path):
    bad = tmp_path / "broken.zip"
    bad.write_bytes(b"not a zip at all")
    with pytest.raises(ValueError, match="broken.zip is not a loadable ppo model"):
        load_model("ppo", bad)
    with pytest.raises(FileNotFoundError, match="no trained agent"):
        load_model("ppo", tmp_path / "missing.zip")
