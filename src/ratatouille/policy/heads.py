"""Action heads. Every head returns the same :class:`HeadOutput`: K candidate
chunks (B, K, H, 2) of (v, omega) with a logit each, so decoding, the ROS action
chunk message and the plots treat all heads alike.

=============  ======  ===================================  =========================
head           K       candidate chunks                     loss
=============  ======  ===================================  =========================
hybrid         3^H     one per omega-bin sequence; each     -w_d log p_i
                       value squashed into its bin             + sum_j p_j ||A_j - a*||^2
continuous     1       the chunk, squashed into the limits  ||A - a*||^2 (MSE)
discrete       25      fixed grid 5 v x 5 omega, H = 1      -log p_i
=============  ======  ===================================  =========================

Decoding rule (:meth:`HeadOutput.decode`): the chunk of the most probable
candidate, i.e. hybrid = the continuous chunk of the most likely bin sequence,
discrete = the centre of the most likely bin, continuous = the chunk itself.

Targets may be masked at an episode's end (``mask`` (B, H) False). Masked steps
add nothing to the squared errors, and the hybrid head's likelihood is that of
the valid steps' bins: the log of the summed probability of every sequence that
agrees with them on the valid steps.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import nn

from .config import PolicyConfig
from .encoder import mlp


@dataclass
class HeadOutput:
    """Candidate action chunks and their logits."""

    logits: torch.Tensor   # (B, K)
    chunks: torch.Tensor   # (B, K, H, 2)

    @property
    def probs(self) -> torch.Tensor:
        return torch.softmax(self.logits, dim=-1)

    def decode(self) -> torch.Tensor:
        """The chunk (B, H, 2) of the most probable candidate."""
        best = self.logits.argmax(dim=-1)
        return self.chunks[torch.arange(len(best), device=best.device), best]


def omega_bin(omega: torch.Tensor, omega_max: float, bins: int) -> torch.Tensor:
    """Index of the equal omega bin (0 = the most negative) that each omega falls in, clamped."""
    width = 2.0 * omega_max / bins
    return torch.floor((omega + omega_max) / width).long().clamp(0, bins - 1)


def _masked_sq_error(chunks: torch.Tensor, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """Per-candidate ||A_j - a*||^2 over valid steps: (B, K)."""
    err = (chunks - target[:, None]).pow(2).sum(-1)       # (B, K, H)
    return (err * mask[:, None, :]).sum(-1)


class HybridActionHead(nn.Module):
    """omega split into ``omega_bins`` equal bins; one candidate per bin sequence."""

    def __init__(self, config: PolicyConfig):
        super().__init__()
        self.config = config
        h, nb = config.horizon, config.omega_bins
        seqs = torch.tensor(list(itertools.product(range(nb), repeat=h)), dtype=torch.int64)  # (K, H)
        width = 2.0 * config.omega_max / nb
        self.register_buffer("sequences", seqs, persistent=False)
        self.register_buffer("omega_low", -config.omega_max + width * seqs.float(), persistent=False)
        self.width = width
        self.num_candidates = nb ** h
        self.net = mlp([config.fusion_dim, config.head_hidden, config.head_hidden, self.num_candidates * (2 * h + 1)],
                       final_activation=False)

    def forward(self, z: torch.Tensor) -> HeadOutput:
        b, h, k = z.shape[0], self.config.horizon, self.num_candidates
        out = self.net(z).view(b, k, 2 * h + 1)
        raw = out[..., 1:].reshape(b, k, h, 2)
        v = self.config.v_max * torch.sigmoid(raw[..., 0])
        omega = self.omega_low + self.width * torch.sigmoid(raw[..., 1])
        return HeadOutput(out[..., 0], torch.stack([v, omega], dim=-1))

    def target_bins(self, target: torch.Tensor) -> torch.Tensor:
        """Omega bin (B, H) of each target step."""
        return omega_bin(target[..., 1], self.config.omega_max, self.config.omega_bins)

    def loss(self, out: HeadOutput, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        bins = self.target_bins(target)                                       # (B, H)
        agree = (self.sequences[None] == bins[:, None, :]) | ~mask[:, None, :]  # (B, K, H)
        compatible = agree.all(-1)
        logp = F.log_softmax(out.logits, dim=-1)
        nll = -torch.logsumexp(logp.masked_fill(~compatible, float("-inf")), dim=-1)
        mse = (out.probs * _masked_sq_error(out.chunks, target, mask)).sum(-1)
        return (self.config.discrete_weight * nll + mse).mean()


class ContinuousActionHead(nn.Module):
    """The 2H chunk: v = v_max sigmoid(.), omega = omega_max tanh(.)."""

    def __init__(self, config: PolicyConfig):
        super().__init__()
        self.config = config
        self.num_candidates = 1
        self.net = mlp([config.fusion_dim, config.head_hidden, config.head_hidden, 2 * config.horizon],
                       final_activation=False)

    def forward(self, z: torch.Tensor) -> HeadOutput:
        raw = self.net(z).view(z.shape[0], 1, self.config.horizon, 2)
        chunk = torch.stack([self.config.v_max * torch.sigmoid(raw[..., 0]),
                             self.config.omega_max * torch.tanh(raw[..., 1])], dim=-1)
        return HeadOutput(torch.zeros(z.shape[0], 1, device=z.device), chunk)

    def loss(self, out: HeadOutput, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        return _masked_sq_error(out.chunks, target, mask)[:, 0].mean()


class DiscreteActionHead(nn.Module):
    """A fixed grid of ``discrete_v_bins x discrete_omega_bins`` actions (H = 1)."""

    def __init__(self, config: PolicyConfig):
        super().__init__()
        self.config = config
        v = torch.linspace(0.0, config.v_max, config.discrete_v_bins)
        w = torch.linspace(-config.omega_max, config.omega_max, config.discrete_omega_bins)
        grid = torch.cartesian_prod(v, w)                                     # (K, 2), v-major
        self.register_buffer("v_centres", v, persistent=False)
        self.register_buffer("omega_centres", w, persistent=False)
        self.register_buffer("grid", grid, persistent=False)
        self.num_candidates = len(grid)
        self.net = mlp([config.fusion_dim, config.head_hidden, config.head_hidden, self.num_candidates],
                       final_activation=False)

    def forward(self, z: torch.Tensor) -> HeadOutput:
        logits = self.net(z)
        chunks = self.grid.view(1, -1, 1, 2).expand(z.shape[0], -1, 1, 2)
        return HeadOutput(logits, chunks)

    def target_class(self, target: torch.Tensor) -> torch.Tensor:
        """Index (B,) of the grid cell nearest to the first target action."""
        iv = (target[:, 0, 0, None] - self.v_centres).abs().argmin(-1)
        iw = (target[:, 0, 1, None] - self.omega_centres).abs().argmin(-1)
        return iv * len(self.omega_centres) + iw

    def loss(self, out: HeadOutput, target: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        return F.cross_entropy(out.logits, self.target_class(target))


HEAD_CLASSES = {"hybrid": HybridActionHead, "continuous": ContinuousActionHead,
                "discrete": DiscreteActionHead}
