"""Simulator and episode-rule parameters (one frozen dataclass, read from scenario YAML)."""

from __future__ import annotations

from dataclasses import dataclass, fields, replace

from ratatouille.core.state import CONTROL_PERIOD


@dataclass(frozen=True)
class SimConfig:
    """Simulator and episode-rule parameters (defaults: docs/background.md, section 3).

    ORCA radius of a human is ``human_radius + orca_extra + safety_space``
    (0.485 m); aggressive humans use ``aggressive_safety_space`` instead (0.0,
    so 0.31 m: they pass the robot with about 2 cm to spare). The robot's ORCA
    radius is ``robot_radius + orca_extra``.
    """

    dt: float = CONTROL_PERIOD
    robot_radius: float = 0.3
    v_max: float = 1.0
    omega_max: float = 1.0
    human_radius: float = 0.3
    human_max_speed: float = 1.0
    human_pref_speed: float = 1.0
    orca_extra: float = 0.01
    safety_space: float = 0.175
    aggressive_safety_space: float = 0.0
    neighbor_dist: float = 10.0
    max_neighbors: int = 10
    time_horizon: float = 5.0
    time_horizon_obst: float = 5.0
    crowd_radius: float = 5.0
    crowd_noise: float = 0.5
    goal_noise: float = 0.3
    goal_switch_dist: float = 0.3
    goal_radius: float = 0.3
    goal_angle: float = 0.5
    max_deviation: float = 1.6
    stuck_steps: int = 6
    stuck_threshold: float = 0.025
    time_per_metre: float = 3.0
    min_time_limit: float = 20.0
    static_margin_start: float = 2.0
    static_margin_end: float = 1.5
    static_min_gap: float = 1.2
    static_lateral_noise: float = 0.05

    @classmethod
    def from_dict(cls, d: dict | None) -> "SimConfig":
        """Build from a YAML mapping, rejecting unknown keys by name."""
        d = dict(d or {})
        known = {f.name for f in fields(cls)}
        bad = sorted(set(d) - known)
        if bad:
            raise ValueError(f"unknown simulator option(s) {bad}; known: {sorted(known)}")
        return replace(cls(), **d)

    def time_limit(self, path_length: float) -> float:
        """Episode time limit in seconds for a path of ``path_length`` metres."""
        return max(self.min_time_limit, self.time_per_metre * path_length)
