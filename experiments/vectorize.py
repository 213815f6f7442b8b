"""The one way from a registered env to an SB3 VecEnv.

Single-robot Gymnasium envs go through SB3's own ``make_vec_env`` (a
``Monitor`` per copy, ``<rank>.monitor.csv`` files). Multi-robot PettingZoo
envs go PettingZoo -> SuperSuit -> SB3 with parameter sharing: every robot
is one slot of the VecEnv and all slots feed one policy. SuperSuit 3.11.0
needs five thin fixes, each below where it applies:

- ``black_death_v3`` ends an episode only when every agent is terminated
  *and* truncated (fixed upstream in Farama-Foundation/SuperSuit PR #265,
  not yet released), so it runs one step late, and it hides each agent's own
  end from the learner. :class:`PerAgentBlackDeath` reports each robot's end
  in its own slot and pads the slot until the episode ends.
- SuperSuit never sets ``TimeLimit.truncated``, so SB3 would treat timeouts
  as terminal; :class:`SeededSB3VecEnv` sets it.
- ``ConcatVecEnv`` has no ``seed()`` (SB3 calls it when given a seed);
  :class:`SeededSB3VecEnv` passes the seed to the next ``reset``.
- ``render_mode`` was lost on the way to SB3 (gymnasium's VectorEnv has no
  ``get_attr``); :class:`SeededSB3VecEnv` answers it.
- VecMonitor counts every ``done`` as an episode, padding included;
  :class:`AgentVecMonitor` counts the robots' episodes only.

Env copies are rebuilt from constructor arguments (EzPickle), so seeding an
env before vectorizing does nothing: pass ``seed`` here. With ``num_cpus``
>= 2 the caller needs an ``if __name__ == "__main__"`` guard and must
``close()`` the VecEnv, or the process hangs at exit.
"""

import time
from pathlib import Path

import gymnasium
import numpy as np
import supersuit as ss
from pettingzoo import ParallelEnv
from stable_baselines3.common.env_util import make_vec_env as sb3_make_vec_env
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecEnv, VecMonitor
from supersuit.multiagent_wrappers.black_death import black_death_par
from supersuit.vector.concat_vec_env import ConcatVecEnv
from supersuit.vector.markov_vector_wrapper import MarkovVectorEnv
from supersuit.vector.sb3_vector_wrapper import SB3VecEnvWrapper
from supersuit.vector.vector_constructors import vec_env_args

import envs

PADDING = "padding"
"""Info key marking a slot whose robot already finished its episode."""


class PerAgentBlackDeath(black_death_par):
    """Black death that keeps each robot's own termination and truncation.

    The step a robot ends, its slot gets that robot's true flags (its last
    observation in ``info["terminal_observation"]``, a zero observation as
    the next one); afterwards the slot is padding: zero observation, zero
    reward, not done, until the whole episode ends, when it is terminated.
    """

    def __init__(self, env) -> None:
        super().__init__(env)
        self._zeros = {a: np.zeros_like(env.observation_space(a).low) for a in env.possible_agents}

    def step(self, actions: dict):
        live = self.env.agents[:]
        obss, rews, terms, truncs, infos = self.env.step({a: actions[a] for a in live})
        episode_over = not self.env.agents
        obs_out, rew_out, term_out, trunc_out, info_out = {}, {}, {}, {}, {}
        for agent in self.possible_agents:
            if agent in obss:
                ended = terms[agent] or truncs[agent]
                info = infos.get(agent, {})
                if ended:
                    info = {**info, "agent": agent}
                if ended and not episode_over:
                    info = {**info, "terminal_observation": obss[agent]}
                    obs_out[agent] = np.zeros_like(obss[agent])
                else:
                    obs_out[agent] = obss[agent]
                rew_out[agent], info_out[agent] = rews[agent], info
                term_out[agent], trunc_out[agent] = terms[agent], truncs[agent]
            else:
                obs_out[agent] = self._zeros[agent].copy()
                rew_out[agent], info_out[agent] = 0.0, {PADDING: True}
                term_out[agent], trunc_out[agent] = episode_over, False
        return obs_out, rew_out, term_out, trunc_out, info_out


