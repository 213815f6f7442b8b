"""Training callbacks SB3 does not have.

SB3 stops a run on a reward threshold, an episode count or a lack of improvement
(``stable_baselines3.common.callbacks``), not on elapsed time; a session on a shared machine
has a wall clock, so ``experiments.train --max-wall-time`` stops here and saves the model (and
an off-policy run's replay buffer) for ``-i`` to resume.
"""

import time

from stable_baselines3.common.callbacks import BaseCallback


class StopTrainingOnWallTime(BaseCallback):
    """Stop ``learn`` once ``max_seconds`` have passed since training started.

    :param max_seconds: the wall-clock limit in seconds, above 0
    """

    def __init__(self, max_seconds: float, verbose: int = 0):
        super().__init__(verbose)
        if max_seconds <= 0:
            raise ValueError(f"max_seconds must be above 0, got {max_seconds}")
        self.max_seconds = max_seconds
        self.started = 0.0
        self.reached = False

    def _on_training_start(self) -> None:
        self.started = time.monotonic()

    def _on_step(self) -> bool:
        self.reached = time.monotonic() - self.started >= self.max_seconds
        if self.reached and self.verbose:
            print(f"stopping at {self.num_timesteps} steps: {self.max_seconds} s have passed")
        return not self.reached
