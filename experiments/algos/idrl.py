"""Interlaced deep reinforcement learning (IDRL, seed 000) as an SB3 off-policy algorithm.

The robots act with :class:`~experiments.policies.idrl_policy.IDRLPolicy` (target
selection by a DQN-style ``Q_ts``, collision avoidance by a DDPG-style ``mu`` and ``Q_ca``
when an obstacle lies within ``d_e`` in the chosen target's direction). SB3's
``OffPolicyAlgorithm`` runs the rollouts, callbacks, logging, saving and loading; the
replay buffer keeps, with each transition, the chosen target, the executed steering and
whether ``mu`` acted.

The losses use the slides' interlaced targets: with ``a'* = argmax_a' Q_ts(s', a')``,

    y = r + gamma Q_ts'(s', a'*)                         if the way to a'* is free in s'
    y = r + gamma Q_ca'(o(a'*), mu'(o(a'*)))              otherwise

(primes: target networks; ``(1 - done)`` on the bootstrap). ``Q_ts(s, a_ts)`` learns ``y``
on every transition ("unified learning structure": where ``mu`` acted, the choice's value
is the avoidance's); ``Q_ca(o(a_ts), a_ca)`` learns ``y`` on the transitions where ``mu``
acted, and ``mu`` ascends ``Q_ca`` there (DDPG's deterministic policy gradient).
"""

import numpy as np
import torch as th
import torch.nn.functional as F
from gymnasium import spaces
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.utils import LinearSchedule, polyak_update

from experiments.policies.idrl_policy import IDRLPolicy

BUFFER_ACTION = spaces.Box(-np.inf, np.inf, (3,), np.float32)
"""What the replay buffer keeps as a transition's action: target, steering, mu acted."""


def interlaced_target(
    policy: IDRLPolicy, next_obs: th.Tensor, rewards: th.Tensor, dones: th.Tensor, gamma: float
) -> th.Tensor:
    """The slides' y, with two cases (module docstring), shape (batch, 1)."""
    with th.no_grad():
        q_next = policy.target_q(next_obs, policy.q_ts_target)
        best = q_next.argmax(dim=1)
        ca, _, free = policy.view(next_obs, best)
        q_avoid = policy.critic_target(th.cat([ca, policy.actor_target(ca)], dim=1)).squeeze(1)
        q_free = th.where(th.isfinite(q_next.max(dim=1).values), q_next.max(dim=1).values, 0.0)
        bootstrap = th.where(free, q_free, q_avoid).view(-1, 1)
        return rewards + (1 - dones) * gamma * bootstrap


