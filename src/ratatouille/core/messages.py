"""The stack's ROS messages <-> the core library's values, without importing ROS.

Every function reads or writes attributes only, so one copy serves the rclpy messages of the
nodes and the rosbags messages of bag extraction and replay (both follow the .msg field names).
"""

from __future__ import annotations

import numpy as np

from .geometry import yaw_from_quaternion
from .paths import PathPolyline
from .state import PolicyState


def stamp_seconds(stamp) -> float:
    """Seconds of a builtin_interfaces/Time."""
    return stamp.sec + 1e-9 * stamp.nanosec


def stamp_nanoseconds(stamp) -> int:
    """Integer nanoseconds of a builtin_interfaces/Time (exact, for comparing stamps)."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def header_seconds(msg) -> float | None:
    """Seconds of ``msg.header.stamp``, or None for a message without a header."""
    header = getattr(msg, "header", None)
    return None if header is None else stamp_seconds(header.stamp)


def split_seconds(t: float) -> tuple[int, int]:
    """``(sec, nanosec)`` of a time in seconds, for a builtin_interfaces/Time."""
    ns = int(round(t * 1e9))
    return ns // 1_000_000_000, ns % 1_000_000_000


def pose_of_odometry(msg) -> np.ndarray:
    """(x, y, yaw) of a nav_msgs/Odometry."""
    p = msg.pose.pose
    return np.array([p.position.x, p.position.y, yaw_from_quaternion(p.orientation)])


def polyline_of_path(msg) -> PathPolyline:
    """A :class:`PathPolyline` of a nav_msgs/Path (raises ValueError when degenerate)."""
    pts = np.array([[ps.pose.position.x, ps.pose.position.y] for ps in msg.poses], dtype=np.float64)
    return PathPolyline(pts.reshape(-1, 2))


def tracks_of_msg(msg) -> tuple[dict, dict]:
    """``({id: (x, y)}, {id: (vx, vy)})`` of a ratatouille_msgs/TrackedHumanArray.

    What the state node and bag extraction both hand to
    :meth:`ratatouille.core.state_assembly.StateAssembler.update_tracks`, with the array's header
    stamp (the time the tracker's estimates are for).
    """
    positions = {int(h.id): (float(h.position.x), float(h.position.y)) for h in msg.humans}
    velocities = {int(h.id): (float(h.velocity.x), float(h.velocity.y)) for h in msg.humans}
    return positions, velocities


def twist_values(msg) -> tuple[float, float]:
    """(v, omega) of a geometry_msgs/Twist or TwistStamped."""
    t = msg.twist if hasattr(msg, "twist") else msg
    return float(t.linear.x), float(t.angular.z)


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


def image_array(msg, expect_hw: tuple[int, int]) -> np.ndarray:
    """The uint16 (H, W) payload of a mono16 ``sensor_msgs/Image`` (the Ouster images); ValueError
    saying what is wrong."""
    if msg.encoding != "mono16":
        raise ValueError(f"encoding {msg.encoding!r}, expected 'mono16'")
    h, w = int(msg.height), int(msg.width)
    if (h, w) != tuple(expect_hw):
        raise ValueError(f"size {h} x {w}, the metadata says {expect_hw[0]} x {expect_hw[1]}")
    if int(msg.step) != 2 * w or len(msg.data) != 2 * w * h:
        raise ValueError(f"step {msg.step} / {len(msg.data)} bytes do not fit {h} x {w} mono16")
    a = np.frombuffer(bytes(msg.data), dtype=">u2" if msg.is_bigendian else "<u2").reshape(h, w)
    return a.astype(np.uint16)
