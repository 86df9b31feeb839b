"""Where the shipped detector's recall and AP50 go: its misses and false positives, by kind.

On the held-out realistic frames the model card scores (set 9, 200 frames, people within 10 m),
every counted person is put in one class:

* ``found``: a detection at or above the threshold matches them (IoU >= 0.5; greedy, as the
  recall figure);
* ``taken_by_another``: a detection at or above the threshold has IoU >= 0.5 with them, but the
  greedy matching gave it to another box it overlaps more (one box for two people);
* ``below_threshold``: otherwise, a detection with IoU >= 0.5 scores under the threshold;
* ``mislocalised``: otherwise, a detection at or above the threshold overlaps them by IoU
  0.1-0.5;
* ``unseen``: none of these (no detection of 0.01 or more with IoU >= 0.5, and none at the
  threshold with IoU >= 0.1).

Each class is broken down by sensor and width, range, box size in pixels, the share of the
person's unoccluded width that is visible, and whether another person's box overlaps theirs
(groups). False positives at the threshold are split as well: ``duplicate`` (IoU >= 0.5 with a
counted person another detection matched), ``on_a_person`` (IoU 0.1-0.5 with a counted person: a
box beside them), ``on_a_fragment`` (overlapping only an ignored or out-of-range box), and
``clutter`` (no person near). At most 100 candidates per frame enter NMS (as in COCO's
evaluation and the node), so in a busy frame the lowest-scored are cut. No training; writes
``experiments/results/detector/misses.json``.

    OMP_NUM_THREADS=1 python experiments/detector_misses.py [--checkpoint models/yolox_nano_person.pth]
"""

from __future__ import annotations

import argparse
import json
import math
from collections import Counter
from pathlib import Path

import numpy as np
import torch

from ratatouille.perception.evaluate import frame_detections, held_out_frames
from ratatouille.perception.metrics import box_iou, match_frame
from ratatouille.perception.yolox.loading import load_checkpoint

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "experiments" / "results" / "detector" / "misses.json"
CLASSES = ("found", "taken_by_another", "below_threshold", "mislocalised", "unseen")
PERSON_WIDTH_M = 0.56      # the renderer's person: cylinders of 0.28 m radius (render.person_boxes)


def person_rows(frame) -> list[dict]:
    """One row per counted box (not ignored, within 10 m) of ``frame``: its geometry."""
    rng = frame.box_range()
    width = frame.range.shape[1]
    rows = []
    for j, box in enumerate(frame.boxes):
        if frame.box_ignore[j] or rng[j] > 10.0:
            continue
        u0, v0, u1, v1 = (float(x) for x in box)
        dist = max(float(rng[j]), 0.05)
        exp_cols = 2 * math.asin(min(1.0, PERSON_WIDTH_M / 2 / dist)) / (2 * math.pi) * width
        others = np.delete(frame.boxes, j, axis=0)
        overlap = bool(len(others)) and bool((box_iou(box[None], others) > 0).any())
        rows.append({"box": j, "range_m": dist, "cols": u1 - u0, "rows": v1 - v0,
                     "visible_width": min((u1 - u0) / max(exp_cols, 1e-6), 1.0), "in_a_group": overlap})
    return rows


def classify(frame, boxes, scores, threshold: float) -> tuple[list[dict], list[str]]:
    """The counted people of one frame with their class, and the class of each false positive."""
    counted = (~frame.box_ignore) & (frame.box_range() <= 10.0)
    keep = scores >= threshold
    _, taken = match_frame(boxes[keep], scores[keep], frame.boxes, ~frame.box_ignore)
    iou = box_iou(boxes, frame.boxes) if len(boxes) and len(frame.boxes) else np.zeros((len(boxes), len(frame.boxes)))
    people = []
    for row in person_rows(frame):
        j = row["box"]
        if taken[j]:
            kind = "found"
        elif (iou[keep, j] >= 0.5).any():
            kind = "taken_by_another"
        elif (iou[~keep, j] >= 0.5).any():
            kind = "below_threshold"
        elif (iou[keep, j] >= 0.1).any():
            kind = "mislocalised"
        else:
            kind = "unseen"
        best = (iou[:, j] >= 0.5) & ~keep
        row.update(kind=kind, best_score=float(scores[best].max()) if best.any() else 0.0)
        people.append(row)
    out, _ = match_frame(boxes[keep], scores[keep], frame.boxes, counted)
    false = []
    for i in np.flatnonzero(out == 0):
        near, over = iou[keep][i] >= 0.1, iou[keep][i] >= 0.5
        false.append("duplicate" if (over & counted).any() else "on_a_person" if (near & counted).any()
                     else "on_a_fragment" if near.any() else "clutter")
    return people, false


