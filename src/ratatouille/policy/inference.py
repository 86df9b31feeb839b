"""Single-state inference for the policy node: ONNX Runtime onboard, torch as the reference.

Both backends answer :meth:`PolicyInference.infer` with every candidate chunk the head
predicts and its probability, as float64 numpy arrays, which is what the safety shield and the
chunk executor take. They run the same network:

``torch``
    :class:`~ratatouille.policy.model.RatatouillePolicy` itself (the training code).
``onnxruntime``
    The same network exported to ONNX (:func:`export_onnx`) and run by ONNX Runtime on one
    thread. A single state costs about 1,500 small torch operator calls, and their per-call
    overhead, not the 9 MFLOP of arithmetic, sets the torch latency; ONNX Runtime runs the
    fixed graph without it (bench/policy_latency.py measures both in one run).

The export (:mod:`.onnx_export`) handles an empty crowd and a BEV policy's image.

An exported file sits beside its checkpoint (``models/x.pt`` -> ``models/x.onnx``), written by
:func:`~ratatouille.policy.save_policy` with every policy file and by ``ratatouille
export-onnx`` for older ones, and records the checkpoint's SHA-256 in its metadata. The robot
never exports at start-up: a missing file, or one whose hash does not match (the checkpoint was
retrained or replaced), is refused with the command that makes the right one.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np
import torch

from ratatouille.core.contract import file_sha256
from ratatouille.core.state import PolicyState, collate_one, collate_states
from .checkpoint import CheckpointError, load_policy
from .onnx_export import OUTPUTS, SHA_KEY, export_onnx, onnx_path_for, write_export
from .config import PolicyConfig
from .model import RatatouillePolicy

BACKENDS = ("onnxruntime", "torch")

class PolicyInference(Protocol):
    """What the policy node needs of a backend."""

    name: str
    config: PolicyConfig

    def infer(self, state: PolicyState, bev: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``probs`` (K,) and ``modes`` (K, H, 2), float64, of one validated state.

        ``bev`` (1, rows, columns): a BEV policy's image of this instant (on the robot, from the
        LiDAR); without it one is cast from the state's humans (:func:`state_bev`)."""
        ...


def state_bev(state: PolicyState, config: PolicyConfig) -> np.ndarray:
    """The BEV (1, rows, columns) a BEV policy is given for ``state`` in the simulator: the 2-D
    ray cast of its humans' current positions (what training saw)."""
    from ratatouille.core.bev import bev_from_discs, newest_positions

    return bev_from_discs(newest_positions(state.humans, state.human_len), config.bev)


def _softmax(logits: np.ndarray) -> np.ndarray:
    z = np.exp(logits - logits.max(axis=-1, keepdims=True))
    return z / z.sum(axis=-1, keepdims=True)


