"""MADDPG (Lowe et al. 2017): decentralised actors, a centralised critic, on SB3's pieces.

Every robot acts with one shared actor ``mu(o_i)``; the critic ``Q(x, a, i)`` sees the
joint observation ``x`` and joint action ``a`` of all robots of the same episode, in
agent order, and the robot's index (one-hot), so one critic serves every robot (the
robots are alike). Per robot i, with target networks primed:

    y_i = r_i + gamma (1 - done) Q'(x', (mu'(o'_1), ..., mu'(o'_n)), i)
    critic: (Q(x, a, i) - y_i)^2          actor: -Q(x, (a_1, .., mu(o_i), .., a_n), i)

SB3's ``OffPolicyAlgorithm`` runs the rollouts on the parameter-shared VecEnv (slot
``c * n + i`` is robot i of env copy c, as SuperSuit lays them out);
:class:`JointReplayBuffer` stores each copy's step as one joint transition, with each
robot's own end: a robot whose episode ended before its team's (the IDRL env's
``episode_end="robot"``) has ``done`` set in the step it ends, and its padded slot
(SuperSuit's black death) is left out of its loss until the team's episode ends.
"""

from copy import deepcopy
from typing import NamedTuple

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.policies import BasePolicy
from stable_baselines3.common.torch_layers import create_mlp
from stable_baselines3.common.utils import polyak_update
from torch import nn

from experiments.vectorize import PADDING


class JointSamples(NamedTuple):
    """A batch of joint transitions; ``dones``, ``rewards`` and ``live`` are (batch, n)."""

    observations: th.Tensor
    actions: th.Tensor
    next_observations: th.Tensor
    dones: th.Tensor
    rewards: th.Tensor
    live: th.Tensor


