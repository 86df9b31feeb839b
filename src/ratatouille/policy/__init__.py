"""The Ratatouille policy: config, encoder, the three action heads and checkpoints."""

from .checkpoint import CheckpointError, checkpoint_meta, load_policy, save_policy
from .config import PolicyConfig
from .heads import ContinuousActionHead, DiscreteActionHead, HeadOutput, HybridActionHead
from .model import RatatouillePolicy

__all__ = ["CheckpointError", "ContinuousActionHead", "DiscreteActionHead", "HeadOutput",
           "HybridActionHead", "PolicyConfig", "RatatouillePolicy", "checkpoint_meta",
           "load_policy", "save_policy"]
