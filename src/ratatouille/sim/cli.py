"""``ratatouille eval``, ``ratatouille compare`` and ``ratatouille collect``.

Register them on any argparse subparsers object with :func:`add_subcommands`;
``python -m ratatouille.sim.cli eval ...`` runs them stand-alone.
"""

from __future__ import annotations

import argparse
from dataclasses import asdict
import json
import sys
from pathlib import Path

from .drivers import DRIVERS
from .metrics import CI_METRICS, CI_RESAMPLES, CI_SEED, format_ci_table, format_table


def _parse_ids(text: str | None) -> list[int]:
    if not text:
        return []
    try:
        return [int(t) for t in text.split(",") if t.strip()]
    except ValueError as exc:
        raise ValueError(f"--gif/--png expects comma-separated episode indices, got {text!r}") from exc


def cmd_eval(args: argparse.Namespace) -> int:
    from .evaluate import evaluate, expert_reference
    from .scenarios import load_scenarios

    if (args.driver is None) == (args.checkpoint is None):
        raise ValueError("give exactly one of --driver {mpc,expert,mix} or --checkpoint PATH")
    if args.checkpoint is not None and not Path(args.checkpoint).exists():
        raise ValueError(f"checkpoint {args.checkpoint} not found")
    if args.workers < 1:
        raise ValueError("--workers must be >= 1")
    if args.resamples < 1:
        raise ValueError("--resamples must be >= 1")
    execution = _execution(args)
    shield = _shield(args)
    scenarios = load_scenarios(args.scenarios)
    if args.episodes_per_scenario is not None:
        scenarios = [sc.with_seeds(sc.seeds[: args.episodes_per_scenario]) for sc in scenarios]
    spec = args.driver or args.checkpoint
    run_spec = spec
    if args.checkpoint is not None:
        from .drivers import PolicySpec

        run_spec = PolicySpec(args.checkpoint, execution, shield)  # picklable for --workers N
    gif_ids, png_ids = _parse_ids(args.gif), _parse_ids(args.png)
    keep = set(gif_ids) | set(png_ids)
    reference = None
    if not args.no_reference and spec != "expert":
        reference = expert_reference(scenarios, args.workers, progress_bar=not args.no_progress)
    out = evaluate(run_spec, scenarios, args.workers, reference, keep, progress_bar=not args.no_progress)
    if spec == "expert":  # the expert is its own reference; cache it for later runs
        from .evaluate import store_reference
        from .metrics import summarize, summarize_by
        from .scenarios import episodes

        store_reference(episodes(scenarios), out["results"])
        reference = {r.key: r.reward for r in out["results"]}

        out["overall"] = summarize(out["results"], reference)
        out["per_group"] = summarize_by(out["results"], "group", reference)
        out["per_scenario"] = summarize_by(out["results"], "scenario", reference)
    method = _add_intervals(out, reference, args.resamples, args.ci_seed)
    label = str(spec)
    rows = out["per_scenario"] if args.per_scenario else out["per_group"]
    print(format_table(rows, "scenario" if args.per_scenario else "group"))
    print(format_table({"overall": out["overall"]}, label[-30:]))
    print(f"\nmean [{100 * method['level']:.0f}% bootstrap interval over episodes, {method['resamples']} resamples, "
          f"seed {method['seed']}]")
    ci_rows = {} if args.per_scenario else {k: v["ci"] for k, v in rows.items()}
    print(format_ci_table({**ci_rows, "overall": out["overall"]["ci"]}, "group" if ci_rows else ""))
    if "shield_intervention_rate" in out["overall"]:
        acts = ", ".join(f"{k} {100 * v:.1f} %" for k, v in out["overall"]["shield_actions"].items())
        print(f"\nsafety shield: changed the chunk on {100 * out['overall']['shield_intervention_rate']:.1f} % "
              f"of steps ({acts})")
    if args.json:
        episodes_out = [{**e, "expert_reward": (reference or {}).get(f"{e['scenario']}|{e['seed']}")}
                        for e in out["episodes"]]
        doc = {**{k: out["overall"][k] for k in out["overall"]}, "driver": label, "scenarios": str(args.scenarios),
               "per_group": out["per_group"], "per_scenario": out["per_scenario"], "episodes": episodes_out,
               "ci_method": method}
        if args.checkpoint is not None:
            doc["execution"] = {"mode": execution.mode, "ensemble_m": execution.ensemble_m}
            doc["shield"] = None if shield is None else asdict(shield)
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(doc, indent=1))
        print(f"wrote {args.json}")
    if args.plots:
        from .plots import episode_gif, success_bars, trajectory_png

        d = Path(args.plots)
        success_bars(out["per_scenario"], d / "success_by_scenario.png", label[-40:])
        for i in png_ids:
            if i in out["logs"]:
                trajectory_png(out["logs"][i], d / f"episode_{i:03d}.png")
        for i in gif_ids:
            if i in out["logs"]:
                episode_gif(out["logs"][i], d / f"episode_{i:03d}.gif")
        print(f"wrote plots to {d}")
    return 0


