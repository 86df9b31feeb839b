"""The DR-MPC-derived state encoder (docs/background.md, section 2, Ratatouille's sizes).

Pipeline, for a :class:`~ratatouille.core.state.StateBatch`:

1. A GRU (input 2, hidden 64) reads each human's history in time order; its
   output at the last valid step is the human's embedding. A second GRU reads
   the robot's own past positions the same way.
2. Multi-head self-attention among humans (8 heads) with a key padding mask,
   then robot -> human cross attention (2 heads): the robot embedding queries
   the humans. A learned "no human" token is always present as a key, so the
   attention is well defined with zero humans and padded humans change nothing.
3. Human-avoidance embedding: MLP of [robot embedding, attended humans] -> 128.
4. Path-tracking embedding: MLP 4P -> 64 -> 64 -> ``path_embed_dim`` (16 in
   Ratatouille, 128 in the ablation).
5. Fusion of [human-avoidance, path, past commands] -> ``fusion_dim`` (64).

With ``encoder: bev`` (the SCAND baseline, docs/scand.md) steps 1-3 are replaced: the
human-avoidance embedding is a small CNN over the bird's-eye view of the LiDAR
(:mod:`ratatouille.core.bev`), three stride-2 convolutions and a linear layer to
``human_embed_dim``. The robot's own history is not part of it: the BEV is the whole
human-avoidance state, as in SCAND. A batch without a ``bev`` gets one from its humans'
current positions by the 2-D ray cast (what the simulator and the dataset give).

Linear layers get orthogonal init with gain sqrt(2) and zero bias (DR-MPC); the
GRU and attention projections get gain 1, since their sigmoid/tanh/softmax
saturate sooner than a ReLU.
"""

from __future__ import annotations

import math

import numpy as np
import torch
from torch import nn

from ratatouille.core.state import StateBatch
from .config import PolicyConfig


def mlp(sizes: list[int], final_activation: bool = True) -> nn.Sequential:
    """Linear layers with LayerNorm + ReLU between them (and after the last if asked)."""
    layers: list[nn.Module] = []
    for i, (a, b) in enumerate(zip(sizes[:-1], sizes[1:])):
        layers.append(nn.Linear(a, b))
        if i < len(sizes) - 2 or final_activation:
            layers += [nn.LayerNorm(b), nn.ReLU()]
    return nn.Sequential(*layers)


def last_valid(seq: torch.Tensor, lengths: torch.Tensor) -> torch.Tensor:
    """``seq[i, lengths[i] - 1]`` for (B, T, D) outputs (index 0 where length is 0)."""
    idx = (lengths.clamp(min=1) - 1).view(-1, 1, 1).expand(-1, 1, seq.shape[-1])
    return seq.gather(1, idx).squeeze(1)


def bev_batch(s: StateBatch, config) -> torch.Tensor:
    """The batch's BEV (B, 1, rows, columns): its own, or one cast from its humans' positions."""
    if s.bev is not None:
        return s.bev
    from ratatouille.core.bev import bev_from_discs, newest_positions

    humans, lengths = s.humans.detach().cpu().numpy(), s.human_len.detach().cpu().numpy()
    images = [bev_from_discs(newest_positions(humans[i], lengths[i]), config) for i in range(len(humans))]
    return torch.from_numpy(np.stack(images)).to(s.path.device)


