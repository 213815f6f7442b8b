"""The dueling Q network (Wang et al., "Dueling network architectures for deep
reinforcement learning", ICML 2016) as an SB3 DQN policy, for SB3's DQN and our Double DQN.

One MLP trunk feeds a state value V(s) and action advantages A(s, a), combined as the
paper's eq. 9:

    Q(s, a) = V(s) + A(s, a) - mean_a' A(s, a')

Why seed 002 wants it (issue 15): one wheel increment changes the team's return by very
little, so the shipped transport agents' best and second-best Q differ by a median of
0.003-0.004 on values of -140 to -200 (about 2e-5 of |Q|, along a greedy test episode),
and their greedy action changes at about every other tick. A network that must carry that
difference inside each action's full value loses it in the value's own error; the
dueling form learns the shared value once and the differences on their own head.
"""

from collections.abc import Sequence

import torch as th
from stable_baselines3.common.torch_layers import create_mlp
from stable_baselines3.dqn.policies import DQNPolicy, QNetwork
from torch import nn


class DuelingHead(nn.Module):
    """V and A heads on one MLP trunk, combined by eq. 9.

    :param features_dim: width of the features the trunk reads.
    :param n_actions: the discrete actions, or for a ``MultiDiscrete`` action the number of
        choices of each part: every part gets its own advantages, combined by eq. 9 with the
        one shared V, and the parts' Q values come out side by side.
    :param net_arch: the trunk's hidden layers (at least one).
    :param activation_fn: the trunk's activation.
    """

    def __init__(
        self,
        features_dim: int,
        n_actions: int | Sequence[int],
        net_arch: list[int],
        activation_fn: type[nn.Module],
    ) -> None:
        super().__init__()
        if not net_arch:
            raise ValueError("a dueling network needs at least one hidden layer (net_arch)")
        self.parts = [int(n_actions)] if isinstance(n_actions, int) else [int(n) for n in n_actions]
        self.trunk = nn.Sequential(*create_mlp(features_dim, -1, net_arch, activation_fn))
        self.value = nn.Linear(net_arch[-1], 1)
        self.advantage = nn.Linear(net_arch[-1], sum(self.parts))

    def forward(self, features: th.Tensor) -> th.Tensor:
        hidden = self.trunk(features)
        value = self.value(hidden)
        return th.cat(
            [
                value + a - a.mean(dim=1, keepdim=True)
                for a in th.split(self.advantage(hidden), self.parts, dim=1)
            ],
            dim=1,
        )


class DuelingQNetwork(QNetwork):
    """SB3's ``QNetwork`` with :class:`DuelingHead` in place of its MLP (same arguments)."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.q_net = DuelingHead(
            self.features_dim, int(self.action_space.n), self.net_arch, self.activation_fn
        )


class DuelingDQNPolicy(DQNPolicy):
    """SB3's ``DQNPolicy`` (``MlpPolicy``) whose online and target networks are dueling."""

    def make_q_net(self) -> DuelingQNetwork:
        net_args = self._update_features_extractor(self.net_args, features_extractor=None)
        return DuelingQNetwork(**net_args).to(self.device)
