"""mpc: the simulator's human-blind path-tracking MPC as a node (VT&R3's `/vtr/command` stand-in).

Subscribes to the localised pose and the taught path, publishes a
geometry_msgs/Twist on `/vtr/command` (unstamped, as VT&R3 does) at `rate_hz`.
It stops (publishes zero) when the pose is older than `pose_timeout` or no path
has arrived: a robot that loses its inputs stops.

Parameters: :class:`MPCParams` (``params/mpc.yaml`` holds what differs).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry, Path as PathMsg
from rclpy.node import Node

from ratatouille.core import topics
from ratatouille.core.messages import polyline_of_path, pose_of_odometry
from ratatouille.core.paths import PathPolyline
from ratatouille.sim.config import SimConfig
from ratatouille.sim.mpc import PathTrackingMPC

from .common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, declare_config, in_frame, run_node


@dataclass(frozen=True)
class MPCParams:
    """The MPC node's parameters (the tracker itself is :class:`PathTrackingMPC`).

    Parameters
    ----------
    rate_hz : float
        Command rate, node clock (VT&R3's control period is 100 ms).
    pose_timeout : float
        s: stop when the localised pose is older than this.
    horizon : int
        Planned steps of the simulator's control period (0.25 s).
    v_ref : float
        Cruise speed along the path, m/s.
    v_max, omega_max : float
        Command limits, m/s and rad/s (the simulated robot's, :class:`SimConfig`).
    world_frame : str
        The frame of the pose and the path; a message in another frame is ignored (logged).
    pose_topic, path_topic, command_topic : str
    """

    rate_hz: float = 10.0
    pose_timeout: float = 0.5
    horizon: int = 16
    v_ref: float = 1.0
    v_max: float = 1.0
    omega_max: float = 1.0
    world_frame: str = "world"
    pose_topic: str = topics.LOCALISED_POSE
    path_topic: str = topics.TAUGHT_PATH
    command_topic: str = topics.MPC_COMMAND

    def __post_init__(self) -> None:
        for name in ("rate_hz", "pose_timeout", "v_ref", "v_max", "omega_max"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a finite number > 0, got {value}")
        if self.horizon < 1:
            raise ValueError(f"horizon must be >= 1 step, got {self.horizon}")


@dataclass
class TrackerView:
    """What :class:`PathTrackingMPC` reads of a world: pose, path, progress and past commands."""

    path: PathPolyline
    pose: np.ndarray = field(default_factory=lambda: np.zeros(3))
    s: float = 0.0
    cmd_hist: list = field(default_factory=list)


class MPCNode(Node):
    NAME = "mpc"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, MPCParams)
        self.mpc = PathTrackingMPC(SimConfig(v_max=p.v_max, omega_max=p.omega_max), horizon=p.horizon,
                                   v_ref=p.v_ref)
        self.view: TrackerView | None = None
        self.pose: np.ndarray | None = None     # the latest localised pose, kept across paths
        self.pose_time = None
        self.pub = self.create_publisher(Twist, p.command_topic, RELIABLE_QOS)
        self.create_subscription(Odometry, p.pose_topic, self._on_pose, SENSOR_QOS)
        self.create_subscription(PathMsg, p.path_topic, self._on_path, LATCHED_QOS)
        self.create_timer(1.0 / p.rate_hz, self._on_timer)

    def _on_path(self, msg: PathMsg) -> None:
        if not in_frame(self, "taught path", msg.header.frame_id, self.p.world_frame):
            self.view = None       # a new route was meant: never keep tracking the old one
            return
        try:
            view = TrackerView(polyline_of_path(msg))
        except ValueError as exc:
            self.view = None
            self.get_logger().error(f"taught path rejected: {exc}")
            return
        # A path that arrives after the pose (a re-published or late latched path) must start
        # from that pose: the view's default is the origin, and the pose is still fresh.
        if self.pose is not None:
            view.pose = self.pose
            view.s = view.path.project(self.pose[:2])
        self.view = view
        self.mpc.reset()
        self.get_logger().info(f"taught path: {len(msg.poses)} poses, {self.view.path.length:.1f} m")

    def _on_pose(self, msg: Odometry) -> None:
        if not in_frame(self, "localised pose", msg.header.frame_id, self.p.world_frame):
            return
        pose = pose_of_odometry(msg)
        if not np.all(np.isfinite(pose)):
            self.get_logger().error("non-finite localised pose ignored", throttle_duration_sec=1.0)
            return
        self.pose = pose
        if self.view is not None:
            hint = self.view.s if self.view.cmd_hist else None
            self.view.pose = pose
            self.view.s = self.view.path.project(pose[:2], s_hint=hint)
        self.pose_time = self.get_clock().now()

    def _on_timer(self) -> None:
        self.pub.publish(self.command())

    def command(self) -> Twist:
        """This tick's command: the tracker's first step, or zero without a fresh pose and a path."""
        cmd = Twist()
        now = self.get_clock().now()
        fresh = self.pose_time is not None and (now - self.pose_time).nanoseconds * 1e-9 <= self.p.pose_timeout
        if self.view is None or not fresh:
            self.get_logger().warn("no fresh pose or no taught path: stopping", throttle_duration_sec=2.0)
        else:
            v, w = self.mpc.act(self.view)
            cmd.linear.x, cmd.angular.z = float(v), float(w)
            self.view.cmd_hist = (self.view.cmd_hist + [np.array([v, w])])[-10:]
        return cmd


def main() -> int:
    return run_node(MPCNode)


if __name__ == "__main__":
    raise SystemExit(main())
