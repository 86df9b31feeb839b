"""tracker: person detections (sensor frame) + localised pose -> world-frame tracks, fixed rate.

Subscribes to `/ratatouille/detections` (ratatouille_msgs/PersonDetectionArray, frame
`os_sensor`) and `/vtr/odometry` (nav_msgs/Odometry, frame `world`); on every detection frame
(`update_on_detections`, the sensor's fixed rate, which must equal `rate_hz`) or else every
`1 / rate_hz` seconds, and on the timer whenever frames stop, it feeds the newest detection frame
(or an empty one) to
:class:`ratatouille.tracking.HumanTracker` and publishes every confirmed track on
`/ratatouille/tracks` (ratatouille_msgs/TrackedHumanArray, frame `world`), empty arrays
included, so downstream can tell "nobody there" from "tracker down".

Each frame is placed in the world with the robot pose nearest its stamp (odometry kept for
1 s); a frame with no pose within `pose_timeout` of its stamp is dropped with a logged reason.
"""

from __future__ import annotations

from collections import deque

import numpy as np
from nav_msgs.msg import Odometry
from rclpy.node import Node
from ratatouille_msgs.msg import PersonDetectionArray, TrackedHuman, TrackedHumanArray

from ratatouille.tracking import HumanTracker, TrackerConfig

from .common import RELIABLE_QOS, SENSOR_QOS, declare, pose_of_odometry, run_node, stamp_seconds


class TrackerNode(Node):
    def __init__(self):
        super().__init__("tracker")
        p = declare(self, rate_hz=10.0, distance_threshold=1.0, hit_counter_max=10, initialization_delay=2,
                    measurement_std=0.1, accel_std=1.0, initial_speed_std=1.0, max_gap_s=1.0, max_range=50.0,
                    sensor_xyz=[0.0, 0.0, 0.0], sensor_rpy=[0.0, 0.0, 0.0], pose_timeout=0.5,
                    update_on_detections=True,
                    frame_id="world", detections_topic="/ratatouille/detections",
                    odometry_topic="/vtr/odometry", tracks_topic="/ratatouille/tracks")
        self.p = p
        self.tracker = HumanTracker(TrackerConfig(
            rate_hz=p["rate_hz"], distance_threshold=p["distance_threshold"], hit_counter_max=p["hit_counter_max"],
            initialization_delay=p["initialization_delay"], measurement_std=p["measurement_std"],
            accel_std=p["accel_std"], initial_speed_std=p["initial_speed_std"], max_gap_s=p["max_gap_s"],
            max_range=p["max_range"], sensor_xyz=tuple(float(v) for v in p["sensor_xyz"]),
            sensor_rpy=tuple(float(v) for v in p["sensor_rpy"])))
        self.poses: deque = deque()           # (stamp s, pose)
        self.pending: tuple[float, np.ndarray] | None = None
        self.last_frame_step: float | None = None  # node-clock time of the last frame-driven step
        self.pub = self.create_publisher(TrackedHumanArray, p["tracks_topic"], RELIABLE_QOS)
        self.create_subscription(PersonDetectionArray, p["detections_topic"], self._on_detections, SENSOR_QOS)
        self.create_subscription(Odometry, p["odometry_topic"], self._on_odometry, SENSOR_QOS)
        self.create_timer(1.0 / p["rate_hz"], self._on_timer)
        self.get_logger().info(f"tracking in frame '{p['frame_id']}' at {p['rate_hz']} Hz")

    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _stamp_or_now(self, stamp) -> float:
        t = stamp_seconds(stamp)
        return t if t > 0 else self._now()

    def _on_odometry(self, msg: Odometry) -> None:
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
        self.pending = (self._stamp_or_now(msg.header.stamp), pts)
        if self.p["update_on_detections"]:
            # Step at once instead of at the next tick: the LiDAR already runs at a fixed rate
            # (set rate_hz to it), so frame-driven steps keep the Kalman filter's fixed dt and
            # save up to 1 / rate_hz of latency. The timer coasts when frames stop.
            self.last_frame_step = self._now()
            self._step()

    def _pose_at(self, t: float) -> np.ndarray | None:
        if not self.poses:
            return None
        stamp, pose = min(self.poses, key=lambda sp: abs(sp[0] - t))
        return pose if abs(stamp - t) <= self.p["pose_timeout"] else None

    def _on_timer(self) -> None:
        now = self._now()
        if (self.p["update_on_detections"] and self.last_frame_step is not None
                and 0.0 <= now - self.last_frame_step < 1.5 / self.p["rate_hz"]):
            return                            # frames are arriving and stepping the tracker
        self._step()

    def _step(self) -> None:
        now = self._now()
        detections, pose = None, None
        if self.pending is not None:
            stamp, detections = self.pending
            self.pending = None
            pose = self._pose_at(stamp)
            if pose is None and len(detections):
                self.get_logger().warn(f"no localised pose within {self.p['pose_timeout']} s of the detections: "
                                       f"dropping {len(detections)}", throttle_duration_sec=2.0)
        out = self.tracker.step(now, detections, pose)
        if out.dropped and pose is not None:
            self.get_logger().warn(f"dropped {len(out.dropped)} detection(s): {out.dropped[0]}",
                                   throttle_duration_sec=2.0)
        if out.event.startswith("reset"):
            self.get_logger().warn(f"tracker {out.event}", throttle_duration_sec=2.0)
        msg = TrackedHumanArray()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.header.frame_id = self.p["frame_id"]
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
