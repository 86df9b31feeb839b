"""Weight perturbation (paper, "Weight Perturbation"): shrink towards a fresh network.

Every ``perturb_period`` steps the trainer optionally resets the model to its
best checkpoint and then moves each parameter 100*a % of the way to a freshly
initialised network: ``w <- (1 - a) w + a w_fresh``.
"""

from __future__ import annotations

import torch
from torch import nn

from ratatouille.policy import PolicyConfig, RatatouillePolicy


def perturbation_alpha(step: int, alpha: float, decay: float, decay_start: int, period: int) -> float:
    """The perturbation size at ``step``: ``alpha`` until ``decay_start``, then x ``decay`` per period.

    With the paper's numbers (0.3, 0.9, 750k, 50k): 0.3 at 750k, 0.27 at 800k, 0.243 at 850k.
    """
    k = max(0, (step - decay_start) // period)
    return alpha * decay ** k


def fresh_network(config: PolicyConfig, seed: int) -> RatatouillePolicy:
    """A newly initialised network from its own seeded generator (global RNG untouched: the
    layers' default initialisation draws from it before the generator's values replace them)."""
    with torch.random.fork_rng(devices=[]):
        return RatatouillePolicy(config, torch.Generator().manual_seed(seed))


@torch.no_grad()
def perturb_weights(model: nn.Module, fresh: nn.Module, alpha: float) -> None:
    """In place: every parameter p <- (1 - alpha) p + alpha p_fresh."""
    fresh_params = dict(fresh.named_parameters())
    for name, p in model.named_parameters():
        p.copy_((1.0 - alpha) * p + alpha * fresh_params[name])


@torch.no_grad()
def periodic_perturbation(model: RatatouillePolicy, best_state: dict, step: int, *, alpha: float,
                          decay: float, decay_start: int, period: int, reset_to_best: bool,
                          seed: int) -> float:
    """The event run every ``period`` steps; returns the perturbation size used.

    Optionally restores ``best_state`` first, then perturbs towards a fresh network
    seeded by ``(seed, step)``, so every DDP rank and every resumed run draws the
    same one.
    """
    if reset_to_best:
        model.load_state_dict(best_state)
    a = perturbation_alpha(step, alpha, decay, decay_start, period)
    device = next(model.parameters()).device
    perturb_weights(model, fresh_network(model.config, seed * 1_000_003 + step).to(device), a)
    return a
