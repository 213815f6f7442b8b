"""A CNN features extractor sized for small grid images such as seed 003's 4 x 20 x 20.

SB3's NatureCNN (8x8 stride 4, 4x4 stride 2, 3x3 stride 1) needs images of at
least 36 x 36; on a 20 x 20 grid its first layer alone would keep 4 x 4 cells.
This one keeps every cell in the first layer and halves twice:
3x3 (16) -> 3x3 stride 2 (32) -> 3x3 stride 2 (32) -> FC ``features_dim`` (128), small
enough to train on a CPU (about 1 MFLOP a forward pass of a 4 x 20 x 20 image).
"""

import gymnasium
import torch
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn


class GridCNN(BaseFeaturesExtractor):
    """Three small convolutions and one fully connected layer over a (channels, rows, cols) grid.

    :param observation_space: a Box of shape (channels, rows, cols), values in [0, 1].
    :param features_dim: width of the last layer.
    :param channels: output channels of the three convolutions.
    """

    def __init__(
        self,
        observation_space: gymnasium.spaces.Box,
        features_dim: int = 128,
        channels: tuple[int, int, int] = (16, 32, 32),
    ) -> None:
        super().__init__(observation_space, features_dim)
        if len(observation_space.shape) != 3:
            raise ValueError(f"GridCNN needs (channels, rows, cols), got {observation_space.shape}")
        c0, (c1, c2, c3) = observation_space.shape[0], channels
        self.cnn = nn.Sequential(
            nn.Conv2d(c0, c1, 3, padding=1),
            nn.ReLU(),
            nn.Conv2d(c1, c2, 3, stride=2, padding=1),
            nn.ReLU(),
            nn.Conv2d(c2, c3, 3, stride=2, padding=1),
            nn.ReLU(),
            nn.Flatten(),
        )
        with torch.no_grad():
            flat = self.cnn(torch.zeros(1, *observation_space.shape)).shape[1]
        self.linear = nn.Sequential(nn.Linear(flat, features_dim), nn.ReLU())

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        return self.linear(self.cnn(observations))
