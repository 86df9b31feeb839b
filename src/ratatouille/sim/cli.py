"""``ratatouille eval`` and ``ratatouille collect``.

Register them on any argparse subparsers object with :func:`add_subcommands`;
``python -m ratatouille.sim.cli eval ...`` runs them stand-alone.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .drivers import DRIVERS
from .metrics import format_table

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
    scenarios = load_scenarios(args.scenarios)
    if args.episodes_per_scenario is not None:
        scenarios = [sc.with_seeds(sc.seeds[: args.episodes_per_scenario]) for sc in scenarios]
    spec = args.driver or args.checkpoint
    gif_ids, png_ids = _parse_ids(args.gif), _parse_ids(args.png)
    keep = set(gif_ids) | set(png_ids)
    reference = None
    if not args.no_reference and spec != "expert":
        reference = expert_reference(scenarios, args.workers, progress_bar=not args.no_progress)
    out = evaluate(spec, scenarios, args.workers, reference, keep, progress_bar=not args.no_progress)
    if spec == "expert":  # the expert is its own reference; cache it for later runs
        from .evaluate import store_reference
        from .metrics import summarize, summarize_by
        from .scenarios import episodes

        store_reference(episodes(scenarios), out["results"])
        ref = {r.key: r.reward for r in out["results"]}

        out["overall"] = summarize(out["results"], ref)
        out["per_group"] = summarize_by(out["results"], "group", ref)
        out["per_scenario"] = summarize_by(out["results"], "scenario", ref)
    label = str(spec)
    print(format_table(out["per_scenario"] if args.per_scenario else out["per_group"],
                       "scenario" if args.per_scenario else "group"))
    print(format_table({"overall": out["overall"]}, label[-30:]))
    if args.json:
        doc = {**{k: out["overall"][k] for k in out["overall"]}, "driver": label, "scenarios": str(args.scenarios),
               "per_group": out["per_group"], "per_scenario": out["per_scenario"], "episodes": out["episodes"]}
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


def cmd_collect(args: argparse.Namespace) -> int:
    from .collect import collect
    from .scenarios import load_scenarios

    stats = collect(args.driver, load_scenarios(args.scenarios), args.out, repeats=args.repeats, seed=args.seed,
                    no_cw=args.no_cw, workers=args.workers, max_horizon=args.max_horizon,
                    success_only=args.success_only, progress_bar=not args.no_progress)
    print(f"kept {stats['kept']}/{stats['episodes']} episodes, {stats['samples']} samples, "
          f"expert actions {100 * stats['expert_share']:.1f}%, outcomes {stats['outcomes']}")
    print(json.dumps(stats))
    return 0


def add_subcommands(sub) -> None:
    """Register ``eval`` and ``collect`` on an argparse subparsers object."""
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
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=cmd_eval)

    p = sub.add_parser("collect", help="simulated demonstrations into a dataset file")
    p.add_argument("--driver", choices=("expert", "mix"), default="mix")
    p.add_argument("--scenarios", default="suite27", help="scenario types (their seeds are replaced)")
    p.add_argument("--repeats", type=int, default=4, help="episodes per scenario")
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
