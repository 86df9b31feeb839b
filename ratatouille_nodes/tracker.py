"""tracker: person detections (sensor frame) + localised pose -> world-frame tracks, fixed rate.

Subscribes to `/ratatouille/detections` (ratatouille_msgs/PersonDetectionArray, frame
`os_sensor`) and `/vtr/odometry` (nav_msgs/Odometry, frame `world`); on every detection frame
(`update_on_detections`, the sensor's fixed rate, which must equal `rate_hz`) or else every
`1 / rate_hz` seconds, and on the timer whenever frames stop, it feeds the newest detection frame
(or an empty one) to
:class:`ratatouille.runtime.tracking.HumanTracker` and publishes every confirmed track on
`/ratatouille/tracks` (ratatouille_msgs/TrackedHumanArray, frame `world`), empty arrays
included, so downstream can tell "nobody there" from "tracker down".

Each frame is placed in the world with the robot pose nearest its stamp (odometry kept for
1 s); a frame with no pose within `pose_timeout` of its stamp is dropped with a logged reason.

The tracks are stamped with the time their estimates are for (`TrackerStep.stamp`): the stamp of
the detection frame the step used, or, when coasting without frames, the previous estimate's
time plus the Kalman steps taken. Not the time of publication: the state node predicts each
track from this stamp to its tick with the track's velocity.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np
from nav_msgs.msg import Odometry
from rclpy.node import Node
from ratatouille_msgs.msg import PersonDetectionArray, TrackedHuman, TrackedHumanArray

from ratatouille.core import topics
from ratatouille.core.messages import pose_of_odometry, split_seconds, stamp_seconds
from ratatouille.runtime.tracking import HumanTracker, TrackerConfig

from .common import RELIABLE_QOS, SENSOR_QOS, declare_config, in_frame, node_now, run_node


@dataclass(frozen=True)
class TrackerNodeParams:
    """The node's own parameters (the tracker's are :class:`TrackerConfig`'s)."""

    pose_timeout: float = 0.5
    update_on_detections: bool = True
    frame_id: str = "world"
    detections_topic: str = topics.DETECTIONS
    odometry_topic: str = topics.LOCALISED_POSE
    tracks_topic: str = topics.TRACKS

    def __post_init__(self) -> None:
        if not self.pose_timeout > 0:
            raise ValueError(f"pose_timeout must be > 0, got {self.pose_timeout}")


class TrackerNode(Node):
    NAME = "tracker"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, TrackerNodeParams)
        self.config = declare_config(self, TrackerConfig)
        self.tracker = HumanTracker(self.config)
        self.poses: deque = deque()           # (stamp s, pose)
        self.pending: tuple | None = None     # (stamp s, detections, header stamp) of the newest frame
        self.last_frame_step: float | None = None  # node-clock time of the last frame-driven step
        self.pub = self.create_publisher(TrackedHumanArray, p.tracks_topic, RELIABLE_QOS)
        self.create_subscription(PersonDetectionArray, p.detections_topic, self._on_detections, SENSOR_QOS)
        self.create_subscription(Odometry, p.odometry_topic, self._on_odometry, SENSOR_QOS)
        self.create_timer(1.0 / self.config.rate_hz, self._on_timer)
        self.get_logger().info(f"tracking in frame '{p.frame_id}' at {self.config.rate_hz} Hz")

    def _stamp_or_now(self, stamp) -> float:
        t = stamp_seconds(stamp)
        return t if t > 0 else node_now(self)

    def _on_odometry(self, msg: Odometry) -> None:
        # Tracks are published in frame_id: a pose in another frame would put them there unlabelled.
        if not in_frame(self, "localised pose", msg.header.frame_id, self.p.frame_id):
            return
        pose = pose_of_odometry(msg)
        if not np.all(np.isfinite(pose)):
            self.get_logger().error("non-finite localised pose ignored", throttle_duration_sec=2.0)
            return
        t = self._stamp_or_now(msg.header.stamp)
        if self.poses and t < self.poses[-1][0]:
            self.poses.clear()                # time went backwards (simulator reset)
        self.poses.append((t, pose))
        while self.poses and self.poses[0][0] < t - 1.0:
            self.poses.popleft()

    def _on_detections(self, msg: PersonDetectionArray) -> None:
        pts = np.array([[d.position.x, d.position.y, d.position.z] for d in msg.detections],
                       dtype=np.float64).reshape(-1, 3)
        self.pending = (self._stamp_or_now(msg.header.stamp), pts, msg.header.stamp)
        if self.p.update_on_detections:
            # Step at once instead of at the next tick: the LiDAR already runs at a fixed rate
            # (set rate_hz to it), so frame-driven steps keep the Kalman filter's fixed dt and
            # save up to 1 / rate_hz of latency. The timer coasts when frames stop.
            self.last_frame_step = node_now(self)
            self._step()

    def _pose_at(self, t: float) -> np.ndarray | None:
        if not self.poses:
            return None
        stamp, pose = min(self.poses, key=lambda sp: abs(sp[0] - t))
        return pose if abs(stamp - t) <= self.p.pose_timeout else None

    def _on_timer(self) -> None:
        now = node_now(self)
        if (self.p.update_on_detections and self.last_frame_step is not None
                and 0.0 <= now - self.last_frame_step < 1.5 / self.config.rate_hz):
            return                            # frames are arriving and stepping the tracker
        self._step()

    def _step(self) -> None:
        now = node_now(self)
        detections, pose, stamp, frame_stamp = None, None, None, None
        if self.pending is not None:
            stamp, detections, frame_stamp = self.pending
            self.pending = None
            pose = self._pose_at(stamp)
            if pose is None and len(detections):
                self.get_logger().warn(f"no localised pose within {self.p.pose_timeout} s of the detections: "
                                       f"dropping {len(detections)}", throttle_duration_sec=2.0)
        out = self.tracker.step(now, detections, pose, stamp=stamp)
        if out.dropped and pose is not None:
            self.get_logger().warn(f"dropped {len(out.dropped)} detection(s): {out.dropped[0]}",
                                   throttle_duration_sec=2.0)
        if out.event.startswith("reset"):
            self.get_logger().warn(f"tracker {out.event}", throttle_duration_sec=2.0)
        msg = TrackedHumanArray()
        if out.stamp is not None and out.stamp == stamp and frame_stamp is not None and stamp_seconds(frame_stamp) > 0:
            msg.header.stamp = frame_stamp       # the frame's own stamp, to the nanosecond
        else:
            msg.header.stamp.sec, msg.header.stamp.nanosec = split_seconds(now if out.stamp is None else out.stamp)
        msg.header.frame_id = self.p.frame_id
        for tr in out.tracks:
            h = TrackedHuman()
            h.id = int(tr.id)
            h.position.x, h.position.y = float(tr.position[0]), float(tr.position[1])
            h.velocity.x, h.velocity.y = float(tr.velocity[0]), float(tr.velocity[1])
            h.age = float(tr.age)
            msg.humans.append(h)
        self.pub.publish(msg)


def main() -> int:
    return run_node(TrackerNode)


if __name__ == "__main__":
    raise SystemExit(main())
