"""Detector latency: one 128 x 1024 Ouster frame -> person detections with 3-D positions.

Times :meth:`ratatouille.perception.detector.PersonDetector.detect` (what the detector node calls)
on rendered frames, for YOLOX-nano and YOLOX-tiny (single class; the shipped nano model when it
exists, else fresh weights of the same shape: the cost does not depend on the weights, only the
post-processing load does, which the shipped model keeps realistic). Reports p50 / p99 and the
share of pre-processing (uint16 -> float tensor), the network, and post-processing (OpenCV NMS
and the range-image position rule) for each backend: ONNX Runtime (what the node runs by
default), the frozen TorchScript trace (``backend: torch``) and eager torch. The backends of one
model are timed frame by frame in turn, in the same process, so a load that comes and goes
weighs on each alike; ``speedup`` is the frozen trace's p50 over ONNX Runtime's.

Goals: nano p50 <= 20 ms (issue 5); on ONNX Runtime p50 <= 15 ms and >= 1.8x the torch
path (issue 16).

    python bench/detector_latency.py [--quick] [--threads 1,2]
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch

from common import percentiles
from ratatouille.perception.detector import PersonDetector
from ratatouille.perception.synth_data import make_frames, make_renderer
from ratatouille.perception.yolox import YOLOX, yolox_config

SHIPPED = Path(__file__).resolve().parents[1] / "models" / "yolox_nano_person.pth"


VARIANTS = (("onnxruntime", {"backend": "onnxruntime"}), ("frozen", {"backend": "torch", "freeze": True}),
            ("eager", {"backend": "torch", "freeze": False}))


def detector_for(name: str, threads: int, **kwargs) -> tuple[PersonDetector, str]:
    if name == "nano" and SHIPPED.exists():
        return PersonDetector.from_checkpoint(SHIPPED, threads=threads, **kwargs), "shipped"
    return PersonDetector(YOLOX(yolox_config(name, num_classes=1)).eval(), channels="reflec_range",
                          threads=threads, **kwargs), "fresh"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repetitions")
    ap.add_argument("--threads", default="1", help="thread counts to time, e.g. 1,2 (on a shared 2-core "
                    "machine two threads can be far slower: OpenMP threads wait for each other)")
    args = ap.parse_args()
    reps, warmup = (30, 5) if args.quick else (200, 20)
    renderer = make_renderer(1024)
    frames = make_frames(9, 8, renderer)            # held-out evaluation seed (not training)
    summary = {}
    for name in ("nano", "tiny"):
        for threads in (int(t) for t in args.threads.split(",")):
            torch.set_num_threads(threads)
            dets = {}
            for mode, kwargs in VARIANTS:
                det, weights = detector_for(name, threads, **kwargs)
                det.set_metadata(renderer.meta)
                dets[mode] = det
            totals = {m: [] for m in dets}
            parts = {m: {"pre": [], "net": [], "post": []} for m in dets}
            for i in range(warmup + reps):
                f = frames[i % len(frames)]
                for mode, det in dets.items():      # in turn, frame by frame
                    t0 = time.perf_counter()
                    out = det.detect(f.reflec, f.range)
                    dt = time.perf_counter() - t0
                    if i >= warmup:
                        totals[mode].append(dt)
                        for k in parts[mode]:
                            parts[mode][k].append(out.timing[k])
            for mode in dets:
                stats = percentiles(totals[mode])
                total = sum(np.sum(v) for v in parts[mode].values())
                share = {k: float(np.sum(v) / total) for k, v in parts[mode].items()}
                key = f"{name}_{mode}_t{threads}"
                summary[key] = {"p50_ms": round(stats["p50_ms"], 2), "p99_ms": round(stats["p99_ms"], 2),
                                "share": {k: round(v, 3) for k, v in share.items()}, "weights": weights}
                print(f"YOLOX-{name:4s} {mode:11s} threads {threads}: p50 {stats['p50_ms']:7.2f} ms  "
                      f"p99 {stats['p99_ms']:7.2f} ms  pre {100 * share['pre']:4.1f} %  net {100 * share['net']:4.1f} %"
                      f"  post {100 * share['post']:4.1f} %  ({weights} weights, {reps} frames)")
            speedup = summary[f"{name}_frozen_t{threads}"]["p50_ms"] / summary[f"{name}_onnxruntime_t{threads}"]["p50_ms"]
            summary[f"{name}_speedup_t{threads}"] = round(speedup, 3)
            print(f"YOLOX-{name:4s} threads {threads}: ONNX Runtime x{speedup:.2f} the frozen torch path")
    ort_p50 = summary["nano_onnxruntime_t1"]["p50_ms"] if "nano_onnxruntime_t1" in summary else float("nan")
    speedup = summary.get("nano_speedup_t1", float("nan"))
    goals = {"goal_nano_p50_le_20ms": ort_p50 <= 20, "goal_nano_ort_p50_le_15ms": ort_p50 <= 15,
             "goal_nano_ort_speedup_ge_1_8": speedup >= 1.8}
    print(f"goals: ONNX Runtime nano p50 {ort_p50:.1f} ms (<= 15: {'met' if goals['goal_nano_ort_p50_le_15ms'] else 'NOT met'}), "
          f"x{speedup:.2f} the torch path (>= 1.8: {'met' if goals['goal_nano_ort_speedup_ge_1_8'] else 'NOT met'})")
    print(json.dumps({"bench": "detector_latency", "quick": args.quick, "frame": "128x1024", **summary, **goals}))


if __name__ == "__main__":
    main()
