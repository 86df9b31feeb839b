"""Evaluate a detector checkpoint on held-out synthetic frames: AP50 and recall within 10 m (also
per sensor and width), recall by range, and the 3-D position error of matched detections.

    python -m ratatouille.perception.evaluate models/yolox_nano_person.pth [--frames 200] [--seed 9] [--world realistic]

``world``: ``v1`` (the first renderer's scenes, OS0-128 1024 columns) or ``realistic``
(:func:`~.synth_data.make_realistic_frames`: clutter, several sensors and widths).
"""

from __future__ import annotations

import argparse
import json

import numpy as np
import torch

from .detector import PersonDetector
from .metrics import box_iou, evaluate_detections
from .synth_data import make_frames, make_realistic_frames, make_renderer


def evaluate_checkpoint(path: str, frames: int = 200, seed: int = 9, score_threshold: float = 0.01,
                        position_score: float = 0.4, world: str = "v1") -> dict:
    """Metrics of ``path`` on ``frames`` frames of held-out set ``seed`` (never a training seed)."""
    if world == "v1":
        renderer = make_renderer(1024)
        data = make_frames(seed, frames, renderer)
    elif world == "realistic":
        renderer, data = None, make_realistic_frames(seed, frames)
    else:
        raise ValueError(f"world must be 'v1' or 'realistic', got {world!r}")
    det = PersonDetector.from_checkpoint(path, score_threshold=score_threshold)
    dets, pos_err, pos_range = [], [], []
    current = None
    for f in data:
        meta = f.meta if f.meta is not None else renderer.meta
        if meta is not current:
            det.set_metadata(meta)
            current = meta
        out = det.detect(f.reflec, f.range)
        dets.append((out.boxes, out.scores))
        keep = out.scores >= position_score
        if len(f.boxes) and keep.any():
            iou = box_iou(out.boxes[keep], f.boxes)
            for i, j in enumerate(np.argmax(iou, axis=1)):
                if iou[i, j] >= 0.5 and not f.box_ignore[j] and np.all(np.isfinite(out.positions[keep][i])):
                    gt = f.people[f.box_person[j]]
                    pos_err.append(float(np.hypot(*(out.positions[keep][i][:2] - gt))))
                    pos_range.append(float(np.hypot(*gt)))
    res = evaluate_detections(data, dets, max_range=10.0, recall_score=position_score)
    res["ap50_all_ranges"] = evaluate_detections(data, dets, max_range=1e9)["ap50"]
    # Per sensor and width (a realistic set mixes OS0-128 and OS1-128 at 512-2,048 columns), to
    # see where the misses are; a mount height is not told apart here.
    sensors: dict[str, list[int]] = {}
    for i, f in enumerate(data):
        meta = f.meta if f.meta is not None else renderer.meta
        sensors.setdefault(f"{meta.prod_line or 'OS-0-128'} {f.range.shape[1]}", []).append(i)
    res["by_sensor"] = {}
    for name, idx in sorted(sensors.items(), key=lambda kv: (kv[0].split()[0], int(kv[0].split()[1]))):
        sub = evaluate_detections([data[i] for i in idx], [dets[i] for i in idx], max_range=10.0,
                                  recall_score=position_score)
        res["by_sensor"][name] = {"frames": len(idx), "people": sub["people"], "ap50": sub["ap50"],
                                  "recall": sub["recall"], "false_positives": sub["false_positives"]}
    e, r = np.asarray(pos_err), np.asarray(pos_range)
    near = r <= 8.0
    res["position_error_m"] = {"median_within_8m": float(np.median(e[near])) if near.any() else None,
                               "p90_within_8m": float(np.percentile(e[near], 90)) if near.any() else None,
                               "median_all": float(np.median(e)) if len(e) else None, "matched": int(len(e))}
    res["frames"], res["seed"], res["world"] = frames, seed, world
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint")
    ap.add_argument("--frames", type=int, default=200)
    ap.add_argument("--seed", type=int, default=9)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--world", default="v1", choices=("v1", "realistic"))
    ap.add_argument("--position-score", type=float, default=0.4, help="threshold for recall and positions")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    print(json.dumps(evaluate_checkpoint(args.checkpoint, args.frames, args.seed, position_score=args.position_score,
                                         world=args.world), indent=2))


if __name__ == "__main__":
    main()
