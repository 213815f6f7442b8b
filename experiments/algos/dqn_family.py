"""Seed 002's value-based learners, each a small extension of SB3's DQN.

- :class:`DoubleDQN`: van Hasselt's target, the online network choosing the next action
  and the target network valuing it: ``y = r + gamma Q_target(s', argmax_a Q(s', a))``.
- :class:`HorizonReplayBuffer`: "horizon learning", a batch made of runs of consecutive
  transitions from random starts instead of independent samples; a run never crosses the
  end of an episode (nor the buffer's write position).
- :class:`MessageDDQN`: Double DQN for a ``MultiDiscrete([motions, symbols])`` action, one
  Q head per part on a shared trunk: the motion head and the message head each learn the
  double target from the same transitions and rewards, and act greedily per head.

SB3's ``DQN.train`` computes its target inline, so :meth:`DoubleDQN.train` restates that
loop (same replay, loss, clipping and logging) with the target of :func:`double_q_target`.
"""

import inspect
from typing import Any

import numpy as np
import torch as th
import torch.nn.functional as F
from gymnasium import spaces
from stable_baselines3 import DQN
from stable_baselines3.common.buffers import ReplayBuffer
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm
from stable_baselines3.common.type_aliases import ReplayBufferSamples
from stable_baselines3.dqn.policies import DQNPolicy, QNetwork

from experiments.policies.dueling import DuelingHead

LOSSES = {"huber": F.smooth_l1_loss, "mse": F.mse_loss}
DQN_DEFAULTS = {
    name: p.default
    for name, p in inspect.signature(DQN.__init__).parameters.items()
    if p.default is not inspect.Parameter.empty and name != "_init_setup_model"
}
"""SB3 DQN's keyword defaults, read from its signature."""
DQN_ONLY = (
    "exploration_fraction", "exploration_initial_eps", "exploration_final_eps",
    "target_update_interval", "max_grad_norm",
)  # fmt: skip
"""DQN's own arguments, which OffPolicyAlgorithm does not take."""


def double_q_target(
    q_online_next: th.Tensor, q_target_next: th.Tensor, rewards, dones, discounts
) -> th.Tensor:
    """``r + (1 - done) gamma Q_target(s', argmax_a Q_online(s', a))``, shape (batch, 1)."""
    best = q_online_next.argmax(dim=1, keepdim=True)
    return rewards + (1 - dones) * discounts * th.gather(q_target_next, 1, best)


class HeldExploration:
    """Temporally extended epsilon-greedy (after Dabney et al. 2021), for DQN classes.

    An env slot that explores draws a random action and holds it for ``n`` steps, ``n``
    uniform in 1..``exploration_hold``; a slot not holding acts greedily, or starts a new
    hold with the probability of SB3's epsilon schedule. ``exploration_hold=1`` is SB3's own
    epsilon-greedy, unchanged. Held actions matter where one action changes little, as
    seed 002's wheel-speed increments (0.001 m/s a tick).

    :param exploration_hold: the longest hold [steps] (1: plain epsilon-greedy).
    """

    def _init_hold(self, exploration_hold: int) -> None:
        if int(exploration_hold) != exploration_hold or exploration_hold < 1:
            raise ValueError(f"exploration_hold={exploration_hold} must be an integer >= 1")
        self.exploration_hold = int(exploration_hold)
        self._hold_left = self._held = None

    def _excluded_save_params(self) -> list[str]:
        # the holds in progress belong to the run that drew them, not to the saved agent
        return [*super()._excluded_save_params(), "_hold_left", "_held"]

    def predict(self, observation, state=None, episode_start=None, deterministic=False):
        if (
            deterministic
            or self.exploration_hold == 1
            or not self.policy.is_vectorized_observation(observation)
        ):
            return super().predict(observation, state, episode_start, deterministic)
        greedy, state = self.policy.predict(observation, state, episode_start, True)
        n = len(greedy)
        if self._hold_left is None or len(self._hold_left) != n:
            self._hold_left, self._held = np.zeros(n, dtype=int), np.array(greedy)
        start = (self._hold_left == 0) & (np.random.rand(n) < self.exploration_rate)
        for k in np.flatnonzero(start):
            self._held[k] = self.action_space.sample()
            self._hold_left[k] = np.random.randint(1, self.exploration_hold + 1)
        holding = self._hold_left > 0
        action = np.where(holding.reshape((n,) + (1,) * (greedy.ndim - 1)), self._held, greedy)
        self._hold_left[holding] -= 1
        return action, state


