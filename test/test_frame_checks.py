"""Inputs in the wrong frame: the tracker, state and mpc nodes ignore them, log why, and stop.

The nodes run in this process (their callbacks called directly, no DDS), as they are built by
their ``main``. A pose in ``odom`` or a path in ``base_link`` would be read as map coordinates;
an empty frame is accepted (some recorders drop it).
"""

from __future__ import annotations

from contextlib import contextmanager

import numpy as np
import rclpy

from ros_harness import ros  # noqa: F401 - the fixture

from geometry_msgs.msg import PoseStamped  # noqa: E402
from nav_msgs.msg import Odometry, Path as PathMsg  # noqa: E402
from ratatouille_msgs.msg import TrackedHumanArray  # noqa: E402

from ratatouille.core.paths import straight_path  # noqa: E402
from ratatouille_nodes.common import in_frame  # noqa: E402
from ratatouille_nodes.mpc import MPCNode  # noqa: E402
from ratatouille_nodes.state import StateNode  # noqa: E402
from ratatouille_nodes.tracker import TrackerNode  # noqa: E402


class RecordingLogger:
    """Stands in for a node's logger to read what it logged (the node itself is real)."""

    def __init__(self):
        self.errors: list[str] = []

    def error(self, text, **_):
        self.errors.append(text)

    def __getattr__(self, name):            # info, warn, ...: not what these tests read
        return lambda *a, **k: None


@contextmanager
def node_in_process(make):
    """A node built in this process (its own rclpy context, in the ``ros`` fixture's domain)."""
    rclpy.init()
    node = make()
    try:
        yield node
    finally:
        node.destroy_node()


def path_msg(frame: str = "world") -> PathMsg:
    msg = PathMsg()
    msg.header.frame_id = frame
    for x, y in straight_path(8.0).points:
        ps = PoseStamped()
        ps.header.frame_id = frame
        ps.pose.position.x, ps.pose.position.y = float(x), float(y)
        msg.poses.append(ps)
    return msg


def odometry(node, frame: str = "world") -> Odometry:
    o = Odometry()
    o.header.stamp = node.get_clock().now().to_msg()
    o.header.frame_id, o.child_frame_id = frame, "base_link"
    o.pose.pose.position.x, o.pose.pose.position.y = 1.0, 0.1
    o.pose.pose.orientation.w = 1.0
    return o


def test_in_frame_accepts_the_frame_or_none_and_logs_each_input_of_another_frame(ros):
    with node_in_process(lambda: rclpy.create_node("frame_check")) as node:
        log = RecordingLogger()
        node.get_logger = lambda: log
        assert in_frame(node, "localised pose", "world", "world")
        assert in_frame(node, "localised pose", "", "world")            # unset: accepted
        assert not in_frame(node, "localised pose", "odom", "world")
        assert not in_frame(node, "localised pose", "odom", "world")     # throttled: not logged twice
        assert not in_frame(node, "taught path", "base_link", "world")   # another input: logged at once
        assert log.errors == ["localised pose in frame 'odom', expected 'world': ignored",
                              "taught path in frame 'base_link', expected 'world': ignored"]


def test_mpc_drops_its_route_for_a_path_in_another_frame(ros):
    with node_in_process(MPCNode) as node:
        node._on_pose(odometry(node))
        node._on_path(path_msg())
        cmd = node.command()
        assert cmd.linear.x > 0.0                                        # tracking the path
        node._on_path(path_msg("base_link"))
        cmd = node.command()
        assert (cmd.linear.x, cmd.angular.z) == (0.0, 0.0)               # not the old route: stop


def test_state_node_ignores_inputs_in_another_frame(ros):
    with node_in_process(StateNode) as node:
        def tracks(frame):
            msg = TrackedHumanArray()
            msg.header.stamp, msg.header.frame_id = node.get_clock().now().to_msg(), frame
            return msg

        def reason():
            return node.assembler.assemble(node.get_clock().now().nanoseconds * 1e-9).reason

        node._on_path(path_msg())
        node._on_odometry(odometry(node, "odom"))
        assert reason() == "no robot pose received yet"
        node._on_odometry(odometry(node))
        node._on_tracks(tracks("os_sensor"))
        assert reason() == "no tracks received yet"
        node._on_tracks(tracks("world"))
        assert node.assembler.assemble(node.get_clock().now().nanoseconds * 1e-9).state is not None
        node._on_path(path_msg("base_link"))                             # a new route, wrong frame
        assert "path" in reason()                                        # the old one is dropped


def test_tracker_ignores_a_pose_in_another_frame(ros):
    with node_in_process(TrackerNode) as node:
        node._on_odometry(odometry(node, "odom"))
        assert len(node.poses) == 0
        node._on_odometry(odometry(node, ""))                            # unset: accepted
        node._on_odometry(odometry(node))
        assert len(node.poses) == 2
        np.testing.assert_allclose(node.poses[-1][1], [1.0, 0.1, 0.0])
