"""Settings of ``ratatouille train-detector`` (torch-free, so the CLI parses fast)."""

from __future__ import annotations

from dataclasses import dataclass

from .clutter import GROUP_SHARE     # numpy only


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
    world: str = "v1"               # synthetic frames: "v1" (random_scene) or "realistic" (clutter.py, REALISTIC_SENSOR)
    sensor_shares: str = ""         # realistic training frames: weights of synth_data.REALISTIC_SENSORS ("" = its shares;
                                    # validation frames keep them, so validation stays comparable across runs)
    group_share: float = GROUP_SHARE  # realistic training frames: share of placement draws that are groups
                                    # (validation frames keep clutter.GROUP_SHARE)
    backgrounds: str = ""           # directory of people-free real scans (real_data.py) to composite people into
    background_names: str = ""      # comma-separated scans of it to train on (default: all but val_backgrounds)
    val_backgrounds: str = ""       # comma-separated scans held out for the false-positive figure and threshold
    background_frames: int = 0      # composited training frames (people pasted into the scans)
    hard_negative_share: float = 0.3  # share of background crops centred on a mined false positive
    target_fp: float = 0.1          # false positives per real frame the stored threshold aims at
