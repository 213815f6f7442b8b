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


def grid_convolutions(in_channels: int, channels: tuple[int, int, int]) -> list[nn.Module]:
    """The three convolutions both extractors share: 3x3, then 3x3 stride 2 twice, ReLU each.

    :param in_channels: the image's channels.
    :param channels: output channels of the three convolutions.
    """
    c1, c2, c3 = channels
    return [
        nn.Conv2d(in_channels, c1, 3, padding=1),
        nn.ReLU(),
        nn.Conv2d(c1, c2, 3, stride=2, padding=1),
        nn.ReLU(),
        nn.Conv2d(c2, c3, 3, stride=2, padding=1),
        nn.ReLU(),
    ]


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
        self.cnn = nn.Sequential(
            *grid_convolutions(observation_space.shape[0], channels), nn.Flatten()
        )
        with torch.no_grad():
            flat = self.cnn(torch.zeros(1, *observation_space.shape)).shape[1]
        self.linear = nn.Sequential(nn.Linear(flat, features_dim), nn.ReLU())

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        return self.linear(self.cnn(observations))


class EgoGridCNN(BaseFeaturesExtractor):
    """GridCNN's convolutions for an egocentric window (the coverage env's
    ``view="egocentric"``), with no weight tied to a place in the window but the robot's
    own neighbourhood: the features are the last feature map's global maximum and mean
    (what lies anywhere in view), its centre ``3 x 3`` cells (what lies around the robot,
    about +-6 cells of the window) and the window's centre ``(2 local + 1)^2`` input cells
    (the moves that would be refused), then one fully connected layer. Shifting the
    grid under the robot shifts nothing the network sees but the window, so one local
    pattern means one action on every map.

    With ``directions`` the features also hold the last feature map's maximum and mean
    over each half of the window beyond the robot's row or column (above, below, left,
    right): which way the far uncovered cells lie, which the global pooling loses. The
    halves are fixed relative to the robot, so the network stays free of any weight tied
    to a place of the map.

    :param observation_space: a Box of shape (channels, side, side), side odd, values in [0, 1].
    :param features_dim: width of the last layer.
    :param channels: output channels of the three convolutions.
    :param local: half-width of the raw centre crop [cells].
    :param directions: add the four half-window poolings.
    """

    def __init__(
        self,
        observation_space: gymnasium.spaces.Box,
        features_dim: int = 128,
        channels: tuple[int, int, int] = (16, 32, 32),
        local: int = 1,
        directions: bool = False,
    ) -> None:
        super().__init__(observation_space, features_dim)
        shape = observation_space.shape
        if len(shape) != 3 or shape[1] != shape[2] or shape[1] % 2 == 0:
            raise ValueError(f"EgoGridCNN needs (channels, side, side), side odd; got {shape}")
        c0, c3 = shape[0], channels[2]
        self.cnn = nn.Sequential(*grid_convolutions(c0, channels))
        with torch.no_grad():
            side = self.cnn(torch.zeros(1, *shape)).shape[-1]
        n_crop = min(3, side)
        first = max(0, side // 2 - n_crop // 2)
        self.crop = slice(first, first + n_crop)
        self.window = slice(shape[1] // 2 - local, shape[1] // 2 + local + 1)
        middle = side // 2
        self.halves = (
            [(slice(0, middle), slice(None)), (slice(middle + 1, side), slice(None)),
             (slice(None), slice(0, middle)), (slice(None), slice(middle + 1, side))]
            if directions and side > 1 else []
        )  # fmt: skip
        width = 2 * c3 * (1 + len(self.halves)) + c3 * n_crop * n_crop + c0 * (2 * local + 1) ** 2
        self.linear = nn.Sequential(nn.Linear(width, features_dim), nn.ReLU())

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        maps = self.cnn(observations)
        parts = [
            maps.amax(dim=(2, 3)),
            maps.mean(dim=(2, 3)),
            maps[:, :, self.crop, self.crop].flatten(1),
            observations[:, :, self.window, self.window].flatten(1),
        ]
        for rows, cols in self.halves:
            half = maps[:, :, rows, cols]
            parts += [half.amax(dim=(2, 3)), half.mean(dim=(2, 3))]
        return self.linear(torch.cat(parts, dim=1))
