"""The MPC node (the Teach & Repeat stand-in) as a real process: its command is the tracker's.

Independent check: the node's first command for a robot 0.3 m left of a straight path equals
``PathTrackingMPC`` run here on the same pose and path (same parameters, cold start), and it
steers right, towards the path; with the pose gone, it stops.
"""

from __future__ import annotations

import numpy as np

from ros_harness import NodeProcess, Probe, ROOT, ros, unique_domain  # noqa: F401 - ros: the fixture

import rclpy  # noqa: E402

from geometry_msgs.msg import PoseStamped, Twist  # noqa: E402
from nav_msgs.msg import Odometry, Path as PathMsg  # noqa: E402

from ratatouille.core import topics  # noqa: E402
from ratatouille.core.geometry import set_yaw  # noqa: E402
from ratatouille.core.paths import straight_path  # noqa: E402
from ratatouille.sim.config import SimConfig  # noqa: E402
from ratatouille.sim.mpc import PathTrackingMPC  # noqa: E402
from ratatouille_nodes.common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS  # noqa: E402
from ratatouille_nodes.mpc import MPCNode, MPCParams, TrackerView  # noqa: E402

POSE = np.array([1.0, 0.3, 0.0])
PATH = straight_path(10.0)


def path_message() -> PathMsg:
    msg = PathMsg()
    msg.header.frame_id = "world"
    for x, y in PATH.points:
        ps = PoseStamped()
        ps.header.frame_id = "world"
        ps.pose.position.x, ps.pose.position.y = float(x), float(y)
        msg.poses.append(ps)
    return msg


def odometry(stamp) -> Odometry:
    o = Odometry()
    o.header.stamp = stamp
    o.header.frame_id, o.child_frame_id = "world", "base_link"
    o.pose.pose.position.x, o.pose.pose.position.y = float(POSE[0]), float(POSE[1])
    set_yaw(o.pose.pose.orientation, float(POSE[2]))
    return o


def tracker_command_at_pose() -> np.ndarray:
    """PathTrackingMPC's cold-start command at POSE on PATH, computed here."""
    p = MPCParams()
    mpc = PathTrackingMPC(SimConfig(v_max=p.v_max, omega_max=p.omega_max), horizon=p.horizon, v_ref=p.v_ref)
    return mpc.act(TrackerView(PATH, POSE.copy(), PATH.project(POSE[:2])))


def test_mpc_node_commands_what_the_tracker_computes_and_stops_without_a_pose(tmp_path):
    domain = unique_domain()
    proc = NodeProcess("mpc", domain, tmp_path, params_file=ROOT / "params/mpc.yaml")
    probe = Probe(domain, name="probe_mpc")
    try:
        n = probe.node
        path_pub = n.create_publisher(PathMsg, topics.TAUGHT_PATH, LATCHED_QOS)
        odom_pub = n.create_publisher(Odometry, topics.LOCALISED_POSE, SENSOR_QOS)
        cmds = probe.listen(Twist, topics.MPC_COMMAND, RELIABLE_QOS)
        assert probe.spin_until(lambda: path_pub.get_subscription_count() > 0 and
                                odom_pub.get_subscription_count() > 0, 60.0), proc.log()[-2000:]
        path_pub.publish(path_message())
        assert probe.spin_until(lambda: "taught path" in proc.log(), 20.0), proc.log()[-2000:]

        moving = lambda: [c for c in cmds if c.linear.x != 0.0 or c.angular.z != 0.0]  # noqa: E731
        for _ in range(200):
            odom_pub.publish(odometry(n.get_clock().now().to_msg()))
            probe.spin_for(0.05)
            if moving():
                break
        first = moving()[0]
        v, w = tracker_command_at_pose()
        np.testing.assert_allclose([first.linear.x, first.angular.z], [v, w], atol=1e-9)
        assert w < 0.0 < v                              # left of the path: steer right, drive on
        # No pose any more: the node stops within its pose timeout (counted in messages).
        count = len(cmds)
        assert probe.spin_until(lambda: len(cmds) > count + 10 and cmds[-1].linear.x == 0.0
                                and cmds[-1].angular.z == 0.0, 20.0)
    finally:
        probe.close()
        proc.stop()


def test_a_path_after_the_pose_is_tracked_from_that_pose(ros):
    """Once seen in a loaded CI run: the latched path reached the node after a pose, and the node
    commanded (1, 0), the tracker's answer for a robot at the origin, while the pose was fresh."""
    rclpy.init()
    node = MPCNode()
    try:
        expected = tracker_command_at_pose()
        stamp = node.get_clock().now().to_msg()
        node._on_pose(odometry(stamp))          # the pose first, then the (late) path
        node._on_path(path_message())
        cmd = node.command()
        np.testing.assert_allclose([cmd.linear.x, cmd.angular.z], expected, atol=1e-9)
        node.command()                           # the tracker warm-starts and keeps a history
        node._on_path(path_message())            # the same path re-published, no new pose
        cmd = node.command()
        np.testing.assert_allclose([cmd.linear.x, cmd.angular.z], expected, atol=1e-9)
    finally:
        node.destroy_node()


def test_a_pose_or_path_in_another_frame_is_ignored(ros):
    """A pose in the odometry frame (or a path in the robot's) would be tracked as if it were in
    the map frame: the node ignores it, so without a map-frame pose it stops."""
    rclpy.init()
    node = MPCNode()
    try:
        stamp = node.get_clock().now().to_msg()
        wrong_path = path_message()
        wrong_path.header.frame_id = "base_link"
        node._on_path(wrong_path)
        assert node.view is None
        node._on_path(path_message())
        wrong_pose = odometry(stamp)
        wrong_pose.header.frame_id = "odom"
        node._on_pose(wrong_pose)
        assert node.pose is None
        cmd = node.command()
        assert (cmd.linear.x, cmd.angular.z) == (0.0, 0.0)       # no map-frame pose: stop
        node._on_pose(odometry(stamp))
        cmd = node.command()
        np.testing.assert_allclose([cmd.linear.x, cmd.angular.z], tracker_command_at_pose(), atol=1e-9)
    finally:
        node.destroy_node()
