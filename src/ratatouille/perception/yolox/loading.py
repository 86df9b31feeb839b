"""Loading official YOLOX checkpoints and our own: strict names and shapes, errors that name the entry."""

from __future__ import annotations

from pathlib import Path

import torch

from ratatouille.policy.checkpoint import CheckpointError, safe_torch_load

from .config import YoloxConfig, yolox_config
from .model import YOLOX


class StateDictMismatch(ValueError):
    """A state dict does not fit the model: lists the missing, unexpected and misshapen entries."""


def check_state_dict(model: torch.nn.Module, state_dict: dict) -> None:
    """Raise :class:`StateDictMismatch` naming every entry that does not match ``model``."""
    expected = model.state_dict()
    missing = [k for k in expected if k not in state_dict]
    unexpected = [k for k in state_dict if k not in expected]
    misshapen = [f"{k}: checkpoint {tuple(state_dict[k].shape)}, model {tuple(v.shape)}"
                 for k, v in expected.items() if k in state_dict and tuple(state_dict[k].shape) != tuple(v.shape)]
    if missing or unexpected or misshapen:
        parts = []
        for label, items in (("missing", missing), ("unexpected", unexpected), ("misshapen", misshapen)):
            if items:
                shown = "; ".join(items[:8]) + (f"; ... ({len(items) - 8} more)" if len(items) > 8 else "")
                parts.append(f"{len(items)} {label}: {shown}")
        raise StateDictMismatch(f"state dict does not match YOLOX-{getattr(model, 'config', None) and model.config.name}"
                                f" ({model.config.num_classes} classes): " + " | ".join(parts))


def load_yolox_state_dict(model: YOLOX, state_dict: dict) -> YOLOX:
    """Load ``state_dict`` (official names) into ``model`` after checking every name and shape.

    Raises
    ------
    StateDictMismatch
        Naming each missing, unexpected or misshapen entry.
    """
    check_state_dict(model, state_dict)
    model.load_state_dict(state_dict, strict=True)
    return model


def _infer_num_classes(state_dict: dict) -> int:
    key = "head.cls_preds.0.bias"
    if key not in state_dict:
        raise StateDictMismatch(f"not a YOLOX state dict: no {key!r}")
    return int(state_dict[key].shape[0])


def load_checkpoint(path: str | Path, name: str | None = None) -> tuple[YOLOX, dict]:
    """A YOLOX model in eval mode from an official release ``.pth`` or one of ours.

    Parameters
    ----------
    path : str or Path
        A file holding a dict with the state dict under ``"model"`` (official releases and ours).
    name : str, optional
        Family member for an official checkpoint ("nano", "tiny", "s", ...); ours record their
        own configuration and ignore it.

    Returns
    -------
    model : YOLOX
    meta : dict
        Our checkpoints' ``"meta"`` (input format, training provenance); for an official one
        ``{"channels": "gray", "classes": COCO ids, "person_class": 0}``.
    """
    if not Path(path).is_file():
        raise CheckpointError(f"{path}: no such checkpoint file")
    ckpt = safe_torch_load(path)        # CheckpointError (a ValueError): one line, never torch's advice
    if not isinstance(ckpt, dict) or "model" not in ckpt:
        raise StateDictMismatch(f"{path}: expected a dict with the state dict under 'model'")
    sd = ckpt["model"]
    if "config" in ckpt:
        config = YoloxConfig.from_dict(ckpt["config"])
        meta = dict(ckpt.get("meta", {}))
    else:
        if name is None:
            raise ValueError(f"{path} is an official checkpoint: say which model it is (name='s', ...)")
        config = yolox_config(name, _infer_num_classes(sd))
        meta = {"channels": "gray", "person_class": 0}
    model = YOLOX(config)
    try:
        load_yolox_state_dict(model, sd)
    except StateDictMismatch as exc:
        raise StateDictMismatch(f"{path}: {exc}") from None
    return model.eval(), meta


def save_checkpoint(path: str | Path, model: YOLOX, meta: dict) -> None:
    """Write ``{"model": state_dict, "config": ..., "meta": ...}`` (loads with ``weights_only``)."""
    torch.save({"model": model.state_dict(), "config": model.config.to_dict(), "meta": meta}, str(path))
