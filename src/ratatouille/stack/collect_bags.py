"""``ratatouille collect-bags``: expert-override sessions in simulation, recorded to bags, extracted.

Each episode runs the data-collection stack (``params/stacks/sim_collect.yaml``: the simulator
bridge, the simulated expert at the joystick, the MPC, the override mux, the recorder) through
:class:`ratatouille.stack.launch.Launcher`; the bags are then extracted as ``ratatouille extract``
does (docs/bags.md).
"""

from __future__ import annotations

import json
from pathlib import Path

from ratatouille.bags.cli import extract_many, summary_lines, write_dataset
from ratatouille.sim.scenarios import load_scenarios

from .launch import Launcher, load_stack, stack_env


def collect_bags_main(args) -> int:
    suite = load_scenarios(args.scenarios)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    bags = []
    for n in range(args.episodes):
        sc = suite[(n * 10) % len(suite)]      # strided: a few episodes already span the file's groups
        # Fresh seeds, never the file's evaluation seeds (as `ratatouille collect`).
        seed = int(args.seed) + 7919 * n + 100_000
        tag = f"{n:03d}_{sc.name}_{seed}"
        bag = (out / tag).resolve()
        if bag.exists():
            print(f"[collect-bags] {tag}: bag exists, kept", flush=True)
            bags.append(bag)
            continue
        stack = load_stack(args.stack, {"sim_bridge": {"scenarios": str(args.scenarios), "scenario": sc.name,
                                                       "seed": seed, "real_time_factor": args.real_time_factor},
                                        "recorder": {"bag": str(bag)}})
        launcher = Launcher(stack, stack_env(args.domain), log_dir=out / "logs" / tag, echo=None)
        rc = launcher.run(args.timeout)
        if rc == 130:
            print("[collect-bags] Ctrl-C: stopped", flush=True)
            return 130
        print(f"[collect-bags] {tag}: {'ok' if rc == 0 else 'stack failed: ' + launcher.message}; bag {bag}",
              flush=True)
        if bag.exists():
            bags.append(bag)
    results = extract_many(bags, args.workers)
    lines, summary = summary_lines(results)
    for line in lines:
        print(line)
    if args.dataset and summary["samples"]:
        write_dataset(results, args.dataset)
        print(f"dataset: {args.dataset}")
    print(json.dumps(summary))
    return 0 if bags and summary["failed"] == 0 else 1


def add_subcommand(sub) -> None:
    p = sub.add_parser("collect-bags", help="expert-override sessions in simulation, recorded to bags")
    p.add_argument("--episodes", type=int, default=3, help="scenarios to run (cycling through the file)")
    p.add_argument("--scenarios", default="suite27")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--stack", default="params/stacks/sim_collect.yaml")
    p.add_argument("--real-time-factor", type=float, default=1.0)
    p.add_argument("--out", default="runs/bags", help="one bag per episode here")
    p.add_argument("--dataset", help="also extract into this .npz")
    p.add_argument("--workers", type=int, default=1, help="extraction processes")
    p.add_argument("--timeout", type=float, default=300.0, help="wall seconds per episode")
    p.add_argument("--domain", type=int)
    p.set_defaults(func=collect_bags_main)
