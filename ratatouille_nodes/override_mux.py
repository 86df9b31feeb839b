"""override_mux: the expert's joystick over the autonomous source, with an e-stop lock.

A thin shell around :class:`ratatouille.runtime.mux.OverrideMux` (all decisions live there).

Subscribes
    ``joy`` (sensor_msgs/Joy, SENSOR_QOS so both reliable and best-effort joy drivers match),
    ``autonomous_topic`` (geometry_msgs/TwistStamped, or Twist with ``autonomous_stamped:
    false`` for VT&R3's unstamped ``/vtr/command``; RELIABLE_QOS),
    ``/ratatouille/estop`` (std_msgs/Bool, true = locked) from publishers of any QoS: three
    subscriptions (transient local, so a lock latched before the mux started is heard; volatile
    reliable; volatile best effort) merged into one stream by
    :class:`ratatouille.runtime.mux.EstopStream` (duplicates dropped, a stale release never
    undoes a newer lock). ``estop_timeout > 0`` makes it a heartbeat (locks when silent).
Publishes, every ``1 / rate_hz`` s of the node clock (``use_sim_time`` honoured)
    ``platform/cmd_vel`` (TwistStamped, frame ``base_link``; Twist with ``use_stamped: false``),
    ``/ratatouille/mux/status`` (ratatouille_msgs/MuxStatus with the same stamp and command).

Unlike twist_mux it publishes a zero command when no source is fresh, so the platform sees
an explicit stop rather than silence.
"""

from __future__ import annotations

from dataclasses import dataclass

from geometry_msgs.msg import Twist, TwistStamped
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Joy
from std_msgs.msg import Bool

from ratatouille.core import topics
from ratatouille.core.messages import header_seconds, twist_values
from ratatouille.runtime.mux import EstopStream, MuxConfig, OverrideMux
from ratatouille_msgs.msg import MuxStatus

from .common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, declare_config, node_now, run_node

#: JoyMapping fields under teleop_twist_joy's parameter names, so a teleop YAML carries over.
JOY_PARAMS = {
    "joy.enable_button": "enable_button",
    "joy.enable_turbo_button": "enable_turbo_button",
    "joy.axis_linear": "axis_linear.x",
    "joy.axis_angular": "axis_angular.yaw",
    "joy.scale_linear": "scale_linear.x",
    "joy.scale_linear_turbo": "scale_linear_turbo.x",
    "joy.scale_angular": "scale_angular.yaw",
    "joy.scale_angular_turbo": "scale_angular_turbo.yaw",
}


@dataclass(frozen=True)
class OverrideMuxParams:
    """The node's own parameters (the arbitration rules are :class:`MuxConfig`'s)."""

    rate_hz: float = 20.0
    joy_topic: str = topics.JOY
    autonomous_topic: str = topics.POLICY_COMMAND
    autonomous_stamped: bool = True
    estop_topic: str = topics.ESTOP
    output_topic: str = topics.PLATFORM_COMMAND
    status_topic: str = topics.MUX_STATUS
    use_stamped: bool = True
    frame_id: str = "base_link"
    check_stamps: bool = True
    log_throttle_s: float = 2.0
    publish_on_input: bool = True

    def __post_init__(self) -> None:
        if not self.rate_hz > 0:
            raise ValueError(f"rate_hz must be > 0, got {self.rate_hz}")


