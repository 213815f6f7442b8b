"""Custom SB3 feature extractors and policies, addressable by short name from the zoo configs."""

from experiments.policies.dueling import DuelingDQNPolicy
from experiments.policies.goal_frame import GoalFrameExtractor
from experiments.policies.grid_cnn import EgoGridCNN, GridCNN
from experiments.policies.idrl_policy import IDRLPolicy
from experiments.policies.laser_cnn import LaserCNN

POLICY_CLASSES = {
    "LaserCNN": LaserCNN, "GridCNN": GridCNN, "EgoGridCNN": EgoGridCNN, "IDRLPolicy": IDRLPolicy,
    "DuelingMlpPolicy": DuelingDQNPolicy, "GoalFrameExtractor": GoalFrameExtractor,
}  # fmt: skip
"""Short names resolved in configs (``policy``, ``features_extractor_class``, ...)."""
FEATURES_EXTRACTORS = {
    "LaserCNN": LaserCNN, "GridCNN": GridCNN, "EgoGridCNN": EgoGridCNN,
    "GoalFrameExtractor": GoalFrameExtractor,
}  # fmt: skip
