"""The hierarchical policy of interlaced DRL (seed 000): target selection, then avoidance.

Three networks, shared by every robot (the slides' "homogeneous agents share a common
policy"):

- ``q_ts``: target selection, DQN-style: the full state -> one Q value per target;
- ``actor`` (mu) and ``critic`` (Q_ca): collision avoidance, DDPG-style, on ``o(a_ts)``,
  the view of the chosen target: the 3 beams nearest its direction and its relative
  position (x, y in the robot frame, and its bearing / pi).

Acting (:meth:`IDRLPolicy.act`): the greedy unreached target ``a_ts``; if no obstacle
is within ``d_e`` in its direction (the beam nearest its bearing reads more than
``d_e``, or it lies behind, outside the beams), the robot heads straight for it,
``a_ca = phi(a_ts)`` = its bearing clipped to [-pi/2, pi/2]; otherwise ``a_ca = mu(o(a_ts))``.
The state layout is the env's: ``n_beams`` beams / range, then per target
``(x, y, reached)``, then the rest.

``ts_features="distances"`` (beyond the slides, issue 16) gives ``Q_ts``, beside the state,
two rotation-invariant features per target: the robot's own distance to it and the nearest
other robot's, times ``distance_gain``. The state divides positions by the arena's
diagonal (42.4 m: a target 1 m away reads 0.024) and reads them in the robot frame, so the
turn of one step rotates every input and flips the argmax (the issue's review).

``target_choice="assigned"`` is the slides' DDPG baseline read as "randomly allocate
targets in advance" (their convergence slide): the same phi and mu, but each robot goes
for the target the env gave it (``target_assignment="random"`` lists it first), so
``Q_ts`` has one choice and learns only its value.
"""

import math

import gymnasium
import numpy as np
import torch as th
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.torch_layers import create_mlp
from torch import nn

CA_BEAMS = 3
"""Beams the avoidance networks see, centred on the chosen target's direction."""
TARGET_CHOICES = ("learned", "assigned")
TS_FEATURES = ("state", "distances")


