"""False positives on real scans, the threshold that keeps them rare, and ``ratatouille eval-detector``.

The real scans (:mod:`.real_data`) have no people, so every detection at or above the threshold on
one is a false positive; on a scan with people composited in (:mod:`.composite`) a detection is a
false positive unless it matches (IoU >= 0.5) a pasted person's box (an *ignore* fragment
included: finding a half-hidden person is not a false alarm).

The threshold is chosen on validation frames: the lowest score on a 0.01 grid at which the false
positives per real frame are at most the target. Cross-validated over the scans, each scan is
scored at the threshold chosen on the *other* scans, so no scan scores a threshold it chose.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from .metrics import match_frame

#: The detector node's score threshold before issue 18 (params/detector.yaml).
NODE_THRESHOLD = 0.4
THRESHOLD_GRID = np.round(np.arange(0.05, 0.96, 0.01), 2)
#: ``eval-detector --min-columns``.
MIN_COLUMNS_HELP = ("frames narrower than this many columns are widened (each column repeated) before the network, "
                    "as the node does; default: the checkpoint's width (meta input.width); 0: frames as they are")


def false_positive_scores(boxes, scores, gt_boxes=None, gt_ignore=None) -> np.ndarray:
    """Scores of the detections that match no person (all of them on a scan without people)."""
    scores = np.asarray(scores, dtype=np.float64).reshape(-1)
    if gt_boxes is None or len(gt_boxes) == 0:
        return scores
    counted = ~np.asarray(gt_ignore, dtype=bool) if gt_ignore is not None else np.ones(len(gt_boxes), bool)
    outcome, _ = match_frame(np.asarray(boxes).reshape(-1, 4), scores, np.asarray(gt_boxes).reshape(-1, 4),
                             counted)
    return scores[outcome == 0]


def fp_per_frame(fp_scores: Sequence[np.ndarray], threshold: float) -> float:
    """Mean number of false positives at or above ``threshold`` per frame."""
    if not len(fp_scores):
        return float("nan")
    return float(np.mean([np.sum(np.asarray(s) >= threshold) for s in fp_scores]))


def choose_threshold(fp_scores: Sequence[np.ndarray], target: float = 0.1, grid=THRESHOLD_GRID) -> float:
    """The lowest grid threshold with at most ``target`` false positives per frame (the grid's top
    when none has)."""
    for t in grid:
        if fp_per_frame(fp_scores, float(t)) <= target:
            return float(t)
    return float(grid[-1])


def cross_validated_fp(fp_scores: dict[str, np.ndarray], groups: dict[str, str] | None = None,
                       target: float = 0.1) -> dict:
    """Each scan scored at the threshold chosen on the scans outside its group (frames of one
    recording share a group: ``groups`` maps name -> group, default each scan its own)."""
    groups = groups or {k: k for k in fp_scores}
    per = {}
    for name, s in fp_scores.items():
        others = [v for k, v in fp_scores.items() if groups[k] != groups[name]]
        t = choose_threshold(others, target) if others else float(THRESHOLD_GRID[-1])
        per[name] = {"threshold": t, "false_positives": int(np.sum(np.asarray(s) >= t))}
    return {"fp_per_frame": float(np.mean([p["false_positives"] for p in per.values()])) if per else float("nan"),
            "per_scan": per, "target": target}


def detect_scans(detect: Callable, scans) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """(boxes, scores) of ``detect(reflec, range, meta)`` on each scan, by name."""
    return {s.name: detect(s.reflec, s.range, s.meta) for s in scans}


def real_report(detections: dict, threshold: float = NODE_THRESHOLD, groups=None, target: float = 0.1) -> dict:
    """False positives of detections on people-free scans: at ``threshold``, per scan and per frame,
    the cross-validated figure, and the threshold the scans would choose together."""
    fps = {k: np.asarray(v[1], dtype=np.float64) for k, v in detections.items()}
    per = {k: {"false_positives": int(np.sum(s >= threshold)),
               "top_scores": [round(float(x), 3) for x in np.sort(s)[::-1][:5]]} for k, s in fps.items()}
    return {"threshold": threshold, "frames": len(fps), "fp_per_frame": fp_per_frame(list(fps.values()), threshold),
            "per_scan": per, "threshold_for_target": choose_threshold(list(fps.values()), target),
            "cross_validated": cross_validated_fp(fps, groups, target)}


def recording_groups(scans) -> dict[str, str]:
    """Scans of one recording share a group (``index.json``'s ``source_path``)."""
    return {s.name: (s.info or {}).get("source_path", s.name) for s in scans}


def fold_report(folds: dict[str, dict], threshold: float) -> dict:
    """Cross-validation over fold models: ``folds`` maps a fold checkpoint to ``{"threshold": its
    own stored threshold, "scores": {held-out scan: detection scores}}``; each scan is scored only
    by the fold that held it out, at that fold's threshold and at ``threshold`` (the shipped one)."""
    own, shipped, seen = {}, {}, {}
    for name, fold in folds.items():
        for scan, scores in fold["scores"].items():
            if scan in seen:
                raise ValueError(f"scan {scan} is held out by both {seen[scan]} and {name}")
            seen[scan] = name
            s = np.asarray(scores, dtype=np.float64)
            own[scan] = {"fold": name, "threshold": fold["threshold"], "false_positives": int(np.sum(s >= fold["threshold"]))}
            shipped[scan] = int(np.sum(s >= threshold))
    n = max(len(own), 1)
    return {"scans": len(own), "threshold": threshold,
            "fp_per_frame_at_fold_thresholds": sum(v["false_positives"] for v in own.values()) / n,
            "fp_per_frame_at_threshold": sum(shipped.values()) / n,
            "per_scan": {k: {**own[k], "false_positives_at_threshold": shipped[k]} for k in own}}


def detector_fn(checkpoint: str | Path, threads: int = 1, score_threshold: float = 0.05,
                min_columns: int | None = None):
    """``detect(reflec, range, meta) -> (boxes, scores)`` of a checkpoint (exports for other
    image sizes are made in memory); ``min_columns``: see :class:`~.detector.PersonDetector`
    (None: the checkpoint's width, as the node runs it)."""
    from .detector import PersonDetector

    det = PersonDetector.from_checkpoint(checkpoint, score_threshold=score_threshold, threads=threads,
                                         min_columns=min_columns)
    state = {}

    def detect(reflec, range_counts, meta):
        key = (meta.height, meta.width, tuple(meta.pixel_shift_by_row.tolist()))
        if state.get("key") != key:
            det.set_metadata(meta)
            state["key"] = key
        out = det.detect(reflec, range_counts)
        return out.boxes, out.scores

    return detect


# ----------------------------------------------------------------------------- CLI
def add_subcommand(sub) -> None:
    from .real_data import DEFAULT_REAL_DIR

    p = sub.add_parser("eval-detector", help="a detector's false positives per real frame, synthetic AP50 "
                                             "and recall by range")
    p.add_argument("checkpoint")
    p.add_argument("--real-dir", default=str(DEFAULT_REAL_DIR),
                   help="directory of people-free real scans (index.json, frames/, metadata/)")
    p.add_argument("--threshold", type=float, default=None,
                   help=f"score threshold (default: the checkpoint's chosen one, else {NODE_THRESHOLD})")
    p.add_argument("--target", type=float, default=0.1, help="false positives per frame the threshold aims at")
    p.add_argument("--synthetic-frames", type=int, default=200, help="held-out synthetic frames (0: none)")
    p.add_argument("--seed", type=int, default=9, help="synthetic held-out set")
    p.add_argument("--world", default="realistic", choices=("v1", "realistic"),
                   help="synthetic frames: the first renderer's, or the realistic worlds with clutter")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--folds", default="",
                   help="comma-separated fold checkpoints (train-detector --val-backgrounds): each scores the "
                        "scans it held out, at its own threshold and at --threshold")
    p.add_argument("--min-columns", type=int, default=None, help=MIN_COLUMNS_HELP)
    p.add_argument("--json", default="", help="also write the report here")
    p.set_defaults(func=_cmd)


