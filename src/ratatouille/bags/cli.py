"""``ratatouille extract``: bags -> the demonstration dataset (docs/bags.md)."""

from __future__ import annotations

import json
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import replace
from functools import partial

from . import names as bag_names
from .extract import BagError, BagExtraction, ExtractConfig, extract_bag


def _extract_one(path: str, names: bag_names.TopicNames = bag_names.TopicNames(),
                 cfg: ExtractConfig = ExtractConfig()) -> BagExtraction:
    try:
        return extract_bag(path, cfg, names)
    except BagError as exc:
        return BagExtraction(path, error=str(exc))
    except Exception as exc:  # noqa: BLE001 - one broken bag must not stop the others
        return BagExtraction(path, error=f"{path}: extraction failed: {type(exc).__name__}: {exc}")


def extract_many(bags, workers: int = 1, names: bag_names.TopicNames = bag_names.TopicNames(),
                 cfg: ExtractConfig = ExtractConfig()) -> list[BagExtraction]:
    """Extract every bag (in ``workers`` processes); failures come back with ``error`` set.

    ``names``: how the bags name the roles (:mod:`ratatouille.bags.names`); ``cfg``: the rules.
    """
    bags = [str(b) for b in bags]
    one = partial(_extract_one, names=names, cfg=cfg)
    if workers <= 1 or len(bags) <= 1:
        return [one(b) for b in bags]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(one, bags))


def write_dataset(results: list[BagExtraction], out) -> int:
    """Write every episode of ``results`` with :class:`DatasetWriter`; returns the sample count."""
    from ratatouille.learn.dataset import DatasetWriter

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
        lines += [f"WARNING {r.bag}: salvaged, {d}" for d in r.damage]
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
    try:
        names = bag_names.from_arguments(args)
    except ValueError as exc:
        print(f"ERROR {exc}", file=sys.stderr)
        return 2
    cfg = ExtractConfig()
    if args.no_predict_tracks:
        cfg = replace(cfg, assembler=replace(cfg.assembler, predict_tracks_to_tick=False))
    results = extract_many(args.bags, args.workers, names, cfg)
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


def add_subcommand(sub) -> None:
    p = sub.add_parser("extract", help="bags -> demonstration dataset (states rebuilt every state period)")
    p.add_argument("bags", nargs="+", help="rosbag2 bag directories (or .mcap files)")
    p.add_argument("--out", required=True, help="dataset .npz")
    p.add_argument("--workers", type=int, default=1, help="parallel processes over bags")
    p.add_argument("--no-predict-tracks", action="store_true",
                   help="take track positions as recorded instead of predicting them to each tick "
                        "(reproduces bags whose state node ran without predict_tracks_to_tick)")
    bag_names.add_arguments(p)
    p.set_defaults(func=extract_main)


# ---------------------------------------------------------------- bag-check
def check_bag(bag, names: bag_names.TopicNames = bag_names.TopicNames()) -> tuple[int, list[str]]:
    """``(exit code, report lines)``: 0 intact, 1 damaged but usable, 2 unusable."""
    from .extract import _scan

    lines = [f"bag: {bag}"]
    per_topic: dict[str, list] = {}

    def see(c, t, raw):
        e = per_topic.setdefault(c.topic, [c.msgtype, 0, t, t])
        e[1] += 1
        e[2], e[3] = min(e[2], t), max(e[3], t)

    try:
        scan = _scan(bag, sink=see)
    except BagError as exc:
        return 2, lines + [f"UNUSABLE {exc}"]
    chunks = scan.chunks
    ok = [c for c in chunks if c.status == "ok"]
    unchecked = [c for c in chunks if c.status == "unchecked"]
    lines.append(f"files: {len(scan.files)}; chunks: {len(chunks)}, {len(ok)} CRC ok, {len(unchecked)} without CRC, "
                 f"{len(scan.bad_chunks)} bad")
    lines += [f"DAMAGE {line}" for line in scan.report_lines()]
    lines.append("topics (messages in intact chunks, first-last message time):")
    for topic, (msgtype, n, a, b) in sorted(per_topic.items()):
        lines.append(f"  {topic} ({msgtype}): {n} messages, {a * 1e-9:.3f}-{b * 1e-9:.3f} s")
    r = _extract_one(str(bag), names)
    if r.error:
        lines.append(f"extract: nothing ({r.error})")
    else:
        lines.append(f"extract: {len(r.episodes)} episodes, {r.samples} samples ({r.expert_samples} expert), "
                     f"{r.duration:.1f} s")
    return (1 if scan.damaged else 0), lines


def bag_check_main(args) -> int:
    try:
        names = bag_names.from_arguments(args)
    except ValueError as exc:
        print(f"ERROR {exc}", file=sys.stderr)
        return 2
    code, lines = check_bag(args.bag, names)
    for line in lines:
        print(line)
    print({0: "intact", 1: "damaged, usable", 2: "unusable"}[code])
    return code


def add_check_subcommand(sub) -> None:
    p = sub.add_parser("bag-check", help="bag integrity (chunk CRCs, truncation), topics and what extract gets")
    p.add_argument("bag", help="rosbag2 bag directory (or .mcap file)")
    bag_names.add_arguments(p)
    p.set_defaults(func=bag_check_main)