class JointReplayBuffer(ReplayBuffer):
    """Joint transitions of the robots of one env copy: observations and actions
    concatenated in agent order; per robot its reward, whether its episode ended there
    (terminated, not truncated: ``done``) and whether it acted at all (``live``: False on
    the padding after its own end).

    :param n_agents: robots per env copy.
    :param kwargs: SB3 ReplayBuffer's arguments, with the joint spaces and ``n_envs`` copies.
    """

    def __init__(self, *args, n_agents: int, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.n_agents = n_agents
        shape = (self.buffer_size, self.n_envs, n_agents)
        self.agent_rewards = np.zeros(shape, dtype=np.float32)
        self.agent_dones = np.zeros(shape, dtype=np.float32)
        self.agent_live = np.zeros(shape, dtype=np.float32)

    def add_robots(self, reward, agent_done, agent_live) -> None:
        """The per-robot part of the next ``add``, each (copies * n,) in slot order."""
        shape = (self.n_envs, self.n_agents)
        self.agent_rewards[self.pos] = np.asarray(reward).reshape(shape)
        self.agent_dones[self.pos] = np.asarray(agent_done).reshape(shape)
        self.agent_live[self.pos] = np.asarray(agent_live).reshape(shape)

    def add(self, obs, next_obs, action, reward, done, infos) -> None:
        super().add(obs, next_obs, action, np.zeros(self.n_envs), done, infos)

    def _get_samples(self, batch_inds: np.ndarray, env=None) -> JointSamples:
        env_inds = np.random.randint(0, self.n_envs, size=len(batch_inds))
        data = (
            self.observations[batch_inds, env_inds],
            self.actions[batch_inds, env_inds],
            self.next_observations[batch_inds, env_inds],
            self.agent_dones[batch_inds, env_inds],
            self.agent_rewards[batch_inds, env_inds],
            self.agent_live[batch_inds, env_inds],
        )
        return JointSamples(*tuple(map(self.to_torch, data)))


class MADDPGPolicy(BasePolicy):
    """The shared actor and the centralised critic (and their target networks).

    :param observation_space: one robot's observation space.
    :param action_space: one robot's action space (a Box).
    :param lr_schedule: SB3's learning rate schedule.
    :param n_agents: robots per episode.
    :param net_arch: hidden layers of the actor and of the critic.
    """

    def __init__(
        self,
        observation_space,
        action_space,
        lr_schedule,
        n_agents: int = 3,
        net_arch: list[int] | None = None,
        optimizer_class=th.optim.Adam,
        optimizer_kwargs: dict | None = None,
    ) -> None:
        super().__init__(
            observation_space,
            action_space,
            optimizer_class=optimizer_class,
            optimizer_kwargs=optimizer_kwargs,
            squash_output=True,
        )
        self.n_agents, self.net_arch = n_agents, net_arch or [64, 64]
        d, a = observation_space.shape[0], action_space.shape[0]
        joint = n_agents * (d + a) + n_agents
        self.actor = nn.Sequential(*create_mlp(d, a, self.net_arch, squash_output=True))
        self.actor_target = deepcopy(self.actor).requires_grad_(False)
        self.critic = nn.Sequential(*create_mlp(joint, 1, self.net_arch))
        self.critic_target = deepcopy(self.critic).requires_grad_(False)
        lr = lr_schedule(1)
        self.optimizer = self.optimizer_class(
            self.critic.parameters(), lr=lr, **self.optimizer_kwargs
        )
        self.actor_optimizer = self.optimizer_class(
            self.actor.parameters(), lr=lr, **self.optimizer_kwargs
        )

    def _get_constructor_parameters(self) -> dict:
        data = super()._get_constructor_parameters()
        data.update(
            n_agents=self.n_agents,
            net_arch=self.net_arch,
            lr_schedule=self._dummy_schedule,
            optimizer_class=self.optimizer_class,
            optimizer_kwargs=self.optimizer_kwargs,
        )
        return data

    def q(
        self, net: nn.Module, joint_obs: th.Tensor, joint_actions: th.Tensor, agent: int
    ) -> th.Tensor:
        """The critic ``net`` for robot ``agent``: (batch, 1)."""
        one_hot = th.zeros(len(joint_obs), self.n_agents, device=joint_obs.device)
        one_hot[:, agent] = 1.0
        return net(th.cat([joint_obs, joint_actions, one_hot], dim=1))

    def _predict(self, observation: th.Tensor, deterministic: bool = True) -> th.Tensor:
        return self.actor(observation)

    def forward(self, obs: th.Tensor, deterministic: bool = True) -> th.Tensor:
        return self._predict(obs)

    def set_training_mode(self, mode: bool) -> None:
        self.actor.train(mode)
        self.critic.train(mode)
        self.training = mode


class MADDPG(OffPolicyAlgorithm):
    """MADDPG on a parameter-shared VecEnv of robots (module docstring).

    :param policy: ``"MlpPolicy"`` (:class:`MADDPGPolicy`).
    :param env: the VecEnv; its slots come in groups of ``n_agents`` robots of one env copy.
    :param n_agents: robots per env copy.
    :param action_noise: SB3 action noise on the (scaled) actions (configs: ``noise_type``
        / ``noise_std``); default Gaussian with std 0.1.
    :param kwargs: SB3 ``OffPolicyAlgorithm``'s arguments.
    """

    supported_action_spaces = (spaces.Box,)
    policy_aliases = {"MlpPolicy": MADDPGPolicy}  # noqa: RUF012

    def __init__(
        self,
        policy,
        env,
        n_agents: int = 3,
        learning_rate=1e-3,
        buffer_size: int = 200_000,
        learning_starts: int = 5_000,
        batch_size: int = 256,
        tau: float = 0.01,
        gamma: float = 0.95,
        train_freq=1,
        gradient_steps: int = 1,
        action_noise=None,
        policy_kwargs: dict | None = None,
        tensorboard_log: str | None = None,
        verbose: int = 0,
        seed: int | None = None,
        device="cpu",
        _init_setup_model: bool = True,
    ) -> None:
        policy_kwargs = {**(policy_kwargs or {}), "n_agents": n_agents}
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
        self.n_agents = n_agents
        if self.env is not None and self.env.num_envs % n_agents:
            raise ValueError(
                f"MADDPG: {self.env.num_envs} env slots are not copies of {n_agents} robots"
            )
        if _init_setup_model:
            self._setup_model()

    def _setup_model(self) -> None:
        n, a = self.n_agents, self.action_space.shape[0]
        joint = lambda low, high: spaces.Box(  # noqa: E731
            np.tile(low, n).astype(np.float32), np.tile(high, n).astype(np.float32)
        )
        self.replay_buffer = JointReplayBuffer(
            self.buffer_size,
            joint(self.observation_space.low, self.observation_space.high),
            joint(-np.ones(a), np.ones(a)),
            device=self.device,
            n_envs=max(self.n_envs // n, 1),
            n_agents=n,
        )
        super()._setup_model()

    def joint(self, per_slot: np.ndarray) -> np.ndarray:
        """Slots (copies * n, ...) as joint rows (copies, n * ...) in agent order."""
        return per_slot.reshape(-1, self.n_agents * int(np.prod(per_slot.shape[1:])))

    def _sample_action(self, learning_starts: int, action_noise=None, n_envs: int = 1):
        if self.num_timesteps < learning_starts:
            scaled = np.random.uniform(-1, 1, (n_envs, *self.action_space.shape))
        else:
            with th.no_grad():
                obs = th.as_tensor(self._last_obs, device=self.device, dtype=th.float32)
                scaled = self.policy.actor(obs).cpu().numpy()
            if self.action_noise is not None:
                # with n_envs > 1, SB3 has wrapped it in a VectorizedActionNoise: one draw each
                noise = np.asarray(self.action_noise()).reshape(scaled.shape)
            else:
                noise = 0.1 * np.random.randn(*scaled.shape)
            scaled = np.clip(scaled + noise, -1, 1)
        return self.policy.unscale_action(scaled), scaled

    def _store_transition(
        self, replay_buffer, buffer_action, new_obs, reward, dones, infos
    ) -> None:
        next_obs = deepcopy(new_obs)
        for i, done in enumerate(dones):
            if done and infos[i].get("terminal_observation") is not None:
                next_obs[i] = infos[i]["terminal_observation"]
        n = self.n_agents
        padding = np.array([bool(info.get(PADDING)) for info in infos])
        truncated = np.array([bool(info.get("TimeLimit.truncated")) for info in infos])
        # a padded slot is an ended robot: absorbing (done, no reward) and out of the loss
        agent_done = (dones & ~truncated) | padding
        replay_buffer.add_robots(reward, agent_done, ~padding)
        copies_done = dones.reshape(-1, n).all(axis=1)  # every slot done: the team's end
        copy_infos = [
            {
                "TimeLimit.truncated": all(
                    infos[c * n + i].get("TimeLimit.truncated", False) for i in range(n)
                )
            }
            for c in range(len(copies_done))
        ]
        replay_buffer.add(
            self.joint(self._last_obs),
            self.joint(next_obs),
            self.joint(buffer_action),
            reward,
            copies_done,
            copy_infos,
        )
        self._last_obs = new_obs

    def train(self, gradient_steps: int, batch_size: int = 100) -> None:
        self.policy.set_training_mode(True)
        p, n = self.policy, self.n_agents
        self._update_learning_rate([p.optimizer, p.actor_optimizer])  # SB3's schedule
        d, a = self.observation_space.shape[0], self.action_space.shape[0]
        critic_losses, actor_losses = [], []
        for _ in range(gradient_steps):
            data = self.replay_buffer.sample(batch_size)
            x, u, x_next = data.observations, data.actions, data.next_observations
            with th.no_grad():
                u_next = p.actor_target(x_next.view(-1, d)).view(len(x), n * a)
            critic_loss, actor_loss = 0.0, 0.0
            live = data.live
            weight = live / live.sum(dim=0).clamp(min=1.0)  # each robot's mean over its live rows
            for i in range(n):
                with th.no_grad():
                    bootstrap = p.q(p.critic_target, x_next, u_next, i)
                    y = (
                        data.rewards[:, i : i + 1]
                        + (1 - data.dones[:, i : i + 1]) * self.gamma * bootstrap
                    )
                error = (p.q(p.critic, x, u, i) - y).pow(2).squeeze(1)
                critic_loss = critic_loss + (weight[:, i] * error).sum()
            p.optimizer.zero_grad()
            critic_loss.backward()
            p.optimizer.step()
            for i in range(n):
                mine = p.actor(x[:, i * d : (i + 1) * d])
                joint_u = th.cat([u[:, : i * a], mine, u[:, (i + 1) * a :]], dim=1)
                q_i = p.q(p.critic, x, joint_u, i).squeeze(1)
                actor_loss = actor_loss - (weight[:, i] * q_i).sum()
            p.actor_optimizer.zero_grad()
            actor_loss.backward()
            p.actor_optimizer.step()
            polyak_update(p.critic.parameters(), p.critic_target.parameters(), self.tau)
            polyak_update(p.actor.parameters(), p.actor_target.parameters(), self.tau)
            critic_losses.append(critic_loss.item() / n)
            actor_losses.append(actor_loss.item() / n)
        self._n_updates += gradient_steps
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/critic_loss", np.mean(critic_losses))
        self.logger.record("train/actor_loss", np.mean(actor_losses))

    def _get_torch_save_params(self) -> tuple[list[str], list[str]]:
        return ["policy", "policy.optimizer", "policy.actor_optimizer"], []