class BoxMarkovVectorEnv(MarkovVectorEnv):
    """SuperSuit's MarkovVectorEnv with a direct path for Box observations and array actions.

    gymnasium's ``iterate`` / ``concatenate`` dispatch and allocate an empty batch on every
    step, and the step's dict handling is generic: for Box observations this class stacks
    the robots' arrays and builds the flags in one pass, with SuperSuit's semantics (the
    padding of black death, ``terminal_observation``, the reset when every slot is done).
    ``make bench`` measures what is left against a zero-cost env (the PPO ceiling).
    """

    def __init__(self, par_env, black_death: bool = False) -> None:
        super().__init__(par_env, black_death)
        self._box = isinstance(self.observation_space, gymnasium.spaces.Box)
        self._agents = list(par_env.possible_agents)

    def concat_obs(self, obs_dict):
        if not self._box:
            return super().concat_obs(obs_dict)
        try:  # np.array: a quarter of np.stack's time on a few small arrays of one shape
            return np.array([obs_dict[a] for a in self._agents])
        except KeyError:
            return super().concat_obs(obs_dict)  # SuperSuit's own error message

    def step(self, actions):
        if not self._box:
            return super().step(actions)
        agents, live = self._agents, self.par_env.agents
        if len(live) == len(agents):
            act_dict = dict(zip(agents, actions, strict=True))
        else:
            alive = set(live)
            act_dict = {a: actions[i] for i, a in enumerate(agents) if a in alive}
        observations, rewards, terms, truncs, infos = self.par_env.step(act_dict)
        env_done = all(t or tr for t, tr in zip(terms.values(), truncs.values(), strict=True))
        if env_done:
            for agent, obs in observations.items():
                infos[agent]["terminal_observation"] = obs
        n = len(agents)
        rews = np.fromiter((rewards.get(a, 0) for a in agents), dtype=np.float32, count=n)
        tms = np.fromiter((terms.get(a, False) for a in agents), dtype=np.uint8, count=n)
        tcs = np.fromiter((truncs.get(a, False) for a in agents), dtype=np.uint8, count=n)
        infs = [infos.get(a, {}) for a in agents]
        if env_done:
            observations, reset_infs = self.reset()
            infs = [{**inf, **more} for inf, more in zip(infs, reset_infs, strict=True)]
        else:
            observations = self.concat_obs(observations)
        return observations, rews, tms, tcs, infs


class BoxConcatVecEnv(ConcatVecEnv):
    """SuperSuit's ConcatVecEnv (one process) slicing and concatenating plain arrays when
    every part is a :class:`BoxMarkovVectorEnv` of Box observations; otherwise SuperSuit's."""

    def __init__(self, vec_env_fns, obs_space=None, act_space=None) -> None:
        super().__init__(vec_env_fns, obs_space, act_space)
        self._fast = all(isinstance(v, BoxMarkovVectorEnv) and v._box for v in self.vec_envs)

    def concat_obs(self, observations):
        return np.concatenate(observations) if self._fast else super().concat_obs(observations)

    def step(self, actions):
        if not self._fast:
            return super().step(actions)
        actions, parts, start = np.asarray(actions), [], 0
        for venv in self.vec_envs:
            parts.append(venv.step(actions[start : start + venv.num_envs]))
            start += venv.num_envs
        observations, rewards, terms, truncs, infos = zip(*parts, strict=True)
        return (
            np.concatenate(observations), np.concatenate(rewards), np.concatenate(terms),
            np.concatenate(truncs), [info for part in infos for info in part],
        )  # fmt: skip


