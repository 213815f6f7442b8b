"""Post-hoc checkpoint selection: validation seeds, the best copied, every score written."""

import yaml
from stable_baselines3 import DQN

from experiments import select_checkpoint
from experiments.vectorize import make_vec_env

ENV_KWARGS = {"max_steps": 30}


def _run(tmp_path):
    """A run folder with two checkpoints of a tiny DQN on the transport env."""
    venv = make_vec_env("collective_transport_v0", ENV_KWARGS, 1, 0)
    for steps in (100, 200):
        model = DQN("MlpPolicy", venv, seed=steps, learning_starts=10, buffer_size=500)
        model.save(tmp_path / f"rl_model_{steps}_steps.zip")
    (tmp_path / "train_info.yml").write_text(yaml.safe_dump({"seed": 3}))
    venv.close()
    return tmp_path


def test_the_best_checkpoint_on_validation_seeds_is_kept(tmp_path):
    run = _run(tmp_path)
    argv = ["--algo", "dqn", "--env", "ct_dqn_baseline", "--run", str(run), "-n", "2",
            "--metric", "team_reward", "--env-kwargs", "max_steps:30"]  # fmt: skip
    assert select_checkpoint.main(argv) == 0
    record = yaml.safe_load((run / "checkpoint_selection.yml").read_text())
    scores = {s["checkpoint"]: s["team_reward"] for s in record["scores"]}
    assert set(scores) == {"rl_model_100_steps.zip", "rl_model_200_steps.zip"}
    assert record["best"]["team_reward"] == max(scores.values())
    assert "10000" in record["seeds"]  # validation seeds, not test seeds
    best = (run / record["best"]["checkpoint"]).read_bytes()
    assert (run / "best_model.zip").read_bytes() == best


def test_a_folder_that_is_no_run_is_refused(tmp_path, capsys):
    argv = ["--algo", "dqn", "--env", "ct_dqn_baseline", "--run", str(tmp_path)]
    assert select_checkpoint.main(argv) == 2
    assert "train_info.yml" in capsys.readouterr().err
