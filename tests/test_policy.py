import pytest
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


def test_ego_grid_cnn_sees_a_far_pattern_alike_wherever_it_lies():
    """An uncovered patch far from the robot, at two places of the window (8 cells apart,
    so both stride-2 layers align): the same features, unlike GridCNN's dense layer."""
    import gymnasium

    from experiments.policies import EgoGridCNN, GridCNN

    torch.manual_seed(0)
    space = gymnasium.spaces.Box(0.0, 1.0, (4, 39, 39))
    scenes = torch.zeros(3, 4, 39, 39)
    scenes[0, 3, 4:7, 12:15] = 1.0
    scenes[1, 3, 4:7, 20:23] = 1.0  # the same patch 8 cells to the right; scene 2: none
    ego = EgoGridCNN(space)(scenes)
    assert ego.shape == (3, 128)
    torch.testing.assert_close(ego[0], ego[1])
    assert not torch.allclose(ego[0], ego[2])
    dense = GridCNN(space)(scenes)
    assert not torch.allclose(dense[0], dense[1])
    with pytest.raises(ValueError, match="side odd"):
        EgoGridCNN(gymnasium.spaces.Box(0.0, 1.0, (4, 20, 20)))


def test_ego_grid_cnn_with_directions_tells_where_a_far_patch_lies():
    """The far patch of the test above, 8 cells left of the robot's column or on it: alike
    without ``directions`` (global pooling), told apart with them."""
    import gymnasium

    from experiments.policies import EgoGridCNN

    space = gymnasium.spaces.Box(0.0, 1.0, (4, 39, 39))
    scenes = torch.zeros(2, 4, 39, 39)
    scenes[0, 3, 4:7, 12:15] = 1.0
    scenes[1, 3, 4:7, 20:23] = 1.0
    torch.manual_seed(0)
    plain = EgoGridCNN(space)(scenes)
    torch.testing.assert_close(plain[0], plain[1])
    torch.manual_seed(0)
    directed = EgoGridCNN(space, directions=True)(scenes)
    assert directed.shape == (2, 128)
    assert not torch.allclose(directed[0], directed[1])


def test_goal_frame_extractor_gives_the_goals_distance_and_bearing_in_the_robot_frame():
    import math

    import numpy as np

    from envs.obstacle_avoidance import GOAL_HEADING, GOAL_POSITION
    from experiments.policies import GoalFrameExtractor

    env = envs.make("swarmzoo/ObstacleAvoidanceGoal-v0", pairs="random")
    obs, _ = env.reset(seed=4)
    extractor = GoalFrameExtractor(env.observation_space)
    batch = {k: torch.as_tensor(v)[None] for k, v in obs.items()}
    features = extractor(batch)[0].numpy()
    own = obs["observation"]
    x, y = own[GOAL_POSITION]
    phi = math.atan2(own[GOAL_HEADING][1], own[GOAL_HEADING][0])
    gx, gy = obs["desired_goal"]
    diagonal = math.hypot(*env.observation_space["desired_goal"].high)
    bearing = math.atan2(gy - y, gx - x) - phi
    assert features.shape == (extractor.features_dim,) == (own.shape[0] - 2 + 3,)
    np.testing.assert_allclose(features[: own.shape[0] - 2], own[:-2])
    np.testing.assert_allclose(
        features[-3:],
        [math.hypot(gx - x, gy - y) / diagonal, math.cos(bearing), math.sin(bearing)],
        atol=1e-5,
    )
    # a relabelled goal 1 m straight ahead of the robot
    ahead = torch.as_tensor([x + math.cos(phi), y + math.sin(phi)], dtype=torch.float32)[None]
    relabelled = extractor(batch | {"desired_goal": ahead})[0].numpy()
    np.testing.assert_allclose(relabelled[-3:], [1 / diagonal, 1.0, 0.0], atol=1e-5)