class SeededSB3VecEnv(SB3VecEnvWrapper):
    """SuperSuit's SB3 adapter with ``seed()`` and ``TimeLimit.truncated``."""

    def __init__(self, venv) -> None:
        super().__init__(venv)
        self._next_seed: int | None = None
        self._next_options: dict | None = None

    def set_options(self, options: dict | list | None = None) -> None:
        # SB3's VecEnv API: options for the next reset (SuperSuit's venv has no set_options)
        self._next_options = options

    def seed(self, seed: int | None = None) -> list[int | None]:
        self._next_seed = seed
        return [None if seed is None else seed + i for i in range(self.num_envs)]

    def reset(self, seed: int | None = None, options: dict | None = None) -> np.ndarray:
        if seed is not None:
            self._next_seed = seed
        options = options if options is not None else self._next_options
        observations, self.reset_infos = self.venv.reset(seed=self._next_seed, options=options)
        self._next_seed, self._next_options = None, None
        return observations

    def get_attr(self, attr_name: str, indices=None) -> list:
        # gymnasium's VectorEnv (under ConcatVecEnv) has no get_attr, so SuperSuit's own
        # raises AttributeError: read the attribute off each slot's PettingZoo env instead
        if attr_name == "render_mode":
            return [self.render_mode] * self.num_envs
        vec_envs = getattr(self.venv, "vec_envs", None)
        if vec_envs is None:
            raise AttributeError(f"get_attr({attr_name!r}): the envs run in worker processes")
        slots = [markov for markov in vec_envs for _ in range(markov.num_envs)]
        return [getattr(slots[i].par_env.unwrapped, attr_name) for i in self._get_indices(indices)]

    def has_attr(self, attr_name: str) -> bool:
        try:
            self.get_attr(attr_name)
        except AttributeError:
            return False
        return True

    def env_method(self, method_name: str, *args, indices=None, **kwargs) -> list:
        """SB3's ``env_method`` for ``action_masks`` (sb3-contrib's MaskablePPO): each
        slot's robot's mask, all True on a padded slot (its action is ignored)."""
        if method_name != "action_masks":
            raise NotImplementedError(f"env_method({method_name!r}): only action_masks")
        vec_envs = getattr(self.venv, "vec_envs", None)
        if vec_envs is None:
            raise AttributeError("env_method('action_masks'): the envs run in worker processes")
        masks = []
        for markov in vec_envs:
            par = markov.par_env.unwrapped
            live = par.action_masks(*args, **kwargs)
            for agent in par.possible_agents:
                n = par.action_space(agent).n
                masks.append(live[agent] if agent in live else np.ones(n, dtype=bool))
        return [masks[i] for i in self._get_indices(indices)]

    def step_wait(self):
        observations, rewards, terminations, truncations, infos = self.venv.step_wait()
        for info, term, trunc in zip(infos, terminations, truncations, strict=True):
            info["TimeLimit.truncated"] = bool(trunc and not term)
        return observations, rewards, (terminations | truncations).astype(bool), infos


