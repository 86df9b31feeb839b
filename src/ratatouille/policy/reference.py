"""A straightforward re-implementation of the policy's forward pass, for checking.

It reads the weights of a :class:`~ratatouille.policy.model.RatatouillePolicy`
and recomputes one state at a time with explicit equations: the GRU cell
stepped per human over its valid steps only, attention as softmax(QK^T/sqrt d)V
over real humans only (no padding, no masks). Tests use it to confirm the
batched, masked network computes the documented maths; ``bench/policy_latency.py``
uses it as the baseline of its speed ratio.
"""

from __future__ import annotations

import math

import torch
import torch.nn.functional as F
from torch import nn

from ratatouille.core.state import PolicyState
from .model import RatatouillePolicy


def _gru(gru: nn.GRU, xs: torch.Tensor) -> torch.Tensor:
    """Final hidden state after stepping the GRU equations over ``xs`` (L, 2)."""
    w_ih, w_hh, b_ih, b_hh = gru.weight_ih_l0, gru.weight_hh_l0, gru.bias_ih_l0, gru.bias_hh_l0
    h = torch.zeros(gru.hidden_size)
    for x in xs:
        gi, gh = w_ih @ x + b_ih, w_hh @ h + b_hh
        i_r, i_z, i_n = gi.chunk(3)
        h_r, h_z, h_n = gh.chunk(3)
        r, z = torch.sigmoid(i_r + h_r), torch.sigmoid(i_z + h_z)
        n = torch.tanh(i_n + r * h_n)
        h = (1 - z) * n + z * h
    return h


def _attention(mha: nn.MultiheadAttention, q: torch.Tensor, kv: torch.Tensor) -> torch.Tensor:
    """Multi-head attention of queries (Lq, E) over keys/values (Lk, E)."""
    e, heads = mha.embed_dim, mha.num_heads
    wq, wk, wv = mha.in_proj_weight.chunk(3)
    bq, bk, bv = mha.in_proj_bias.chunk(3)
    d = e // heads
    qh = (q @ wq.T + bq).view(-1, heads, d).transpose(0, 1)
    kh = (kv @ wk.T + bk).view(-1, heads, d).transpose(0, 1)
    vh = (kv @ wv.T + bv).view(-1, heads, d).transpose(0, 1)
    weights = torch.softmax(qh @ kh.transpose(1, 2) / math.sqrt(d), dim=-1)
    out = (weights @ vh).transpose(0, 1).reshape(-1, e)
    return F.linear(out, mha.out_proj.weight, mha.out_proj.bias)


@torch.no_grad()
def reference_forward(policy: RatatouillePolicy, state: PolicyState) -> tuple[torch.Tensor, torch.Tensor]:
    """(logits (K,), chunks (K, H, 2)) for one state, computed the straightforward way."""
    enc = policy.encoder
    robot = _gru(enc.robot_gru, torch.from_numpy(state.robot_history[: state.robot_len]))
    humans = [enc.human_mlp(_gru(enc.human_gru, torch.from_numpy(state.humans[i, : state.human_len[i]])))
              for i in range(state.num_humans) if state.human_len[i] > 0]
    tokens = torch.stack([enc.null_human[0, 0], *humans])
    tokens = enc.self_norm(tokens + _attention(enc.self_attn, tokens, tokens))
    crowd = _attention(enc.cross_attn, robot[None], tokens)[0]
    human_avoidance = enc.human_avoidance(torch.cat([robot, crowd]))
    path = enc.path_tracking(torch.from_numpy(state.path).reshape(-1))
    commands = torch.from_numpy(state.command_history).clone()
    commands[state.command_len:] = 0.0
    z = enc.fusion(torch.cat([human_avoidance, path, commands.reshape(-1)]))
    out = policy.head(z[None])
    return out.logits[0], out.chunks[0]
