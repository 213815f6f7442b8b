"""Custom SB3 feature extractors and policies, addressable by name from the zoo configs."""

from experiments.policies.laser_cnn import LaserCNN

FEATURES_EXTRACTORS = {"LaserCNN": LaserCNN}
