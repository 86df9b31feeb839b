"""The expert with more room: its clearance margin against SR, closeness and the normalised reward.

Runs the sampling-MPC expert on the 54 episodes of the shipped ``validation`` suite once per
margin (``ExpertConfig.margin0``, the clearance it plans to keep beyond the reward's too-close
distance at the first step; the frozen expert has 0.04 m) and reports SR, CPM, navigation
time, the normalised reward against the frozen expert, the too-close steps, and the per-episode
smallest clearance (p10, p50). ``--checkpoints`` adds trained policies on the same episodes, so
the expert's clearance and theirs compare like with like. Chose the margin of
``study_v2.yaml``'s ``expert100k_m16`` dataset. About a minute per margin and half a minute per
policy on one core; writes ``experiments/results/v2/expert_margin.json``.

    OMP_NUM_THREADS=1 python experiments/expert_margin.py [--margins 0.04,0.10,0.16] \
        [--checkpoints runs/study_v2/paper_wd_s0/policy.pt,...]
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "experiments" / "results" / "v2" / "expert_margin.json"


def main(argv: list[str] | None = None) -> int:
    from ratatouille.sim.drivers import ExpertDriver
    from ratatouille.sim.evaluate import evaluate, expert_reference
    from ratatouille.sim.expert import ExpertConfig
    from ratatouille.sim.reward import RewardConfig
    from ratatouille.sim.scenarios import load_scenarios

    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--margins", default="0.04,0.10,0.16", help="comma-separated margins, m")
    ap.add_argument("--checkpoints", default="", help="comma-separated policy checkpoints to score alike")
    ap.add_argument("--scenarios", default="validation")
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    import torch

    torch.set_num_threads(1)   # the checkpoints' forward passes: one thread on the 2-core machine
    scenarios = load_scenarios(args.scenarios)
    reference = expert_reference(scenarios, args.workers)  # the frozen expert, cached
    penalty = RewardConfig().too_close
    rows = []
    drivers = [(f"expert, margin {float(m):.2f} m", {"margin0": float(m)}, ExpertDriver(ExpertConfig(margin0=float(m))))
               for m in args.margins.split(",") if m]
    drivers += [(c, {"checkpoint": c}, c) for c in args.checkpoints.split(",") if c]
    for label, what, driver in drivers:
        t0 = time.perf_counter()
        res = evaluate(driver, scenarios, args.workers, reference)
        eps, o = res["episodes"], res["overall"]
        clear = np.array([np.inf if e["min_clearance"] is None else e["min_clearance"] for e in eps])
        rows.append({**what, "episodes": len(eps), "success_rate": o["success_rate"],
                     "collisions_per_meter": o["collisions_per_meter"], "navigation_time": o["navigation_time"],
                     "normalized_reward": o["normalized_reward"],
                     "too_close_steps": int(round(sum(e["terms"].get("too_close", 0.0) for e in eps) / penalty)),
                     "too_close_episodes": sum(e["terms"].get("too_close", 0.0) < 0 for e in eps),
                     "min_clearance_p10": float(np.percentile(clear, 10)),
                     "min_clearance_p50": float(np.percentile(clear, 50)),
                     "outcomes": dict(Counter(e["outcome"] for e in eps)), "seconds": time.perf_counter() - t0})
        r = rows[-1]
        print(f"{label}: SR {r['success_rate']:.3f}, CPM {r['collisions_per_meter']:.4f}, "
              f"NT {r['navigation_time']:.1f} s, normalised {r['normalized_reward']:.3f}, "
              f"too-close steps {r['too_close_steps']} in {r['too_close_episodes']} episodes, min clearance p10 {r['min_clearance_p10']:.3f} "
              f"p50 {r['min_clearance_p50']:.3f} m, {r['outcomes']} ({r['seconds']:.0f} s)", flush=True)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    OUT.write_text(json.dumps({"scenarios": args.scenarios, "rows": rows}, indent=1) + "\n")
    print(f"wrote {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
