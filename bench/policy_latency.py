"""One-state inference latency and batched throughput of the policy, with a baseline.

Measures, on one thread, ``RatatouillePolicy.predict_action_chunk(state)`` (what the
policy node calls: validate, collate, forward, decode) for 0, 5, 15 and 30 humans,
and batched forward throughput at batch 256. The baseline in the same run is the
straightforward per-state implementation (:mod:`ratatouille.policy.reference`):
``speedup`` = baseline time / optimised time.

Goal (issue 2): p99 <= 2 ms at 30 humans; >= 20,000 states/s batched.

The safety shield (:mod:`ratatouille.core.shield`) is timed beside the policy on the same states:
``shield_*`` is its decision alone on the network's modes (all 27 for the hybrid head), and
``with_shield_*`` the forward pass plus the decision, as the policy node runs them.
Goal (shield): <= 0.5 ms added p99 at 30 humans.

The policy node's two inference backends (:mod:`ratatouille.policy.inference`) are timed on the
same states, call by call in turn: ``onnxruntime_*`` (the node's default) and ``torch_*`` (the
reference backend's ``infer``: collate, forward, probabilities). Goal (issue 16): ONNX Runtime
p99 <= 1.2 ms at 30 humans.

The SCAND baseline (``--scand-checkpoint``, default a fresh ``scand`` network; docs/scand.md) is
timed the same way on one state with its BEV given (``scand_*``), beside what the policy node
does per LiDAR scan for it: the BEV of a 128 x 1024 range image (``scand_bev_from_scan_*``).

    python bench/policy_latency.py [--quick] [--checkpoint models/x.pt]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
import torch

from common import make_state, percentiles
from ratatouille.policy import PolicyConfig, RatatouillePolicy, load_policy
from ratatouille.policy.inference import OnnxInference, TorchInference, export_onnx
from ratatouille.policy.reference import reference_forward
from ratatouille.core.shield import SafetyShield
from ratatouille.core.state import collate_states


def time_calls(fn, reps: int, warmup: int = 10) -> list[float]:
    for _ in range(warmup):
        fn()
    out = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return out


def time_in_turn(fns: dict, reps: int, warmup: int = 10) -> dict[str, list[float]]:
    """Time each callable once per round, in turn, so a passing load weighs on each alike."""
    out = {k: [] for k in fns}
    for i in range(warmup + reps):
        for k, fn in fns.items():
            t0 = time.perf_counter()
            fn()
            if i >= warmup:
                out[k].append(time.perf_counter() - t0)
    return out


def scand_latency(checkpoint: str | None, reps: int, rng: np.random.Generator) -> dict:
    """One SCAND state through each backend (its BEV given), and the BEV of one scan."""
    from ratatouille.core.bev import bev_from_discs, newest_positions
    from ratatouille.learn.presets import make_config
    from ratatouille.perception.bev import bev_from_scan
    from ratatouille.perception.ouster import Projection
    from ratatouille.perception.synth_data import make_frames, make_renderer

    scand = load_policy(checkpoint) if checkpoint else \
        RatatouillePolicy(make_config("scand", "cpu").policy, torch.Generator().manual_seed(0)).eval()
    backends = {"onnxruntime": OnnxInference(export_onnx(scand), scand.config), "torch": TorchInference(scand)}
    state = make_state(rng, 15)
    bev = bev_from_discs(newest_positions(state.humans, state.human_len), scand.config.bev)
    timed = time_in_turn({k: (lambda b=b: b.infer(state, bev)) for k, b in backends.items()}, reps)
    stats = {k: percentiles(v) for k, v in timed.items()}
    renderer = make_renderer(1024)
    frame = make_frames(9, 1, renderer)[0]
    proj = Projection(renderer.meta)
    scan = percentiles(time_calls(lambda: bev_from_scan(frame.range, proj, scand.config.bev,
                                                        ground_z=renderer.ground_z), max(reps // 4, 20), 3))
    o, t = stats["onnxruntime"], stats["torch"]
    print(f"SCAND ({'checkpoint' if checkpoint else 'fresh'} scand network, BEV {scand.config.bev.rows} x "
          f"{scand.config.bev.columns}): onnxruntime p50 {o['p50_ms']:.3f} ms p99 {o['p99_ms']:.3f} ms; "
          f"torch p50 {t['p50_ms']:.3f} ms p99 {t['p99_ms']:.3f} ms; BEV of a 128 x 1024 scan "
          f"p50 {scan['p50_ms']:.2f} ms p99 {scan['p99_ms']:.2f} ms")
    return {"scand_onnxruntime_p50_ms": o["p50_ms"], "scand_onnxruntime_p99_ms": o["p99_ms"],
            "scand_torch_p50_ms": t["p50_ms"], "scand_torch_p99_ms": t["p99_ms"],
            "scand_bev_from_scan_p50_ms": scan["p50_ms"], "scand_bev_from_scan_p99_ms": scan["p99_ms"]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    parser.add_argument("--checkpoint", help="policy file (default: a fresh Ratatouille network)")
    parser.add_argument("--scand-checkpoint", help="SCAND policy file (default: a fresh scand network)")
    args = parser.parse_args()
    torch.set_num_threads(1)
    policy = load_policy(args.checkpoint) if args.checkpoint else \
        RatatouillePolicy(PolicyConfig(), torch.Generator().manual_seed(0)).eval()
    reps = 200 if args.quick else 2000
    rng = np.random.default_rng(0)
    print(f"policy: head={policy.config.head} H={policy.config.horizon} threads=1 reps={reps}")

    shield = SafetyShield(dt=policy.config.state.dt)
    backends = {"onnxruntime": OnnxInference(export_onnx(policy), policy.config), "torch": TorchInference(policy)}

    def node_step(state):
        """What the policy node runs per state: the forward pass, then the shield on every mode."""
        with torch.inference_mode():
            out = policy(collate_states([state]))
        return shield.decide(out.probs[0].numpy().astype(np.float64), out.chunks[0].numpy().astype(np.float64),
                             state)

    single, shielded, backend_stats = {}, {}, {}
    for n in (0, 5, 15, 30):
        state = make_state(rng, n)
        timed = time_in_turn({k: (lambda b=b: b.infer(state)) for k, b in backends.items()}, reps)
        backend_stats[n] = {k: percentiles(v) for k, v in timed.items()}
        o, t = backend_stats[n]["onnxruntime"], backend_stats[n]["torch"]
        print(f"{n:2d} humans, node backends: onnxruntime p50 {o['p50_ms']:.3f} ms p99 {o['p99_ms']:.3f} ms; "
              f"torch p50 {t['p50_ms']:.3f} ms p99 {t['p99_ms']:.3f} ms (x{t['p50_ms'] / o['p50_ms']:.2f} p50, "
              f"x{t['p99_ms'] / o['p99_ms']:.2f} p99)")
        fast = percentiles(time_calls(lambda: policy.predict_action_chunk(state), reps))
        base = percentiles(time_calls(lambda: reference_forward(policy, state), max(reps // 10, 20), 3))
        single[n] = {**fast, "baseline_p50_ms": base["p50_ms"], "speedup_p50": base["p50_ms"] / fast["p50_ms"]}
        with torch.inference_mode():
            out = policy(collate_states([state]))
        probs, modes = out.probs[0].numpy().astype(np.float64), out.chunks[0].numpy().astype(np.float64)
        alone = percentiles(time_calls(lambda: shield.decide(probs, modes, state), reps))
        both = percentiles(time_calls(lambda: node_step(state), reps))
        shielded[n] = {"shield_p50_ms": alone["p50_ms"], "shield_p99_ms": alone["p99_ms"],
                       "with_shield_p50_ms": both["p50_ms"], "with_shield_p99_ms": both["p99_ms"]}
        print(f"{n:2d} humans: p50 {fast['p50_ms']:.3f} ms  p99 {fast['p99_ms']:.3f} ms  "
              f"(baseline p50 {base['p50_ms']:.3f} ms, x{single[n]['speedup_p50']:.1f}); "
              f"shield alone p50 {alone['p50_ms']:.3f} ms p99 {alone['p99_ms']:.3f} ms, "
              f"forward + shield p99 {both['p99_ms']:.3f} ms")

    states = [make_state(rng, int(rng.integers(0, 16))) for _ in range(256)]
    batch = collate_states(states)
    with torch.inference_mode():
        batched = time_calls(lambda: policy.predict_action_chunk(batch), 20 if args.quick else 100, 3)
    per_s = 256 / float(np.median(batched))
    base_batch = time_calls(lambda: [reference_forward(policy, s) for s in states[:32]], 2 if args.quick else 5, 1)
    base_per_s = 32 / float(np.median(base_batch))
    print(f"batch 256 (0-15 humans): {per_s:,.0f} states/s  (baseline {base_per_s:,.0f} states/s, "
          f"x{per_s / base_per_s:.1f})")
    scand = scand_latency(args.scand_checkpoint, reps, rng)
    summary = {"bench": "policy_latency", "quick": args.quick, "threads": 1,
               "p50_ms_30_humans": single[30]["p50_ms"], "p99_ms_30_humans": single[30]["p99_ms"],
               "p99_ms": {str(n): v["p99_ms"] for n, v in single.items()},
               "speedup_p50_30_humans": single[30]["speedup_p50"],
               "batched_states_per_s": per_s, "baseline_states_per_s": base_per_s,
               "batched_speedup": per_s / base_per_s,
               "goal_p99_le_2ms": single[30]["p99_ms"] <= 2.0, "goal_ge_20k_per_s": per_s >= 20_000,
               "shield_p50_ms_30_humans": shielded[30]["shield_p50_ms"],
               "shield_p99_ms_30_humans": shielded[30]["shield_p99_ms"],
               "with_shield_p99_ms_30_humans": shielded[30]["with_shield_p99_ms"],
               "shield_p99_ms": {str(n): v["shield_p99_ms"] for n, v in shielded.items()},
               "goal_shield_p99_le_0_5ms": shielded[30]["shield_p99_ms"] <= 0.5,
               "onnxruntime_p50_ms": {str(n): v["onnxruntime"]["p50_ms"] for n, v in backend_stats.items()},
               "onnxruntime_p99_ms": {str(n): v["onnxruntime"]["p99_ms"] for n, v in backend_stats.items()},
               "torch_backend_p50_ms": {str(n): v["torch"]["p50_ms"] for n, v in backend_stats.items()},
               "torch_backend_p99_ms": {str(n): v["torch"]["p99_ms"] for n, v in backend_stats.items()},
               "onnxruntime_speedup_p50_30_humans": backend_stats[30]["torch"]["p50_ms"]
               / backend_stats[30]["onnxruntime"]["p50_ms"],
               "onnxruntime_speedup_p99_30_humans": backend_stats[30]["torch"]["p99_ms"]
               / backend_stats[30]["onnxruntime"]["p99_ms"],
               "goal_onnxruntime_p99_le_1_2ms": backend_stats[30]["onnxruntime"]["p99_ms"] <= 1.2,
               **scand}
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
