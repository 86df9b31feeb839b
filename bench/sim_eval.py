"""Simulator benchmark: raw steps/s, and the wall time of the 108-episode suite with a learned policy.

Also the wall time of 270 policy episodes (suite27 x 10 seeds: the shipped ``suite27_x10`` file
if there is one, else the suite's 27 scenarios with seeds 900000 + 10 i + k, k < 10, far from
every shipped seed), with the same worker counts; the goal is 270 episodes in 60 s or less.

Usage::

    python bench/sim_eval.py                 # fresh seeded policy, 1 and 2 workers, full suite27
    python bench/sim_eval.py --checkpoint runs/x/best.pt
    python bench/sim_eval.py --quick         # 1 seed per scenario (27 episodes); the 270 still run
    python bench/sim_eval.py --no-x10        # skip the 270 episodes

Prints the figures, then a one-line JSON summary as the very last line.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time

import numpy as np
import torch

from ratatouille.sim.evaluate import run_parallel
from ratatouille.sim.scenarios import episodes, load_scenarios, suite_path
from ratatouille.sim.world import World


def sim_steps_per_second(scenarios, seconds: float) -> float:
    """World.step + World.state calls per second with a fixed command (no driver cost)."""
    n, t0 = 0, time.perf_counter()
    k = 0
    while time.perf_counter() - t0 < seconds:
        sc = scenarios[k % len(scenarios)]
        w = World(sc, sc.seeds[0])
        k += 1
        while not w.done:
            w.state()
            w.step([0.6, 0.05])
            n += 1
    return n / (time.perf_counter() - t0)


X10_SEED_BASE = 900000


def x10_scenarios(scenarios) -> tuple[list, str]:
    """suite27 x 10 seeds: the shipped ``suite27_x10`` file, or ``scenarios`` with 10 fresh seeds each."""
    if suite_path("suite27_x10").exists():
        return load_scenarios("suite27_x10"), "suite27_x10.yaml"
    return ([sc.with_seeds([X10_SEED_BASE + 10 * i + k for k in range(10)]) for i, sc in enumerate(scenarios)],
            f"suite27 scenarios x seeds {X10_SEED_BASE} + 10 i + k (k < 10)")


def time_run(policy, items, w: int) -> tuple[float, list]:
    torch.set_num_threads(1)  # one thread per worker process, also for the in-process run
    t0 = time.perf_counter()
    res, _ = run_parallel(policy, items, workers=w)
    return time.perf_counter() - t0, res


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--checkpoint", help="policy checkpoint (default: a freshly initialised, seeded policy)")
    ap.add_argument("--scenarios", default="suite27")
    ap.add_argument("--quick", action="store_true", help="one episode per scenario, shorter step timing")
    ap.add_argument("--workers", default="1,2", help="worker counts to time")
    ap.add_argument("--no-x10", action="store_true", help="skip the 270-episode (suite27 x 10 seeds) timing")
    args = ap.parse_args(argv)

    scenarios = load_scenarios(args.scenarios)
    big, big_source = x10_scenarios(scenarios)
    if args.quick:
        scenarios = [sc.with_seeds(sc.seeds[:1]) for sc in scenarios]
    if args.checkpoint:
        policy, label = args.checkpoint, args.checkpoint
    else:
        from ratatouille.policy import PolicyConfig, RatatouillePolicy

        policy = RatatouillePolicy(PolicyConfig(), generator=torch.Generator().manual_seed(0))
        label = "fresh RatatouillePolicy(PolicyConfig()), seed 0"
    items = episodes(scenarios)
    sps = sim_steps_per_second(scenarios, 1.0 if args.quick else 3.0)
    print(f"simulator: {sps:.0f} steps/s (World.step + World.state, one process)")
    summary = {"sim_steps_per_s": round(sps, 1), "episodes": len(items), "policy": label}
    workers = [int(x) for x in args.workers.split(",")]
    for w in workers:
        wall, res = time_run(policy, items, w)
        steps = sum(r.steps for r in res)
        sr = float(np.mean([r.success for r in res]))
        print(f"{len(items)} episodes, {w} worker(s): {wall:.1f} s wall, {steps} steps "
              f"({steps / wall:.0f} steps/s), SR {sr:.3f}")
        summary[f"wall_s_{w}w"] = round(wall, 2)
        summary[f"policy_steps_{w}w"] = steps
    if not args.no_x10:
        big_items = episodes(big)
        summary.update(x10_episodes=len(big_items), x10_scenarios=big_source)
        for w in workers:
            wall, res = time_run(policy, big_items, w)
            steps = sum(r.steps for r in res)
            sr = float(np.mean([r.success for r in res]))
            print(f"{len(big_items)} episodes (x10 seeds), {w} worker(s): {wall:.1f} s wall, {steps} steps "
                  f"({steps / wall:.0f} steps/s), SR {sr:.3f}")
            summary[f"x10_wall_s_{w}w"] = round(wall, 2)
            summary[f"x10_policy_steps_{w}w"] = steps
        summary["goal_270_in_60s"] = (bool(min(summary[f"x10_wall_s_{w}w"] for w in workers) <= 60.0)
                                      if len(big_items) == 270 else None)
    summary.update(cpus=os.cpu_count(), python=platform.python_version(), torch=torch.__version__,
                   goal_108_in_60s=bool(min(v for k, v in summary.items() if k.startswith("wall_s_")) <= 60.0)
                   if len(items) == 108 else None)
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
