"""Detector latency: one 128 x 1024 Ouster frame -> person detections with 3-D positions.

Times :meth:`ratatouille.perception.detector.PersonDetector.detect` (what the detector node calls)
on rendered frames, for YOLOX-nano and YOLOX-tiny (single class; the shipped nano model when it
exists, else fresh weights of the same shape: the cost does not depend on the weights, only the
post-processing load does, which the shipped model keeps realistic). Reports p50 / p99 and the
share of pre-processing (uint16 -> float tensor), the network, and post-processing (OpenCV NMS
and the range-image position rule), for the network frozen (TorchScript trace + freeze, what the
node runs) and in eager mode, for each torch thread count given.

Goal (issue 5): nano p50 <= 20 ms.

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


def detector_for(name: str, freeze: bool) -> tuple[PersonDetector, str]:
    if name == "nano" and SHIPPED.exists():
        return PersonDetector.from_checkpoint(SHIPPED, freeze=freeze), "shipped"
    return PersonDetector(YOLOX(yolox_config(name, num_classes=1)).eval(), channels="reflec_range",
                          freeze=freeze), "fresh"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer repetitions")
    ap.add_argument("--threads", default="1", help="torch thread counts to time, e.g. 1,2 (on a shared 2-core "
                    "machine two threads can be far slower: OpenMP threads wait for each other)")
    args = ap.parse_args()
    reps, warmup = (30, 5) if args.quick else (200, 20)
    renderer = make_renderer(1024)
    frames = make_frames(9, 8, renderer)            # held-out evaluation seed (not training)
    summary = {}
    for name, freeze in (("nano", True), ("nano", False), ("tiny", True), ("tiny", False)):
        for threads in (int(t) for t in args.threads.split(",")):
            torch.set_num_threads(threads)
            det, weights = detector_for(name, freeze)
            det.set_metadata(renderer.meta)
            mode = "frozen" if freeze else "eager"
            totals, parts = [], {"pre": [], "net": [], "post": []}
            for i in range(warmup + reps):
                f = frames[i % len(frames)]
                t0 = time.perf_counter()
                out = det.detect(f.reflec, f.range)
                dt = time.perf_counter() - t0
                if i >= warmup:
                    totals.append(dt)
                    for k in parts:
                        parts[k].append(out.timing[k])
            stats = percentiles(totals)
            total = sum(np.sum(v) for v in parts.values())
            share = {k: float(np.sum(v) / total) for k, v in parts.items()}
            key = f"{name}_{mode}_t{threads}"
            summary[key] = {"p50_ms": round(stats["p50_ms"], 2), "p99_ms": round(stats["p99_ms"], 2),
                            "share": {k: round(v, 3) for k, v in share.items()}, "weights": weights}
            print(f"YOLOX-{name:4s} {mode:6s} threads {threads}: p50 {stats['p50_ms']:7.2f} ms  p99 {stats['p99_ms']:7.2f} ms"
                  f"  pre {100 * share['pre']:4.1f} %  net {100 * share['net']:4.1f} %"
                  f"  post {100 * share['post']:4.1f} %  ({weights} weights, {reps} frames)")
    best_nano = min(v["p50_ms"] for k, v in summary.items() if k.startswith("nano"))
    print(f"goal nano p50 <= 20 ms: {'met' if best_nano <= 20 else 'NOT met'} (best {best_nano:.1f} ms)")
    print(json.dumps({"frame": "128x1024", **summary, "nano_best_p50_ms": best_nano}))


if __name__ == "__main__":
    main()
