"""sb3-contrib's ``MlpLstmPolicy`` with one LSTM call per minibatch instead of one per time step.

``RecurrentActorCriticPolicy._process_sequence`` (sb3-contrib 2.9) loops over the time steps in
Python whenever any ``episode_start`` of the minibatch is set, to reset the state there. Its
``RecurrentRolloutBuffer`` cuts every sequence at an episode start (``create_sequencers``), so
an episode can only start at a sequence's first step; with many robots per env copy nearly
every minibatch holds one, and the slow loop ran for 96% of RecurrentPPO's training time on
seed 001 (zoo_configs/ppo_lstm.yml). Resetting the initial state of the sequences that start an
episode and running the LSTM once over the whole sequence computes the same thing; the loop is
kept for a start anywhere later, which that buffer never produces.
"""

import torch as th
from sb3_contrib.common.recurrent.policies import RecurrentActorCriticPolicy
from torch import nn


class SequenceLstmPolicy(RecurrentActorCriticPolicy):
    """``MlpLstmPolicy`` whose sequences reset only at their first step run in one LSTM call."""

    @staticmethod
    def _process_sequence(
        features: th.Tensor,
        lstm_states: tuple[th.Tensor, th.Tensor],
        episode_starts: th.Tensor,
        lstm: nn.LSTM,
    ) -> tuple[th.Tensor, th.Tensor]:
        """The LSTM's output per step and its last state.

        :param features: ``(n_seq * length, features_dim)``, sequence by sequence.
        :param lstm_states: ``(h, c)``, each ``(layers, n_seq, hidden)``, before each sequence.
        :param episode_starts: ``(n_seq * length,)``, 1 where a robot's episode starts.
        :param lstm: the actor's or the critic's LSTM.
        """
        n_seq = lstm_states[0].shape[1]
        starts = episode_starts.reshape((n_seq, -1)).swapaxes(0, 1)
        if th.any(starts[1:] != 0.0):
            return RecurrentActorCriticPolicy._process_sequence(
                features, lstm_states, episode_starts, lstm
            )
        keep = (1.0 - starts[0]).view(1, n_seq, 1)
        sequence = features.reshape((n_seq, -1, lstm.input_size)).swapaxes(0, 1)
        output, states = lstm(sequence, (keep * lstm_states[0], keep * lstm_states[1]))
        return th.flatten(output.transpose(0, 1), start_dim=0, end_dim=1), states
