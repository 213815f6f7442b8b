"""The real RL Zoo trains on our single-robot env from our config, and enjoys what it wrote."""

import subprocess
import sys

from experiments.paths import CONFIG_DIR


def test_rl_zoo3_trains_and_enjoys_the_obstacle_avoidance_env(tmp_path):
    common = ["--algo", "ddpg", "--env", "swarmzoo/ObstacleAvoidance-v0", "--gym-packages", "envs"]
    train = subprocess.run(
        [sys.executable, "-m", "rl_zoo3.train", *common, "-conf", str(CONFIG_DIR / "ddpg.yml"),
         "-n", "300", "-f", "logs", "--eval-freq", "-1", "-params", "learning_starts:100"],
        cwd=tmp_path, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert train.returncode == 0, train.stderr[-2000:]
    run = tmp_path / "logs" / "ddpg" / "swarmzoo-ObstacleAvoidance-v0_1"
    assert (run / "swarmzoo-ObstacleAvoidance-v0.zip").is_file()
    assert (
        "net_arch=[200, 100]" in (run / "swarmzoo-ObstacleAvoidance-v0" / "config.yml").read_text()
    )
    enjoy = subprocess.run(
        [sys.executable, "-m", "rl_zoo3.enjoy", *common, "-f", "logs", "--exp-id", "1",
         "-n", "200", "--no-render"],
        cwd=tmp_path, capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert enjoy.returncode == 0, enjoy.stderr[-2000:]
    assert "Episode Reward" in enjoy.stdout
