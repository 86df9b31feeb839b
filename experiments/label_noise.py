"""How noisy are the expert's labels?  Replan sampled states with several sampler seeds.

For each sampled step of expert-driven episodes, the expert's planner is copied (same warm start)
and asked for the same state's action with ``--reseeds`` different sampler seeds; the spread of
the first (v, omega) is the label noise a policy has to average out.  It also times a plan.

    python experiments/label_noise.py --episodes 12 --every 8
"""

from __future__ import annotations

import argparse
import copy
import json
import time

import numpy as np

from ratatouille.sim.expert import ExpertConfig, SamplingExpert
from ratatouille.sim.generator import generate
from ratatouille.sim.scenarios import episodes, load_scenarios
from ratatouille.sim.world import World


def measure(items, config: ExpertConfig, every: int, reseeds: int) -> dict:
    stds, times = [], []
    for sc, seed in items:
        world = World(sc, seed)
        expert = SamplingExpert(world, config, seed=seed)
        done = False
        while not done:
            if world.steps % every == every - 1 and world.pos.shape[0]:
                acts = []
                for k in range(reseeds):
                    twin = copy.deepcopy(expert)
                    twin.reseed(10_000 + k)
                    acts.append(twin.plan(world)[0])
                stds.append(np.std(np.array(acts), axis=0))
            t0 = time.perf_counter()
            a = expert.act(world)
            times.append(time.perf_counter() - t0)
            done = world.step(a).done
    s = np.array(stds)
    return {"states": len(s), "v_std": float(s[:, 0].mean()), "omega_std": float(s[:, 1].mean()),
            "plan_ms_p50": 1e3 * float(np.median(times))}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=12)
    ap.add_argument("--every", type=int, default=8)
    ap.add_argument("--reseeds", type=int, default=6)
    ap.add_argument("--samples", type=int, default=None)
    ap.add_argument("--iters", type=int, default=None)
    ap.add_argument("--elites", type=int, default=None)
    ap.add_argument("--tolerance", type=float, default=None, help="elite_mean_tolerance")
    ap.add_argument("--legacy", action="store_true",
                    help="the expert before the label-noise fix: one sampler stream per episode, no elite mean")
    args = ap.parse_args(argv)
    over = {k: v for k, v in (("samples", args.samples), ("iters", args.iters),
                                               ("elites", args.elites), ("elite_mean_tolerance", args.tolerance)) if v is not None}
    if args.legacy:
        over.update(step_seeded=False, elite_mean=False)
    config = ExpertConfig(**over)
    suite = [(sc, sc.seeds[0]) for sc in load_scenarios("suite27")[::4]][: args.episodes // 2]
    gen = episodes(generate("validation", args.episodes - len(suite)))
    out = measure(suite + gen, config, args.every, args.reseeds)
    out["config"] = {"samples": config.samples, "iters": config.iters, "elites": config.elites, "tolerance": config.elite_mean_tolerance,
                     "step_seeded": config.step_seeded, "elite_mean": config.elite_mean}
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
