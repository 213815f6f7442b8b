"""PettingZoo's module factories for a ParallelEnv class, so that an env module ends with
its two lines::

    raw_env = YourEnv
    env, parallel_env = pettingzoo_factories(raw_env)
"""

from collections.abc import Callable

from pettingzoo.utils.conversions import parallel_to_aec


def pettingzoo_factories(raw_env: type) -> tuple[Callable, Callable]:
    """``(env, parallel_env)``: the AEC version (through ``parallel_to_aec``) and the
    parallel one, each taking the class's keyword arguments."""

    def parallel_env(**kwargs):
        return raw_env(**kwargs)

    def env(**kwargs):
        return parallel_to_aec(raw_env(**kwargs))

    name = raw_env.metadata["name"]
    parallel_env.__doc__ = f"``{name}`` as a PettingZoo ParallelEnv: ``{raw_env.__name__}``."
    env.__doc__ = f"``{name}`` as a PettingZoo AEC env, through ``parallel_to_aec``."
    return env, parallel_env
