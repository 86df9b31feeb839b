"""state: tracks + localised pose + taught path + executed commands -> the policy state, every 0.25 s.

Subscribes to `/ratatouille/tracks` (TrackedHumanArray, frame `world`), `/vtr/odometry`
(Odometry, frame `world`), `/vtr/loc_path` (Path, latched) and the executed command
`platform/cmd_vel` (TwistStamped, or Twist with `command_stamped: false`); every `dt` it runs
:meth:`ratatouille.state_assembly.StateAssembler.assemble` (which calls the core library's
`build_state`) and publishes `/ratatouille/state` (ratatouille_msgs/PolicyState, frame
`base_link`, stamped with the tick time). When an input is missing or stale it publishes
nothing and logs why (rate-limited); the policy node's watchdog then stops the robot.

Poses and tracks are timed by their header stamps (receipt time when unstamped), commands by
their receipt time, all on the node clock (sim time with `use_sim_time`).
"""

from __future__ import annotations

from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import Odometry, Path as PathMsg
from rclpy.node import Node
from ratatouille_msgs.msg import PolicyState as PolicyStateMsg, TrackedHumanArray

from ratatouille.state import StateConfig
from ratatouille.state_assembly import AssemblerConfig, StateAssembler

from .common import (LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, declare, policy_state_to_msg, polyline_of_path,
                     pose_of_odometry, run_node, stamp_seconds, twist_values)


class StateNode(Node):
    def __init__(self):
        super().__init__("state")
        p = declare(self, dt=0.25, history_steps=10, path_nodes_behind=5, path_nodes_ahead=20, path_spacing=0.2,
                    pose_timeout=0.5, command_timeout=0.5, tracks_timeout=0.5, require_tracks=True,
                    command_stamped=True, frame_id="base_link", world_frame="world",
                    tracks_topic="/ratatouille/tracks", odometry_topic="/vtr/odometry",
                    path_topic="/vtr/loc_path", command_topic="platform/cmd_vel", state_topic="/ratatouille/state")
        self.p = p
        self.assembler = StateAssembler(AssemblerConfig(
            state=StateConfig(path_nodes_behind=p["path_nodes_behind"], path_nodes_ahead=p["path_nodes_ahead"],
                              path_spacing=p["path_spacing"], history_steps=p["history_steps"], dt=p["dt"]),
            pose_timeout=p["pose_timeout"], command_timeout=p["command_timeout"],
            tracks_timeout=p["tracks_timeout"], require_tracks=p["require_tracks"]))
        self.pub = self.create_publisher(PolicyStateMsg, p["state_topic"], RELIABLE_QOS)
        self.create_subscription(TrackedHumanArray, p["tracks_topic"], self._on_tracks, RELIABLE_QOS)
        self.create_subscription(Odometry, p["odometry_topic"], self._on_odometry, SENSOR_QOS)
        self.create_subscription(PathMsg, p["path_topic"], self._on_path, LATCHED_QOS)
        self.create_subscription(TwistStamped if p["command_stamped"] else Twist, p["command_topic"],
                                 self._on_command, RELIABLE_QOS)
        self.create_timer(p["dt"], self._on_timer)
        self._last_reason = ""

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _stamp_or_now(self, stamp) -> float:
        t = stamp_seconds(stamp)
        return t if t > 0 else self._now()

    def _check_frame(self, what: str, frame: str) -> bool:
        if frame and frame != self.p["world_frame"]:
            self.get_logger().error(f"{what} in frame '{frame}', expected '{self.p['world_frame']}': ignored",
                                    throttle_duration_sec=2.0)
            return False
        return True

    def _on_path(self, msg: PathMsg) -> None:
        if not self._check_frame("taught path", msg.header.frame_id):
            return
        try:
            path = polyline_of_path(msg)
        except ValueError as exc:
            self.assembler.set_path(None)
            self.get_logger().error(f"taught path rejected: {exc}")
            return
        self.assembler.set_path(path)
        self.get_logger().info(f"taught path: {len(msg.poses)} poses, {path.length:.1f} m")

    def _on_odometry(self, msg: Odometry) -> None:
        if not self._check_frame("localised pose", msg.header.frame_id):
            return
        try:
            self.assembler.update_pose(self._stamp_or_now(msg.header.stamp), pose_of_odometry(msg))
        except ValueError as exc:
            self.get_logger().error(f"{exc}: ignored", throttle_duration_sec=2.0)

    def _on_command(self, msg) -> None:
        try:
            self.assembler.update_command(self._now(), *twist_values(msg))
        except ValueError as exc:
            self.get_logger().error(f"{exc}: ignored", throttle_duration_sec=2.0)

    def _on_tracks(self, msg: TrackedHumanArray) -> None:
        if not self._check_frame("tracks", msg.header.frame_id):
            return
        bad = self.assembler.update_tracks(self._stamp_or_now(msg.header.stamp),
                                           {h.id: (h.position.x, h.position.y) for h in msg.humans})
        if bad:
            self.get_logger().error(f"tracks {bad} with non-finite positions dropped", throttle_duration_sec=2.0)

    def _on_timer(self) -> None:
        now = self.get_clock().now()
        try:
            result = self.assembler.assemble(now.nanoseconds * 1e-9)
        except ValueError as exc:                # the builder refused its inputs
            result = None
            reason = f"state builder failed: {exc}"
        else:
            reason = result.reason
        if result is None or result.state is None:
            self.get_logger().warn(f"no state published: {reason}", throttle_duration_sec=2.0)
            self._last_reason = reason
            return
        if self._last_reason:
            self.get_logger().info("inputs fresh again: publishing states")
            self._last_reason = ""
        msg = PolicyStateMsg()
        msg.header.stamp = now.to_msg()
        msg.header.frame_id = self.p["frame_id"]
        policy_state_to_msg(result.state, msg)
        self.pub.publish(msg)


def main() -> int:
    return run_node(StateNode)


if __name__ == "__main__":
    raise SystemExit(main())