def _shield(args: argparse.Namespace):
    """The ShieldConfig of ``--shield`` / ``--shield-margin`` (None without ``--shield``)."""
    from ratatouille.core.shield import ShieldConfig

    if args.shield_margin is not None and not args.shield:
        raise ValueError("--shield-margin applies with --shield only")
    if not args.shield:
        return None
    if args.checkpoint is None:
        raise ValueError("--shield applies to --checkpoint runs only")
    return ShieldConfig(**({} if args.shield_margin is None else {"margin": args.shield_margin}))


def _execution(args: argparse.Namespace):
    """The ChunkExecutionConfig of ``--execution`` / ``--ensemble-m`` (checked even for drivers)."""
    from ratatouille.core.chunk_execution import ChunkExecutionConfig

    if args.checkpoint is None and (args.execution != "receding" or args.ensemble_m is not None):
        raise ValueError("--execution / --ensemble-m apply to --checkpoint runs only")
    kw = {} if args.ensemble_m is None else {"ensemble_m": args.ensemble_m}
    return ChunkExecutionConfig(mode=args.execution, **kw)


def _add_intervals(out: dict, reference: dict | None, resamples: int, seed: int) -> dict:
    """Put a ``ci`` entry (metric -> mean, low, high) in every summary of ``out``; return the method."""
    from .metrics import bootstrap_intervals, ci_method

    results = out["results"]
    out["overall"]["ci"] = bootstrap_intervals(results, reference, resamples, seed)
    for attr, table in (("group", out["per_group"]), ("scenario", out["per_scenario"])):
        for name, summary in table.items():
            summary["ci"] = bootstrap_intervals([r for r in results if getattr(r, attr) == name], reference,
                                                resamples, seed)
    return ci_method(resamples, seed)


def _load_run(path: str) -> tuple[list, dict | None, dict]:
    from .metrics import results_from_records

    p = Path(path)
    if not p.exists():
        raise ValueError(f"{path} not found")
    try:
        doc = json.loads(p.read_text())
    except ValueError as exc:
        raise ValueError(f"{path} is not valid JSON: {exc}") from exc
    records = doc.get("episodes") if isinstance(doc, dict) else None
    if not isinstance(records, list) or not records:
        raise ValueError(f"{path} holds no per-episode records (write it with `ratatouille eval --json`)")
    try:
        results, reference = results_from_records(records)
    except TypeError as exc:
        raise ValueError(f"{path}: malformed episode record: {exc}") from exc
    return results, reference, doc


def _describe(doc: dict) -> str:
    ex = doc.get("execution")
    mode = "" if not ex else f", {ex['mode']}" + (f" m={ex['ensemble_m']}" if ex["mode"] == "ensemble" else "")
    return f"{doc.get('driver', '?')}{mode}"


