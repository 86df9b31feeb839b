"""fake_jackal: a kinematic Jackal platform for simulation and tests.

A thin shell around :class:`ratatouille.jackal.JackalModel`.

Subscribes ``platform/cmd_vel`` (geometry_msgs/TwistStamped, or Twist with
``use_stamped: false``; RELIABLE_QOS). Every ``1 / rate_hz`` s of the node clock
(``use_sim_time`` honoured) it integrates the unicycle with the Jackal's limits up to
now and publishes ``platform/odom`` (nav_msgs/Odometry, frame ``odom``, child
``base_link``, twist in ``base_link``; SENSOR_QOS, as a platform's odometry stream).
Without a command for ``cmd_timeout`` (0.5 s) the robot decelerates to a stop, as the
Jackal's controller does.
"""

from __future__ import annotations

import math
import sys

from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import Odometry
from rclpy.exceptions import ParameterException
from rclpy.node import Node

from ratatouille.jackal import JackalConfig, JackalModel

from .common import RELIABLE_QOS, SENSOR_QOS, declare, run_node, set_yaw, twist_values


class FakeJackal(Node):
    def __init__(self):
        super().__init__("fake_jackal")
        d = JackalConfig()
        p = declare(self, cmd_topic="platform/cmd_vel", odom_topic="platform/odom", use_stamped=True,
                    rate_hz=d.rate_hz, cmd_timeout=d.cmd_timeout, v_max=d.v_max, a_max=d.a_max,
                    omega_max=d.omega_max, alpha_max=d.alpha_max, odom_frame="odom", base_frame="base_link",
                    initial_pose=[0.0, 0.0, 0.0], log_throttle_s=2.0)
        self.p = p
        pose = list(p["initial_pose"])
        if len(pose) != 3 or not all(math.isfinite(x) for x in pose):
            raise ValueError(f"initial_pose must be 3 finite numbers (x, y, yaw), got {pose}")
        self.model = JackalModel(JackalConfig(v_max=p["v_max"], a_max=p["a_max"], omega_max=p["omega_max"],
                                              alpha_max=p["alpha_max"], cmd_timeout=p["cmd_timeout"],
                                              rate_hz=p["rate_hz"]), pose=pose)
        self.throttle = float(p["log_throttle_s"])
        self.odom_pub = self.create_publisher(Odometry, p["odom_topic"], SENSOR_QOS)
        self.create_subscription(TwistStamped if p["use_stamped"] else Twist, p["cmd_topic"], self._on_cmd,
                                 RELIABLE_QOS)
        self.create_timer(1.0 / p["rate_hz"], self._on_timer)
        self.get_logger().info(
            f"{p['cmd_topic']} ({'TwistStamped' if p['use_stamped'] else 'Twist'}) -> {p['odom_topic']} at "
            f"{p['rate_hz']} Hz; limits v {p['v_max']} m/s, a {p['a_max']} m/s^2, omega {p['omega_max']} rad/s, "
            f"alpha {p['alpha_max']} rad/s^2, timeout {p['cmd_timeout']} s")

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _on_cmd(self, msg) -> None:
        v, w = twist_values(msg)
        if not self.model.command(v, w, self._now()):
            self.get_logger().error(f"non-finite command ignored (v={v}, omega={w})",
                                    throttle_duration_sec=self.throttle)

    def _on_timer(self) -> None:
        now = self.get_clock().now()
        t = now.nanoseconds * 1e-9
        if self.model.time is not None and t < self.model.time - self.model.TIME_TOLERANCE:
            self.get_logger().warn(f"time went backwards by {self.model.time - t:.3f} s (sim time reset?): "
                                   "model clock restarted, command dropped", throttle_duration_sec=self.throttle)
        self.model.advance_to(t)
        m = self.model
        msg = Odometry()
        msg.header.stamp = now.to_msg()
        msg.header.frame_id = self.p["odom_frame"]
        msg.child_frame_id = self.p["base_frame"]
        msg.pose.pose.position.x, msg.pose.pose.position.y = float(m.pose[0]), float(m.pose[1])
        set_yaw(msg.pose.pose.orientation, m.yaw)
        msg.twist.twist.linear.x, msg.twist.twist.angular.z = float(m.v), float(m.omega)
        self.odom_pub.publish(msg)


def main() -> int:
    try:
        return run_node(FakeJackal)
    except (ValueError, ParameterException) as exc:
        print(f"fake_jackal: refusing to start: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
