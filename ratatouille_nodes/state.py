"""state: tracks + localised pose + taught path + executed commands -> the policy state, every period.

Subscribes to `/ratatouille/tracks` (TrackedHumanArray, frame `world`), `/vtr/odometry`
(Odometry, frame `world`), `/vtr/loc_path` (Path, latched) and the executed command
`platform/cmd_vel` (TwistStamped, or Twist with `command_stamped: false`); every `state.dt` it runs
:meth:`ratatouille.core.state_assembly.StateAssembler.assemble` (which calls the core library's
`build_state`) and publishes `/ratatouille/state` (ratatouille_msgs/PolicyState, frame
`base_link`, stamped with the tick time). When an input is missing or stale it publishes
nothing and logs why (rate-limited); the policy node's watchdog then stops the robot.

The state's shape and period (`state.*`: dt, history_steps, path_nodes_behind, path_nodes_ahead,
path_spacing) belong to the policy checkpoint the node serves: with `checkpoint` set, the node
reads the checkpoint's state contract (:mod:`ratatouille.core.contract`, a JSON file beside it,
no torch) and builds its states to it; a `state.*` parameter that disagrees with the contract
makes the node refuse to start, naming each field. Without `checkpoint` (MPC data collection)
the `state.*` parameters are used as given.

Poses and tracks are timed by their header stamps (receipt time when unstamped), commands by
their receipt time, all on the node clock (sim time with `use_sim_time`). A tracks message is the
tracker's estimate for its stamp (the detection frame it used); with `predict_tracks_to_tick`
(default true) each track is moved from that stamp to the tick with its velocity, by at most
`max_prediction_s`, so the state at t holds the humans at t (bag extraction applies the same rule,
:mod:`ratatouille.core.state_assembly`). A track with a non-finite velocity is used unpredicted and
logged.
"""

from __future__ import annotations

from dataclasses import dataclass

from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import Odometry, Path as PathMsg
from rclpy.node import Node
from ratatouille_msgs.msg import PolicyState as PolicyStateMsg, TrackedHumanArray

from ratatouille.core import topics
from ratatouille.core.contract import ContractError, read_contract, state_mismatches
from ratatouille.core.messages import (policy_state_to_msg, polyline_of_path, pose_of_odometry, stamp_seconds,
                                       tracks_of_msg, twist_values)
from ratatouille.core.state_assembly import AssemblerConfig, StateAssembler

from .common import (LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, ParameterError, declare_config, in_frame, node_now,
                     run_node)


@dataclass(frozen=True)
class StateNodeParams:
    """The node's own parameters (timeouts and the state's shape are :class:`AssemblerConfig`'s)."""

    checkpoint: str = ""            # the policy checkpoint these states are for ("" = none)
    command_stamped: bool = True
    frame_id: str = "base_link"
    world_frame: str = "world"
    tracks_topic: str = topics.TRACKS
    odometry_topic: str = topics.LOCALISED_POSE
    path_topic: str = topics.TAUGHT_PATH
    command_topic: str = topics.PLATFORM_COMMAND
    state_topic: str = topics.STATE


class StateNode(Node):
    NAME = "state"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, StateNodeParams)
        contract = None
        if p.checkpoint:
            try:
                contract = read_contract(p.checkpoint)
            except ContractError as exc:
                raise ParameterError("checkpoint", str(exc)) from None
        # The checkpoint's contract is the default; a parameter may only repeat it.
        config = declare_config(self, AssemblerConfig, defaults={"state": contract.state} if contract else None)
        if contract is not None:
            wrong = state_mismatches(contract.state, config.state)
            if wrong:
                raise ParameterError(", ".join(f"state.{name}" for name, _, _ in wrong), "; ".join(
                    f"state.{name} is {given!r}, checkpoint {p.checkpoint} was trained with {want!r}"
                    for name, want, given in wrong))
        self.assembler = StateAssembler(config)
        self.pub = self.create_publisher(PolicyStateMsg, p.state_topic, RELIABLE_QOS)
        self.create_subscription(TrackedHumanArray, p.tracks_topic, self._on_tracks, RELIABLE_QOS)
        self.create_subscription(Odometry, p.odometry_topic, self._on_odometry, SENSOR_QOS)
        self.create_subscription(PathMsg, p.path_topic, self._on_path, LATCHED_QOS)
        self.create_subscription(TwistStamped if p.command_stamped else Twist, p.command_topic,
                                 self._on_command, RELIABLE_QOS)
        self.create_timer(config.state.dt, self._on_timer)
        self._last_reason = ""
        s = config.state
        self.get_logger().info(
            f"states every {s.dt} s: {s.history_steps} history steps, {s.path_nodes_behind} + "
            f"{s.path_nodes_ahead} path nodes every {s.path_spacing} m "
            + (f"(contract of {p.checkpoint})" if contract else "(parameters; no checkpoint)"))

    def _stamp_or_now(self, stamp) -> float:
        t = stamp_seconds(stamp)
        return t if t > 0 else node_now(self)

    def _check_frame(self, what: str, frame: str) -> bool:
        return in_frame(self, what, frame, self.p.world_frame)

    def _on_path(self, msg: PathMsg) -> None:
        if not self._check_frame("taught path", msg.header.frame_id):
            self.assembler.set_path(None)     # a new route was meant: never keep the old one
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
            self.assembler.update_command(node_now(self), *twist_values(msg))
        except ValueError as exc:
            self.get_logger().error(f"{exc}: ignored", throttle_duration_sec=2.0)

    def _on_tracks(self, msg: TrackedHumanArray) -> None:
        if not self._check_frame("tracks", msg.header.frame_id):
            return
        bad = self.assembler.update_tracks(self._stamp_or_now(msg.header.stamp), *tracks_of_msg(msg))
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
            if result.unpredicted:
                self.get_logger().warn(f"tracks {result.unpredicted} have a non-finite velocity: not predicted "
                                       "to the tick", throttle_duration_sec=2.0)
        if result is None or result.state is None:
            self.get_logger().warn(f"no state published: {reason}", throttle_duration_sec=2.0)
            self._last_reason = reason
            return
        if self._last_reason:
            self.get_logger().info("inputs fresh again: publishing states")
            self._last_reason = ""
        msg = PolicyStateMsg()
        msg.header.stamp = now.to_msg()
        msg.header.frame_id = self.p.frame_id
        policy_state_to_msg(result.state, msg)
        self.pub.publish(msg)


def main() -> int:
    return run_node(StateNode)


if __name__ == "__main__":
    raise SystemExit(main())
