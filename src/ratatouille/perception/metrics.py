"""Detection metrics: AP at IoU 0.5 (VOC all-point interpolation) and recall by range."""

from __future__ import annotations

import numpy as np


def box_iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Pairwise IoU of (x0, y0, x1, y1) boxes: (A, B)."""
    a, b = np.asarray(a, np.float64).reshape(-1, 4), np.asarray(b, np.float64).reshape(-1, 4)
    tl = np.maximum(a[:, None, :2], b[None, :, :2])
    br = np.minimum(a[:, None, 2:], b[None, :, 2:])
    inter = np.clip(br - tl, 0, None).prod(-1)
    area = lambda x: np.clip(x[:, 2:] - x[:, :2], 0, None).prod(-1)  # noqa: E731
    return inter / np.maximum(area(a)[:, None] + area(b)[None, :] - inter, 1e-9)


def match_frame(det_boxes, det_scores, gt_boxes, gt_counted, iou_threshold: float = 0.5):
    """Greedy matching of one frame (highest score first).

    Returns, per detection, +1 (true positive), 0 (false positive) or -1 (matched a ground truth
    that is not counted: out of range or ignored; neither), and per ground truth whether matched.
    """
    order = np.argsort(-np.asarray(det_scores), kind="stable")
    iou = box_iou(det_boxes, gt_boxes)
    taken = np.zeros(len(gt_boxes), dtype=bool)
    outcome = np.zeros(len(det_scores), dtype=np.int64)
    for i in order:
        if len(gt_boxes) == 0:
            break
        cand = np.where(taken, -1.0, iou[i])
        j = int(np.argmax(cand))
        if cand[j] >= iou_threshold:
            taken[j] = True
            outcome[i] = 1 if gt_counted[j] else -1
        else:
            # a duplicate on an already matched uncounted box is not penalised either
            if len(gt_boxes) and np.any((iou[i] >= iou_threshold) & ~gt_counted):
                outcome[i] = -1
    return outcome, taken


def average_precision(scores: np.ndarray, outcome: np.ndarray, n_gt: int) -> float:
    """AP from all detections' scores and outcomes (+1 TP, 0 FP, -1 ignored) over ``n_gt`` boxes."""
    keep = outcome >= 0
    scores, tp = np.asarray(scores)[keep], (np.asarray(outcome)[keep] == 1)
    if n_gt == 0:
        return float("nan")
    order = np.argsort(-scores, kind="stable")
    tp = tp[order]
    ctp, cfp = np.cumsum(tp), np.cumsum(~tp)
    recall = ctp / n_gt
    precision = ctp / np.maximum(ctp + cfp, 1)
    mrec = np.concatenate([[0.0], recall, [1.0]])
    mpre = np.concatenate([[1.0], precision, [0.0]])
    mpre = np.maximum.accumulate(mpre[::-1])[::-1]
    idx = np.nonzero(mrec[1:] != mrec[:-1])[0]
    return float(np.sum((mrec[idx + 1] - mrec[idx]) * mpre[idx + 1]))


def evaluate_detections(frames, detections, max_range: float = 10.0,
                        range_bins=(0, 2, 4, 6, 8, 10, 15, 20), recall_score: float = 0.3) -> dict:
    """AP50 and recall (at ``recall_score``) for people within ``max_range``, and recall by range bin.

    Parameters
    ----------
    frames : list of render.Frame
    detections : list of (boxes (M, 4), scores (M,))
    """
    all_scores, all_outcomes, n_gt = [], [], 0
    hit_range, gt_range = [], []
    for f, (boxes, scores) in zip(frames, detections):
        rng = f.box_range()
        counted = (~f.box_ignore) & (rng <= max_range)
        out, _ = match_frame(boxes, scores, f.boxes, counted)
        all_scores.append(np.asarray(scores)), all_outcomes.append(out)
        n_gt += int(counted.sum())
        sel = np.asarray(scores) >= recall_score
        _, taken = match_frame(np.asarray(boxes)[sel], np.asarray(scores)[sel], f.boxes, ~f.box_ignore)
        real = ~f.box_ignore
        gt_range.append(rng[real]), hit_range.append(taken[real])
    scores = np.concatenate(all_scores) if all_scores else np.zeros(0)
    outcomes = np.concatenate(all_outcomes) if all_outcomes else np.zeros(0, np.int64)
    gr = np.concatenate(gt_range) if gt_range else np.zeros(0)
    hr = np.concatenate(hit_range) if hit_range else np.zeros(0, bool)
    recall = {}
    for lo, hi in zip(range_bins[:-1], range_bins[1:]):
        m = (gr >= lo) & (gr < hi)
        recall[f"{lo}-{hi} m"] = {"recall": float(hr[m].mean()) if m.any() else None, "people": int(m.sum())}
    near = gr <= max_range
    return {"ap50": average_precision(scores, outcomes, n_gt), "people": n_gt,
            # the recall goal's figure: people within max_range found at recall_score
            "recall": float(hr[near].mean()) if near.any() else None,
            "false_positives": int(np.sum((outcomes == 0) & (scores >= recall_score))),
            "recall_by_range": recall, "max_range": max_range, "recall_score": recall_score}