def _cmd(args) -> int:
    import torch

    from .real_data import load_scans
    from .yolox import load_checkpoint

    torch.set_num_threads(args.threads)
    threshold = args.threshold
    if threshold is None:
        meta = load_checkpoint(args.checkpoint)[1]
        threshold = float(meta.get("threshold", NODE_THRESHOLD))
    scans = load_scans(args.real_dir)
    detect = detector_fn(args.checkpoint, args.threads, min_columns=args.min_columns)
    report = {"checkpoint": str(args.checkpoint), "real": real_report(detect_scans(detect, scans), threshold,
                                                                      recording_groups(scans), args.target)}
    if args.folds:
        folds = {}
        for ckpt in [c for c in args.folds.split(",") if c]:
            meta = load_checkpoint(ckpt)[1]
            held = meta.get("train", {}).get("held_out_scans") or []
            if not held:
                raise ValueError(f"{ckpt}: held no scans out (train-detector --val-backgrounds)")
            fold_detect = detector_fn(ckpt, args.threads, min_columns=args.min_columns)
            folds[ckpt] = {"threshold": float(meta.get("threshold", NODE_THRESHOLD)),
                           "scores": {k: v[1] for k, v in detect_scans(fold_detect, [s for s in scans if s.name in held]).items()}}
        report["cross_validated_folds"] = fold_report(folds, threshold)
    if args.synthetic_frames:
        from .evaluate import evaluate_checkpoint
        report["synthetic"] = evaluate_checkpoint(args.checkpoint, args.synthetic_frames, args.seed,
                                                  position_score=threshold, world=args.world,
                                                  min_columns=args.min_columns)
    text = json.dumps(report, indent=2)
    print(text)
    if args.json:
        Path(args.json).write_text(text + "\n")
    return 0
