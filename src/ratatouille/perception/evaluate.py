"""Evaluate a detector checkpoint on held-out synthetic frames: AP50 and recall within 10 m (also
per sensor and width), recall by range, and the 3-D position error of matched detections.

    python -m ratatouille.perception.evaluate models/yolox_nano_person.pth [--frames 200] [--seed 9] [--world realistic]
    python -m ratatouille.perception.evaluate NEW.pth --position-score 0.6 --baseline OLD.pth --baseline-score 0.58

``--baseline`` scores two checkpoints on the same frames and gives the candidate's AP50 and recall
minus the baseline's, with paired bootstrap intervals over frames.

``world``: ``v1`` (the first renderer's scenes, OS0-128 1024 columns) or ``realistic``
(:func:`~.synth_data.make_realistic_frames`: clutter, several sensors and widths).

Frames narrower than the checkpoint's width are widened as the node widens them
(:mod:`.detector`); ``--min-columns 0`` scores frames as they are, as every figure recorded before
that was measured.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import replace

import numpy as np
import torch

from .detector import PersonDetector
from .metrics import box_iou, evaluate_detections
from .synth_data import make_frames, make_realistic_frames, make_renderer


def evaluate_checkpoint(path: str, frames: int = 200, seed: int = 9, score_threshold: float = 0.01,
                        position_score: float = 0.4, world: str = "v1", min_columns: int | None = None) -> dict:
    """Metrics of ``path`` on ``frames`` frames of held-out set ``seed`` (never a training seed);
    ``min_columns``: see :class:`~.detector.PersonDetector` (None: the checkpoint's width, as the
    node runs it; 0: frames as they are)."""
    data = held_out_frames(frames, seed, world)
    det = PersonDetector.from_checkpoint(path, score_threshold=score_threshold, min_columns=min_columns)
    dets, pos_err, pos_range = [], [], []
    current = None
    for f in data:
        if f.meta is not current:
            det.set_metadata(f.meta)
            current = f.meta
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
    res["by_sensor"] = by_sensor(data, dets, position_score)
    e, r = np.asarray(pos_err), np.asarray(pos_range)
    near = r <= 8.0
    res["position_error_m"] = {"median_within_8m": float(np.median(e[near])) if near.any() else None,
                               "p90_within_8m": float(np.percentile(e[near], 90)) if near.any() else None,
                               "median_all": float(np.median(e)) if len(e) else None, "matched": int(len(e))}
    res["frames"], res["seed"], res["world"] = frames, seed, world
    res["min_columns"] = det.min_columns
    return res


def by_sensor(data: list, dets: list, recall_score: float) -> dict:
    """AP50, recall and false positives within 10 m per sensor and width: a realistic set mixes
    OS0-128 and OS1-128 at 512-2,048 columns, and this shows where the misses are (a mount height
    is not told apart)."""
    sensors: dict[str, list[int]] = {}
    for i, f in enumerate(data):
        sensors.setdefault(f"{f.meta.prod_line or 'OS-0-128'} {f.range.shape[1]}", []).append(i)
    out = {}
    for name, idx in sorted(sensors.items(), key=lambda kv: (kv[0].split()[0], int(kv[0].split()[1]))):
        sub = evaluate_detections([data[i] for i in idx], [dets[i] for i in idx], max_range=10.0,
                                  recall_score=recall_score)
        out[name] = {"frames": len(idx), "people": sub["people"], "ap50": sub["ap50"],
                     "recall": sub["recall"], "false_positives": sub["false_positives"]}
    return out


def held_out_frames(frames: int, seed: int, world: str) -> list:
    """The frames of held-out set ``seed`` in ``world``, each with its sensor's metadata."""
    if world == "v1":
        renderer = make_renderer(1024)
        return [replace(f, meta=renderer.meta) for f in make_frames(seed, frames, renderer)]
    if world == "realistic":
        return make_realistic_frames(seed, frames)
    raise ValueError(f"world must be 'v1' or 'realistic', got {world!r}")


