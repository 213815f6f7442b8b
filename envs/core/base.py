"""The base class of the multi-robot envs: the constructor every study shares.

A study's env subclasses :class:`StudyParallelEnv`, sets ``metadata`` (with
:func:`parallel_metadata`), ``params_class``, ``outcomes`` and ``metrics``, and builds
its world from ``self.params`` in :meth:`~StudyParallelEnv.setup`. The constructor's
arguments are the same for every env:

- ``render_mode``: None, ``"rgb_array"`` (``render()`` returns a frame) or ``"human"``
  (a pygame window refreshed every step at ``metadata["render_fps"]``);
- ``record_trajectories``: put each robot's path and the episode's arena (``scene``) in
  its final ``info``, for figures;
- ``max_cycles``: PettingZoo's name for the episode length in steps;
- the fields of ``params_class`` as keyword arguments, checked by name.

Every env's ``step`` is :meth:`StudyParallelEnv.step`, which calls the study's four
hooks in this order, each given ``live``, the indices of the robots acting this step
(in ``self.agents`` order):

- ``_move(live, actions)``: the physics or motion of one step under the robots' actions;
- ``_reward(live)``: each acting robot's reward, the paper's equations named there;
- ``_outcomes(live)``: per acting robot, how its episode ended this step (one of
  ``outcomes``), or None;
- ``_observe(live)``: the acting robots' observations (the rows of ``live``), also
  what ``reset`` returns for every robot.

:meth:`~StudyParallelEnv.end_step` then ends the episodes that ended. A hook may keep
what a later hook of the same step reads (the lasers the reward and the observation
share) on ``self``.
"""

from dataclasses import asdict

from gymnasium.utils import EzPickle
from pettingzoo import ParallelEnv

from envs.core.params import params_from_arguments
from envs.core.render import HumanWindow


def parallel_metadata(name: str, render_fps: int) -> dict:
    """PettingZoo's ``metadata`` of a multi-robot env named ``name``."""
    return {
        "name": name,
        "render_modes": ["human", "rgb_array"],
        "is_parallelizable": True,
        "render_fps": render_fps,
    }


class StudyParallelEnv(ParallelEnv, EzPickle):
    """A PettingZoo ParallelEnv built from a parameters dataclass (module docstring).

    :param render_mode: None, ``"rgb_array"`` or ``"human"``.
    :param record_trajectories: put paths and the arena in the final ``info``.
    :param max_cycles: PettingZoo's name for the episode length in steps.
    :param kwargs: the fields of ``params_class``.
    """

    params_class: type
    outcomes: tuple[str, ...]
    truncations: tuple[str, ...] = ("timeout",)
    """The outcomes that truncate a robot's episode (the others terminate it)."""
    metrics: tuple
    step_seconds: float | None = None
    """The step [s] of an env whose length is a time (``max_time``), else None."""

    def __init__(
        self,
        render_mode: str | None = None,
        record_trajectories: bool = False,
        max_cycles: int | None = None,
        **kwargs,
    ) -> None:
        EzPickle.__init__(
            self, render_mode=render_mode, record_trajectories=record_trajectories,
            max_cycles=max_cycles, **kwargs,
        )  # fmt: skip
        meta = self.metadata
        self.params = params_from_arguments(
            self.params_class, meta["name"], kwargs, render_mode, meta["render_modes"],
            max_cycles, dt=self.step_seconds,
        )  # fmt: skip
        self.render_mode, self.record_trajectories = render_mode, record_trajectories
        self.window = HumanWindow(meta["name"], meta["render_fps"])
        self.agents: list[str] = []
        self._was_reset = False
        self.setup()
        self.agent_index = {a: i for i, a in enumerate(self.possible_agents)}
        """The index of each robot's name in ``possible_agents``."""

    def setup(self) -> None:
        """Build the env's world, spaces and state from ``self.params``."""
        raise NotImplementedError

    def close(self) -> None:
        self.window.close()

    def step(self, actions: dict):
        """PettingZoo's step: the four hooks of the module docstring, then ``end_step``.

        :param actions: an action for every robot in ``self.agents``.
        """
        if not self._was_reset:
            raise RuntimeError(f"{self.metadata['name']}: call reset() before step()")
        if not self.agents:  # the episode is over: PettingZoo's empty step
            return {}, {}, {}, {}, {}
        names = self.agents
        try:
            acts = [actions[a] for a in names]
        except KeyError as exc:
            raise KeyError(f"no action given for active agent {exc}") from None
        live = [self.agent_index[a] for a in names]
        self._move(live, acts)
        rewards = self._reward(live)
        outcomes = self._outcomes(live)
        return self.end_step(names, live, self._observe(live), rewards, outcomes)

    def _move(self, live: list[int], actions: list) -> None:
        """One step of the physics or motion of the robots ``live`` under ``actions``."""
        raise NotImplementedError

    def _reward(self, live: list[int]):
        """The robots' ``live`` rewards of this step (one per robot, in order)."""
        raise NotImplementedError

    def _outcomes(self, live: list[int]) -> list[str | None]:
        """Per robot of ``live``: its episode's outcome if it ended this step, else None."""
        raise NotImplementedError

    def _observe(self, live: list[int]):
        """The observations of the robots ``live`` (rows in order)."""
        raise NotImplementedError

    def end_step(self, names: list[str], indices, obs, rewards, outcomes: list[str | None]):
        """The step's PettingZoo return for the robots ``names`` that acted, and the end of
        the episodes that ended: each of those robots gets ``_final_info(index, outcome)``
        and leaves ``self.agents``; an outcome in ``truncations`` is a truncation, any
        other a termination. The one hook every env shares for outcomes.

        :param names: the robots that acted this step, in order.
        :param indices: their indices, as ``_final_info`` takes them.
        :param obs: their observations (rows in ``names`` order).
        :param rewards: their rewards.
        :param outcomes: per robot, its outcome if its episode ended this step, else None.
        """
        infos, terms, truncs = {}, {}, {}
        for name, i, outcome in zip(names, indices, outcomes, strict=True):
            infos[name] = {} if outcome is None else self._final_info(i, outcome)
            truncs[name] = outcome in self.truncations
            terms[name] = outcome is not None and not truncs[name]
        self.agents = [a for a, o in zip(names, outcomes, strict=True) if o is None]
        if self.render_mode == "human":
            self.render()
        return (
            dict(zip(names, obs, strict=True)),
            dict(zip(names, [float(r) for r in rewards], strict=True)),
            terms,
            truncs,
            infos,
        )

    def describe(self) -> dict:
        """The parameters in force, for configs and result files."""
        return asdict(self.params)
