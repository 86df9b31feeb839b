"""The policy's ONNX export: the graph ONNX Runtime runs onboard (:mod:`.inference`).

The export runs the human GRU on every padded row (``skip_padded=False``, see
:class:`~ratatouille.policy.encoder.StateEncoder`) so that its shapes never depend on the data;
a state with no humans is fed one padded row with length 0, masked out by the attention as in
training, so the graph never sees an empty batch. It outputs every mode's logit and chunk, so
the safety shield runs on its output as on torch's. A BEV policy's graph takes the image as the
input ``bev``; ONNX drops the inputs a network never reads.

An export sits beside its checkpoint (``models/x.pt`` -> ``models/x.onnx``) and records the
checkpoint's SHA-256 in its metadata (:data:`SHA_KEY`).
"""

from __future__ import annotations

import io
import os
import warnings
from pathlib import Path

import numpy as np
import torch
from torch import nn

from ratatouille.core.contract import file_sha256
from ratatouille.core.state import _BATCH_FIELDS, StateBatch, collate_arrays
from .config import PolicyConfig
from .model import RatatouillePolicy

#: ONNX opset of the exports (ONNX Runtime 1.32 runs up to 23).
OPSET = 17
#: Metadata key of an exported file: the SHA-256 of the checkpoint it was exported from.
SHA_KEY = "checkpoint_sha256"
OUTPUTS = ("logits", "chunks")


def onnx_path_for(checkpoint: str | Path) -> Path:
    """``models/x.pt`` -> ``models/x.onnx``."""
    return Path(checkpoint).with_suffix(".onnx")


def _inputs(config: PolicyConfig) -> tuple[str, ...]:
    """The exported graph's inputs: the batch's fields, and the BEV for a BEV policy."""
    return _BATCH_FIELDS + (("bev",) if config.encoder == "bev" else ())


class _GraphPolicy(nn.Module):
    """The policy with plain tensor inputs and outputs, in the order of ``_BATCH_FIELDS``."""

    def __init__(self, policy: RatatouillePolicy):
        super().__init__()
        self.policy = policy

    def forward(self, *tensors: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        out = self.policy(StateBatch(*tensors), skip_padded=False)     # bev last, when an input
        return out.logits, out.chunks


def export_onnx(policy: RatatouillePolicy, checkpoint_sha256: str = "") -> bytes:
    """The policy as an ONNX model (batch and crowd size dynamic), with the checkpoint's hash."""
    import onnx   # export-time only; ONNX Runtime alone runs the result

    from ratatouille.core.state import empty_state

    example = collate_arrays([empty_state(policy.config.state)] * 2)
    example["humans"] = np.repeat(example["humans"], 3, axis=1)      # a crowd of 3, 2 states
    example["human_len"] = np.repeat(example["human_len"], 3, axis=1)
    inputs = _inputs(policy.config)
    if "bev" in inputs:
        example["bev"] = np.zeros((2, *policy.config.bev.shape), dtype=np.float32)
    args = tuple(torch.from_numpy(example[f]) for f in inputs)
    dynamic = {f: {0: "batch"} for f in inputs}
    dynamic["humans"] = {0: "batch", 1: "humans"}
    dynamic["human_len"] = {0: "batch", 1: "humans"}
    dynamic.update({o: {0: "batch"} for o in OUTPUTS})
    buffer = io.BytesIO()
    # Traced with gradients enabled: without them, eval-mode attention takes torch's fused
    # fast path, an operator ONNX does not have (the two paths compute the same function).
    with warnings.catch_warnings(), torch.enable_grad():
        # The GRU warning is about an implicit initial state sized to the example's batch; the
        # exporter emits a zero state sized from the input, which the tests check at several sizes.
        warnings.simplefilter("ignore")
        torch.onnx.export(_GraphPolicy(policy).eval(), args, buffer, dynamo=False, opset_version=OPSET,
                          input_names=list(inputs), output_names=list(OUTPUTS),
                          dynamic_axes=dynamic)
    model = onnx.load_from_string(buffer.getvalue())
    entry = model.metadata_props.add()
    entry.key, entry.value = SHA_KEY, checkpoint_sha256
    return model.SerializeToString()


def write_export(checkpoint: str | Path, policy: RatatouillePolicy, out: str | Path | None = None,
                 checkpoint_sha256: str | None = None) -> Path:
    """Export ``policy``, the network of the file ``checkpoint``, beside it (or to ``out``), atomically.

    ``checkpoint_sha256``: the file's hash as it was when ``policy`` was read from it (default:
    hashed now)."""
    out = Path(out) if out else onnx_path_for(checkpoint)
    tmp = out.with_name(f"{out.name}.{os.getpid()}.tmp")     # two writers never share one
    tmp.write_bytes(export_onnx(policy, checkpoint_sha256 or file_sha256(checkpoint)))
    tmp.replace(out)
    return out
