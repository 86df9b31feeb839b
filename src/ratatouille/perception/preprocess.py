"""Ouster images -> YOLOX input, and YOLOX boxes -> person detections with 3-D positions."""

from __future__ import annotations

import numpy as np
import torch

from .ouster import RANGE_UNIT_M

#: Input channel modes. "gray": the reflectivity image in all three channels (how a COCO YOLOX
#: sees a LiDAR image, as in the paper). "reflec_range": reflectivity, a near-weighted range
#: channel, reflectivity (ours: the range edge around a person separates it from a wall of the
#: same reflectivity).
CHANNEL_MODES = ("gray", "reflec_range")
#: Range channel: 255 * exp(-range / RANGE_SCALE_M), 0 where there is no return.
RANGE_SCALE_M = 8.0


def reflec_to_u8(reflec: np.ndarray) -> np.ndarray:
    """16-bit auto-exposed reflectivity -> 0..255."""
    return (np.asarray(reflec, dtype=np.uint32) >> 8).astype(np.uint8)


def range_to_u8(range_counts: np.ndarray) -> np.ndarray:
    """Range image (4 mm units) -> 0..255, near bright, no return 0."""
    r = np.asarray(range_counts, dtype=np.float32) * RANGE_UNIT_M
    out = 255.0 * np.exp(-r / RANGE_SCALE_M)
    return np.where(r > 0, out, 0.0).astype(np.uint8)


def network_channels(reflec_u8: np.ndarray, range_u8: np.ndarray, mode: str) -> np.ndarray:
    """(..., H, W) uint8 planes -> (..., 3, H, W) float32 in 0..255 (YOLOX takes unnormalised pixels)."""
    if mode == "gray":
        planes = (reflec_u8, reflec_u8, reflec_u8)
    elif mode == "reflec_range":
        planes = (reflec_u8, range_u8, reflec_u8)
    else:
        raise ValueError(f"unknown channel mode {mode!r}; choose from {CHANNEL_MODES}")
    return np.stack(planes, axis=-3).astype(np.float32)


def frame_to_tensor(reflec: np.ndarray, range_counts: np.ndarray, mode: str) -> torch.Tensor:
    """One frame's mono16 images -> a (1, 3, H, W) tensor."""
    return torch.from_numpy(network_channels(reflec_to_u8(reflec), range_to_u8(range_counts), mode)[None])
