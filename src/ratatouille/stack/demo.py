"""``ratatouille demo``: the whole offline pipeline, end to end, in a few minutes.

1. Collect demonstrations in the simulator with the data-collection mix (the
   path-tracking MPC drives, the privileged expert takes over when humans need
   it), on the 27 scenario types with fresh seeds.
2. Train the Ratatouille preset on them (the ``cpu`` schedule's ratios, fewer
   steps).
3. Evaluate the trained policy closed loop on the 27-scenario suite (and every
   shipped model in ``models/``), beside the expert and the MPC, and print SR,
   CPM, NT and normalised reward.

No ROS: the offline pipeline only (the main job, the node stack closed loop, is
:mod:`ratatouille.stack.stack_eval`).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from ratatouille import REPO_ROOT

MODELS_DIR = REPO_ROOT / "models"


def run_demo(args: argparse.Namespace) -> int:
    from ratatouille.learn.presets import make_config, scaled_schedule
    from ratatouille.sim.metrics import format_table
    from ratatouille.sim.collect import collect
    from ratatouille.sim.evaluate import evaluate, expert_reference, make_closed_loop_evaluator
    from ratatouille.sim.scenarios import load_scenarios
    from ratatouille.learn.train import train

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    suite = load_scenarios(args.scenarios)
    data = out / "demos.npz"
    if not data.exists():
        print(f"[demo] 1/3 collecting {args.repeats} mix episodes per scenario type ...", flush=True)
        stats = collect("mix", suite, data, repeats=args.repeats, seed=args.seed, workers=args.workers,
                        progress_bar=True)
        print(f"[demo] kept {stats['kept']}/{stats['episodes']} episodes, {stats['samples']} samples, "
              f"expert actions {100 * stats['expert_share']:.0f}%", flush=True)
    else:
        print(f"[demo] 1/3 reusing {data}")

    print(f"[demo] 2/3 training the ratatouille preset for {args.steps} steps ...", flush=True)
    cfg = make_config("ratatouille", "cpu", seed=args.seed, **scaled_schedule(args.steps))
    evaluator = make_closed_loop_evaluator(cfg.val_scenarios, cfg.val_episodes, workers=args.workers)
    train(cfg, data, out / "train", evaluator=evaluator)

    print("[demo] 3/3 closed-loop evaluation ...", flush=True)
    scenarios = [sc.with_seeds(sc.seeds[:args.episodes_per_scenario]) for sc in suite]
    reference = expert_reference(scenarios, workers=args.workers, progress_bar=True)
    drivers = {"expert": "expert", "mpc (ignores humans)": "mpc",
               "demo policy (just trained)": str(out / "train" / "policy.pt")}
    for shipped in sorted(MODELS_DIR.glob("*.pt")):
        drivers[f"shipped {shipped.name}"] = str(shipped)
    rows = {}
    for name, spec in drivers.items():
        rows[name] = evaluate(spec, scenarios, workers=args.workers, reference=reference,
                              progress_bar=True)["overall"]
    n = len(scenarios) * args.episodes_per_scenario
    print()
    print(format_table(rows, f"{n} episodes"))
    summary = {name: {k: m[k] for k in ("success_rate", "collisions_per_meter", "navigation_time",
                                        "reward", "normalized_reward")} for name, m in rows.items()}
    (out / "metrics.json").write_text(json.dumps(summary, indent=2))
    print(f"\n[demo] done in {time.perf_counter() - t0:.0f} s; metrics in {out / 'metrics.json'}, "
          f"curves in {out / 'train' / 'curves.png'}")
    return 0


def add_subcommand(sub) -> None:
    p = sub.add_parser("demo", help="collect -> train -> evaluate closed loop, offline (no ROS)")
    p.add_argument("--out", default="runs/demo", help="working directory (re-used: demos are kept)")
    p.add_argument("--scenarios", default="suite27", help="scenario file or shipped suite")
    p.add_argument("--repeats", type=int, default=2, help="demonstration episodes per scenario type")
    p.add_argument("--steps", type=int, default=1600, help="training steps")
    p.add_argument("--episodes-per-scenario", type=int, default=1, help="evaluation episodes per scenario")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    p.set_defaults(func=run_demo)
