import pytest
import yaml

from experiments import train
from experiments.config import ConfigError, get_experiment, load_config
from experiments.paths import CONFIG_DIR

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
    from experiments.registry import ALGOS

    for algo in ALGOS:
        path = CONFIG_DIR / f"{algo}.yml"
        if path.is_file():
            for name in load_config(algo):
                get_experiment(algo, name)
    for name in load_config("ppo"):
        exp = get_experiment("ppo", name)
        if exp.env_id != "multi_robot_navigation_v0":
            continue
        assert exp.n_envs == 20
        assert exp.algo_kwargs["learning_rate"] == 3e-4 and exp.algo_kwargs["gamma"] == 0.99
        assert exp.algo_kwargs["gae_lambda"] == 0.95 and exp.algo_kwargs["clip_range"] == 0.2
        assert exp.algo_kwargs["vf_coef"] == 0.5  # Table 5.1


def test_yaml_anchors_share_settings():
    raw = load_config("ppo")
    assert raw["nav_car1_corridor"]["learning_rate"] == raw["nav_circle3_fig6_1"]["learning_rate"]
    text = (CONFIG_DIR / "ppo.yml").read_text()
    with_it = sum("gae_lambda" in entry for entry in raw.values())
    assert text.count("gae_lambda") < with_it / 2  # written once per family, then merged


def test_seed_004_networks_are_200_100():
    for algo in ("ddpg", "td3"):
        exp = get_experiment(algo, f"oa_{algo}_fixed")
        assert exp.algo_kwargs["policy_kwargs"]["net_arch"] == [200, 100]


def test_rl_zoo_entry_keyed_by_env_id_needs_no_env_key():
    exp = get_experiment("ddpg", "swarmzoo/ObstacleAvoidance-v0")
    assert exp.env_id == "swarmzoo/ObstacleAvoidance-v0" and "env" not in exp.raw


def test_dotted_names_resolve(tmp_path):
    from stable_baselines3 import HerReplayBuffer

    from experiments.policies import LaserCNN

    entry = {
        "env": "swarmzoo/ObstacleAvoidanceGoal-v0",
        "n_timesteps": 100,
        "policy": "MultiInputPolicy",
        "replay_buffer_class": "stable_baselines3.her.her_replay_buffer.HerReplayBuffer",
        "replay_buffer_kwargs": {"n_sampled_goal": 2},
        "policy_kwargs": {"activation_fn": "torch.nn.Tanh", "net_arch": [8]},
    }
    path = tmp_path / "ddpg.yml"
    path.write_text(yaml.safe_dump({"exp": entry}))
    exp = get_experiment("ddpg", "exp", path)
    assert exp.algo_kwargs["replay_buffer_class"] is HerReplayBuffer
    import torch

    assert exp.algo_kwargs["policy_kwargs"]["activation_fn"] is torch.nn.Tanh
    short = {
        **GOOD,
        "policy_kwargs": "dict(features_extractor_class=experiments.policies.LaserCNN)",
    }
    exp = get_experiment("ppo", "exp", write(tmp_path, short))
    assert exp.algo_kwargs["policy_kwargs"]["features_extractor_class"] is LaserCNN
    dotted = {**GOOD, "policy": "stable_baselines3.ppo.MlpPolicy"}
    assert (
        get_experiment("ppo", "exp", write(tmp_path, dotted)).policy.__name__ == "ActorCriticPolicy"
    )


def test_unknown_names_are_reported_by_name(tmp_path):
    for change, message in (
        ({"policy": "experiments.policies.NoSuchPolicy"}, "NoSuchPolicy"),
        ({"policy_kwargs": {"features_extractor_class": "NoSuchExtractor"}}, "NoSuchExtractor"),
    ):
        with pytest.raises(ConfigError, match=message):
            get_experiment("ppo", "exp", write(tmp_path, {**GOOD, **change}))


def test_action_noise_from_noise_type(tmp_path):
    from stable_baselines3.common.noise import NormalActionNoise

    exp = get_experiment("ddpg", "oa_ddpg_fixed")
    noise = exp.algo_kwargs["action_noise"]
    assert isinstance(noise, NormalActionNoise) and noise._sigma.tolist() == [0.2, 0.2]
    entry = dict(load_config("ddpg")["oa_ddpg_fixed"], noise_type="pink")
    path = tmp_path / "ddpg.yml"
    path.write_text(yaml.safe_dump({"exp": entry}))
    with pytest.raises(ConfigError, match="noise_type='pink'"):
        get_experiment("ddpg", "exp", path)


def test_ddpg_on_a_discrete_env_is_refused_by_name(tmp_path):
    entry = {**GOOD, "policy_kwargs": None}
    del entry["policy_kwargs"], entry["n_envs"]
    path = tmp_path / "ddpg.yml"
    path.write_text(yaml.safe_dump({"exp": {**entry, "learning_rate": 1e-3}}))
    with pytest.raises(ConfigError, match="'ddpg' acts only in Box action spaces.*Discrete"):
        get_experiment("ddpg", "exp", path)


def test_registry_takes_any_sb3_like_class():
    from experiments.registry import ALGOS, get_algo, register_algo

    class Toy:
        def learn(self): ...
        def predict(self): ...
        def save(self): ...
        @classmethod
        def load(cls): ...

    register_algo("toy", Toy)
    try:
        assert get_algo("toy") is Toy
    finally:
        del ALGOS["toy"]
    with pytest.raises(TypeError, match="lacks"):
        register_algo("broken", type("Broken", (), {"learn": lambda self: None}))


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
        ({"n_timesteps": "many"}, "n_timesteps"),
        ({"noise_std": 0.1}, "noise_std is given without noise_type"),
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
    with pytest.raises(ValueError, match="unknown algorithm 'a3c'"):
        get_experiment("a3c", "nav_circle1_empty")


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
        train.parse_args(["--env", "x", "--algo", "a3c"])
