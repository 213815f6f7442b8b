"""Custom SB3 feature extractors and policies, addressable by short name from the zoo configs."""

from experiments.policies.laser_cnn import LaserCNN

POLICY_CLASSES = {"LaserCNN": LaserCNN}
"""Short names resolved in configs (``policy``, ``features_extractor_class``, ...)."""
FEATURES_EXTRACTORS = {"LaserCNN": LaserCNN}
