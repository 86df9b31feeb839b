"""What every node shares: loopback-only start-up, QoS profiles, clean spin, conversions."""

from __future__ import annotations

import math
import os
import sys
from typing import Callable

import numpy as np

from ratatouille.middleware import dds_environment

# Never multicast beyond this machine, and a shared-memory segment that holds LiDAR images:
# set before rclpy creates its participant.
dds_environment()

import rclpy  # noqa: E402
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy,  # noqa: E402
                       qos_profile_sensor_data)

from ratatouille.paths import PathPolyline  # noqa: E402
from ratatouille.state import PolicyState  # noqa: E402

#: Sensor streams (detections, images, odometry): best effort, keep the latest few.
SENSOR_QOS = qos_profile_sensor_data
#: Commands and derived state: reliable, shallow queue.
RELIABLE_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE)
#: Published once, needed by late joiners (taught path, sensor metadata).
LATCHED_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)


def run_node(make_node: Callable[[], Node], argv: list[str] | None = None) -> int:
    """Init rclpy, spin the node until Ctrl-C or shutdown, then tear down cleanly.

    Returns the process exit code: 0, or the node's ``exit_code`` attribute when it
    shut the process down itself.
    """
    if os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE") != "LOCALHOST":
        print("refusing to start: ROS_AUTOMATIC_DISCOVERY_RANGE must be LOCALHOST", file=sys.stderr)
        return 2
    rclpy.init(args=argv if argv is not None else sys.argv)
    node = None
    code = 0
    try:
        node = make_node()
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            # A node may end the process itself (rclpy.shutdown() in a callback) with a verdict.
            code = int(getattr(node, "exit_code", 0))
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
    return code


def declare(node: Node, **params) -> dict:
    """Declare parameters with defaults and return their current values."""
    return {name: node.declare_parameter(name, default).value for name, default in params.items()}


# ---------------------------------------------------------------- geometry conversions
def yaw_from_quaternion(q) -> float:
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def set_yaw(q, yaw: float) -> None:
    q.x, q.y, q.z, q.w = 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)


def pose_of_odometry(msg) -> np.ndarray:
    """(x, y, yaw) of a nav_msgs/Odometry."""
    p = msg.pose.pose
    return np.array([p.position.x, p.position.y, yaw_from_quaternion(p.orientation)])


def polyline_of_path(msg) -> PathPolyline:
    """A :class:`PathPolyline` of a nav_msgs/Path (raises ValueError when degenerate)."""
    pts = np.array([[ps.pose.position.x, ps.pose.position.y] for ps in msg.poses], dtype=np.float64)
    return PathPolyline(pts.reshape(-1, 2))


def twist_values(msg) -> tuple[float, float]:
    """(v, omega) of a geometry_msgs/Twist or TwistStamped."""
    t = msg.twist if hasattr(msg, "twist") else msg
    return float(t.linear.x), float(t.angular.z)


def stamp_seconds(stamp) -> float:
    return stamp.sec + 1e-9 * stamp.nanosec


# ---------------------------------------------------------------- policy state <-> message
def policy_state_to_msg(state: PolicyState, msg) -> None:
    """Fill a ratatouille_msgs/PolicyState (header left to the caller)."""
    t = state.robot_history.shape[0]
    msg.history_steps = t
    msg.path_nodes = state.path.shape[0]
    msg.path = state.path.astype(np.float32).ravel().tolist()
    msg.robot_history = state.robot_history.astype(np.float32).ravel().tolist()
    msg.robot_len = int(state.robot_len)
    msg.command_history = state.command_history.astype(np.float32).ravel().tolist()
    msg.command_len = int(state.command_len)
    msg.humans = state.humans.astype(np.float32).ravel().tolist()
    msg.human_len = [int(n) for n in state.human_len]


def policy_state_from_msg(msg) -> PolicyState:
    """The :class:`PolicyState` in a ratatouille_msgs/PolicyState (ValueError when inconsistent)."""
    t, p, n = int(msg.history_steps), int(msg.path_nodes), len(msg.human_len)
    try:
        return PolicyState(
            path=np.asarray(msg.path, dtype=np.float32).reshape(p, 4),
            robot_history=np.asarray(msg.robot_history, dtype=np.float32).reshape(t, 2),
            robot_len=int(msg.robot_len),
            command_history=np.asarray(msg.command_history, dtype=np.float32).reshape(t, 2),
            command_len=int(msg.command_len),
            humans=np.asarray(msg.humans, dtype=np.float32).reshape(n, t, 2),
            human_len=np.asarray(msg.human_len, dtype=np.int64),
        )
    except ValueError as exc:
        raise ValueError(f"PolicyState message with inconsistent sizes: {exc}") from exc