class TorchInference:
    """The reference backend: the torch network, as trained."""

    name = "torch"

    def __init__(self, policy: RatatouillePolicy):
        self.policy = policy
        self.config = policy.config

    def infer(self, state: PolicyState, bev: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        batch = collate_states([state])
        if self.config.encoder == "bev":
            batch.bev = torch.from_numpy(np.asarray(bev if bev is not None else state_bev(state, self.config),
                                                    dtype=np.float32)[None])
        with torch.inference_mode():
            out = self.policy(batch)
            return (out.probs[0].numpy().astype(np.float64), out.chunks[0].numpy().astype(np.float64))


def write_onnx(checkpoint: str | Path, out: str | Path | None = None,
               policy: RatatouillePolicy | None = None) -> Path:
    """Export the policy file ``checkpoint`` to ``out`` (default: beside it, ``.onnx``), atomically.

    ``policy``: the network already loaded from that file (saves loading it again).

    Raises
    ------
    CheckpointError
        The file changed while it was being read (a trainer rewrote ``best.pt``): the export
        would have carried one file's hash and another's weights.
    """
    if policy is not None:
        return write_export(checkpoint, policy, out)
    sha = file_sha256(checkpoint)
    policy = load_policy(checkpoint)
    if file_sha256(checkpoint) != sha:
        raise CheckpointError(f"{checkpoint} changed while it was being exported; run the export again")
    return write_export(checkpoint, policy, out, checkpoint_sha256=sha)


@dataclass
class OnnxInference:
    """The onboard backend: an ONNX Runtime session on ``threads`` threads.

    Parameters
    ----------
    model : bytes
        An ONNX model from :func:`export_onnx`.
    config : PolicyConfig
        The checkpoint's config (limits, period, state shape).
    threads : int
    """

    model: bytes
    config: PolicyConfig
    threads: int = 1
    name: str = "onnxruntime"

    def __post_init__(self) -> None:
        import onnxruntime as ort

        options = ort.SessionOptions()
        options.intra_op_num_threads = self.threads
        options.inter_op_num_threads = 1
        options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        options.log_severity_level = 3      # warnings about unused initialisers are noise here
        try:
            self.session = ort.InferenceSession(self.model, options, providers=["CPUExecutionProvider"])
        except Exception as exc:  # noqa: BLE001 - ORT raises its own exception types
            raise CheckpointError(f"ONNX Runtime cannot load the exported policy: {exc}") from None
        self.checkpoint_sha256 = self.session.get_modelmeta().custom_metadata_map.get(SHA_KEY, "")
        # The exporter drops inputs the network never reads (a BEV policy's human histories).
        self.input_names = [i.name for i in self.session.get_inputs()]

    def run(self, arrays: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        """``logits`` (B, K) and ``chunks`` (B, K, H, 2) of a batch from :func:`collate_arrays`
        (with ``bev`` (B, 1, rows, columns) for a BEV policy)."""
        logits, chunks = self.session.run(list(OUTPUTS), {f: arrays[f] for f in self.input_names})
        return logits, chunks

    def infer(self, state: PolicyState, bev: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        arrays = collate_one(state)           # collate_arrays([state]), in fewer NumPy calls
        if self.config.encoder == "bev":
            arrays["bev"] = np.asarray(bev if bev is not None else state_bev(state, self.config),
                                       dtype=np.float32)[None]
        logits, chunks = self.run(arrays)
        return _softmax(logits[0].astype(np.float64)), chunks[0].astype(np.float64)


def load_inference(checkpoint: str | Path, backend: str = "onnxruntime", threads: int = 1,
                   onnx_file: str | Path | None = None) -> PolicyInference:
    """The backend ``backend`` for the policy file ``checkpoint``.

    ``onnxruntime`` runs ``onnx_file`` (default: the ``.onnx`` beside the checkpoint), which must
    have been exported from this very checkpoint (its recorded SHA-256).

    Raises
    ------
    CheckpointError
        An unusable checkpoint (see :func:`~ratatouille.policy.load_policy`), or an ONNX file
        that is missing, that ONNX Runtime cannot load, or that belongs to another checkpoint;
        the message names the command that writes the right one.
    ValueError
        An unknown backend.
    """
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    policy = load_policy(checkpoint)
    if backend == "torch":
        torch.set_num_threads(threads)
        return TorchInference(policy)
    sha = file_sha256(checkpoint)
    path = Path(onnx_file) if onnx_file else onnx_path_for(checkpoint)
    fix = f"`ratatouille export-onnx {checkpoint}` writes it"
    if not path.is_file():
        raise CheckpointError(f"{path}: no ONNX export of {checkpoint} ({fix})")
    session = OnnxInference(path.read_bytes(), policy.config, threads)
    if session.checkpoint_sha256 != sha:
        raise CheckpointError(f"{path} was exported from another checkpoint (SHA-256 "
                              f"{session.checkpoint_sha256[:12] or 'not recorded'}; {checkpoint} is "
                              f"{sha[:12]}): {fix}")
    return session