class IDRL(OffPolicyAlgorithm):
    """Interlaced DRL: one hierarchical policy learned by two coupled losses.

    :param policy: ``"IDRLPolicy"`` (or the class).
    :param env: the (vectorized) env; every slot a robot.
    :param exploration_fraction: share of training over which epsilon decays.
    :param exploration_initial_eps: epsilon of the target choice at the start.
    :param exploration_final_eps: epsilon at the end.
    :param action_noise: SB3 action noise on mu's steering while training (configs:
        ``noise_type`` / ``noise_std``).
    :param kwargs: SB3 ``OffPolicyAlgorithm``'s arguments (learning_rate, buffer_size, ...).
    """

    supported_action_spaces = (spaces.Box,)
    policy_aliases = {"IDRLPolicy": IDRLPolicy, "MlpPolicy": IDRLPolicy}  # noqa: RUF012

    def __init__(
        self,
        policy,
        env,
        learning_rate=1e-3,
        buffer_size: int = 200_000,
        learning_starts: int = 5_000,
        batch_size: int = 256,
        tau: float = 0.005,
        gamma: float = 0.99,
        train_freq=1,
        gradient_steps: int = 1,
        exploration_fraction: float = 0.3,
        exploration_initial_eps: float = 1.0,
        exploration_final_eps: float = 0.05,
        action_noise=None,
        policy_kwargs: dict | None = None,
        tensorboard_log: str | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device="cpu",
        _init_setup_model: bool = True,
    ) -> None:
        super().__init__(
            policy,
            env,
            learning_rate,
            buffer_size,
            learning_starts,
            batch_size,
            tau,
            gamma,
            train_freq,
            gradient_steps,
            action_noise=action_noise,
            policy_kwargs=policy_kwargs,
            tensorboard_log=tensorboard_log,
            verbose=verbose,
            device=device,
            seed=seed,
            supported_action_spaces=self.supported_action_spaces,
            support_multi_env=True,
            sde_support=False,
        )
        self.exploration_fraction = exploration_fraction
        self.exploration_initial_eps = exploration_initial_eps
        self.exploration_final_eps = exploration_final_eps
        self.exploration_rate = exploration_initial_eps
        if _init_setup_model:
            self._setup_model()

    def _setup_model(self) -> None:
        self.replay_buffer = ReplayBuffer(
            self.buffer_size,
            self.observation_space,
            BUFFER_ACTION,
            device=self.device,
            n_envs=self.n_envs,
        )
        super()._setup_model()
        self.exploration_schedule = LinearSchedule(
            self.exploration_initial_eps, self.exploration_final_eps, self.exploration_fraction
        )

    def _on_step(self) -> None:
        self.exploration_rate = self.exploration_schedule(self._current_progress_remaining)
        self.logger.record("rollout/exploration_rate", self.exploration_rate)

    def _sample_action(self, learning_starts: int, action_noise=None, n_envs: int = 1):
        """The env action and what the buffer keeps (target, steering, mu acted)."""
        obs = th.as_tensor(self._last_obs, device=self.device, dtype=th.float32)
        warmup = self.num_timesteps < learning_starts
        epsilon = 1.0 if warmup else self.exploration_rate
        target, steering, avoided = self.policy.act(obs, epsilon)
        if self.action_noise is not None:  # exploration on mu's steering only
            # SB3 wraps the noise in VectorizedActionNoise when n_envs > 1: one draw per env,
            # of the env action's size; its first component perturbs the steering
            draw = np.asarray(self.action_noise(), dtype=np.float32).reshape(n_envs, -1)
            noise = th.as_tensor(draw[:, 0])
            steering = th.where(avoided, th.clamp(steering + noise.float(), -1, 1), steering)
        action = self.policy.env_action(target, steering).cpu().numpy()
        buffer_action = th.stack([target.float(), steering, avoided.float()], dim=1).cpu().numpy()
        return action, buffer_action

    def train(self, gradient_steps: int, batch_size: int = 100) -> None:
        self.policy.set_training_mode(True)
        p = self.policy
        self._update_learning_rate([p.optimizer, p.critic_optimizer, p.actor_optimizer])
        ts_losses, ca_losses, actor_losses = [], [], []
        for _ in range(gradient_steps):
            data = self.replay_buffer.sample(batch_size, env=self._vec_normalize_env)
            target, steering, avoided = (
                data.actions[:, 0].long(),
                data.actions[:, 1:2],
                data.actions[:, 2] > 0.5,
            )
            y = interlaced_target(p, data.next_observations, data.rewards, data.dones, self.gamma)
            q = th.gather(p.q_values(data.observations), 1, target.view(-1, 1))
            ts_loss = F.mse_loss(q, y)
            p.optimizer.zero_grad()
            ts_loss.backward()
            p.optimizer.step()
            ts_losses.append(ts_loss.item())
            if avoided.any():
                ca, _, _ = p.view(data.observations[avoided], target[avoided])
                q_ca = p.critic(th.cat([ca, steering[avoided]], dim=1))
                ca_loss = F.mse_loss(q_ca, y[avoided])
                p.critic_optimizer.zero_grad()
                ca_loss.backward()
                p.critic_optimizer.step()
                actor_loss = -p.critic(th.cat([ca, p.actor(ca)], dim=1)).mean()
                p.actor_optimizer.zero_grad()
                actor_loss.backward()
                p.actor_optimizer.step()
                ca_losses.append(ca_loss.item())
                actor_losses.append(actor_loss.item())
            for online, target_net in p.online_target_pairs:
                polyak_update(online.parameters(), target_net.parameters(), self.tau)
        self._n_updates += gradient_steps
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/target_selection_loss", np.mean(ts_losses))
        if ca_losses:
            self.logger.record("train/avoidance_critic_loss", np.mean(ca_losses))
            self.logger.record("train/avoidance_actor_loss", np.mean(actor_losses))

    def _excluded_save_params(self) -> list[str]:
        return [*super()._excluded_save_params(), "exploration_schedule"]

    def _get_torch_save_params(self) -> tuple[list[str], list[str]]:
        return [
            "policy",
            "policy.optimizer",
            "policy.actor_optimizer",
            "policy.critic_optimizer",
        ], []
