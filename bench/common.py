"""Shared helpers for the benchmarks: seeded states and percentile summaries."""

from __future__ import annotations

import numpy as np

from ratatouille.core.paths import circle_path
from ratatouille.core.state import PolicyState, StateConfig, build_state


def make_state(rng: np.random.Generator, n_humans: int, config: StateConfig = StateConfig()) -> PolicyState:
    """A full-history state on the 8 m circle with ``n_humans`` humans walking nearby."""
    path = circle_path(8.0)
    t = config.history_steps
    poses = path.pose_at(3.0 + 0.2 * np.arange(t))
    tracks = [poses[-1, :2] + rng.uniform(-5, 5, 2) + np.cumsum(rng.normal(0, 0.2, (t, 2)), axis=0)
              for _ in range(n_humans)]
    commands = np.column_stack([rng.uniform(0, 1, t), rng.uniform(-1, 1, t)])
    return build_state(poses, tracks, path, commands, config)[0]


def percentiles(samples_s: list[float]) -> dict:
    ms = 1e3 * np.asarray(samples_s)
    return {"p50_ms": float(np.percentile(ms, 50)), "p99_ms": float(np.percentile(ms, 99)),
            "mean_ms": float(ms.mean())}
