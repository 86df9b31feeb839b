"""The Ratatouille policy: state encoder + action head."""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from ratatouille.core.state import PolicyState, StateBatch, collate_states
from .config import PolicyConfig
from .encoder import StateEncoder, init_weights
from .heads import HEAD_CLASSES, HeadOutput


class RatatouillePolicy(nn.Module):
    """Maps a state to H future (v, omega) actions.

    Parameters
    ----------
    config : PolicyConfig
    generator : torch.Generator, optional
        Source of the initial weights (a seeded generator gives a reproducible
        network, which the weight perturbation's fresh networks rely on).
    """

    def __init__(self, config: PolicyConfig, generator: torch.Generator | None = None):
        super().__init__()
        self.config = config
        self.encoder = StateEncoder(config)
        self.head = HEAD_CLASSES[config.head](config)
        init_weights(self, generator)
        # Output layers start small so initial chunks sit mid-range and logits near uniform.
        last = self.head.net[-1]
        nn.init.orthogonal_(last.weight, gain=0.01, generator=generator)

    def forward(self, states: StateBatch, skip_padded: bool = True) -> HeadOutput:
        return self.head(self.encoder(states, skip_padded))

    def loss(self, states: StateBatch, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """Training loss of the configured head; ``target`` (B, H, 2), ``mask`` (B, H)."""
        return self.head.loss(self(states), target, mask)

    @torch.inference_mode()
    def predict_action_chunk(self, states: StateBatch | PolicyState) -> torch.Tensor | np.ndarray:
        """Decode the action chunk (see :mod:`ratatouille.policy.heads` for the rule).

        Parameters
        ----------
        states : StateBatch or PolicyState
            A batch, or one state (validated against the config first).

        Returns
        -------
        torch.Tensor (B, H, 2) for a batch, numpy.ndarray (H, 2) for one state.
        """
        if isinstance(states, PolicyState):
            states.validate(self.config.state)
            return self.predict_action_chunk(collate_states([states]))[0].cpu().numpy()
        # No dropout or batch norm anywhere, so train/eval mode does not change outputs
        # and is deliberately not toggled here (toggling costs ~0.5 ms per call).
        return self(states).decode()