class DoubleDQN(HeldExploration, DQN):
    """SB3's DQN with the double-Q target (van Hasselt et al. 2016).

    :param loss: ``"huber"`` (SB3's DQN) or ``"mse"`` (seed 002's).
    :param exploration_hold: see :class:`HeldExploration` (1: SB3's epsilon-greedy).
    :param kwargs: SB3 DQN's arguments.
    """

    def __init__(self, *args, loss: str = "huber", exploration_hold: int = 1, **kwargs) -> None:
        if loss not in LOSSES:
            raise ValueError(f"loss={loss!r} must be one of {sorted(LOSSES)}")
        self.loss = loss
        self._init_hold(exploration_hold)
        super().__init__(*args, **kwargs)

    def targets(self, replay_data: ReplayBufferSamples) -> th.Tensor:
        """The TD targets of a batch, shape (batch, 1)."""
        discounts = replay_data.discounts if replay_data.discounts is not None else self.gamma
        with th.no_grad():
            return double_q_target(
                self.q_net(replay_data.next_observations),
                self.q_net_target(replay_data.next_observations),
                replay_data.rewards, replay_data.dones, discounts,
            )  # fmt: skip

    def td_loss(self, replay_data: ReplayBufferSamples) -> th.Tensor:
        current = th.gather(self.q_net(replay_data.observations), 1, replay_data.actions.long())
        return LOSSES[self.loss](current, self.targets(replay_data))

    def train(self, gradient_steps: int, batch_size: int = 100) -> None:
        self.policy.set_training_mode(True)
        self._update_learning_rate(self.policy.optimizer)
        losses = []
        for _ in range(gradient_steps):
            replay_data = self.replay_buffer.sample(batch_size, env=self._vec_normalize_env)
            loss = self.td_loss(replay_data)
            losses.append(loss.item())
            self.policy.optimizer.zero_grad()
            loss.backward()
            th.nn.utils.clip_grad_norm_(self.policy.parameters(), self.max_grad_norm)
            self.policy.optimizer.step()
        self._n_updates += gradient_steps
        self.logger.record("train/n_updates", self._n_updates, exclude="tensorboard")
        self.logger.record("train/loss", np.mean(losses))


class HorizonReplayBuffer(ReplayBuffer):
    """A replay buffer whose batches are runs of ``horizon`` consecutive transitions.

    A run starts at a random stored transition of a random env slot and follows that
    slot forward in time; it stops after a transition that ended an episode and before
    the buffer's write position, so a run may be shorter and then another run fills the
    batch. Each transition is still learned from on its own (the losses are not chained).

    :param horizon: transitions per run (seed 002 does not give it; 10 is our choice).
    :param kwargs: SB3 ReplayBuffer's arguments.
    """

    def __init__(self, *args, horizon: int = 10, **kwargs) -> None:
        if kwargs.get("optimize_memory_usage"):
            raise ValueError("HorizonReplayBuffer does not support optimize_memory_usage")
        super().__init__(*args, **kwargs)
        if horizon < 1:
            raise ValueError(f"horizon={horizon} must be at least 1")
        self.horizon = horizon

    def runs(self, batch_size: int) -> list[tuple[int, np.ndarray]]:
        """Runs ``(env slot, time indices)`` holding at least ``batch_size`` transitions."""
        upper = self.buffer_size if self.full else self.pos
        runs, total = [], 0
        while total < batch_size:
            start = np.random.randint(0, upper)
            slot = np.random.randint(0, self.n_envs)
            run = [start]
            for k in range(1, self.horizon):
                t = (start + k) % self.buffer_size
                if self.dones[run[-1], slot] or t == self.pos or (not self.full and t >= upper):
                    break
                run.append(t)
            runs.append((slot, np.array(run)))
            total += len(run)
        return runs

    def sample(self, batch_size: int, env=None) -> ReplayBufferSamples:
        runs = self.runs(batch_size)
        times = np.concatenate([t for _, t in runs])[:batch_size]
        slots = np.concatenate([np.full(len(t), s) for s, t in runs])[:batch_size]
        data = (
            self._normalize_obs(self.observations[times, slots, :], env),
            self.actions[times, slots, :],
            self._normalize_obs(self.next_observations[times, slots, :], env),
            (self.dones[times, slots] * (1 - self.timeouts[times, slots])).reshape(-1, 1),
            self._normalize_reward(self.rewards[times, slots].reshape(-1, 1), env),
        )
        return ReplayBufferSamples(*tuple(map(self.to_torch, data)))