class IDRLPolicy(BasePolicy):
    """Target-selection Q network, avoidance actor and critic, and their targets.

    :param observation_space: the env's state space.
    :param action_space: the env's action space (steering, and an announced target).
    :param lr_schedule: learning rate schedule (SB3's).
    :param n_targets: targets in the state.
    :param n_beams: beams in the state, spread over [-90, 90] degrees.
    :param switch_distance: d_e as a share of the beam range (a beam reading below it
        means an obstacle in that direction).
    :param net_arch_ts: hidden layers of the target-selection network.
    :param net_arch_ca: hidden layers of the actor and of the critic.
    :param target_choice: ``"learned"`` (IDRL: argmax of ``Q_ts``) or ``"assigned"`` (the
        first target of the state, the env's random assignment; the DDPG baseline).
    :param ts_features: what ``Q_ts`` sees: ``"state"`` (the slides') or ``"distances"``
        (the state and, per target, the robot's and the nearest other robot's distance).
    :param n_robots: robots in the state (their relative positions follow the targets'),
        read under ``ts_features="distances"``.
    :param distance_gain: the distances' factor on the state's scale (4.24 on a 30 m
        arena reads them in units of 10 m).
    """

    def __init__(
        self,
        observation_space: gymnasium.spaces.Box,
        action_space: gymnasium.spaces.Box,
        lr_schedule,
        n_targets: int = 3,
        n_beams: int = 7,
        switch_distance: float = 0.4,
        net_arch_ts: list[int] | None = None,
        net_arch_ca: list[int] | None = None,
        target_choice: str = "learned",
        ts_features: str = "state",
        n_robots: int = 3,
        distance_gain: float = 1.0,
        optimizer_class=th.optim.Adam,
        optimizer_kwargs: dict | None = None,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            optimizer_class=optimizer_class,
            optimizer_kwargs=optimizer_kwargs,
            squash_output=False,
        )
        need = n_beams + 3 * n_targets + (2 * (n_robots - 1) if ts_features == "distances" else 0)
        if observation_space.shape[0] < need:
            raise ValueError(
                f"IDRLPolicy: a state of {observation_space.shape[0]} values cannot hold "
                f"{n_beams} beams and {n_targets} targets"
                + (f" and {n_robots - 1} other robots" if ts_features == "distances" else "")
            )
        if ts_features not in TS_FEATURES:
            raise ValueError(f"IDRLPolicy: ts_features {ts_features!r} is not one of {TS_FEATURES}")
        if n_robots < 1 or not distance_gain > 0:
            raise ValueError(
                f"IDRLPolicy: n_robots {n_robots} must be >= 1 and distance_gain "
                f"{distance_gain} > 0"
            )
        if target_choice not in TARGET_CHOICES:
            raise ValueError(
                f"IDRLPolicy: target_choice {target_choice!r} is not one of {TARGET_CHOICES}"
            )
        self.n_targets, self.n_beams, self.switch_distance = n_targets, n_beams, switch_distance
        self.target_choice = target_choice
        self.ts_features, self.n_robots, self.distance_gain = ts_features, n_robots, distance_gain
        self.net_arch_ts, self.net_arch_ca = net_arch_ts or [64, 64], net_arch_ca or [64, 64]
        ca_dim = CA_BEAMS + 3
        obs_dim = observation_space.shape[0] + (2 * n_targets if ts_features == "distances" else 0)
        self.q_ts = nn.Sequential(*create_mlp(obs_dim, n_targets, self.net_arch_ts))
        self.q_ts_target = nn.Sequential(*create_mlp(obs_dim, n_targets, self.net_arch_ts))
        self.actor = nn.Sequential(*create_mlp(ca_dim, 1, self.net_arch_ca, squash_output=True))
        self.actor_target = nn.Sequential(
            *create_mlp(ca_dim, 1, self.net_arch_ca, squash_output=True)
        )
        self.critic = nn.Sequential(*create_mlp(ca_dim + 1, 1, self.net_arch_ca))
        self.critic_target = nn.Sequential(*create_mlp(ca_dim + 1, 1, self.net_arch_ca))
        for target, online in (
            (self.q_ts_target, self.q_ts),
            (self.actor_target, self.actor),
            (self.critic_target, self.critic),
        ):
            target.load_state_dict(online.state_dict())
            target.requires_grad_(False)
        lr = lr_schedule(1)
        self.optimizer = self.optimizer_class(
            self.q_ts.parameters(), lr=lr, **self.optimizer_kwargs
        )
        self.actor_optimizer = self.optimizer_class(
            self.actor.parameters(), lr=lr, **self.optimizer_kwargs
        )
        self.critic_optimizer = self.optimizer_class(
            self.critic.parameters(), lr=lr, **self.optimizer_kwargs
        )
        angles = th.linspace(-math.pi / 2, math.pi / 2, n_beams) if n_beams > 1 else th.zeros(1)
        self.register_buffer("beam_angles", angles)

    def _get_constructor_parameters(self) -> dict:
        data = super()._get_constructor_parameters()
        data.update(
            n_targets=self.n_targets,
            n_beams=self.n_beams,
            switch_distance=self.switch_distance,
            net_arch_ts=self.net_arch_ts,
            net_arch_ca=self.net_arch_ca,
            target_choice=self.target_choice,
            ts_features=self.ts_features,
            n_robots=self.n_robots,
            distance_gain=self.distance_gain,
            optimizer_class=self.optimizer_class,
            optimizer_kwargs=self.optimizer_kwargs,
            lr_schedule=self._dummy_schedule,
        )
        return data

    # --- the state's parts ------------------------------------------------------------------
    def ts_input(self, obs: th.Tensor) -> th.Tensor:
        """What ``Q_ts`` sees: the state, and under ``ts_features="distances"`` per target the
        robot's own distance to it, then per target the nearest other robot's."""
        if self.ts_features == "state":
            return obs
        b, m = self.n_beams, self.n_targets
        targets = obs[:, b : b + 3 * m].view(-1, m, 3)[:, :, :2]
        others = obs[:, b + 3 * m : b + 3 * m + 2 * (self.n_robots - 1)].view(
            -1, self.n_robots - 1, 2
        )
        own = targets.norm(dim=2)
        if self.n_robots > 1:
            nearest_other = (
                (targets.unsqueeze(2) - others.unsqueeze(1)).norm(dim=3).min(dim=2).values
            )
        else:
            nearest_other = th.full_like(own, 2.0)
        return th.cat([obs, self.distance_gain * own, self.distance_gain * nearest_other], dim=1)

    def q_values(self, obs: th.Tensor, net: nn.Module | None = None) -> th.Tensor:
        """``Q_ts`` (or its target network ``net``) of every target, none masked."""
        return (net or self.q_ts)(self.ts_input(obs))

    def target_q(self, obs: th.Tensor, net: nn.Module | None = None) -> th.Tensor:
        """Q_ts of every target, reached ones set to -inf (they cannot be chosen); under
        ``target_choice="assigned"`` every target but the first."""
        q = self.q_values(obs, net)
        if self.target_choice == "assigned":
            return q.masked_fill(th.arange(self.n_targets, device=q.device) > 0, -th.inf)
        reached = obs[:, self.n_beams + 2 : self.n_beams + 3 * self.n_targets : 3] > 0.5
        return q.masked_fill(reached, -th.inf) if not reached.all() else q

    def view(self, obs: th.Tensor, target: th.Tensor) -> tuple[th.Tensor, th.Tensor, th.Tensor]:
        """``o(a_ts)``, the straight steering ``phi(a_ts)`` and whether the way is free.

        :param obs: states (batch, dim).
        :param target: chosen target indices (batch,).
        """
        b = self.n_beams
        k = target.long().view(-1, 1)
        rel = th.gather(
            obs[:, b : b + 3 * self.n_targets].view(-1, self.n_targets, 3),
            1,
            k.unsqueeze(-1).expand(-1, 1, 3),
        ).squeeze(1)[:, :2]
        bearing = th.atan2(rel[:, 1], rel[:, 0])
        spacing = math.pi / max(b - 1, 1)
        nearest = th.clamp(th.round((bearing + math.pi / 2) / spacing), 0, b - 1).long()
        window = th.clamp(nearest.view(-1, 1) + th.arange(-1, 2, device=obs.device), 0, b - 1)
        beams = th.gather(obs[:, :b], 1, window)
        ahead = bearing.abs() <= math.pi / 2 + spacing / 2
        blocked = ahead & (
            th.gather(obs[:, :b], 1, nearest.view(-1, 1)).squeeze(1) < self.switch_distance
        )
        straight = th.clamp(bearing / (math.pi / 2), -1.0, 1.0)
        ca = th.cat([beams, rel, (bearing / math.pi).view(-1, 1)], dim=1)
        return ca, straight, ~blocked

    # --- acting -----------------------------------------------------------------------------
    def act(
        self, obs: th.Tensor, epsilon: float = 0.0, noise: float = 0.0
    ) -> tuple[th.Tensor, ...]:
        """Target choice (epsilon-greedy among unreached ones), steering, and whether mu acted.

        :return: ``(target, steering, avoided)``, each of shape (batch,).
        """
        with th.no_grad():
            q = self.target_q(obs)
            target = q.argmax(dim=1)
            if epsilon > 0:
                explore = th.rand(len(obs), device=obs.device) < epsilon
                random = th.multinomial(th.isfinite(q).float(), 1).squeeze(1)
                target = th.where(explore, random, target)
            ca, straight, free = self.view(obs, target)
            mu = self.actor(ca).squeeze(1)
            if noise > 0:
                mu = th.clamp(mu + noise * th.randn_like(mu), -1.0, 1.0)
            steering = th.where(free, straight, mu)
        return target, steering, ~free

    def env_action(self, target: th.Tensor, steering: th.Tensor) -> th.Tensor:
        """The env's action: the steering, and (when the env takes one) the announced target."""
        if self.action_space.shape[0] == 1:
            return steering.view(-1, 1)
        announced = (target.float() + 0.5) / self.n_targets * 2 - 1
        return th.stack([steering, announced], dim=1)

    def _predict(self, observation: th.Tensor, deterministic: bool = True) -> th.Tensor:
        target, steering, _ = self.act(observation)
        return self.env_action(target, steering)

    def forward(self, obs: th.Tensor, deterministic: bool = True) -> th.Tensor:
        return self._predict(obs, deterministic)

    def set_training_mode(self, mode: bool) -> None:
        for net in (self.q_ts, self.actor, self.critic):
            net.train(mode)
        self.training = mode

    @property
    def online_target_pairs(self) -> list[tuple[nn.Module, nn.Module]]:
        return [
            (self.q_ts, self.q_ts_target),
            (self.actor, self.actor_target),
            (self.critic, self.critic_target),
        ]


def phi(bearing: np.ndarray) -> np.ndarray:
    """The straight steering towards a target at ``bearing`` [rad], as the env's [-1, 1]."""
    return np.clip(bearing / (np.pi / 2), -1.0, 1.0)