class AgentVecMonitor(VecMonitor):
    """VecMonitor that logs each robot's episode, skips padding slots and records the env
    copy each robot belongs to (column ``copy``), so that the rows of one team episode can
    be found (``experiments.figures.team_rows``).

    :param venv: the parameter-shared VecEnv, ``n_robots`` slots a copy.
    :param n_robots: robots of one env copy.
    :param filename: the monitor CSV, or None.
    :param info_keywords: final-``info`` keys recorded.
    """

    def __init__(self, venv, n_robots: int, filename=None, info_keywords: tuple = ()) -> None:
        super().__init__(venv, filename=filename, info_keywords=(*info_keywords, "copy"))
        self.n_robots = n_robots

    def step_wait(self):
        obs, rewards, dones, infos = self.venv.step_wait()
        padding = np.fromiter((PADDING in info for info in infos), dtype=bool, count=len(infos))
        self.episode_returns += rewards
        self.episode_lengths += ~padding
        new_infos = list(infos)
        for i in np.flatnonzero(dones):
            if not padding[i]:
                episode = {
                    "r": round(float(self.episode_returns[i]), 6),
                    "l": int(self.episode_lengths[i]),
                    "t": round(time.time() - self.t_start, 6),
                }
                for key in self.info_keywords:
                    episode[key] = infos[i].get(key)
                episode["copy"] = int(i // self.n_robots)
                new_infos[i] = {**infos[i], "episode": episode}
                self.episode_count += 1
                if self.results_writer:
                    self.results_writer.write_row(episode)
            self.episode_returns[i] = 0
            self.episode_lengths[i] = 0
        return obs, rewards, dones, new_infos


def make_parallel_env(env_id: str, env_kwargs: dict | None = None) -> ParallelEnv:
    """The raw PettingZoo env; raises ``ValueError`` naming a bad name or argument."""
    return envs.make(env_id, **(env_kwargs or {}))


def monitor_keys(env_id: str) -> tuple[str, ...]:
    """Final-``info`` keys the monitor files record beside reward and length: the outcome,
    every key the env's metrics read, and (multi-robot) the robot's name."""
    keys = ["outcome", *dict.fromkeys(m.key for m in envs.env_class(env_id).metrics if m.key)]
    return (*keys, "agent") if envs.is_multi_agent(env_id) else tuple(keys)


def make_vec_env(
    env_id: str,
    env_kwargs: dict | None = None,
    n_envs: int = 1,
    seed: int | None = None,
    num_cpus: int = 0,
    monitor_dir: str | Path | None = None,
) -> VecEnv:
    """An SB3 VecEnv of ``n_envs`` env copies (times the robots of a multi-robot env).

    :param env_id: registered env name, e.g. ``multi_robot_navigation_v0``.
    :param env_kwargs: the env's constructor arguments.
    :param n_envs: copies of the env (the thesis trains on 20).
    :param seed: copy k is reset with ``seed + k`` at the first reset; None leaves it random.
    :param num_cpus: worker processes (0 or 1: all copies in this process).
    :param monitor_dir: folder of the monitor CSVs (one row per robot episode), or None.
    """
    if n_envs < 1:
        raise ValueError(f"n_envs={n_envs} must be at least 1")
    if not envs.is_multi_agent(env_id):
        env_kwargs = env_kwargs or {}
        envs.make(env_id, **env_kwargs).close()  # bad arguments fail here, by name
        return sb3_make_vec_env(
            env_id,
            n_envs=n_envs,
            seed=seed,
            env_kwargs=env_kwargs,
            monitor_dir=None if monitor_dir is None else str(monitor_dir),
            monitor_kwargs={"info_keywords": monitor_keys(env_id)},
            vec_env_cls=SubprocVecEnv if num_cpus > 1 else DummyVecEnv,
        )
    return share_parameters(
        make_parallel_env(env_id, env_kwargs), n_envs, seed, num_cpus, monitor_dir,
        monitor_keys(env_id),
    )  # fmt: skip


def share_parameters(
    env: ParallelEnv,
    n_envs: int = 1,
    seed: int | None = None,
    num_cpus: int = 0,
    monitor_dir: str | Path | None = None,
    info_keywords: tuple[str, ...] = (),
) -> VecEnv:
    """Any PettingZoo ParallelEnv as a parameter-shared SB3 VecEnv (SuperSuit and our fixes).

    :param env: the env (copies are rebuilt from it, EzPickle).
    :param n_envs: copies of the env.
    :param seed: copy k is reset with ``seed + k`` at the first reset.
    :param num_cpus: worker processes.
    :param monitor_dir: folder of the monitor CSV, or None.
    :param info_keywords: final-``info`` keys the monitor records.
    """
    markov = BoxMarkovVectorEnv(PerAgentBlackDeath(env), black_death=True)
    if num_cpus <= 1:
        concat = BoxConcatVecEnv(*vec_env_args(markov, n_envs))
    else:
        concat = ss.concat_vec_envs_v1(markov, n_envs, num_cpus=num_cpus, base_class="gymnasium")
    monitor_file = None if monitor_dir is None else str(Path(monitor_dir) / "monitor.csv")
    venv = AgentVecMonitor(
        SeededSB3VecEnv(concat), len(env.possible_agents), monitor_file, info_keywords
    )
    if seed is not None:
        venv.seed(seed)
    return venv
