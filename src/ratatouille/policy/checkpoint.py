"""Policy checkpoints: safe loading (``weights_only=True``) with config validation.

A policy file is a ``torch.save`` of a plain dict (tensors, strings, numbers):

* ``format`` = ``"ratatouille-policy"``, ``version`` = 1
* ``config``: the :class:`PolicyConfig` as JSON
* ``state_dict``: the network's weights
* ``meta``: JSON with free-form provenance (preset, step, scores, ...)

Training checkpoints (see :mod:`ratatouille.learn.train`) add optimiser and RNG state
but load through the same :func:`load_policy`.
"""

from __future__ import annotations

import json
import pickle
import re
from pathlib import Path

import torch

from ratatouille.core.contract import write_contract

from .config import PolicyConfig
from .model import RatatouillePolicy

FORMAT = "ratatouille-policy"
VERSION = 1


class CheckpointError(ValueError):
    """A checkpoint that cannot be used, with the reason in the message."""


def policy_payload(policy: RatatouillePolicy, meta: dict | None = None) -> dict:
    """The dict :func:`save_policy` writes (training checkpoints extend it)."""
    return {"format": FORMAT, "version": VERSION, "config": json.dumps(policy.config.to_dict()),
            "state_dict": {k: v.detach().cpu().clone() for k, v in policy.state_dict().items()},
            "meta": json.dumps(meta or {})}


def save_policy(path: str | Path, policy: RatatouillePolicy, meta: dict | None = None,
                onnx: bool = True) -> Path:
    """Write a policy file atomically, its state contract and its ONNX export beside it; returns its path.

    The contract (:mod:`ratatouille.core.contract`) lets the torch-free state node build states
    to this checkpoint's period and shape, or refuse to start when its parameters disagree. The
    ONNX export (``NAME.onnx``, :mod:`ratatouille.policy.inference`, carrying this file's SHA-256)
    is what the policy node runs on ONNX Runtime (:mod:`.onnx_export`); the robot never exports at
    start-up.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    torch.save(policy_payload(policy, meta), tmp)
    tmp.replace(path)
    write_policy_contract(path, policy.config)
    if onnx:
        from .onnx_export import write_export     # imports onnx: only when a file is written

        write_export(path, policy)
    return path


def write_policy_contract(path: str | Path, config: PolicyConfig) -> Path:
    """The state contract of the policy file at ``path`` (``ratatouille contract`` for older files)."""
    return write_contract(path, config.state, config.v_max, config.omega_max)


def unsafe_reason(exc: BaseException) -> str:
    """One line saying why ``torch.load(..., weights_only=True)`` refused a file -- never torch's
    multi-line advice on how to load it unsafely."""
    text = str(exc)
    found = re.search(r"GLOBAL ([\w.]+)", text)
    if found:
        return (f"it pickles {found.group(1)}, which is code or an object, not weights "
                f"(only tensors, numbers, strings and containers are read)")
    if isinstance(exc, pickle.UnpicklingError) or "Weights only load failed" in text:
        return "it holds pickled objects a weights-only load refuses"
    first = next((line.strip() for line in text.splitlines() if line.strip()), "")
    if isinstance(exc, RuntimeError) and "zip archive" in first:
        return "the file is truncated or corrupted (not a readable PyTorch zip archive)"
    return f"not a PyTorch checkpoint ({type(exc).__name__}{': ' + first[:160] if first else ''})"


def safe_torch_load(path: str | Path):
    """``torch.load`` of ``path`` without executing pickled code; a refusal is one line:
    :class:`CheckpointError` ``"PATH: not a safe checkpoint: WHY"``."""
    try:
        return torch.load(str(path), map_location="cpu", weights_only=True)
    except Exception as exc:  # noqa: BLE001 - torch raises many kinds for a bad file
        raise CheckpointError(f"{path}: not a safe checkpoint: {unsafe_reason(exc)}") from None


def read_checkpoint(path: str | Path) -> dict:
    """Load a checkpoint dict without executing pickled code."""
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: no such checkpoint file")
    payload = safe_torch_load(path)
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise CheckpointError(f"{path}: not a {FORMAT} file")
    if payload.get("version") != VERSION:
        raise CheckpointError(f"{path}: version {payload.get('version')}, this code reads {VERSION}")
    return payload


def config_differences(a: PolicyConfig, b: PolicyConfig) -> list[str]:
    """Human-readable ``name: a != b`` for each differing field."""
    da, db = a.to_dict(), b.to_dict()
    return [f"{k}: {da[k]!r} != {db[k]!r}" for k in da if da[k] != db[k]]


def build_from_payload(payload: dict, source: str = "checkpoint",
                       expected: PolicyConfig | None = None) -> RatatouillePolicy:
    """A policy from a checkpoint dict, checking config and every tensor's shape."""
    try:
        config = PolicyConfig.from_dict(json.loads(payload["config"]))
    except (KeyError, TypeError, ValueError) as exc:
        raise CheckpointError(f"{source}: invalid policy config ({exc})") from exc
    if expected is not None:
        diff = config_differences(config, expected)
        if diff:
            raise CheckpointError(f"{source}: config does not match the expected one: " + "; ".join(diff))
    policy = RatatouillePolicy(config)
    load_state_checked(policy, payload.get("state_dict", {}), source)
    return policy


def load_state_checked(policy: torch.nn.Module, state_dict: dict, source: str) -> None:
    """``load_state_dict`` that names every missing, unexpected or misshapen tensor."""
    own = policy.state_dict()
    problems = [f"missing {k} {tuple(v.shape)}" for k, v in own.items() if k not in state_dict]
    problems += [f"unexpected {k}" for k in state_dict if k not in own]
    problems += [f"{k} has shape {tuple(state_dict[k].shape)}, expected {tuple(v.shape)}"
                 for k, v in own.items() if k in state_dict and state_dict[k].shape != v.shape]
    if problems:
        raise CheckpointError(f"{source}: weights do not fit the network: " + "; ".join(problems))
    policy.load_state_dict(state_dict)


def load_policy(path: str | Path, expected: PolicyConfig | None = None) -> RatatouillePolicy:
    """Load a policy file (or a training checkpoint) in eval mode.

    Raises
    ------
    CheckpointError
        Naming the file and what does not match (config field, tensor name and shape).
    """
    payload = read_checkpoint(path)
    policy = build_from_payload(payload, str(path), expected)
    policy.eval()
    return policy


def checkpoint_meta(path: str | Path) -> dict:
    """The provenance dict stored with a checkpoint."""
    return json.loads(read_checkpoint(path).get("meta", "{}"))
