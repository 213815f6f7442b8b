"""experiments/surgery.py: a saved agent continued on a longer observation."""

import numpy as np
import pytest
import torch
import yaml
from gymnasium import spaces

import envs
from experiments import surgery, train
from experiments.agents import load_model

BASE = ["--algo", "ppo", "--no-progress", "-v", "0", "--eval-freq", "-1", "--save-freq", "-1",
        "-params", "n_envs:2", "n_steps:32", "batch_size:64", "n_epochs:1"]  # fmt: skip
INDEX = {"map_name": "car2_random", "distance_reward": "progress", "observe_index": True}


def test_the_widened_agent_computes_what_the_saved_one_did_then_learns_its_index(tmp_path):
    assert train.main([*BASE, "-f", str(tmp_path), "--env", "nav_car2_random", "-n", "128"]) == 0
    saved = tmp_path / "ppo" / "nav_car2_random_1" / "nav_car2_random.zip"
    index_run = ["--env", "nav_car2_random_index", "-n", "128", "--surgery", "-i", str(saved)]
    assert train.main([*BASE, "-f", str(tmp_path), *index_run]) == 0
    run = tmp_path / "ppo" / "nav_car2_random_index_1"
    old = load_model("ppo", saved)
    info = yaml.safe_load((run / "train_info.yml").read_text())
    assert info["surgery"] is True and info["n_timesteps"] > old.num_timesteps
    trained = load_model("ppo", run / "nav_car2_random_index.zip")
    index_weights = trained.policy.state_dict()["features_extractor.goal.0.weight"][:, -2:]
    assert index_weights.abs().sum() > 0  # the index's weights started at zero and learnt

    surgery.transplant(trained, saved)  # the surgery again, without the training after it
    env = envs.make("multi_robot_navigation_v0", **INDEX)
    obs, _ = env.reset(seed=3)
    batch = np.stack([obs[a] for a in env.agents])
    assert batch[:, -2:].tolist() == [[1, 0], [0, 1]]
    with torch.no_grad():
        v_old = old.policy.predict_values(torch.as_tensor(batch[:, :-2]))
        v_new = trained.policy.predict_values(torch.as_tensor(batch))
    torch.testing.assert_close(v_new, v_old)
    a_old = old.predict(batch[:, :-2], deterministic=True)[0]
    np.testing.assert_array_equal(trained.predict(batch, deterministic=True)[0], a_old)
    assert trained.num_timesteps == old.num_timesteps


def test_surgery_refuses_what_is_not_an_appended_observation():
    old = spaces.Box(0.0, 1.0, (3,))
    surgery.check_appended(old, spaces.Box(0.0, 1.0, (5,)))
    with pytest.raises(ValueError, match="appends entries"):
        surgery.check_appended(old, spaces.Box(0.0, 1.0, (2,)))
    inserted = spaces.Box(np.array([-1, 0, 0, 0], np.float32), np.ones(4, np.float32))
    with pytest.raises(ValueError, match="not appended"):
        surgery.check_appended(old, inserted)
    with pytest.raises(ValueError, match="a saved \\(4, 3\\) does not widen"):
        surgery.widened_state({"w": torch.ones(4, 3)}, {"w": torch.ones(5, 3)})
    with pytest.raises(ValueError, match="networks differ"):
        surgery.widened_state({"w": torch.ones(4, 3)}, {"v": torch.ones(4, 3)})
    with pytest.raises(SystemExit):
        train.parse_args(["--env", "nav_car2_random_index", "--surgery"])