class OverrideMuxNode(Node):
    NAME = "override_mux"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, OverrideMuxParams)
        config = declare_config(self, MuxConfig, names=JOY_PARAMS)
        joy = config.joy
        self.mux = OverrideMux(config)
        self.throttle = p.log_throttle_s
        self.stamped = p.use_stamped

        self.cmd_pub = self.create_publisher(TwistStamped if self.stamped else Twist, p.output_topic, RELIABLE_QOS)
        self.status_pub = self.create_publisher(MuxStatus, p.status_topic, RELIABLE_QOS)
        self.create_subscription(Joy, p.joy_topic, self._on_joy, SENSOR_QOS)
        auto_type = TwistStamped if p.autonomous_stamped else Twist
        self.create_subscription(auto_type, p.autonomous_topic, self._on_autonomous, RELIABLE_QOS)
        # The e-stop from publishers of every kind (EstopStream): the transient-local
        # subscription gets a lock latched before we joined, the volatile ones hear volatile
        # publishers (reliably, and best-effort ones too). Each hears what it can match; the
        # durability / reliability mismatches of the first two are expected, not warnings.
        self.estop_stream = EstopStream()
        quiet = SubscriptionEventCallbacks(incompatible_qos=lambda event: None)
        for qos, events in ((LATCHED_QOS, quiet), (RELIABLE_QOS, quiet),
                            (QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT), None)):
            self.create_subscription(Bool, p.estop_topic, self._on_estop, qos, event_callbacks=events)
        self.create_timer(1.0 / p.rate_hz, self._on_timer)
        self._last_source = None
        self._last_estop = None
        self._last_t = None
        self.get_logger().info(
            f"autonomous source {p.autonomous_topic} ({auto_type.__name__}), joystick {p.joy_topic} "
            f"(deadman {joy.enable_button}, turbo {joy.enable_turbo_button}), output {p.output_topic} "
            f"({'TwistStamped' if self.stamped else 'Twist'}) at {p.rate_hz} Hz")

    def _stamp(self, msg) -> float | None:
        return header_seconds(msg) if self.p.check_stamps else None

    # Each input has its own log call site: rclpy throttles per call site, so one noisy
    # source cannot hide another's errors.
    def _on_joy(self, msg: Joy) -> None:
        if not self.mux.joy(list(msg.axes), list(msg.buttons), node_now(self), self._stamp(msg)):
            self.get_logger().error(self.mux.last_event, throttle_duration_sec=self.throttle)
            return
        if self.mux.last_joy_stamp_note:      # reported only: the joystick is judged by receipt time
            self.get_logger().warn(self.mux.last_joy_stamp_note, throttle_duration_sec=self.throttle)
        if self.p.publish_on_input:
            self._on_timer()

    def _on_autonomous(self, msg) -> None:
        v, w = twist_values(msg)
        if not self.mux.autonomous(v, w, node_now(self), self._stamp(msg)):
            self.get_logger().error(self.mux.last_event, throttle_duration_sec=self.throttle)
        elif self.p.publish_on_input:
            # Forward a fresh command at once (as twist_mux does) instead of holding it until
            # the next tick: up to 1 / rate_hz less latency. The timer still publishes at
            # rate_hz, so timeouts and the zero-when-stale rule do not depend on inputs.
            self._on_timer()

    def _on_estop(self, msg: Bool, info) -> None:
        if not self.estop_stream.accept(bool(msg.data), info.get("source_timestamp", 0),
                                        info.get("publication_sequence_number", 0)):
            return                      # heard through another subscription already, or a stale release
        self.mux.estop(bool(msg.data), node_now(self))
        if bool(msg.data) != self._last_estop:
            # Logged on change only: an operator console may repeat the lock as a heartbeat.
            self.get_logger().warn(f"e-stop {'LOCKED' if msg.data else 'released'}")
            self._last_estop = bool(msg.data)

    def _on_timer(self) -> None:
        # One conversion for callbacks and timer, so equal clock values compare equal.
        now_t = self.get_clock().now()
        stamp, now = now_t.to_msg(), now_t.nanoseconds * 1e-9
        if self._last_t is not None and now < self._last_t - self.mux.TIME_TOLERANCE:
            # Input drops are logged where they happen; a time reset only shows here.
            self.get_logger().warn(f"time went backwards by {self._last_t - now:.3f} s (sim time reset?): "
                                   "all sources reset to stale", throttle_duration_sec=self.throttle)
        self._last_t = now
        out = self.mux.output(now)
        if out.active_source != self._last_source:
            # Source changes are rare and matter for a demonstration log: always logged.
            self.get_logger().info(f"active source: {out.active_source} ({out.reason})")
            self._last_source = out.active_source

        twist = Twist()
        twist.linear.x, twist.angular.z = float(out.v), float(out.omega)
        if self.stamped:
            cmd = TwistStamped()
            cmd.header.stamp, cmd.header.frame_id = stamp, self.p.frame_id
            cmd.twist = twist
        else:
            cmd = twist
        status = MuxStatus()
        status.header.stamp, status.header.frame_id = stamp, self.p.frame_id
        status.active_source = out.active_source
        status.expert_override = bool(out.expert_override)
        status.estop = bool(out.estop)
        status.reason = out.reason + (f" [{'; '.join(out.events)}]" if out.events else "")
        status.command = twist
        self.cmd_pub.publish(cmd)
        self.status_pub.publish(status)


def main() -> int:
    return run_node(OverrideMuxNode)


if __name__ == "__main__":
    raise SystemExit(main())
