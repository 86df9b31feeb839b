"""Image scale at inference: frames of other sensors and widths resampled before the network.

The shipped detector's recall within 10 m is 0.722 on the OS0-128's 512-column frames and 0.659
on the OS1-128's 2,048-column frames, against 0.842 on the robot's 1,024 columns (model card, by
sensor), and 0.50 on people 4-7 columns wide (`experiments/detector_misses.py`). A person at 512
columns is half as wide in pixels as at 1,024, and twice as wide at 2,048; the network's strides
and anchors-free heads see most people at the 1,024-column scale. This tries the cheap fix with
the weights unchanged: a frame is resampled to the size a mode names (the reflectivity by pixel-area
averaging where it shrinks and by repetition where it grows; the range by nearest pixel, since
averaging ranges across a person's edge makes returns that are neither the person nor the
background), detected, and its boxes scaled back.

Modes, each a rule for the size the network sees:

``native``
    frames as they are (the shipped node);
``to_1024``
    every width resized to 1,024 columns;
``grow_to_1024``
    only frames narrower than 1,024 columns resized (512 -> 1,024), others as they are;
``os0_grid``
    resampled to the angular grid the network sees most, the OS0-128 at 1,024 columns (0.35
    degrees a column, about 0.7 a row): 1,024 columns, and rows in proportion to the sensor's
    vertical field of view against the OS0's 90 degrees, to a multiple of the stride (the
    OS1-128's 45 degrees: 64 rows).

For each mode, on the trainer's validation frames (realistic set 8, 60 frames): AP50 within 10 m,
the score threshold by the trainer's rule and recall at it; the mode with the highest validation
recall (then AP50) is ``chosen``. Then each on the card's held-out
frames (set 9, 200 frames): AP50, recall and false positives, per sensor, and each mode minus
``native`` paired over frames (1,000 bootstrap resamples). The real scans' false positives per
frame at each threshold are given too (the shipped model saw those scans in training, so this
is a check, not the card's cross-validated figure).
Writes ``experiments/results/detector/image_scale.json``.

    OMP_NUM_THREADS=1 python experiments/detector_image_scale.py [--checkpoint models/yolox_nano_person.pth]
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import cv2
import numpy as np

from ratatouille.perception.detector import PersonDetector
from ratatouille.perception.eval_real import fp_per_frame
from ratatouille.perception.evaluate import by_sensor, detector_detections
from ratatouille.perception.metrics import evaluate_detections

from detector_nms import paired, rule_threshold, sweep_setup

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "experiments" / "results" / "detector" / "image_scale.json"
NETWORK_WIDTH = 1024
MODES = ("native", "to_1024", "grow_to_1024", "os0_grid")
OS0_VERTICAL_FOV_DEG = 90.0
STRIDE = 32


def network_shape(item, mode: str) -> tuple[int, int]:
    """(rows, columns) the network sees ``item`` at under ``mode``."""
    h, w = item.reflec.shape
    if mode == "native" or (mode == "grow_to_1024" and w >= NETWORK_WIDTH):
        return h, w
    if mode in ("to_1024", "grow_to_1024"):
        return h, NETWORK_WIDTH
    if mode == "os0_grid":
        fov = float(np.ptp(item.meta.altitude_deg)) * h / max(h - 1, 1)
        rows = max(STRIDE, int(round(h * fov / OS0_VERTICAL_FOV_DEG / STRIDE)) * STRIDE)
        return min(rows, h), NETWORK_WIDTH
    raise ValueError(f"unknown mode {mode!r}; choose from {MODES}")


def resize(reflec: np.ndarray, range_counts: np.ndarray, rows: int, cols: int) -> tuple[np.ndarray, np.ndarray]:
    """Both images resized to ``rows`` x ``cols``: the reflectivity by area averaging where it
    shrinks and by repetition where it grows, the range by nearest pixel."""
    h, w = reflec.shape
    how = cv2.INTER_AREA if cols < w or rows < h else cv2.INTER_NEAREST
    return (cv2.resize(reflec, (cols, rows), interpolation=how),
            cv2.resize(range_counts, (cols, rows), interpolation=cv2.INTER_NEAREST))


class Resampled:
    """An item (frame or scan) as the network sees it under a mode."""

    def __init__(self, item, rows: int, cols: int, metas: dict):
        self.reflec, self.range = resize(item.reflec, item.range, rows, cols)
        key = (id(item.meta), rows, cols)
        if key not in metas:
            # only the image size matters here: the boxes are scored in pixels, not positions
            keep = np.linspace(0, item.reflec.shape[0] - 1, rows).round().astype(int)
            metas[key] = replace(item.meta, width=cols, altitude_deg=item.meta.altitude_deg[keep],
                                 azimuth_deg=item.meta.azimuth_deg[keep],
                                 pixel_shift_by_row=item.meta.pixel_shift_by_row[keep])
        self.meta = metas[key]
        self.scale = (item.reflec.shape[1] / cols, item.reflec.shape[0] / rows)


def detections(det: PersonDetector, items, mode: str) -> list:
    """(boxes, scores) of ``det`` on each item under ``mode``, in the item's own pixels."""
    metas: dict = {}
    seen = []
    for it in items:
        shape = network_shape(it, mode)
        seen.append(it if shape == it.reflec.shape else Resampled(it, *shape, metas))
    out = []
    for s, (boxes, scores) in zip(seen, detector_detections(det, seen)):
        b = np.array(boxes, dtype=np.float64, copy=True).reshape(-1, 4)
        if isinstance(s, Resampled):
            b[:, [0, 2]] *= s.scale[0]
            b[:, [1, 3]] *= s.scale[1]
        out.append((b, scores))
    return out


def main() -> None:
    args, val, test, scans = sweep_setup(__doc__, OUT)
    det = PersonDetector.from_checkpoint(args.checkpoint, score_threshold=0.01, min_columns=0)  # the modes resample
    res = {"checkpoint": Path(args.checkpoint).name, "network_width": NETWORK_WIDTH,
           "validation": {"world": "realistic", "seed": 8, "frames": 60},
           "test": {"world": "realistic", "seed": 9, "frames": 200}}
    dets_test, thresholds = {}, {}
    for mode in MODES:
        v, s = detections(det, val, mode), detections(det, scans, mode)
        t = thresholds[mode] = rule_threshold(val, v, s)
        rv = evaluate_detections(val, v, max_range=10.0, recall_score=t)
        dets_test[mode] = d = detections(det, test, mode)
        rt = evaluate_detections(test, d, max_range=10.0, recall_score=t)
        res[mode] = {"threshold": t, "val_ap50": rv["ap50"], "val_recall": rv["recall"],
                     "real_fp_per_frame": fp_per_frame([sc for _, sc in s], t),
                     "real_max_score": float(max((sc.max() for _, sc in s if len(sc)), default=0.0)),
                     "test_ap50": rt["ap50"], "test_recall": rt["recall"], "test_false_positives": rt["false_positives"],
                     "test_by_sensor": by_sensor(test, d, t)}
        print(json.dumps({mode: {k: v for k, v in res[mode].items() if k != "test_by_sensor"}}), flush=True)
    # chosen on validation only, as the NMS IoU was (experiments/detector_nms.py)
    res["chosen"] = max(MODES, key=lambda m: (res[m]["val_recall"], res[m]["val_ap50"]))
    for mode in MODES[1:]:
        res[f"test_{mode}_minus_native"] = paired(test, dets_test["native"], thresholds["native"],
                                                  dets_test[mode], thresholds[mode])
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
