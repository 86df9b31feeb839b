"""Seeded synthetic states and datasets for tests (built through the real state builder)."""

from __future__ import annotations

import numpy as np

from ratatouille.learn.dataset import DatasetWriter
from ratatouille.core.paths import circle_path, straight_path
from ratatouille.core.state import PolicyState, StateConfig, build_state


def random_state(rng: np.random.Generator, n_humans: int, config: StateConfig = StateConfig(),
                 history: int | None = None) -> PolicyState:
    """A state with ``n_humans`` humans of random history lengths near a random path."""
    path = [straight_path(), circle_path(clockwise=False), circle_path(clockwise=True)][rng.integers(3)]
    t = config.history_steps
    steps = history if history is not None else int(rng.integers(1, t + 1))
    s0 = rng.uniform(0.5, path.length - 2.0)
    poses = path.pose_at(s0 + 0.2 * np.arange(steps))
    poses[:, :2] += rng.normal(0, 0.1, (steps, 2))
    poses[:, 2] += rng.normal(0, 0.1, steps)
    tracks = []
    for _ in range(n_humans):
        length = int(rng.integers(1, t + 1))
        start = poses[-1, :2] + rng.uniform(-4, 4, 2)
        tracks.append(start + np.cumsum(rng.normal(0, 0.2, (length, 2)), axis=0))
    commands = np.column_stack([rng.uniform(0, 1, steps - 1), rng.uniform(-1, 1, steps - 1)])
    state, _ = build_state(poses, tracks, path, commands, config)
    return state


def write_random_dataset(path, n_episodes: int = 4, steps: int = 16, seed: int = 0,
                         max_humans: int = 6) -> str:
    """A dataset file of random states; actions depend on the state so they can be learned."""
    rng = np.random.default_rng(seed)
    writer = DatasetWriter()
    for ep in range(n_episodes):
        states = [random_state(rng, int(rng.integers(0, max_humans + 1))) for _ in range(steps)]
        # A learnable target: steer towards the path node 1 m ahead, slow down near humans.
        actions = []
        for s in states:
            ahead = s.path[10]
            near = s.humans[np.arange(s.num_humans), np.maximum(s.human_len - 1, 0)] if s.num_humans else np.zeros((0, 2))
            d = np.min(np.linalg.norm(near, axis=1)) if len(near) else 5.0
            actions.append([np.clip(d / 5.0, 0, 1), np.clip(np.arctan2(ahead[1], ahead[0]), -1, 1)])
        sources = rng.integers(0, 2, steps)
        writer.add_episode(states, np.array(actions), sources, 0.25 * np.arange(steps), ep)
    writer.save(path)
    return str(path)
