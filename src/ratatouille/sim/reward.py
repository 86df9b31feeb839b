"""The DR-MPC reward (docs/background.md, section 4), one function per term.

Every step's reward is the sum of the terms returned by :func:`step_reward`.
Human-avoidance terms are unscaled; the path terms (progress, deviation,
corridor, passing the end) are multiplied by ``path_scale`` = 0.5 as in DR-MPC.
"""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

import numpy as np


@dataclass(frozen=True)
class RewardConfig:
    """Weights and thresholds of the reward terms."""

    collision: float = -15.0
    too_close: float = -15.0
    too_close_clearance: float = 0.22
    stuck: float = -20.0
    disturb_radius: float = 1.5
    disturb_speed: float = 5.6
    disturb_heading: float = 3.5
    progress_per_node: float = 2.0
    node_spacing: float = 0.2
    deviation_scale: float = 0.9
    deviation_heading: float = 0.05
    corridor: float = -20.0
    end: float = -10.0
    path_scale: float = 0.5

    @classmethod
    def from_dict(cls, d: dict | None) -> "RewardConfig":
        """Build from a YAML mapping, rejecting unknown keys by name."""
        d = dict(d or {})
        bad = sorted(set(d) - {f.name for f in fields(cls)})
        if bad:
            raise ValueError(f"unknown reward option(s) {bad}")
        return replace(cls(), **d)


@dataclass
class StepInfo:
    """What the reward needs to know about one step.

    Clearances are centre distance minus both radii (negative = overlap).
    ``dyn_*`` arrays have one entry per dynamic human; speeds are the human's
    before and after the step, ``dyn_heading_change`` the absolute change of its
    velocity direction (radians, 0 when it stands still).
    """

    min_clearance: float
    collided: bool
    dyn_clearance: np.ndarray
    dyn_speed_before: np.ndarray
    dyn_speed_after: np.ndarray
    dyn_heading_change: np.ndarray
    ds: float
    xy_dev: float
    th_dev: float
    left_corridor: bool
    passed_end: bool
    stuck: bool


def collision_term(info: StepInfo, cfg: RewardConfig) -> float:
    return cfg.collision if info.collided else 0.0


def too_close_term(info: StepInfo, cfg: RewardConfig) -> float:
    # Only when not already colliding: the collision term covers that step.
    return cfg.too_close if (not info.collided and info.min_clearance < cfg.too_close_clearance) else 0.0


def stuck_term(info: StepInfo, cfg: RewardConfig) -> float:
    return cfg.stuck if info.stuck else 0.0


def disturbance_term(info: StepInfo, cfg: RewardConfig) -> float:
    """How much the robot disturbs nearby humans: their slow-down and turning, weighted by proximity."""
    d = np.asarray(info.dyn_clearance, dtype=np.float64)
    if d.size == 0:
        return 0.0
    w = np.clip(1.0 - d / cfg.disturb_radius, 0.0, None) * (d < cfg.disturb_radius)
    w = np.minimum(w, 1.0)  # overlapping humans weigh as much as touching ones
    dv = np.minimum(np.asarray(info.dyn_speed_after) - np.asarray(info.dyn_speed_before), 0.0)
    per = cfg.disturb_speed * dv - cfg.disturb_heading * np.abs(info.dyn_heading_change)
    return float(np.sum(w * per))


def progress_term(info: StepInfo, cfg: RewardConfig) -> float:
    """+2 per path node advanced (fractional nodes; going backwards costs the same)."""
    return cfg.path_scale * cfg.progress_per_node * info.ds / cfg.node_spacing


def deviation_term(info: StepInfo, cfg: RewardConfig) -> float:
    return -cfg.path_scale * cfg.deviation_scale * (info.xy_dev + cfg.deviation_heading * abs(info.th_dev))


def corridor_term(info: StepInfo, cfg: RewardConfig) -> float:
    return cfg.path_scale * cfg.corridor if info.left_corridor else 0.0


def end_term(info: StepInfo, cfg: RewardConfig) -> float:
    return cfg.path_scale * cfg.end if info.passed_end else 0.0


TERMS = {
    "collision": collision_term,
    "too_close": too_close_term,
    "stuck": stuck_term,
    "disturbance": disturbance_term,
    "progress": progress_term,
    "deviation": deviation_term,
    "corridor": corridor_term,
    "end": end_term,
}


def step_reward(info: StepInfo, cfg: RewardConfig = RewardConfig()) -> dict[str, float]:
    """Every term's value for one step (sum them for the step reward)."""
    return {name: float(fn(info, cfg)) for name, fn in TERMS.items()}