def table(rows: list[dict], key, bins) -> dict:
    """Counts of each class per bin of ``key`` (a function of a row)."""
    res = {}
    for name, test in bins:
        sel = [r for r in rows if test(key(r))]
        c = Counter(r["kind"] for r in sel)
        res[name] = {"people": len(sel), **{k: c.get(k, 0) for k in CLASSES},
                     "recall": round(c.get("found", 0) / len(sel), 3) if sel else None}
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--checkpoint", default=str(ROOT / "models" / "yolox_nano_person.pth"))
    ap.add_argument("--threshold", type=float, help="default: the one stored in the checkpoint")
    ap.add_argument("--frames", type=int, default=200)
    ap.add_argument("--seed", type=int, default=9)
    ap.add_argument("--out", default=str(OUT))
    args = ap.parse_args()
    torch.set_num_threads(1)
    threshold = args.threshold
    if threshold is None:
        threshold = float(load_checkpoint(args.checkpoint)[1]["threshold"])
    data = held_out_frames(args.frames, args.seed, "realistic")
    dets = frame_detections(args.checkpoint, data, min_columns=0)   # frames as they are, as misses.json was measured
    people, false = [], []
    for f, (boxes, scores) in zip(data, dets):
        p, fp = classify(f, np.asarray(boxes), np.asarray(scores), threshold)
        sensor = f"{f.meta.prod_line or 'OS-0-128'} {f.range.shape[1]}"
        people += [{**r, "sensor": sensor} for r in p]
        false += fp
    everyone = Counter(r["kind"] for r in people)
    res = {
        "checkpoint": Path(args.checkpoint).name, "threshold": threshold, "frames": args.frames,
        "seed": args.seed, "world": "realistic", "people": len(people),
        "classes": {k: everyone.get(k, 0) for k in CLASSES},
        "recall": round(everyone.get("found", 0) / max(len(people), 1), 4),
        "by_sensor": table(people, lambda r: r["sensor"],
                           [(s, (lambda s: lambda v: v == s)(s)) for s in sorted({r["sensor"] for r in people})]),
        "by_range_m": table(people, lambda r: r["range_m"],
                            [(f"{lo}-{lo + 2}", (lambda lo: lambda v: lo <= v < lo + 2)(lo)) for lo in range(0, 10, 2)]),
        "by_box_rows": table(people, lambda r: r["rows"],
                             [("< 8", lambda v: v < 8), ("8-15", lambda v: 8 <= v < 16),
                              ("16-31", lambda v: 16 <= v < 32), (">= 32", lambda v: v >= 32)]),
        "by_box_cols": table(people, lambda r: r["cols"],
                             [("< 4", lambda v: v < 4), ("4-7", lambda v: 4 <= v < 8),
                              ("8-15", lambda v: 8 <= v < 16), (">= 16", lambda v: v >= 16)]),
        "by_visible_width": table(people, lambda r: r["visible_width"],
                                  [("0.5-0.75", lambda v: v < 0.75), ("0.75-0.9", lambda v: 0.75 <= v < 0.9),
                                   (">= 0.9", lambda v: v >= 0.9)]),
        "by_group": table(people, lambda r: r["in_a_group"],
                          [("alone", lambda v: not v), ("box overlaps another person's", lambda v: v)]),
        "below_threshold_scores": np.round(np.percentile(
            [r["best_score"] for r in people if r["kind"] == "below_threshold"] or [0.0], [10, 50, 90]), 3).tolist(),
        "false_positives": dict(Counter(false)),
    }
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
