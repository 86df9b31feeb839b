"""Non-maximum suppression for groups: the shipped detector's NMS IoU, chosen on validation.

`experiments/detector_misses.py` found the shipped detector's recall at 0.64 for people whose box
overlaps another person's (0.87 alone), with 23 of its 24 mislocalised misses there; YOLOX's NMS
at IoU 0.45 suppresses the lower-scored of two people whose boxes overlap that much. This sweeps
the NMS IoU with the weights unchanged. For each value, on the validation frames the trainer
used (realistic set 8, 60 frames): AP50 within 10 m, the score threshold by the trainer's rule
(the lowest on a 0.01 grid with at most 0.1 false positives per frame on the synthetic
validation frames and on the seven real training scans) and recall at it. The value with the
highest validation recall is chosen; only then are the chosen value and 0.45 scored on the
held-out frames of the model card (set 9, 200 frames), paired over frames (1,000 bootstrap
resamples). Writes ``experiments/results/detector/nms.json``.

    OMP_NUM_THREADS=1 python experiments/detector_nms.py [--checkpoint models/yolox_nano_person.pth]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from ratatouille.perception.detector import PersonDetector
from ratatouille.perception.eval_real import choose_threshold, false_positive_scores, fp_per_frame
from ratatouille.perception.evaluate import detector_detections as detections, held_out_frames
from ratatouille.perception.metrics import evaluate_detections
from ratatouille.perception.real_data import DEFAULT_REAL_DIR, load_scans

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "experiments" / "results" / "detector" / "nms.json"
GRID = (0.45, 0.5, 0.55, 0.6, 0.65, 0.7, 0.75)
SHIPPED_NMS = 0.45


def rule_threshold(val, val_dets, scan_dets) -> float:
    """The trainer's stored-threshold rule (train_detector._choose_threshold) on these detections."""
    syn = [false_positive_scores(b[s >= 0.05], s[s >= 0.05], f.boxes, f.box_ignore) for f, (b, s) in zip(val, val_dets)]
    real = [s[s >= 0.05] for _, s in scan_dets]
    return max(choose_threshold(real), choose_threshold(syn))


def paired(test, dets_a, t_a, dets_b, t_b, resamples: int = 1000, seed: int = 0) -> dict:
    """B - A on the same frames: AP50 and recall within 10 m, each at its own threshold."""
    def figures(idx):
        out = []
        for dets, t in ((dets_a, t_a), (dets_b, t_b)):
            r = evaluate_detections([test[i] for i in idx], [dets[i] for i in idx], max_range=10.0, recall_score=t)
            out.append(np.array([r["ap50"], r["recall"]]))
        return out[1] - out[0]

    full = figures(np.arange(len(test)))
    rng = np.random.default_rng(seed)
    draws = np.array([figures(rng.integers(0, len(test), len(test))) for _ in range(resamples)])
    lo, hi = np.nanpercentile(draws, [2.5, 97.5], axis=0)
    return {name: {"diff": float(full[k]), "low": float(lo[k]), "high": float(hi[k])}
            for k, name in enumerate(("ap50", "recall"))}


def sweep_setup(doc: str, out: Path):
    """A detector sweep's command line (``--checkpoint``, ``--real-dir``, ``--out``) and its frames:
    the trainer's validation frames (realistic set 8, 60), the card's held-out frames (set 9, 200)
    and the real scans."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--checkpoint", default=str(ROOT / "models" / "yolox_nano_person.pth"))
    ap.add_argument("--real-dir", default=str(DEFAULT_REAL_DIR))
    ap.add_argument("--out", default=str(out))
    args = ap.parse_args()
    torch.set_num_threads(1)
    val = held_out_frames(60, 8, "realistic")        # the trainer's validation frames (val_seed 8)
    test = held_out_frames(200, 9, "realistic")      # the card's held-out frames
    return args, val, test, load_scans(args.real_dir)


def main() -> None:
    args, val, test, scans = sweep_setup(__doc__, OUT)
    sweep, dets_test = [], {}
    for iou in GRID:
        # frames as they are, as nms.json was measured (before narrow frames were widened)
        det = PersonDetector.from_checkpoint(args.checkpoint, score_threshold=0.01, nms_iou=iou, min_columns=0)
        v, s = detections(det, val), detections(det, scans)
        t = rule_threshold(val, v, s)
        r = evaluate_detections(val, v, max_range=10.0, recall_score=t)
        syn_fp = fp_per_frame([false_positive_scores(b, sc, f.boxes, f.box_ignore) for f, (b, sc) in zip(val, v)], t)
        row = {"nms_iou": iou, "threshold": t, "val_ap50": r["ap50"], "val_recall": r["recall"],
               "val_fp_per_frame": syn_fp, "real_fp_per_frame": fp_per_frame([sc for _, sc in s], t),
               "real_max_score": float(max((sc.max() for _, sc in s if len(sc)), default=0.0))}
        sweep.append(row)
        print(json.dumps(row), flush=True)
        dets_test[iou] = detections(det, test)
    chosen = max(sweep, key=lambda r: (r["val_recall"], r["val_ap50"], -r["nms_iou"]))
    res = {"checkpoint": Path(args.checkpoint).name, "validation": {"world": "realistic", "seed": 8, "frames": 60},
           "test": {"world": "realistic", "seed": 9, "frames": 200}, "sweep": sweep, "chosen": chosen["nms_iou"]}
    by = {r["nms_iou"]: r for r in sweep}
    for iou in sorted({SHIPPED_NMS, chosen["nms_iou"]}):
        r = evaluate_detections(test, dets_test[iou], max_range=10.0, recall_score=by[iou]["threshold"])
        res[f"test_nms_{iou}"] = {"threshold": by[iou]["threshold"], "ap50": r["ap50"], "recall": r["recall"],
                                  "false_positives": r["false_positives"], "recall_by_range": r["recall_by_range"]}
    res["test_chosen_minus_shipped"] = paired(test, dets_test[SHIPPED_NMS], by[SHIPPED_NMS]["threshold"],
                                              dets_test[chosen["nms_iou"]], chosen["threshold"])
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(res, indent=2) + "\n")
    print(json.dumps({k: res[k] for k in res if k != "sweep"}, indent=2))


if __name__ == "__main__":
    main()
