"""An RLlib env runner that counts sampled steps once per ``sample()`` (issue 19).

RLlib's ``MultiAgentEnvRunner._increase_sampled_metrics`` logs 2 counters, plus 4 per
robot, through ``MetricsLogger.log_value`` after every step of every env copy: 14 calls
a step with 3 robots, 18% of sampling time on the navigation env (cProfile of
``experiments.bench_rllib``'s sampling, ray 2.60). Upstream trimmed the single-agent
runner's per-step overhead (``validate``, ray-project/ray#61144), not this one.
:class:`CountOnceEnvRunner` adds up the same counts while it samples and logs each
counter once when ``sample()`` returns, so every metric it reports ends with the same
value; only the time series of the counts has one point per ``sample()``.
"""

from collections import Counter

from ray.rllib.env.multi_agent_env_runner import MultiAgentEnvRunner
from ray.rllib.utils.metrics import (
    NUM_AGENT_STEPS_SAMPLED,
    NUM_AGENT_STEPS_SAMPLED_LIFETIME,
    NUM_ENV_STEPS_SAMPLED,
    NUM_ENV_STEPS_SAMPLED_LIFETIME,
    NUM_EPISODES,
    NUM_EPISODES_LIFETIME,
    NUM_MODULE_STEPS_SAMPLED,
    NUM_MODULE_STEPS_SAMPLED_LIFETIME,
)


class CountOnceEnvRunner(MultiAgentEnvRunner):
    """``MultiAgentEnvRunner`` with its step counters summed in the runner and logged
    once per ``sample()``, under the keys and reductions RLlib's runner uses."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._pending: Counter = Counter()

    def _increase_sampled_metrics(self, num_steps, next_obs, episode) -> int:
        pending = self._pending
        pending[NUM_ENV_STEPS_SAMPLED] += num_steps
        if episode.is_done:
            pending[NUM_EPISODES] += 1
        for aid in next_obs:
            pending[(NUM_AGENT_STEPS_SAMPLED, str(aid))] += 1
            pending[(NUM_MODULE_STEPS_SAMPLED, episode.module_for(aid))] += 1
        return num_steps

    def sample(self, **kwargs):
        try:
            return super().sample(**kwargs)
        finally:
            self._log_pending()

    def _log_pending(self) -> None:
        """Log the counts summed since the last call, as RLlib's runner logs each step."""
        pending, self._pending = self._pending, Counter()
        log = self.metrics.log_value
        for key, lifetime in (
            (NUM_ENV_STEPS_SAMPLED, NUM_ENV_STEPS_SAMPLED_LIFETIME),
            (NUM_EPISODES, NUM_EPISODES_LIFETIME),
        ):
            if pending[key]:
                log(key, pending[key], reduce="sum")
                log(lifetime, pending[key], reduce="lifetime_sum",
                    with_throughput=key == NUM_ENV_STEPS_SAMPLED)  # fmt: skip
        for key, count in pending.items():
            if isinstance(key, tuple):
                name, who = key
                lifetime = {
                    NUM_AGENT_STEPS_SAMPLED: NUM_AGENT_STEPS_SAMPLED_LIFETIME,
                    NUM_MODULE_STEPS_SAMPLED: NUM_MODULE_STEPS_SAMPLED_LIFETIME,
                }[name]
                log((name, who), count, reduce="sum")
                log((lifetime, who), count, reduce="lifetime_sum")
