"""fake_jackal: a kinematic Jackal platform for simulation and tests.

A thin shell around :class:`ratatouille.runtime.jackal.JackalModel`.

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
from dataclasses import dataclass

from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node

from ratatouille.core import topics
from ratatouille.core.geometry import set_yaw
from ratatouille.core.messages import twist_values
from ratatouille.runtime.jackal import JackalConfig, JackalModel

from .common import RELIABLE_QOS, SENSOR_QOS, declare_config, node_now, run_node


@dataclass(frozen=True)
class FakeJackalParams:
    """The node's own parameters (the platform's limits are :class:`JackalConfig`'s)."""

    cmd_topic: str = topics.PLATFORM_COMMAND
    odom_topic: str = topics.WHEEL_ODOMETRY
    use_stamped: bool = True
    odom_frame: str = "odom"
    base_frame: str = "base_link"
    initial_pose: tuple = (0.0, 0.0, 0.0)
    log_throttle_s: float = 2.0

    def __post_init__(self) -> None:
        if len(self.initial_pose) != 3 or not all(math.isfinite(x) for x in self.initial_pose):
            raise ValueError(f"initial_pose must be 3 finite numbers (x, y, yaw), got {list(self.initial_pose)}")


class FakeJackal(Node):
    NAME = "fake_jackal"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, FakeJackalParams)
        limits = declare_config(self, JackalConfig)
        self.model = JackalModel(limits, pose=list(p.initial_pose))
        self.throttle = p.log_throttle_s
        self.odom_pub = self.create_publisher(Odometry, p.odom_topic, SENSOR_QOS)
        self.create_subscription(TwistStamped if p.use_stamped else Twist, p.cmd_topic, self._on_cmd,
                                 RELIABLE_QOS)
        self.create_timer(1.0 / limits.rate_hz, self._on_timer)
        self.get_logger().info(
            f"{p.cmd_topic} ({'TwistStamped' if p.use_stamped else 'Twist'}) -> {p.odom_topic} at "
            f"{limits.rate_hz} Hz; limits v {limits.v_max} m/s, a {limits.a_max} m/s^2, omega {limits.omega_max} "
            f"rad/s, alpha {limits.alpha_max} rad/s^2, timeout {limits.cmd_timeout} s")

    def _on_cmd(self, msg) -> None:
        v, w = twist_values(msg)
        if not self.model.command(v, w, node_now(self)):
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
        msg.header.frame_id = self.p.odom_frame
        msg.child_frame_id = self.p.base_frame
        msg.pose.pose.position.x, msg.pose.pose.position.y = float(m.pose[0]), float(m.pose[1])
        set_yaw(msg.pose.pose.orientation, m.yaw)
        msg.twist.twist.linear.x, msg.twist.twist.angular.z = float(m.v), float(m.omega)
        self.odom_pub.publish(msg)


def main() -> int:
    return run_node(FakeJackal)


if __name__ == "__main__":
    raise SystemExit(main())
