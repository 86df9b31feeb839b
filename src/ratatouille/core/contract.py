"""The state contract: what a policy checkpoint expects of the states it is given.

A checkpoint was trained on states of one shape and timing (:class:`StateConfig`: the period,
the history length, the path nodes behind and ahead and their spacing) and commands within its
limits. Its writer (:func:`ratatouille.policy.checkpoint.save_policy`) puts that contract in a
small JSON file beside it, ``NAME.state.json``, with the checkpoint's SHA-256, so that the
state node -- which must stay torch-free -- can read it without loading the model, build its
states to it, and refuse to start when its own parameters disagree.

Stacks without a policy (MPC data collection) have no contract; their state node takes its
configuration from its parameters (``params/state.yaml``).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, fields
from pathlib import Path

from .state import StateConfig

#: The shipped policy (relative to the repository root), the policy node's default checkpoint.
SHIPPED_POLICY = "models/ratatouille_cpu.pt"

FORMAT = "ratatouille-state-contract"
VERSION = 1


class ContractError(ValueError):
    """A contract file that is missing, unreadable, or not the one of its checkpoint."""


@dataclass(frozen=True)
class StateContract:
    """The state a checkpoint expects, and the command limits it was trained with."""

    state: StateConfig
    v_max: float
    omega_max: float
    checkpoint_sha256: str


def contract_path(checkpoint: str | Path) -> Path:
    """``models/x.pt`` -> ``models/x.state.json``."""
    p = Path(checkpoint)
    return p.with_name(p.stem + ".state.json")


def file_sha256(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def write_contract(checkpoint: str | Path, state: StateConfig, v_max: float, omega_max: float) -> Path:
    """Write the contract of the (already written) ``checkpoint`` beside it; returns its path."""
    out = contract_path(checkpoint)
    doc = {"format": FORMAT, "version": VERSION, "checkpoint": Path(checkpoint).name,
           "checkpoint_sha256": file_sha256(checkpoint), "state": state.to_dict(),
           "v_max": float(v_max), "omega_max": float(omega_max)}
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(json.dumps(doc, indent=2) + "\n")
    tmp.replace(out)
    return out


def read_contract(checkpoint: str | Path) -> StateContract:
    """The contract beside ``checkpoint``, checked against the checkpoint's bytes.

    Raises
    ------
    ContractError
        Missing or unreadable file, another format, unknown state fields, or a hash that is
        not the checkpoint's (the checkpoint was replaced after its contract was written).
    """
    path = contract_path(checkpoint)
    if not Path(checkpoint).is_file():
        raise ContractError(f"checkpoint {checkpoint} does not exist")
    try:
        doc = json.loads(path.read_text())
    except FileNotFoundError:
        raise ContractError(f"{path} is missing: write it with `ratatouille contract {checkpoint}`") from None
    except (OSError, ValueError) as exc:
        raise ContractError(f"{path} is not readable JSON: {exc}") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT or doc.get("version") != VERSION:
        raise ContractError(f"{path} is not a version-{VERSION} state contract")
    known = {f.name for f in fields(StateConfig)}
    state = doc.get("state")
    if not isinstance(state, dict) or set(state) - known:
        raise ContractError(f"{path}: 'state' must map the fields {sorted(known)}")
    try:
        contract = StateContract(StateConfig(**state), float(doc["v_max"]), float(doc["omega_max"]),
                                 str(doc["checkpoint_sha256"]))
    except (KeyError, TypeError, ValueError) as exc:
        raise ContractError(f"{path}: invalid contract: {exc}") from None
    if contract.checkpoint_sha256 != file_sha256(checkpoint):
        raise ContractError(f"{path} belongs to another version of {checkpoint} (SHA-256 differs): "
                            f"rewrite it with `ratatouille contract {checkpoint}`")
    return contract


def state_mismatches(expected: StateConfig, configured: StateConfig) -> list[tuple[str, object, object]]:
    """``(field, expected, configured)`` for every state field on which the two disagree."""
    return [(f.name, getattr(expected, f.name), getattr(configured, f.name)) for f in fields(StateConfig)
            if getattr(expected, f.name) != getattr(configured, f.name)]
