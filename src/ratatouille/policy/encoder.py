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

Linear layers get orthogonal init with gain sqrt(2) and zero bias (DR-MPC); the
GRU and attention projections get gain 1, since their sigmoid/tanh/softmax
saturate sooner than a ReLU.
"""

from __future__ import annotations

import math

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


class StateEncoder(nn.Module):
    """Encodes a :class:`StateBatch` into a (B, ``fusion_dim``) embedding."""

    def __init__(self, config: PolicyConfig):
        super().__init__()
        h = config.gru_hidden
        t = config.state.history_steps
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
        human_avoidance = self.human_avoidance(torch.cat([robot, crowd.squeeze(1)], dim=-1))

        path = self.path_tracking(s.path.reshape(b, -1))
        valid_cmd = torch.arange(t, device=s.path.device)[None, :] < s.command_len[:, None]
        commands = (s.command_history * valid_cmd[..., None]).reshape(b, -1)
        return self.fusion(torch.cat([human_avoidance, path, commands], dim=-1))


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
        elif isinstance(m, nn.LayerNorm):
            nn.init.ones_(m.weight)
            nn.init.zeros_(m.bias)
