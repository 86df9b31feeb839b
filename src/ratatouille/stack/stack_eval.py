"""``ratatouille stack-eval``: the whole ROS stack, closed loop, on simulator episodes.

For each episode it launches a stack file (default ``params/stacks/sim_policy.yaml``:
sim_bridge, fake_jackal, override_mux, tracker, state, policy as separate
processes over DDS), lets the bridge run the episode, reads its result, and
finally prints SR, CPM, NT and normalised reward with the same metrics code as
``ratatouille eval``. With ``--compare`` it also runs ``ratatouille eval``'s
runner on the same episodes and policy, so the two can be checked against each
other (they differ by the stack's latency, the fake Jackal's acceleration limits
and the tracker, not by the metrics).
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import shutil

from .launch import Launcher, NodeSpec, load_stack, stack_env

DEFAULT_STACK = "params/stacks/sim_policy.yaml"
#: ``--perception``: humans come from the detector on synthetic Ouster frames, not ground truth.
PERCEPTION_STACK = "params/stacks/sim_policy_perception.yaml"
DEFAULT_SCENARIOS = ("straight_s1_d0", "circle_ccw_s1_d3", "circle_cw_s2_d3")


def run_stack_episodes(items, scenarios_source: str, stack_file: str = DEFAULT_STACK,
                       overrides: dict | None = None, real_time_factor: float = 1.0,
                       out_dir: str | Path = "runs/stack", timeout_s: float = 300.0,
                       echo=None, domain: int | None = None, record: bool = True) -> list:
    """Run ``items`` [(Scenario, seed)] through the stack, one launch per episode.

    With ``record`` a recorder node joins the stack and writes ``out_dir/bags/TAG``.

    Returns
    -------
    list of EpisodeResult
        In ``items`` order; an episode whose stack failed gets outcome ``stack_error``.
    """
    from ratatouille.sim.metrics import EpisodeResult

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    results = []
    for sc, seed in items:
        tag = f"{sc.name}_{seed}"
        result_file = (out / f"{tag}.json").resolve()
        result_file.unlink(missing_ok=True)
        node_over = {k: dict(v) for k, v in (overrides or {}).items()}
        node_over.setdefault("sim_bridge", {}).update(scenarios=str(scenarios_source), scenario=sc.name,
                                                      seed=int(seed), result_file=str(result_file),
                                                      real_time_factor=float(real_time_factor))
        stack = load_stack(stack_file, node_over)
        bag = None
        if record and not any(n.module == "ratatouille_nodes.recorder" for n in stack.nodes):
            # A bag of the run (docs/bags.md): replayable, extractable, viewable in Foxglove.
            bag = (out / "bags" / tag).resolve()
            if bag.exists():
                shutil.rmtree(bag)                  # our own output of an earlier run
            stack.nodes.append(NodeSpec(name="recorder", module="ratatouille_nodes.recorder",
                                        params="params/recorder.yaml", use_sim_time=True,
                                        set={"bag": str(bag)}))
        t0 = time.perf_counter()
        launcher = Launcher(stack, stack_env(domain), log_dir=out / tag, echo=echo)
        rc = launcher.run(timeout_s)
        wall = time.perf_counter() - t0
        if rc == 0 and result_file.exists():
            data = json.loads(result_file.read_text())
            data["min_clearance"] = float("inf") if data.get("min_clearance") is None else data["min_clearance"]
            res = EpisodeResult(**data)
        else:
            res = EpisodeResult(scenario=sc.name, group=sc.group, seed=int(seed), outcome="stack_error",
                                steps=0, time=0.0, distance=0.0, reward=0.0)
            print(f"[stack-eval] {tag}: stack failed ({launcher.message}); logs in {out / tag}", flush=True)
        print(f"[stack-eval] {tag}: {res.outcome} in {res.time:.1f} s sim ({wall:.0f} s wall)"
              + (f"; bag {bag}" if bag is not None else ""), flush=True)
        results.append(res)
    return results


def stack_eval_main(args) -> int:
    from ratatouille.sim.metrics import format_table
    from ratatouille.sim.evaluate import evaluate, expert_reference
    from ratatouille.sim.metrics import summarize
    from ratatouille.sim.scenarios import episodes, load_scenarios

    suite = load_scenarios(args.scenarios)
    names = args.scenario or [n for n in DEFAULT_SCENARIOS if any(sc.name == n for sc in suite)] \
        or [suite[0].name]
    chosen = [sc.with_seeds(sc.seeds[:args.episodes_per_scenario]) for n in names for sc in suite if sc.name == n]
    missing = set(names) - {sc.name for sc in chosen}
    if missing:
        raise ValueError(f"scenarios not in {args.scenarios}: {sorted(missing)}")
    checkpoint = str(Path(args.checkpoint).resolve())
    if getattr(args, "perception", False) and args.stack == DEFAULT_STACK:
        args.stack = PERCEPTION_STACK
    items = episodes(chosen)
    print(f"[stack-eval] {len(items)} episodes through {args.stack} with {args.checkpoint} "
          f"(real-time factor {args.real_time_factor})", flush=True)
    # The state node builds its states to the checkpoint's contract: both get the same file.
    overrides = {"policy": {"checkpoint": checkpoint}, "state": {"checkpoint": checkpoint}}
    results = run_stack_episodes(items, args.scenarios, args.stack, overrides, args.real_time_factor,
                                 args.out, echo=None if args.quiet else __import__("sys").stdout)
    reference = expert_reference(chosen)
    rows = {"ROS stack": summarize(results, reference)}
    if args.compare:
        from ratatouille.core.shield import ShieldConfig
        from ratatouille.sim.drivers import PolicySpec

        rows["ratatouille eval (same policy)"] = evaluate(checkpoint, chosen, reference=reference)["overall"]
        # The policy node runs its safety shield (on by default): the same rule in the simulator.
        rows["eval, with the node's shield"] = evaluate(PolicySpec(checkpoint, shield=ShieldConfig()), chosen,
                                                        reference=reference)["overall"]
    print()
    print(format_table(rows, f"{len(items)} episodes"))
    summary = {name: {k: m[k] for k in ("success_rate", "collisions_per_meter", "navigation_time",
                                        "reward", "normalized_reward")} for name, m in rows.items()}
    Path(args.out).mkdir(parents=True, exist_ok=True)
    (Path(args.out) / "metrics.json").write_text(json.dumps(
        {"summary": summary, "episodes": [r.to_dict() for r in results]}, indent=2))
    print(json.dumps(summary["ROS stack"]))
    return 0 if all(r.outcome != "stack_error" for r in results) else 1


def add_subcommand(sub, default_checkpoint: str) -> None:
    p = sub.add_parser("stack-eval", help="the ROS node stack closed loop on simulator episodes")
    p.add_argument("--checkpoint", default=default_checkpoint, help="policy file (default: the shipped model)")
    p.add_argument("--stack", default=DEFAULT_STACK, help="stack file")
    p.add_argument("--perception", action="store_true",
                   help=f"perceived humans: the detector on synthetic Ouster frames ({PERCEPTION_STACK})")
    p.add_argument("--scenarios", default="suite27", help="scenario file or shipped suite")
    p.add_argument("--scenario", action="append", help="scenario name (repeatable; default: 3 of the suite)")
    p.add_argument("--episodes-per-scenario", type=int, default=1)
    p.add_argument("--real-time-factor", type=float, default=1.0)
    p.add_argument("--compare", action="store_true", help="also run `ratatouille eval` on the same episodes")
    p.add_argument("--out", default="runs/stack", help="results and per-node logs")
    p.add_argument("--quiet", action="store_true", help="do not echo node output")
    p.set_defaults(func=stack_eval_main)
