"""An RLlib module around one of our SB3 features extractors (GridCNN, LaserCNN).

An experiment whose ``policy_kwargs`` name a ``features_extractor_class`` trains under
RLlib with the same extractor: its features feed a policy head and a value head, as in
SB3's ``ActorCriticPolicy`` with ``share_features_extractor=True``, each after the
layers of ``net_arch`` (``[]``: the heads sit on the features). Experiments without an
extractor use RLlib's default MLP (see :func:`experiments.rllib_train.ppo_config`).
"""

from typing import Any

import gymnasium
import torch
from ray.rllib.core.columns import Columns
from ray.rllib.core.rl_module.apis import ValueFunctionAPI
from ray.rllib.core.rl_module.torch import TorchRLModule
from torch import nn


def _mlp(sizes: list[int]) -> nn.Module:
    layers: list[nn.Module] = []
    for n_in, n_out in zip(sizes, sizes[1:], strict=False):
        layers += [nn.Linear(n_in, n_out), nn.Tanh()]
    return nn.Sequential(*layers)


class FeaturesExtractorModule(TorchRLModule, ValueFunctionAPI):
    """PPO's policy and value heads on an SB3 features extractor.

    ``model_config`` keys:

    - ``features_extractor_class``: a ``BaseFeaturesExtractor`` subclass;
    - ``features_extractor_kwargs``: its keyword arguments (default none);
    - ``net_arch``: hidden sizes between the features and each head (default ``[]``).

    Discrete actions get one logit per action; Box actions a mean and a log-std per
    dimension (RLlib's diagonal Gaussian).
    """

    def setup(self) -> None:
        cls = self.model_config["features_extractor_class"]
        self.features = cls(
            self.observation_space, **self.model_config.get("features_extractor_kwargs", {})
        )
        hidden = list(self.model_config.get("net_arch", []))
        sizes = [self.features.features_dim, *hidden]
        if isinstance(self.action_space, gymnasium.spaces.Discrete):
            n_out = int(self.action_space.n)
        elif isinstance(self.action_space, gymnasium.spaces.Box):
            n_out = 2 * int(self.action_space.shape[0])
        else:
            raise ValueError(
                f"FeaturesExtractorModule takes a Discrete or Box action, not {self.action_space}"
            )
        self.pi = nn.Sequential(_mlp(sizes), nn.Linear(sizes[-1], n_out))
        self.vf = nn.Sequential(_mlp(sizes), nn.Linear(sizes[-1], 1))

    def _forward(self, batch: dict[str, Any], **kwargs) -> dict[str, Any]:
        return {Columns.ACTION_DIST_INPUTS: self.pi(self.features(batch[Columns.OBS]))}

    def _forward_train(self, batch: dict[str, Any], **kwargs) -> dict[str, Any]:
        embeddings = self.features(batch[Columns.OBS])
        return {Columns.ACTION_DIST_INPUTS: self.pi(embeddings), Columns.EMBEDDINGS: embeddings}

    def compute_values(self, batch: dict[str, Any], embeddings: Any = None) -> torch.Tensor:
        if embeddings is None:
            embeddings = self.features(batch[Columns.OBS])
        return self.vf(embeddings).squeeze(-1)
