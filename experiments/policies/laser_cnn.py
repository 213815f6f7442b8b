"""The feature extractor of the thesis's Fig. 5.1 as an SB3 ``BaseFeaturesExtractor``.

Input: the observation of eq. 3.4, ``n_frames * n_beams`` laser values (newest
frame first) then the goal direction (2) and orientation (1). The laser
history goes through two Conv1d layers (kernel 4, stride 1, 16 then 32
channels, the frames as input channels); direction and orientation through
FC 32; both are concatenated and go through FC 352. With ``net_arch=[]`` the
actor (10) and critic (1) heads sit on these shared features, as in Fig. 5.1.
"""

import gymnasium
import torch
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn


class LaserCNN(BaseFeaturesExtractor):
    """Conv1d over the laser history beside an FC layer over goal direction and heading.

    :param observation_space: the env's Box observation space.
    :param n_frames: stacked laser frames (4 in the thesis).
    :param n_beams: beams per frame (16).
    :param features_dim: width of the last FC layer (352 in Fig. 5.1).
    """

    def __init__(
        self,
        observation_space: gymnasium.spaces.Box,
        n_frames: int = 4,
        n_beams: int = 16,
        features_dim: int = 352,
    ) -> None:
        super().__init__(observation_space, features_dim)
        n_laser = n_frames * n_beams
        n_rest = observation_space.shape[0] - n_laser
        if n_rest < 1:
            raise ValueError(
                f"observation of size {observation_space.shape[0]} is too small for "
                f"n_frames={n_frames} x n_beams={n_beams} lasers"
            )
        self.n_frames, self.n_beams, self.n_laser = n_frames, n_beams, n_laser
        self.conv = nn.Sequential(
            nn.Conv1d(n_frames, 16, kernel_size=4, stride=1),
            nn.ReLU(),
            nn.Conv1d(16, 32, kernel_size=4, stride=1),
            nn.ReLU(),
            nn.Flatten(),
        )
        conv_out = 32 * (n_beams - 6)
        self.goal = nn.Sequential(nn.Linear(n_rest, 32), nn.ReLU())
        self.head = nn.Sequential(nn.Linear(conv_out + 32, features_dim), nn.ReLU())

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        lasers = observations[:, : self.n_laser].reshape(-1, self.n_frames, self.n_beams)
        rest = observations[:, self.n_laser :]
        return self.head(torch.cat([self.conv(lasers), self.goal(rest)], dim=1))
