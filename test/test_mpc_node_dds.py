"""The MPC node (the Teach & Repeat stand-in) as a real process: its command is the tracker's.

Independent check: the node's first command for a robot 0.3 m left of a straight path equals
``PathTrackingMPC`` run here on the same pose and path (same parameters, cold start), and it
steers right, towards the path; with the pose gone, it stops.
"""

from __future__ import annotations

import numpy as np

from ros_harness import NodeProcess, Probe, ROOT, unique_domain

from geometry_msgs.msg import PoseStamped, Twist  # noqa: E402
from nav_msgs.msg import Odometry, Path as PathMsg  # noqa: E402

from ratatouille.core import topics  # noqa: E402
from ratatouille.core.geometry import set_yaw  # noqa: E402
from ratatouille.core.paths import straight_path  # noqa: E402
from ratatouille.sim.config import SimConfig  # noqa: E402
from ratatouille.sim.mpc import PathTrackingMPC  # noqa: E402
from ratatouille_nodes.common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS  # noqa: E402
from ratatouille_nodes.mpc import MPCParams, TrackerView  # noqa: E402

POSE = np.array([1.0, 0.3, 0.0])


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
        path = straight_path(10.0)
        msg = PathMsg()
        msg.header.frame_id = "world"
        for x, y in path.points:
            ps = PoseStamped()
            ps.header.frame_id = "world"
            ps.pose.position.x, ps.pose.position.y = float(x), float(y)
            msg.poses.append(ps)
        path_pub.publish(msg)
        assert probe.spin_until(lambda: "taught path" in proc.log(), 20.0), proc.log()[-2000:]

        def odom():
            o = Odometry()
            o.header.stamp = n.get_clock().now().to_msg()
            o.header.frame_id, o.child_frame_id = "world", "base_link"
            o.pose.pose.position.x, o.pose.pose.position.y = float(POSE[0]), float(POSE[1])
            set_yaw(o.pose.pose.orientation, float(POSE[2]))
            return o

        moving = lambda: [c for c in cmds if c.linear.x != 0.0 or c.angular.z != 0.0]  # noqa: E731
        for _ in range(200):
            odom_pub.publish(odom())
            probe.spin_for(0.05)
            if moving():
                break
        first = moving()[0]
        p = MPCParams()
        mpc = PathTrackingMPC(SimConfig(v_max=p.v_max, omega_max=p.omega_max), horizon=p.horizon, v_ref=p.v_ref)
        view = TrackerView(path, POSE.copy(), path.project(POSE[:2]))
        v, w = mpc.act(view)
        np.testing.assert_allclose([first.linear.x, first.angular.z], [v, w], atol=1e-9)
        assert w < 0.0 < v                              # left of the path: steer right, drive on
        # No pose any more: the node stops within its pose timeout (counted in messages).
        count = len(cmds)
        assert probe.spin_until(lambda: len(cmds) > count + 10 and cmds[-1].linear.x == 0.0
                                and cmds[-1].angular.z == 0.0, 20.0)
    finally:
        probe.close()
        proc.stop()
