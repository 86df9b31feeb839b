"""markers: tracks, the state's local path and the action chunks as visualization_msgs/MarkerArray.

A thin shell around :mod:`ratatouille.runtime.markers` (which decides every marker). Subscribes
to `/ratatouille/tracks`, `/ratatouille/state`, `/ratatouille/policy/action_chunk` (the executed
chunk), `/ratatouille/policy/candidates` (every mode, with probabilities) and `/vtr/odometry`
(the robot's pose, to draw robot-frame things in the world frame); publishes
`/ratatouille/markers/tracks` (cylinder, id text and velocity arrow per person),
`/ratatouille/markers/path` (the state's path nodes), `/ratatouille/markers/chunk` (the executed
chunk) and `/ratatouille/markers/candidates` (every mode, opacity by probability), chunks rolled
out with the unicycle model. Each array begins with a DELETEALL, one topic per kind so that
one kind never clears another. Nothing is published
until an input arrives; a robot-frame input without a pose within `pose_timeout` of its stamp is
drawn in the robot frame (`base_link`). For Foxglove: `params/foxglove_layout.json`.

Parameters: :class:`MarkersParams` (``params/markers.yaml`` holds what differs).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

from geometry_msgs.msg import Point
from nav_msgs.msg import Odometry
from rclpy.node import Node
from ratatouille_msgs.msg import ActionChunk, PolicyState, TrackedHumanArray
from visualization_msgs.msg import Marker as MarkerMsg
from visualization_msgs.msg import MarkerArray

from ratatouille.core import topics
from ratatouille.core.messages import pose_of_odometry, stamp_seconds
from ratatouille.runtime import markers as build

from .common import RELIABLE_QOS, SENSOR_QOS, declare_config, run_node

_TYPES = {"arrow": MarkerMsg.ARROW, "cylinder": MarkerMsg.CYLINDER, "line_strip": MarkerMsg.LINE_STRIP,
          "sphere_list": MarkerMsg.SPHERE_LIST, "text": MarkerMsg.TEXT_VIEW_FACING}


@dataclass(frozen=True)
class MarkersParams:
    """The markers node's parameters.

    Parameters
    ----------
    world_frame, robot_frame : str
        Frames of the tracks / localised pose, and of the state and chunks.
    pose_timeout : float
        s: the pose nearest a state's or chunk's stamp must be this close, else the robot frame.
    body_height, body_radius : float
        m: a track's cylinder.
    arrow_s : float
        s: a track's velocity arrow is the distance covered in this time.
    """

    tracks_topic: str = topics.TRACKS
    state_topic: str = topics.STATE
    chunk_topic: str = topics.POLICY_CHUNK
    candidates_topic: str = topics.POLICY_CANDIDATES
    pose_topic: str = topics.LOCALISED_POSE
    tracks_markers_topic: str = topics.MARKERS_TRACKS
    path_markers_topic: str = topics.MARKERS_PATH
    chunk_markers_topic: str = topics.MARKERS_CHUNK
    candidates_markers_topic: str = topics.MARKERS_CANDIDATES
    world_frame: str = "world"
    robot_frame: str = "base_link"
    pose_timeout: float = 0.5
    body_height: float = 1.7
    body_radius: float = 0.25
    arrow_s: float = 1.0

    def __post_init__(self) -> None:
        for name in ("pose_timeout", "body_height", "body_radius", "arrow_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be > 0, got {value}")


def marker_array(markers, stamp) -> MarkerArray:
    out = MarkerArray()
    for m in markers:
        msg = MarkerMsg()
        msg.header.stamp, msg.header.frame_id = stamp, m.frame
        msg.ns, msg.id = m.ns, int(m.id)
        if m.action == "delete_all":
            msg.action = MarkerMsg.DELETEALL
            out.markers.append(msg)
            continue
        msg.action = MarkerMsg.ADD
        msg.type = _TYPES[m.kind]
        msg.pose.position.x, msg.pose.position.y, msg.pose.position.z = (float(v) for v in m.position)
        msg.pose.orientation.z, msg.pose.orientation.w = math.sin(m.yaw / 2), math.cos(m.yaw / 2)
        msg.scale.x, msg.scale.y, msg.scale.z = (float(v) for v in m.scale)
        msg.color.r, msg.color.g, msg.color.b, msg.color.a = (float(v) for v in m.color)
        msg.points = [Point(x=float(x), y=float(y), z=float(z)) for x, y, z in m.points]
        msg.text = m.text
        out.markers.append(msg)
    return out


class MarkersNode(Node):
    NAME = "markers"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, MarkersParams)
        self.poses: deque = deque(maxlen=200)          # (stamp s, pose), about 10 s at 20 Hz
        self.tracks_pub = self.create_publisher(MarkerArray, p.tracks_markers_topic, RELIABLE_QOS)
        self.path_pub = self.create_publisher(MarkerArray, p.path_markers_topic, RELIABLE_QOS)
        self.chunk_pub = self.create_publisher(MarkerArray, p.chunk_markers_topic, RELIABLE_QOS)
        self.candidates_pub = self.create_publisher(MarkerArray, p.candidates_markers_topic, RELIABLE_QOS)
        self.create_subscription(Odometry, p.pose_topic, self._on_pose, SENSOR_QOS)
        self.create_subscription(TrackedHumanArray, p.tracks_topic, self._on_tracks, RELIABLE_QOS)
        self.create_subscription(PolicyState, p.state_topic, self._on_state, RELIABLE_QOS)
        self.create_subscription(ActionChunk, p.chunk_topic, self._on_chunk, RELIABLE_QOS)
        self.create_subscription(ActionChunk, p.candidates_topic, self._on_candidates, RELIABLE_QOS)
        self.get_logger().info(f"markers on {p.tracks_markers_topic}, {p.path_markers_topic}, {p.chunk_markers_topic}, "
                               f"{p.candidates_markers_topic} (frame {p.world_frame}, or {p.robot_frame} without a pose)")

    def _pose_at(self, stamp: float):
        """The received pose nearest ``stamp``, if within ``pose_timeout``."""
        best = min(self.poses, key=lambda sp: abs(sp[0] - stamp), default=None)
        return best[1] if best is not None and abs(best[0] - stamp) <= self.p.pose_timeout else None

    def _on_pose(self, msg: Odometry) -> None:
        self.poses.append((stamp_seconds(msg.header.stamp), pose_of_odometry(msg)))

    def _on_tracks(self, msg: TrackedHumanArray) -> None:
        tracks = [(h.id, h.position.x, h.position.y, h.velocity.x, h.velocity.y) for h in msg.humans]
        frame = msg.header.frame_id or self.p.world_frame
        self.tracks_pub.publish(marker_array(build.track_markers(
            tracks, frame, self.p.body_height, self.p.body_radius, self.p.arrow_s), msg.header.stamp))

    def _on_state(self, msg: PolicyState) -> None:
        pose = self._pose_at(stamp_seconds(msg.header.stamp))
        markers = build.path_markers(list(msg.path), pose, self.p.world_frame, self.p.robot_frame)
        self.path_pub.publish(marker_array(markers, msg.header.stamp))

    def _on_chunk(self, msg: ActionChunk) -> None:
        pose = self._pose_at(stamp_seconds(msg.header.stamp))
        markers = build.chunk_markers(list(msg.v), list(msg.omega), float(msg.dt), pose, self.p.world_frame,
                                      self.p.robot_frame)
        self.chunk_pub.publish(marker_array(markers, msg.header.stamp))

    def _on_candidates(self, msg: ActionChunk) -> None:
        k = len(msg.probabilities)
        if k == 0 or len(msg.v) != len(msg.omega) or len(msg.v) % k:
            self.get_logger().error(f"candidates with {len(msg.v)} / {len(msg.omega)} values for {k} modes: "
                                    "not K x H, ignored", throttle_duration_sec=2.0)
            return
        pose = self._pose_at(stamp_seconds(msg.header.stamp))
        markers = build.candidate_markers(list(msg.v), list(msg.omega), list(msg.probabilities), int(msg.selected),
                                          float(msg.dt), pose, self.p.world_frame, self.p.robot_frame)
        self.candidates_pub.publish(marker_array(markers, msg.header.stamp))


def main() -> int:
    return run_node(MarkersNode)


if __name__ == "__main__":
    raise SystemExit(main())
