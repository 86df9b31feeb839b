"""Tune the data-collection mix to the paper's expert share (27 % of actions from the expert).

The mix (``ratatouille.sim.drivers.MixDriver``) lets the human-blind MPC drive and hands the
joystick to the expert while the humans' cost of the MPC's plan is high. With its default
thresholds it gave 69.5 % expert actions on suite27 (docs/simulator.md), far above the paper's
real data, because the scenes put people on the path. This script runs the mix at each
threshold setting of ``GRID`` on a pilot: every ``--every``-th episode of the study's
``mix100k`` dataset spec (the same scenes and seeds, so nothing here is an evaluation episode),
and reports, per setting, the expert share of the goal-reaching episodes (what ``collect
--success-only`` keeps), how many reach the goal, and the outcomes. The setting whose share is
nearest the target is written to ``experiments/results/v2/mix_share.json``; the study's
``mix100k`` dataset uses it.

``--dataset`` pilots another mix dataset of the study (its scenes, seeds and ``expert:``
mapping) and writes ``mix_share_<dataset>.json``; ``--grid`` replaces the settings. An expert
with a larger margin scores the MPC's plans as costlier, so it needs higher thresholds for the
same share.

    OMP_NUM_THREADS=1 python experiments/mix_share.py [--every 15] [--workers 1]
    OMP_NUM_THREADS=1 python experiments/mix_share.py --dataset mix100k_m16 --grid 60,20,1 120,40,1
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
STUDY = ROOT / "experiments" / "study_v2.yaml"
OUT = ROOT / "experiments" / "results" / "v2" / "mix_share.json"
TARGET = 0.27
#: (take_cost, release_cost, release_steps): the default first, then later takeovers (a higher
#: take cost) and earlier hand-backs (a third of it, after one calm step). A first pilot of 20
#: episodes gave shares 0.54 (default), 0.385 (take 24) and 0.187 (take 60; 150: 0.006, with 9 of
#: 20 episodes colliding), so the grid brackets 27 % between 24 and 60.
GRID = [(1.5, 0.5, 4), (24.0, 8.0, 1), (32.0, 10.0, 1), (40.0, 13.0, 1), (48.0, 16.0, 1), (60.0, 20.0, 1)]


def pilot_items(args: dict, every: int) -> list:
    """Every ``every``-th (scenario, seed) of a dataset's collection (``run_study.collection_args``),
    in collection order."""
    from ratatouille.sim.collect import collection_items

    items, _ = collection_items(args["scenarios"], args["repeats"], args["seed"], no_cw=args["no_cw"],
                                extra=args["extra"])
    return items[::every]


def kept_share(results) -> tuple[float, int, int]:
    """Expert share over the goal-reaching episodes' steps, their count and their steps."""
    kept = [r for r in results if r.success]
    steps = sum(r.steps for r in kept)
    share = sum(r.expert_share * r.steps for r in kept) / steps if steps else float("nan")
    return share, len(kept), steps


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--every", type=int, default=15, help="pilot: every k-th episode of the dataset's spec")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--target", type=float, default=TARGET)
    ap.add_argument("--dataset", default="mix100k", help="the study's mix dataset whose spec is piloted")
    ap.add_argument("--grid", nargs="+", metavar="TAKE,RELEASE,STEPS", help=f"settings (default {GRID})")
    args = ap.parse_args(argv)
    if args.every < 1 or args.workers < 1 or not 0.0 <= args.target <= 1.0:
        ap.error("--every and --workers must be >= 1 and --target a share in [0, 1]")
    from run_study import collection_args
    from ratatouille.sim.collect import collection_driver
    from ratatouille.sim.drivers import MixConfig
    from ratatouille.sim.evaluate import run_parallel

    datasets = yaml.safe_load(STUDY.read_text())["datasets"]
    if args.dataset not in datasets:
        ap.error(f"--dataset {args.dataset!r} is not one of the study's ({', '.join(datasets)})")
    spec = datasets[args.dataset]
    if spec.get("driver") != "mix":
        ap.error(f"dataset {args.dataset} is not collected by the mix")
    # Every setting is checked before the first pilot (minutes each), so a bad one loses nothing.
    try:
        grid = [(float(t), float(r), int(n)) for t, r, n in (g.split(",") for g in args.grid)] if args.grid else GRID
        configs = [MixConfig(take_cost=t, release_cost=r, release_steps=n) for t, r, n in grid]
    except ValueError as e:
        ap.error(f"--grid {args.grid or GRID}: {e}")
    try:
        collection = collection_args(spec)      # its expert: and mix: checked (and its scenes generated)
    except ValueError as e:
        ap.error(f"dataset {args.dataset}: {e}")
    out = OUT if args.dataset == "mix100k" else OUT.with_name(f"mix_share_{args.dataset}.json")
    items, expert = pilot_items(collection, args.every), collection["expert"]
    rows = []
    for cfg in configs:
        take, release, steps = cfg.take_cost, cfg.release_cost, cfg.release_steps
        t0 = time.perf_counter()
        results, _ = run_parallel(collection_driver(cfg, expert), items, args.workers)
        share, kept, kept_steps = kept_share(results)
        rows.append({"take_cost": take, "release_cost": release, "release_steps": steps,
                     "expert_share_kept": share, "episodes": len(results), "goal": kept, "kept_steps": kept_steps,
                     "outcomes": dict(Counter(r.outcome for r in results)), "seconds": time.perf_counter() - t0})
        print(f"{cfg}: expert share {share:.3f} over {kept}/{len(results)} goal episodes, "
              f"outcomes {rows[-1]['outcomes']} ({rows[-1]['seconds']:.0f} s)", flush=True)
    best = min(rows, key=lambda r: abs(r["expert_share_kept"] - args.target))
    doc = {"dataset": args.dataset, "expert": spec.get("expert") or {}, "target": args.target,
           "pilot_every": args.every, "pilot_episodes": len(items), "grid": rows,
           "chosen": {k: best[k] for k in ("take_cost", "release_cost", "release_steps")},
           "chosen_share": best["expert_share_kept"]}
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"chosen {doc['chosen']} (pilot share {best['expert_share_kept']:.3f}); wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
