"""Settings of ``ratatouille train-detector`` (torch-free, so the CLI parses fast)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass
class DetectorTrainConfig:
    model: str = "nano"
    channels: str = "reflec_range"
    width: int = 1024               # full frame columns (lidar_mode)
    crop: int = 256                 # training crop columns (multiple of 32)
    frames: int = 1000              # training frames (seed ``seed``)
    val_frames: int = 60            # validation frames (seed ``val_seed``)
    steps: int = 900
    batch: int = 16
    lr: float = 2e-3
    weight_decay: float = 5e-4
    warmup: int = 60
    ema_decay: float = 0.99
    seed: int = 1
    val_seed: int = 8
    eval_every: int = 300
    threads: int = 2
    init: str = ""                  # start from this checkpoint's weights (fine-tuning / continuing)
