"""The tracker node as a real process over DDS (LOCALHOST, unique domain).

A probe plays the sensors: the localised pose (robot at (2, 1), heading 90 degrees, 20 Hz)
and person detections in the sensor frame at 10 Hz: one person walking, one standing. The
node's tracks must be those people in the world frame at the stamp of the frame they used, with
the walker's velocity, and when
the frames stop the tracks must coast and then end (empty arrays keep coming: "nobody there"
is not "tracker down").
"""

from __future__ import annotations

import math

import numpy as np

from ros_harness import NodeProcess, Probe, ROOT, unique_domain

from nav_msgs.msg import Odometry  # noqa: E402
from ratatouille_msgs.msg import PersonDetection, PersonDetectionArray, TrackedHumanArray  # noqa: E402
from ratatouille.core.geometry import set_yaw  # noqa: E402
from ratatouille.core.messages import stamp_nanoseconds  # noqa: E402
from ratatouille_nodes.common import RELIABLE_QOS, SENSOR_QOS  # noqa: E402

ROBOT = np.array([2.0, 1.0, math.pi / 2])   # world pose of base_link (sensor at identity)


def _to_sensor(xy_world: np.ndarray) -> np.ndarray:
    """World point -> sensor frame of the robot at ROBOT."""
    c, s = math.cos(ROBOT[2]), math.sin(ROBOT[2])
    d = xy_world - ROBOT[:2]
    return np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])


def test_tracker_node_tracks_in_the_world_frame_then_coasts_and_ends(tmp_path):
    domain = unique_domain()
    proc = NodeProcess("tracker", domain, tmp_path, params_file=ROOT / "params/tracker.yaml")
    probe = Probe(domain, "tracker_probe")
    try:
        n = probe.node
        det_pub = n.create_publisher(PersonDetectionArray, "/ratatouille/detections", SENSOR_QOS)
        pose_pub = n.create_publisher(Odometry, "/vtr/odometry", RELIABLE_QOS)
        tracks = probe.listen(TrackedHumanArray, "/ratatouille/tracks", RELIABLE_QOS)
        t0 = n.get_clock().now().nanoseconds * 1e-9
        walker_v = np.array([0.5, 0.0])       # world frame, m/s
        sending = {"on": True}
        frame_stamps: set[int] = set()

        def people(t: float) -> dict[str, np.ndarray]:
            return {"walker": np.array([0.0, 4.0]) + walker_v * t, "stander": np.array([4.0, 3.0])}

        def publish_pose():
            msg = Odometry()
            msg.header.stamp = n.get_clock().now().to_msg()
            msg.header.frame_id, msg.child_frame_id = "world", "base_link"
            msg.pose.pose.position.x, msg.pose.pose.position.y = float(ROBOT[0]), float(ROBOT[1])
            set_yaw(msg.pose.pose.orientation, float(ROBOT[2]))
            pose_pub.publish(msg)

        def publish_frame():
            if not sending["on"]:
                return
            now = n.get_clock().now()
            msg = PersonDetectionArray()
            msg.header.stamp = now.to_msg()
            frame_stamps.add(now.nanoseconds)
            msg.header.frame_id = "os_sensor"
            for xy in people(now.nanoseconds * 1e-9 - t0).values():
                d = PersonDetection(score=0.9)
                d.position.x, d.position.y = (float(v) for v in _to_sensor(xy))
                msg.detections.append(d)
            det_pub.publish(msg)

        n.create_timer(0.05, publish_pose)
        n.create_timer(0.1, publish_frame)
        assert probe.spin_until(lambda: len(tracks) > 0 and len(tracks[-1].humans) == 2, 40.0), proc.log()[-3000:]
        probe.spin_for(3.0)                   # let the filter settle on the walker's speed
        last = tracks[-1]
        assert last.header.frame_id == "world"
        # Stamped with the frame the estimates are for (not the publication time).
        assert all(stamp_nanoseconds(m.header.stamp) in frame_stamps for m in tracks[-10:])
        t = last.header.stamp.sec + 1e-9 * last.header.stamp.nanosec - t0
        truth = people(t)
        for h in last.humans:
            pos = np.array([h.position.x, h.position.y])
            name = min(truth, key=lambda k: np.linalg.norm(truth[k] - pos))
            assert np.linalg.norm(truth[name] - pos) < 0.1, (name, pos, truth[name])
            want_v = walker_v if name == "walker" else np.zeros(2)
            assert np.linalg.norm(np.array([h.velocity.x, h.velocity.y]) - want_v) < 0.2, (name, h.velocity)
        assert len({h.id for h in last.humans}) == 2

        sending["on"] = False                 # frames stop: coast, then end, still publishing
        n_before = len(tracks)
        probe.spin_for(0.5)
        assert len(tracks) > n_before + 2     # the timer keeps publishing without frames
        assert probe.spin_until(lambda: len(tracks[-1].humans) == 0, 5.0), [len(m.humans) for m in tracks[-10:]]
        # Coasting: each step's estimates one period later than the last, never a frame's stamp.
        coast = [stamp_nanoseconds(m.header.stamp) for m in tracks[n_before:]]
        assert all(b > a for a, b in zip(coast, coast[1:]))
        assert not frame_stamps.intersection(coast[3:])
        assert proc.alive(), proc.log()[-3000:]
    finally:
        probe.close()
        proc.stop()