def frame_detections(path: str, data: list, **detector_kwargs) -> list:
    """(boxes, scores) of checkpoint ``path`` on each frame, every score down to 0.01."""
    return detector_detections(PersonDetector.from_checkpoint(path, score_threshold=0.01, **detector_kwargs), data)


def detector_detections(det: PersonDetector, items) -> list:
    """(boxes, scores) of ``det`` on each of ``items`` (frames or scans, each with its ``meta``)."""
    out, current = [], None
    for f in items:
        if f.meta is not current:
            det.set_metadata(f.meta)
            current = f.meta
        o = det.detect(f.reflec, f.range)
        out.append((o.boxes, o.scores))
    return out


def compare_checkpoints(baseline: str, candidate: str, baseline_score: float, candidate_score: float,
                        frames: int = 200, seed: int = 9, world: str = "realistic", resamples: int = 1000,
                        ci_seed: int = 0, min_columns: int | None = None) -> dict:
    """Candidate minus baseline on the same held-out frames: AP50 and recall within 10 m (each at its
    own threshold), with 95 % percentile-bootstrap intervals over frames (paired: one resample of
    frames scores both)."""
    data = held_out_frames(frames, seed, world)
    dets = {"baseline": frame_detections(baseline, data, min_columns=min_columns),
            "candidate": frame_detections(candidate, data, min_columns=min_columns)}
    score = {"baseline": baseline_score, "candidate": candidate_score}

    def figures(idx):
        out = {}
        for who in dets:
            r = evaluate_detections([data[i] for i in idx], [dets[who][i] for i in idx], max_range=10.0,
                                    recall_score=score[who])
            out[who] = np.array([r["ap50"], r["recall"] if r["recall"] is not None else np.nan])
        return out

    full = figures(np.arange(len(data)))
    rng = np.random.default_rng(ci_seed)
    diffs = []
    for _ in range(resamples):
        f = figures(rng.integers(0, len(data), len(data)))
        diffs.append(f["candidate"] - f["baseline"])
    lo, hi = np.nanpercentile(np.array(diffs), [2.5, 97.5], axis=0)
    res = {"baseline": baseline, "candidate": candidate, "baseline_score": baseline_score,
           "candidate_score": candidate_score, "frames": frames, "seed": seed, "world": world,
           "resamples": resamples, "ci_seed": ci_seed, "min_columns": min_columns}
    for k, name in enumerate(("ap50", "recall")):
        res[name] = {"baseline": float(full["baseline"][k]), "candidate": float(full["candidate"][k]),
                     "diff": float(full["candidate"][k] - full["baseline"][k]), "low": float(lo[k]), "high": float(hi[k])}
    return res


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("checkpoint")
    ap.add_argument("--frames", type=int, default=200)
    ap.add_argument("--seed", type=int, default=9)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--world", default="v1", choices=("v1", "realistic"))
    ap.add_argument("--position-score", type=float, default=0.4, help="threshold for recall and positions")
    ap.add_argument("--baseline", help="compare with this checkpoint on the same frames, paired (bootstrap over frames)")
    ap.add_argument("--baseline-score", type=float, help="the baseline's threshold (default: --position-score)")
    ap.add_argument("--resamples", type=int, default=1000, help="bootstrap resamples of the comparison")
    ap.add_argument("--min-columns", type=int, default=None,
                    help="frames narrower than this are widened before the network, as the node does "
                         "(default: the checkpoint's width; 0: frames as they are)")
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    if args.baseline:
        print(json.dumps(compare_checkpoints(args.baseline, args.checkpoint,
                                             args.position_score if args.baseline_score is None else args.baseline_score,
                                             args.position_score, args.frames, args.seed, args.world, args.resamples,
                                             min_columns=args.min_columns),
                         indent=2))
        return
    print(json.dumps(evaluate_checkpoint(args.checkpoint, args.frames, args.seed, position_score=args.position_score,
                                         world=args.world, min_columns=args.min_columns), indent=2))


if __name__ == "__main__":
    main()
