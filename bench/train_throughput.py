"""Training throughput: steps/s at batch 256, achieved FLOP/s vs the machine's matmul FLOP/s,
and the share of a step spent loading data.

Runs the trainer's own pieces (GlobalBatchSampler, DemoDataset.batch, flip
augmentation, the head's loss, AdamW) on a seeded dataset built with the real
state builder (or ``--data``). FLOPs per step are counted by
``torch.utils.flop_counter.FlopCounterMode`` (matmuls, forward + backward); the
machine's reference is a square float32 matmul timed in the same process with the
same threads.

Goals: data loading under 10% of a step (issue 2); model FLOP/s >= 0.35 of the 1-thread
matmul FLOP/s (issue 12). The step is also timed at 2 torch threads and with the unfused
optimiser, in the same process, so the ratios are comparable (docs/training.md, "Trainer speed").

    python bench/train_throughput.py [--quick] [--preset ratatouille] [--data demos.npz]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import torch
from torch.utils.flop_counter import FlopCounterMode

from common import make_state
from ratatouille.learn.dataset import DatasetWriter, DemoDataset
from ratatouille.learn.presets import make_config
from ratatouille.policy import RatatouillePolicy
from ratatouille.learn.train import GlobalBatchSampler, flip_batch, make_optimizer


def synthetic_dataset(path: Path, episodes: int, steps: int) -> Path:
    rng = np.random.default_rng(0)
    writer = DatasetWriter()
    for ep in range(episodes):
        states = [make_state(rng, int(rng.integers(0, 10))) for _ in range(steps)]
        actions = np.column_stack([rng.uniform(0, 1, steps), rng.uniform(-1, 1, steps)])
        writer.add_episode(states, actions, rng.integers(0, 2, steps), 0.25 * np.arange(steps), ep)
    return writer.save(path)


def matmul_flops(n: int = 1024, reps: int = 20) -> float:
    a, b = torch.randn(n, n), torch.randn(n, n)
    for _ in range(3):
        a @ b
    t0 = time.perf_counter()
    for _ in range(reps):
        a @ b
    return 2 * n ** 3 * reps / (time.perf_counter() - t0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--preset", default="ratatouille")
    parser.add_argument("--data", help="dataset .npz (default: a seeded synthetic one)")
    parser.add_argument("--batch-size", type=int, default=256)
    parser.add_argument("--threads", type=int, default=1, help="torch threads of the main measurement")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    steps = 15 if args.quick else 80
    cfg = make_config(args.preset, "cpu", batch_size=args.batch_size)
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(args.data) if args.data else synthetic_dataset(Path(tmp) / "d.npz", 20 if args.quick else 60, 100)
        data = DemoDataset.load(path)
    h = cfg.policy.horizon
    policy = RatatouillePolicy(cfg.policy, torch.Generator().manual_seed(0))
    optimizer = make_optimizer(cfg, policy.parameters())
    sampler = GlobalBatchSampler(len(data), cfg.batch_size, 1)

    def load():
        idx, flips = sampler.next()
        states, target, mask = data.batch(idx, h)
        return (*flip_batch(states, target, flips), mask)

    def step(batch):
        loss = policy.loss(*batch)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()

    for _ in range(3):
        step(load())
    with FlopCounterMode(display=False) as counter:
        step(load())
    flops_per_step = counter.get_total_flops()

    def timed(n: int) -> tuple[float, float]:
        load_s = step_s = 0.0
        for _ in range(n):
            t0 = time.perf_counter()
            batch = load()
            t1 = time.perf_counter()
            step(batch)
            t2 = time.perf_counter()
            load_s += t1 - t0
            step_s += t2 - t0
        return load_s, step_s

    threads = torch.get_num_threads()
    load_s, step_s = timed(steps)
    per_step = step_s / steps
    model_flops = flops_per_step / per_step
    machine = matmul_flops(512 if args.quick else 1024)
    # The same step at 2 threads and with the unfused (for-each) optimiser, same process.
    torch.set_num_threads(2)
    ms_2_threads = 1e3 * timed(steps)[1] / steps
    torch.set_num_threads(threads)
    fused = optimizer
    optimizer = make_optimizer(replace(cfg, fused_optimizer=False), policy.parameters())
    step(load())
    ms_unfused = 1e3 * timed(steps)[1] / steps
    optimizer = fused
    print(f"preset {args.preset}: head={cfg.policy.head} H={h} batch={cfg.batch_size} threads={torch.get_num_threads()} "
          f"samples={len(data)}")
    print(f"{1 / per_step:.1f} steps/s ({1e3 * per_step:.1f} ms/step), data loading {100 * load_s / step_s:.1f}% of a step")
    print(f"model {model_flops / 1e9:.2f} GFLOP/s ({flops_per_step / 1e9:.3f} GFLOP/step) vs matmul "
          f"{machine / 1e9:.1f} GFLOP/s: ratio {model_flops / machine:.3f}")
    print(f"same step at 2 threads: {ms_2_threads:.1f} ms ({ms_2_threads / (1e3 * per_step):.2f}x the "
          f"{threads}-thread time); unfused optimiser: {ms_unfused:.1f} ms (fused is x{ms_unfused / (1e3 * per_step):.3f})")
    print(json.dumps({"bench": "train_throughput", "quick": args.quick, "preset": args.preset,
                      "batch_size": cfg.batch_size, "threads": torch.get_num_threads(),
                      "steps_per_s": 1 / per_step, "ms_per_step": 1e3 * per_step,
                      "data_loading_share": load_s / step_s, "gflop_per_step": flops_per_step / 1e9,
                      "model_gflops": model_flops / 1e9, "matmul_gflops": machine / 1e9,
                      "flops_ratio": model_flops / machine, "goal_data_lt_10pct": load_s / step_s < 0.10,
                      "ms_per_step_2_threads": ms_2_threads, "ms_per_step_unfused": ms_unfused,
                      "goal_flops_ratio_ge_0_35": model_flops / machine >= 0.35}))


if __name__ == "__main__":
    main()
