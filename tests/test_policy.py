import torch
from stable_baselines3 import PPO

import envs
from experiments.policies import LaserCNN
from experiments.vectorize import make_vec_env


def test_laser_cnn_is_fig_5_1():
    space = envs.make("multi_robot_navigation_v0").observation_space("circle_0")
    net = LaserCNN(space)
    convs = [m for m in net.conv if isinstance(m, torch.nn.Conv1d)]
    assert [(c.in_channels, c.out_channels, c.kernel_size, c.stride) for c in convs] == [
        (4, 16, (4,), (1,)),
        (16, 32, (4,), (1,)),
    ]
    assert net.goal[0].in_features == 3 and net.goal[0].out_features == 32
    assert net.head[0].in_features == 32 * 10 + 32 and net.head[0].out_features == 352
    assert net(torch.zeros(5, 67)).shape == (5, 352)


def test_ppo_heads_sit_on_shared_features():
    venv = make_vec_env("multi_robot_navigation_v0", {"map_name": "empty"}, n_envs=1)
    model = PPO(
        "MlpPolicy",
        venv,
        device="cpu",
        policy_kwargs={"features_extractor_class": LaserCNN, "net_arch": []},
    )
    assert model.policy.action_net.in_features == 352 and model.policy.action_net.out_features == 10
    assert model.policy.value_net.out_features == 1
    assert model.policy.share_features_extractor
    venv.close()