def cmd_compare(args: argparse.Namespace) -> int:
    from .metrics import ci_method, fmt_interval, paired_difference

    if args.resamples < 1:
        raise ValueError("--resamples must be >= 1")
    ra, ref_a, doc_a = _load_run(args.a)
    rb, ref_b, doc_b = _load_run(args.b)
    try:
        diff = paired_difference(ra, rb, ref_a, ref_b, args.resamples, args.ci_seed)
    except ValueError as exc:
        raise ValueError(f"cannot compare {args.a} with {args.b}: {exc}") from exc
    method = {**ci_method(args.resamples, args.ci_seed), "kind": "paired percentile bootstrap over episodes"}
    names = {"success_rate": "SR", "collisions_per_meter": "CPM", "navigation_time": "NT", "reward": "reward",
             "normalized_reward": "norm"}
    print(f"A = {args.a} ({_describe(doc_a)})\nB = {args.b} ({_describe(doc_b)})\n"
          f"{len(ra)} episodes, matched by scenario|seed; B - A with a paired {100 * method['level']:.0f}% "
          f"bootstrap interval ({method['resamples']} resamples, seed {method['seed']})")
    rows = []
    for k in CI_METRICS:
        d = diff[k]
        iv = None if d["diff"] is None else {"mean": d["diff"], "low": d["low"], "high": d["high"]}
        fa = fmt_interval({"mean": d["a"]}) if d["a"] is not None else "-"
        fb = fmt_interval({"mean": d["b"]}) if d["b"] is not None else "-"
        sig = "-" if d["excludes_zero"] is None else ("yes" if d["excludes_zero"] else "no")
        rows.append((names[k], fa, fb, fmt_interval(iv), sig))
    head = ("metric", "A", "B", "B - A [95% CI]", "excl. 0")
    widths = [max(len(h), *(len(r[i]) for r in rows)) + 2 for i, h in enumerate(head)]
    print("".join(h.ljust(widths[0]) if i == 0 else h.rjust(widths[i]) for i, h in enumerate(head)))
    for r in rows:
        print("".join(c.ljust(widths[0]) if i == 0 else c.rjust(widths[i]) for i, c in enumerate(r)))
    if ref_a and ref_b and any(ref_a.get(k) != ref_b.get(k) for k in ref_a):
        print("note: the two files record different expert returns for some episodes "
              "(normalised rewards use each file's own)")
    if args.json:
        doc = {"a": str(args.a), "b": str(args.b), "driver_a": doc_a.get("driver"), "driver_b": doc_b.get("driver"),
               "episodes": len(ra), "ci_method": method, "metrics": diff}
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps(doc, indent=1))
        print(f"wrote {args.json}")
    return 0


def cmd_collect(args: argparse.Namespace) -> int:
    from .collect import collect
    from .scenarios import load_scenarios

    if args.expert_margin is not None and args.driver is None:
        # The default driver is the mix, whose thresholds were tuned for the frozen expert: a
        # margin must say whose it is (it once took --driver expert only), never quietly go into a mix.
        raise ValueError("--expert-margin needs --driver expert (the expert alone) or --driver mix (the expert "
                         "inside the mix)")
    extra = []
    if args.generated_train:
        from .generator import generate
        extra = generate("train", args.generated_train, first=args.generated_first)
    scenarios = load_scenarios(args.scenarios) if args.repeats > 0 else []
    driver, expert = args.driver or "mix", None
    if driver == "mix":
        from .drivers import MixConfig
        driver = MixConfig(args.take_cost, args.release_cost, args.release_steps)
    if args.expert_margin is not None:
        from .expert import ExpertConfig
        expert = ExpertConfig(margin0=args.expert_margin)
    stats = collect(driver, scenarios, args.out, expert=expert, repeats=max(args.repeats, 1), seed=args.seed,
                    no_cw=args.no_cw, workers=args.workers, max_horizon=args.max_horizon,
                    success_only=args.success_only, progress_bar=not args.no_progress, extra=extra,
                    shard_dir=args.shards, shard_episodes=args.shard_episodes)
    print(f"kept {stats['kept']}/{stats['episodes']} episodes, {stats['samples']} samples, "
          f"expert actions {100 * stats['expert_share']:.1f}%, outcomes {stats['outcomes']}")
    print(json.dumps(stats))
    return 0


def _add_ci_args(p) -> None:
    p.add_argument("--resamples", type=int, default=CI_RESAMPLES, help="bootstrap resamples for the intervals")
    p.add_argument("--ci-seed", type=int, default=CI_SEED, help="seed of the bootstrap's numpy Generator")


