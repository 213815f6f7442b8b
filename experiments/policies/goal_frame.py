"""The goal seen from the robot, for seed 004's goal variant under HER (issue 18).

``swarmzoo/ObstacleAvoidanceGoal-v0`` gives the robot's position and its goal in the room
frame, in metres, so a policy must learn the rotation into its own frame that v0 hands
TD3 directly (distance and bearing). This extractor computes them from the Dict
observation inside the network, so it sees the goal after HER has relabelled it:

    d = |g - p| / diagonal,   beta = atan2(g - p) - phi,

features ``[observation without its position, d, cos beta, sin beta]`` (``p`` the
achieved goal, ``g`` the desired goal, ``phi`` from the observation's cos and sin).
"""

import gymnasium
import torch
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor

from envs.obstacle_avoidance import GOAL_HEADING, GOAL_POSITION


class GoalFrameExtractor(BaseFeaturesExtractor):
    """The goal's distance and bearing in the robot frame beside the robot's own readings.

    :param observation_space: the goal variant's Dict space (``observation``,
        ``achieved_goal``, ``desired_goal``); distances are divided by the diagonal of
        ``desired_goal``'s upper bound (the arena's size).
    """

    def __init__(self, observation_space: gymnasium.spaces.Dict) -> None:
        own = observation_space["observation"].shape[0]
        n_position = len(range(own)[GOAL_POSITION])
        super().__init__(observation_space, features_dim=own - n_position + 3)
        diagonal = float(torch.linalg.vector_norm(torch.as_tensor(
            observation_space["desired_goal"].high, dtype=torch.float32)))  # fmt: skip
        self.diagonal = diagonal
        keep = torch.ones(own, dtype=torch.bool)
        keep[GOAL_POSITION] = False
        self.register_buffer("keep", keep, persistent=False)

    def forward(self, observations: dict[str, torch.Tensor]) -> torch.Tensor:
        own = observations["observation"]
        cos_phi, sin_phi = own[:, GOAL_HEADING].unbind(dim=1)
        gap = observations["desired_goal"] - observations["achieved_goal"]
        forward = cos_phi * gap[:, 0] + sin_phi * gap[:, 1]  # the gap in the robot frame
        left = -sin_phi * gap[:, 0] + cos_phi * gap[:, 1]
        distance = torch.hypot(forward, left)
        safe = distance.clamp_min(1e-6)
        bearing = torch.stack([forward / safe, left / safe], dim=1)
        return torch.cat([own[:, self.keep], (distance / self.diagonal)[:, None], bearing], dim=1)
