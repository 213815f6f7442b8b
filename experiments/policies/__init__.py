"""Custom SB3 feature extractors and policies, addressable by short name from the zoo configs."""

from experiments.policies.dueling import DuelingDQNPolicy
from experiments.policies.goal_frame import GoalFrameExtractor
from experiments.policies.grid_cnn import EgoGridCNN, GridCNN
from experiments.policies.idrl_policy import IDRLPolicy
from experiments.policies.laser_cnn import LaserCNN
from experiments.policies.sequence_lstm import SequenceLstmPolicy

POLICY_CLASSES = {
    "LaserCNN": LaserCNN, "GridCNN": GridCNN, "EgoGridCNN": EgoGridCNN, "IDRLPolicy": IDRLPolicy,
    "DuelingMlpPolicy": DuelingDQNPolicy, "GoalFrameExtractor": GoalFrameExtractor,
    "SequenceLstmPolicy": SequenceLstmPolicy,
}  # fmt: skip
"""Short names resolved in configs (``policy``, ``features_extractor_class``, ...)."""
FEATURES_EXTRACTORS = {
    "LaserCNN": LaserCNN, "GridCNN": GridCNN, "EgoGridCNN": EgoGridCNN,
    "GoalFrameExtractor": GoalFrameExtractor,
}  # fmt: skip