def add_subcommands(sub) -> None:
    """Register ``eval``, ``compare`` and ``collect`` on an argparse subparsers object."""
    from ratatouille.core.chunk_execution import MODES

    p = sub.add_parser("eval", help="closed-loop evaluation on a scenario suite")
    p.add_argument("--driver", choices=DRIVERS, help="built-in driver")
    p.add_argument("--checkpoint", help="policy checkpoint to evaluate")
    p.add_argument("--scenarios", default="suite27", help="scenario YAML, or a shipped suite name (suite27)")
    p.add_argument("--episodes-per-scenario", type=int, help="use only the first K seeds of each scenario")
    p.add_argument("--workers", type=int, default=1, help="parallel worker processes")
    p.add_argument("--json", help="write metrics (overall, per group, per scenario, per episode) here")
    p.add_argument("--plots", help="directory for success bars and episode pictures")
    p.add_argument("--png", help="episode indices (comma-separated) to draw as PNG (with --plots)")
    p.add_argument("--gif", help="episode indices (comma-separated) to animate as GIF (with --plots)")
    p.add_argument("--per-scenario", action="store_true", help="print the per-scenario table")
    p.add_argument("--no-reference", action="store_true", help="skip the expert run for the normalised reward")
    p.add_argument("--execution", choices=MODES, default="receding",
                   help="how a checkpoint's chunks become commands (ChunkExecutor, as on the robot)")
    p.add_argument("--ensemble-m", type=float, default=None,
                   help="temporal ensembling weight exponent m (with --execution ensemble; default 0.1)")
    shield = p.add_mutually_exclusive_group()
    shield.add_argument("--shield", dest="shield", action="store_true",
                        help="run the safety shield on the checkpoint's modes, as the policy node does")
    shield.add_argument("--no-shield", dest="shield", action="store_false", help="the policy alone (default)")
    p.set_defaults(shield=False)
    p.add_argument("--shield-margin", type=float, default=None,
                   help="the shield's clearance between surfaces, m (default: the reward's too-close distance)")
    _add_ci_args(p)
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=cmd_eval)

    p = sub.add_parser("compare", help="paired comparison of two eval --json runs on the same episodes")
    p.add_argument("a", help="eval --json file A (the baseline)")
    p.add_argument("b", help="eval --json file B; differences are B - A")
    p.add_argument("--json", help="write the differences and intervals here")
    _add_ci_args(p)
    p.set_defaults(func=cmd_compare)

    p = sub.add_parser("collect", help="simulated demonstrations into a dataset file")
    p.add_argument("--driver", choices=("expert", "mix"),
                   help="who drives: the expert alone, or the MPC with the expert taking over (default: mix; "
                        "say it with --expert-margin)")
    from .drivers import MixConfig
    mix = MixConfig()
    p.add_argument("--take-cost", type=float, default=mix.take_cost,
                   help="mix: the expert takes over when the humans' cost of the MPC's plan exceeds this "
                        "(higher: fewer expert actions)")
    p.add_argument("--release-cost", type=float, default=mix.release_cost,
                   help="mix: ... and hands back once that cost stays below this")
    p.add_argument("--release-steps", type=int, default=mix.release_steps, help="mix: ... for this many steps")
    p.add_argument("--expert-margin", type=float, metavar="M",
                   help="the expert (alone, or the mix's) plans with this clearance margin at the first step, m "
                        "(ExpertConfig.margin0; default: the frozen expert's); needs an explicit --driver. Demonstrations with more room than the reward's "
                        "too-close distance (docs/simulator.md, \"An expert with more room\")")
    p.add_argument("--scenarios", default="suite27", help="scenario types (their seeds are replaced)")
    p.add_argument("--repeats", type=int, default=4, help="episodes per scenario (0: none of --scenarios)")
    p.add_argument("--generated-train", type=int, default=0, metavar="N",
                   help="also N scenes of the generator's train split, one episode each at its own seed")
    p.add_argument("--generated-first", type=int, default=0, help="index of the first generated train scene")
    p.add_argument("--shards", metavar="DIR",
                   help="resumable: write shards of episodes to DIR as they finish, skip those already there")
    p.add_argument("--shard-episodes", type=int, default=100, help="episodes per shard (with --shards)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--no-cw", action="store_true", help="drop clockwise paths")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--max-horizon", type=int, default=5, help="longest stored action chunk")
    p.add_argument("--success-only", action="store_true", help="keep only episodes that reached the goal")
    p.add_argument("--out", required=True, help="output .npz")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=cmd_collect)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m ratatouille.sim.cli")
    add_subcommands(parser.add_subparsers(dest="command", required=True))
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (ValueError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