class FactoredQNetwork(QNetwork):
    """One MLP trunk, one linear Q head per part of a ``MultiDiscrete`` action."""

    def __init__(self, observation_space, action_space: spaces.MultiDiscrete, *args, **kwargs):
        nvec = [int(n) for n in action_space.nvec]
        # SB3's MLP with sum(nvec) outputs is the shared trunk and every head's last layer
        super().__init__(observation_space, spaces.Discrete(sum(nvec)), *args, **kwargs)
        self.action_space = action_space
        self.nvec = nvec

    def heads(self, q_values: th.Tensor) -> list[th.Tensor]:
        """The per-part Q values of ``forward``'s output."""
        return list(th.split(q_values, self.nvec, dim=1))

    def _predict(self, observation, deterministic: bool = True) -> th.Tensor:
        return th.stack([h.argmax(dim=1) for h in self.heads(self(observation))], dim=1)


class FactoredDQNPolicy(DQNPolicy):
    """DQN policy with :class:`FactoredQNetwork` (MultiDiscrete actions)."""

    def make_q_net(self) -> FactoredQNetwork:
        net_args = self._update_features_extractor(self.net_args, features_extractor=None)
        return FactoredQNetwork(**net_args).to(self.device)


class FactoredDuelingDQNPolicy(FactoredDQNPolicy):
    """:class:`FactoredDQNPolicy` whose trunk feeds one V and each part's advantages (eq. 9
    of the dueling paper, per part: ``experiments/policies/dueling.py``)."""

    def make_q_net(self) -> FactoredQNetwork:
        q_net = super().make_q_net()
        q_net.q_net = DuelingHead(
            q_net.features_dim, q_net.nvec, q_net.net_arch, q_net.activation_fn
        ).to(self.device)
        return q_net


class MessageDDQN(DoubleDQN):
    """Double DQN with a motion head and a message head (seed 002's message policy).

    The env's action is ``MultiDiscrete([motions, symbols])``. Both heads share the trunk,
    the transitions and the rewards; each learns its own double target, and their losses
    are summed. Exploration draws both parts at random.

    :param kwargs: :class:`DoubleDQN`'s arguments (``exploration_hold`` holds both parts);
        ``policy`` is :class:`FactoredDQNPolicy` (``MlpPolicy``) or
        :class:`FactoredDuelingDQNPolicy` (``DuelingMlpPolicy``).
    """

    supported_action_spaces = (spaces.MultiDiscrete,)
    policy_aliases = {  # noqa: RUF012
        "MlpPolicy": FactoredDQNPolicy, "DuelingMlpPolicy": FactoredDuelingDQNPolicy,
    }  # fmt: skip

    def __init__(
        self, policy, env, loss: str = "huber", exploration_hold: int = 1, **kwargs: Any
    ) -> None:
        if loss not in LOSSES:
            raise ValueError(f"loss={loss!r} must be one of {sorted(LOSSES)}")
        self.loss = loss
        self._init_hold(exploration_hold)
        setup = kwargs.pop("_init_setup_model", True)
        # DQN.__init__ asserts a Discrete action space; this is its body, with its defaults
        # read from its signature so that they follow SB3's
        defaults = {**DQN_DEFAULTS, **kwargs}
        for key in DQN_ONLY:
            setattr(self, key, defaults.pop(key))
        OffPolicyAlgorithm.__init__(
            self, policy if policy != "MlpPolicy" else FactoredDQNPolicy, env,
            action_noise=None, sde_support=False,
            supported_action_spaces=self.supported_action_spaces, support_multi_env=True,
            **defaults,
        )  # fmt: skip
        self._n_calls = 0
        self.exploration_rate = 0.0
        if setup:
            self._setup_model()

    def td_loss(self, replay_data: ReplayBufferSamples) -> th.Tensor:
        discounts = replay_data.discounts if replay_data.discounts is not None else self.gamma
        net, target_net = self.q_net, self.q_net_target
        current = net.heads(net(replay_data.observations))
        with th.no_grad():
            online_next = net.heads(net(replay_data.next_observations))
            target_next = target_net.heads(target_net(replay_data.next_observations))
        loss = 0.0
        for k, q in enumerate(current):
            chosen = th.gather(q, 1, replay_data.actions[:, k : k + 1].long())
            y = double_q_target(
                online_next[k], target_next[k], replay_data.rewards, replay_data.dones, discounts
            )
            loss = loss + LOSSES[self.loss](chosen, y)
        return loss
