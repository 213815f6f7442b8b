import pytest
import yaml

from experiments import train
from experiments.config import ConfigError, get_experiment, load_config

GOOD = {
    "env": "multi_robot_navigation_v0",
    "env_kwargs": {"map_name": "empty"},
    "n_timesteps": 1000,
    "policy": "MlpPolicy",
    "n_envs": 2,
    "learning_rate": "lin_3e-4",
    "policy_kwargs": "dict(features_extractor_class=LaserCNN, net_arch=[])",
}


def write(tmp_path, entry, name="exp"):
    path = tmp_path / "ppo.yml"
    path.write_text(yaml.safe_dump({name: entry}))
    return path


def test_shipped_configs_all_parse():
    for name in load_config("ppo"):
        exp = get_experiment("ppo", name)
        assert exp.env_id == "multi_robot_navigation_v0" and exp.n_envs == 20
        assert exp.algo_kwargs["learning_rate"] == 3e-4 and exp.algo_kwargs["gamma"] == 0.99
        assert exp.algo_kwargs["gae_lambda"] == 0.95 and exp.algo_kwargs["clip_range"] == 0.2
        assert exp.algo_kwargs["vf_coef"] == 0.5  # Table 5.1


def test_good_entry_parses_schedules_and_policy_kwargs(tmp_path):
    exp = get_experiment("ppo", "exp", write(tmp_path, GOOD))
    assert exp.algo_kwargs["learning_rate"](1.0) == pytest.approx(3e-4)
    assert exp.algo_kwargs["learning_rate"](0.5) == pytest.approx(1.5e-4)
    assert exp.algo_kwargs["policy_kwargs"]["features_extractor_class"].__name__ == "LaserCNN"


@pytest.mark.parametrize(
    "change, message",
    [
        ({"n_stepz": 8}, "unknown key.*n_stepz"),
        ({"env": "nav_v9"}, "unknown env 'nav_v9'"),
        ({"env_kwargs": {"map_name": "empty", "c_wrld": 1}}, "c_wrld"),
        ({"env_kwargs": {"map_name": "empty", "c_world": -3}}, "c_world=-3"),
        ({"learning_rate": "cos_3e-4"}, "lin_<number>"),
        ({"policy_kwargs": "dict(net_arch=[64,"}, "policy_kwargs"),
        ({"n_envs": 0}, "n_envs"),
    ],
)
def test_config_errors_name_the_culprit(tmp_path, change, message):
    with pytest.raises(ConfigError, match=message):
        get_experiment("ppo", "exp", write(tmp_path, {**GOOD, **change}))


def test_missing_key_unknown_experiment_and_malformed_yaml(tmp_path):
    entry = dict(GOOD)
    del entry["env"]
    with pytest.raises(ConfigError, match="'env' is missing"):
        get_experiment("ppo", "exp", write(tmp_path, entry))
    with pytest.raises(ConfigError, match="'other' is not in the ppo config"):
        get_experiment("ppo", "other", write(tmp_path, GOOD))
    bad = tmp_path / "bad.yml"
    bad.write_text("exp: {env: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        get_experiment("ppo", "exp", bad)


def test_unknown_algorithm():
    with pytest.raises(ValueError, match="unknown algorithm 'a2c'"):
        get_experiment("a2c", "nav_circle1_empty")


def test_cli_reports_config_errors_before_training(tmp_path, capsys):
    code = train.main(
        [
            "--env",
            "exp",
            "-conf",
            str(write(tmp_path, {**GOOD, "n_stepz": 1})),
            "-f",
            str(tmp_path / "logs"),
        ]
    )
    assert code == 2
    assert "n_stepz" in capsys.readouterr().err
    assert not (tmp_path / "logs").exists()


def test_cli_rejects_bad_arguments():
    with pytest.raises(SystemExit):
        train.parse_args(["--env", "x", "-n", "-5"])
    with pytest.raises(SystemExit):
        train.parse_args(["--env", "x", "--algo", "a2c"])
