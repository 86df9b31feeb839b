"""The simulator side of the ROS closed loop (ROS-free; the ``sim_bridge`` node wraps it).

On the robot the Jackal moves and Teach & Repeat localises it. In simulation the
fake Jackal integrates the commands it receives and publishes odometry; this
module turns that odometry into simulator steps: every ``dt`` it takes the
robot's motion since the last step (in the odometry frame), recovers the
constant-(v, omega) arc that produces it, and steps the :class:`World` with that
arc. The world's pose is the localised pose the stack sees, so odometry drift of
the fake Jackal never matters, exactly like a real localiser.
"""

from __future__ import annotations

import math

import numpy as np

from ratatouille.core.geometry import compose_pose, relative_poses, world_to_robot, wrap_angle
from .metrics import EpisodeResult, result_from_world
from .scenarios import Scenario
from .world import StepResult, World


def arc_from_motion(pose0: np.ndarray, pose1: np.ndarray, dt: float) -> tuple[float, float]:
    """The constant (v, omega) over ``dt`` that takes ``pose0`` to ``pose1`` (x, y, yaw).

    Exact for arcs; for other motions it matches the heading change and the chord.
    Backward motion gives a negative v.
    """
    dx, dy = pose1[0] - pose0[0], pose1[1] - pose0[1]
    fx = float(world_to_robot(np.asarray(pose1[:2], dtype=np.float64), np.asarray(pose0, dtype=np.float64))[0])
    dth = float(wrap_angle(pose1[2] - pose0[2]))
    chord = math.hypot(dx, dy)
    if abs(dth) < 1e-6:
        arc = chord
    else:
        arc = chord * (dth / 2.0) / math.sin(dth / 2.0)
    return math.copysign(arc, fx if abs(fx) > 1e-12 else 1.0) / dt, dth / dt


class BridgeEpisode:
    """One episode of ``scenario`` / ``seed`` driven by odometry.

    Parameters
    ----------
    scenario : Scenario
    seed : int
    """

    def __init__(self, scenario: Scenario, seed: int):
        self.world = World(scenario, seed)
        self.dt = self.world.cfg.dt
        self._odom_at_step: np.ndarray | None = None
        self.last_result: StepResult | None = None

    @property
    def done(self) -> bool:
        return self.world.done

    def start(self, odom_pose: np.ndarray) -> None:
        """Anchor the episode: the current odometry pose corresponds to the path's start."""
        self._odom_at_step = np.asarray(odom_pose, dtype=np.float64).copy()

    def step(self, odom_pose: np.ndarray) -> StepResult:
        """Advance the world by one ``dt`` with the motion odometry reports since the last step."""
        if self._odom_at_step is None:
            raise RuntimeError("call start() first")
        odom_pose = np.asarray(odom_pose, dtype=np.float64)
        v, w = arc_from_motion(self._odom_at_step, odom_pose, self.dt)
        self._odom_at_step = odom_pose.copy()
        self.last_result = self.world.step((v, w))
        return self.last_result

    def localised_pose(self, odom_pose: np.ndarray | None = None) -> np.ndarray:
        """The world pose now: the last step's pose plus the odometry motion since then."""
        base = self.world.pose
        if odom_pose is None or self._odom_at_step is None:
            return base.copy()
        rel = relative_poses(odom_pose, self._odom_at_step)[0]
        pose = compose_pose(base, rel)
        pose[2] = float(wrap_angle(pose[2]))
        return pose

    def humans(self) -> tuple[np.ndarray, np.ndarray]:
        """World positions (N, 2) and velocities (N, 2) of every human."""
        return self.world.pos.copy(), self.world.vel.copy()

    def detections(self, pose: np.ndarray, sensor_offset: np.ndarray = np.zeros(3),
                   max_range: float = 30.0) -> np.ndarray:
        """Ground-truth person positions (M, 2) in the sensor frame, within ``max_range``."""
        sensor = compose_pose(np.asarray(pose, dtype=np.float64), np.asarray(sensor_offset, dtype=np.float64))
        pts = world_to_robot(self.world.pos, sensor) if len(self.world.pos) else np.zeros((0, 2))
        return pts[np.linalg.norm(pts, axis=1) <= max_range]

    def result(self) -> EpisodeResult:
        return result_from_world(self.world)