class BevCNN(nn.Module):
    """The BEV (B, 1, rows, columns) -> (B, ``out``): three stride-2 convolutions, then linear."""

    def __init__(self, rows: int, columns: int, width: int, out: int):
        super().__init__()
        layers, c_in = [], 1
        for c_out, k in ((width, 5), (2 * width, 3), (2 * width, 3)):
            layers += [nn.Conv2d(c_in, c_out, k, stride=2, padding=k // 2), nn.ReLU()]
            c_in = c_out
            rows, columns = (rows + 1) // 2, (columns + 1) // 2
        self.convs = nn.Sequential(*layers)
        self.out = mlp([c_in * rows * columns, out])

    def forward(self, bev: torch.Tensor) -> torch.Tensor:
        return self.out(self.convs(bev).flatten(1))


class StateEncoder(nn.Module):
    """Encodes a :class:`StateBatch` into a (B, ``fusion_dim``) embedding."""

    def __init__(self, config: PolicyConfig):
        super().__init__()
        h = config.gru_hidden
        t = config.state.history_steps
        self.encoder = config.encoder
        self.bev_config = config.bev
        if config.encoder == "bev":
            self.bev_cnn = BevCNN(config.bev.rows, config.bev.columns, config.bev_channels, config.human_embed_dim)
        else:
            self.human_gru = nn.GRU(2, h, batch_first=True)
            self.robot_gru = nn.GRU(2, h, batch_first=True)
            self.human_mlp = mlp([h, h, h])
            self.null_human = nn.Parameter(torch.zeros(1, 1, h))
            self.self_attn = nn.MultiheadAttention(h, config.self_attn_heads, batch_first=True)
            self.self_norm = nn.LayerNorm(h)
            self.cross_attn = nn.MultiheadAttention(h, config.cross_attn_heads, batch_first=True)
            self.human_avoidance = mlp([2 * h, config.human_embed_dim, config.human_embed_dim])
        self.path_tracking = mlp([4 * config.state.path_nodes, 64, 64, config.path_embed_dim])
        self.fusion = mlp([config.human_embed_dim + config.path_embed_dim + 2 * t,
                           config.fusion_dim, config.fusion_dim])

    def forward(self, s: StateBatch, skip_padded: bool = True) -> torch.Tensor:
        """The fused embedding (B, ``fusion_dim``).

        ``skip_padded`` runs the human GRU on real humans only (batches are padded to their
        largest crowd, so this saves most of the work in training). ``False`` runs it on every
        row, padded ones included, and zeroes their embeddings: the same result, with shapes
        that do not depend on the data, which is what a graph export (ONNX) needs -- a
        data-dependent selection would hand the exported GRU an empty batch when no human
        is present.
        """
        b = s.path.shape[0]
        if self.encoder == "bev":
            human_avoidance = self.bev_cnn(bev_batch(s, self.bev_config))
        else:
            human_avoidance = self._tracked_humans(s, skip_padded)
        t = s.command_history.shape[1]
        path = self.path_tracking(s.path.reshape(b, -1))
        valid_cmd = torch.arange(t, device=s.path.device)[None, :] < s.command_len[:, None]
        commands = (s.command_history * valid_cmd[..., None]).reshape(b, -1)
        return self.fusion(torch.cat([human_avoidance, path, commands], dim=-1))

    def _tracked_humans(self, s: StateBatch, skip_padded: bool) -> torch.Tensor:
        """The human-avoidance embedding (B, ``human_embed_dim``) of tracked people."""
        b, n, t, _ = s.humans.shape
        robot_seq, _ = self.robot_gru(s.robot_history)
        robot = last_valid(robot_seq, s.robot_len)                       # (B, h)

        valid = s.human_mask.reshape(-1)
        if skip_padded:
            human_seq, _ = self.human_gru(s.humans.reshape(b * n, t, 2)[valid])
            embedded = self.human_mlp(last_valid(human_seq, s.human_len.reshape(-1)[valid]))
            humans = embedded.new_zeros(b * n, embedded.shape[-1]).index_copy(
                0, torch.nonzero(valid).flatten(), embedded).view(b, n, -1)
        else:
            human_seq, _ = self.human_gru(s.humans.reshape(b * n, t, 2))
            embedded = self.human_mlp(last_valid(human_seq, s.human_len.reshape(-1)))
            humans = (embedded * valid[:, None].to(embedded.dtype)).view(b, n, -1)
        tokens = torch.cat([self.null_human.expand(b, 1, -1), humans], dim=1)
        pad = torch.cat([torch.zeros(b, 1, dtype=torch.bool, device=humans.device), ~s.human_mask], dim=1)
        attended, _ = self.self_attn(tokens, tokens, tokens, key_padding_mask=pad, need_weights=False)
        tokens = self.self_norm(tokens + attended)
        crowd, _ = self.cross_attn(robot.unsqueeze(1), tokens, tokens, key_padding_mask=pad,
                                   need_weights=False)
        return self.human_avoidance(torch.cat([robot, crowd.squeeze(1)], dim=-1))


def init_weights(module: nn.Module, generator: torch.Generator | None = None) -> None:
    """Orthogonal init and zero bias (see the module docstring for the gains)."""
    gain = math.sqrt(2.0)
    for m in module.modules():
        if isinstance(m, nn.Linear):
            nn.init.orthogonal_(m.weight, gain=gain, generator=generator)
            if m.bias is not None:
                nn.init.zeros_(m.bias)
        elif isinstance(m, nn.GRU):
            for name, p in m.named_parameters():
                if name.startswith("weight"):
                    nn.init.orthogonal_(p, gain=1.0, generator=generator)
                else:
                    nn.init.zeros_(p)
        elif isinstance(m, nn.MultiheadAttention):
            nn.init.orthogonal_(m.in_proj_weight, gain=1.0, generator=generator)
            nn.init.zeros_(m.in_proj_bias)
        elif isinstance(m, nn.Conv2d):
            nn.init.orthogonal_(m.weight, gain=gain, generator=generator)
            nn.init.zeros_(m.bias)
        elif isinstance(m, nn.LayerNorm):
            nn.init.ones_(m.weight)
            nn.init.zeros_(m.bias)
