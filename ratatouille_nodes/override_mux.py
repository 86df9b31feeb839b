"""override_mux: the expert's joystick over the autonomous source, with an e-stop lock.

A thin shell around :class:`ratatouille.mux.OverrideMux` (all decisions live there).

Subscribes
    ``joy`` (sensor_msgs/Joy, SENSOR_QOS so both reliable and best-effort joy drivers match),
    ``autonomous_topic`` (geometry_msgs/TwistStamped, or Twist with ``autonomous_stamped:
    false`` for VT&R3's unstamped ``/vtr/command``; RELIABLE_QOS),
    ``/ratatouille/estop`` (std_msgs/Bool, true = locked; LATCHED_QOS).
Publishes, every ``1 / rate_hz`` s of the node clock (``use_sim_time`` honoured)
    ``platform/cmd_vel`` (TwistStamped, frame ``base_link``; Twist with ``use_stamped: false``),
    ``/ratatouille/mux/status`` (ratatouille_msgs/MuxStatus with the same stamp and command).

Unlike twist_mux it publishes a zero command when no source is fresh, so the platform sees
an explicit stop rather than silence.
"""

from __future__ import annotations

import sys

from geometry_msgs.msg import Twist, TwistStamped
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from sensor_msgs.msg import Joy
from std_msgs.msg import Bool

from ratatouille.mux import JoyMapping, MuxConfig, OverrideMux
from ratatouille_msgs.msg import MuxStatus

from .common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, declare, run_node, stamp_seconds, twist_values

#: teleop_twist_joy's parameter names -> JoyMapping fields, so a teleop YAML carries over.
JOY_PARAMS = {
    "enable_button": "enable_button",
    "enable_turbo_button": "enable_turbo_button",
    "axis_linear.x": "axis_linear",
    "axis_angular.yaw": "axis_angular",
    "scale_linear.x": "scale_linear",
    "scale_linear_turbo.x": "scale_linear_turbo",
    "scale_angular.yaw": "scale_angular",
    "scale_angular_turbo.yaw": "scale_angular_turbo",
}


class OverrideMuxNode(Node):
    def __init__(self):
        super().__init__("override_mux")
        jm = JoyMapping()
        p = declare(
            self,
            rate_hz=20.0,
            joy_topic="joy",
            autonomous_topic="/ratatouille/policy/cmd_vel",
            autonomous_stamped=True,
            estop_topic="/ratatouille/estop",
            output_topic="platform/cmd_vel",
            status_topic="/ratatouille/mux/status",
            use_stamped=True,
            frame_id="base_link",
            check_stamps=True,
            joy_timeout=0.5,
            autonomous_timeout=0.5,
            estop_timeout=0.0,
            estop_initially_locked=False,
            v_min=0.0,
            v_max=1.0,
            omega_max=1.0,
            log_throttle_s=2.0,
            publish_on_input=True,
            **{name: getattr(jm, field) for name, field in JOY_PARAMS.items()},
        )
        self.p = p
        if not p["rate_hz"] > 0:
            raise ValueError(f"rate_hz must be > 0, got {p['rate_hz']}")
        joy = JoyMapping(**{field: p[name] for name, field in JOY_PARAMS.items()})
        self.mux = OverrideMux(MuxConfig(
            joy=joy, joy_timeout=p["joy_timeout"], autonomous_timeout=p["autonomous_timeout"],
            estop_timeout=p["estop_timeout"], estop_initially_locked=p["estop_initially_locked"],
            v_min=p["v_min"], v_max=p["v_max"], omega_max=p["omega_max"]))
        self.throttle = float(p["log_throttle_s"])
        self.stamped = bool(p["use_stamped"])

        self.cmd_pub = self.create_publisher(TwistStamped if self.stamped else Twist, p["output_topic"], RELIABLE_QOS)
        self.status_pub = self.create_publisher(MuxStatus, p["status_topic"], RELIABLE_QOS)
        self.create_subscription(Joy, p["joy_topic"], self._on_joy, SENSOR_QOS)
        auto_type = TwistStamped if p["autonomous_stamped"] else Twist
        self.create_subscription(auto_type, p["autonomous_topic"], self._on_autonomous, RELIABLE_QOS)
        self.create_subscription(Bool, p["estop_topic"], self._on_estop, LATCHED_QOS)
        self.create_timer(1.0 / p["rate_hz"], self._on_timer)
        self._last_source = None
        self._last_estop = None
        self._last_t = None
        self.get_logger().info(
            f"autonomous source {p['autonomous_topic']} ({auto_type.__name__}), joystick {p['joy_topic']} "
            f"(deadman {joy.enable_button}, turbo {joy.enable_turbo_button}), output {p['output_topic']} "
            f"({'TwistStamped' if self.stamped else 'Twist'}) at {p['rate_hz']} Hz")

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _stamp(self, msg) -> float | None:
        header = getattr(msg, "header", None)
        if header is None or not self.p["check_stamps"]:
            return None
        return stamp_seconds(header.stamp)

    # Each input has its own log call site: rclpy throttles per call site, so one noisy
    # source cannot hide another's errors.
    def _on_joy(self, msg: Joy) -> None:
        if not self.mux.joy(list(msg.axes), list(msg.buttons), self._now(), self._stamp(msg)):
            self.get_logger().error(self.mux.last_event, throttle_duration_sec=self.throttle)
        elif self.p["publish_on_input"]:
            self._on_timer()

    def _on_autonomous(self, msg) -> None:
        v, w = twist_values(msg)
        if not self.mux.autonomous(v, w, self._now(), self._stamp(msg)):
            self.get_logger().error(self.mux.last_event, throttle_duration_sec=self.throttle)
        elif self.p["publish_on_input"]:
            # Forward a fresh command at once (as twist_mux does) instead of holding it until
            # the next tick: up to 1 / rate_hz less latency. The timer still publishes at
            # rate_hz, so timeouts and the zero-when-stale rule do not depend on inputs.
            self._on_timer()

    def _on_estop(self, msg: Bool) -> None:
        self.mux.estop(bool(msg.data), self._now())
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
            cmd.header.stamp, cmd.header.frame_id = stamp, self.p["frame_id"]
            cmd.twist = twist
        else:
            cmd = twist
        status = MuxStatus()
        status.header.stamp, status.header.frame_id = stamp, self.p["frame_id"]
        status.active_source = out.active_source
        status.expert_override = bool(out.expert_override)
        status.estop = bool(out.estop)
        status.reason = out.reason + (f" [{'; '.join(out.events)}]" if out.events else "")
        status.command = twist
        self.cmd_pub.publish(cmd)
        self.status_pub.publish(status)


def main() -> int:
    try:
        return run_node(OverrideMuxNode)
    except (ValueError, ParameterException) as exc:
        # Bad parameters: refuse to start with one clear line (the launcher stops the stack).
        print(f"override_mux: refusing to start: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
