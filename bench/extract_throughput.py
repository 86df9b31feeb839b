"""Bag -> dataset extraction speed, as a multiple of real time (goal: >= 100x per process, no images).

Extracts the recorded simulation session shipped for CI (``test/data/collect_session``: every
stack topic, no images), copied N times, with one process and with two, and reports bag
seconds extracted per wall second.

    python bench/extract_throughput.py            # 8 copies
    python bench/extract_throughput.py --quick    # 2 copies

The last line is a one-line JSON summary.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "src"))

from ratatouille.bags.cli import extract_many  # noqa: E402
from ratatouille.bags.extract import ExtractConfig  # noqa: E402
from ratatouille.core.state_assembly import AssemblerConfig  # noqa: E402

BAG = ROOT / "test" / "data" / "collect_session"
# The bag's own state node took tracks as received: extracted by its rule, every published state
# is rebuilt at the first try, as a bag of today's node is with the default (prediction on).
CFG = ExtractConfig(assembler=AssemblerConfig(predict_tracks_to_tick=False))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--copies", type=int)
    args = ap.parse_args()
    copies = args.copies or (2 if args.quick else 8)
    with tempfile.TemporaryDirectory() as tmp:
        bags = []
        for i in range(copies):
            dst = Path(tmp) / f"copy{i}"
            shutil.copytree(BAG, dst)
            bags.append(dst)
        extract_many(bags[:1], cfg=CFG)         # warm: imports, typestore, page cache
        out = {}
        for workers in (1, 2):
            t0 = time.perf_counter()
            res = extract_many(bags, workers=workers, cfg=CFG)
            wall = time.perf_counter() - t0
            bad = [r.error for r in res if r.error]
            if bad:
                print("\n".join(bad), file=sys.stderr)
                return 1
            bag_s = sum(r.duration for r in res)
            samples = sum(r.samples for r in res)
            out[workers] = {"bag_s": bag_s, "wall_s": wall, "x_real_time": bag_s / wall,
                            "samples_per_s": samples / wall}
            print(f"{workers} process(es): {bag_s:.0f} s of bag in {wall:.2f} s wall = "
                  f"{bag_s / wall:.0f}x real time ({samples / wall:.0f} samples/s"
                  + (f", {bag_s / wall / workers:.0f}x per process)" if workers > 1 else ")"))
    summary = {"bench": "extract_throughput", "copies": copies, "cpus": os.cpu_count(),
               "x_real_time_1proc": round(out[1]["x_real_time"], 1),
               "x_real_time_2proc": round(out[2]["x_real_time"], 1),
               "goal_100x_per_process": out[1]["x_real_time"] >= 100.0}
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
