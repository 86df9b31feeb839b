"""``ratatouille extract``, ``collect-bags`` and ``replay`` (docs/bags.md)."""

from __future__ import annotations

import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from .extract import BagError, BagExtraction, ExtractConfig, extract_bag


def _extract_one(path: str) -> BagExtraction:
    try:
        return extract_bag(path, ExtractConfig())
    except BagError as exc:
        return BagExtraction(path, error=str(exc))
    except Exception as exc:  # noqa: BLE001 - one broken bag must not stop the others
        return BagExtraction(path, error=f"{path}: extraction failed: {type(exc).__name__}: {exc}")


def extract_many(bags, workers: int = 1) -> list[BagExtraction]:
    """Extract every bag (in ``workers`` processes); failures come back with ``error`` set."""
    bags = [str(b) for b in bags]
    if workers <= 1 or len(bags) <= 1:
        return [_extract_one(b) for b in bags]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(_extract_one, bags))


def write_dataset(results: list[BagExtraction], out) -> int:
    """Write every episode of ``results`` with :class:`DatasetWriter`; returns the sample count."""
    from ..dataset import DatasetWriter

    writer = DatasetWriter(ExtractConfig().assembler.state)
    eid = 0
    for r in results:
        for ep in r.episodes:
            writer.add_episode(ep.states, ep.actions, ep.sources, ep.times, eid)
            eid += 1
    if len(writer):
        writer.save(out)
    return len(writer)


def summary_lines(results: list[BagExtraction]) -> tuple[list[str], dict]:
    ok = [r for r in results if not r.error]
    hours = sum(r.duration for r in ok) / 3600.0
    samples = sum(r.samples for r in ok)
    expert = sum(r.expert_samples for r in ok)
    rec = sum(r.recorded_states for r in ok)
    lines = []
    for r in results:
        if r.error:
            lines.append(f"ERROR {r.error}")
            continue
        extra = f", state node states equal {r.matched_states}/{r.recorded_states}" if r.recorded_states else ""
        lines.append(f"{r.bag}: {r.duration:.1f} s, {len(r.episodes)} episodes, {r.samples} samples, "
                     f"{r.expert_samples} expert{extra}"
                     + (f", {r.out_of_order} out-of-order dropped" if r.out_of_order else ""))
    summary = {"bags": len(results), "failed": len(results) - len(ok), "hours": hours, "samples": samples,
               "expert_share": expert / samples if samples else 0.0,
               "episodes": sum(len(r.episodes) for r in ok),
               "state_node_states_equal": sum(r.matched_states for r in ok), "state_node_states": rec}
    lines.append(f"total: {summary['hours'] * 60:.1f} min from {len(ok)}/{len(results)} bags, "
                 f"{summary['episodes']} episodes, {samples} samples, {100 * summary['expert_share']:.1f} % expert")
    return lines, summary


def extract_main(args) -> int:
    results = extract_many(args.bags, args.workers)
    lines, summary = summary_lines(results)
    for line in lines:
        print(line, file=sys.stderr if line.startswith("ERROR") else sys.stdout)
    if summary["samples"]:
        write_dataset(results, args.out)
        print(f"dataset: {args.out}")
    else:
        print("ERROR no samples extracted: no dataset written", file=sys.stderr)
    print(json.dumps(summary))
    return 0 if summary["failed"] == 0 and summary["samples"] else 1


def collect_bags_main(args) -> int:
    from ..launch import Launcher, load_stack, stack_env
    from ..sim.scenarios import load_scenarios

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


def add_subcommands(sub) -> None:
    p = sub.add_parser("extract", help="bags -> demonstration dataset (states rebuilt every 0.25 s)")
    p.add_argument("bags", nargs="+", help="rosbag2 bag directories (or .mcap files)")
    p.add_argument("--out", required=True, help="dataset .npz")
    p.add_argument("--workers", type=int, default=1, help="parallel processes over bags")
    p.set_defaults(func=extract_main)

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

    from .replay_run import add_subcommand
    add_subcommand(sub)
