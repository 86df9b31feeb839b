"""The tracker node as a real process over DDS (LOCALHOST, unique domain).

A probe plays the sensors: the localised pose (robot at (2, 1), heading 90 degrees, 20 Hz)
and person detections in the sensor frame at 10 Hz: one person walking, one standing. The
node's tracks must be those people in the world frame at the stamp of the frame they used, with
the walker's velocity, and when
the frames stop the tracks must coast and then end (empty arrays keep coming: "nobody there"
is not "tracker down").

Nothing here passes on the machine's pace: each wait is for a count of messages, with a
generous deadline, and the coasting is measured in the stamps' Kalman periods.
"""

from __future__ import annotations

import math

import numpy as np

from ros_harness import NodeProcess, Probe, ROOT, unique_domain

from nav_msgs.msg import Odometry  # noqa: E402
from ratatouille_msgs.msg import PersonDetection, PersonDetectionArray, TrackedHumanArray  # noqa: E402
from ratatouille.core.geometry import set_yaw  # noqa: E402
from ratatouille.core.messages import stamp_nanoseconds  # noqa: E402
from ratatouille.runtime.tracking import TrackerConfig  # noqa: E402
from ratatouille_nodes.common import RELIABLE_QOS, SENSOR_QOS  # noqa: E402

ROBOT = np.array([2.0, 1.0, math.pi / 2])   # world pose of base_link (sensor at identity)
RATE_HZ = TrackerConfig().rate_hz           # params/tracker.yaml keeps the defaults
HIT_COUNTER_MAX = TrackerConfig().hit_counter_max
SETTLE_FRAMES = 30                          # frame-driven steps before the estimates are judged
DEADLINE_S = 60.0                           # for each wait: a deadline on a loaded machine, not a pace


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

        def from_frames(msgs) -> list:
            """The messages stamped with a frame's own stamp (the steps that used that frame)."""
            return [m for m in msgs if stamp_nanoseconds(m.header.stamp) in frame_stamps]

        assert probe.spin_until(lambda: len(tracks) > 0 and len(tracks[-1].humans) == 2, DEADLINE_S), \
            proc.log()[-3000:]
        # Let the filter settle on the walker's speed: SETTLE_FRAMES frame-driven steps with both
        # people, counted, not a sleep (a loaded machine takes longer, the filter sees the same).
        confirmed = len(tracks)
        settled = lambda: [m for m in from_frames(tracks[confirmed:]) if len(m.humans) == 2]  # noqa: E731
        assert probe.spin_until(lambda: len(settled()) >= SETTLE_FRAMES, DEADLINE_S), \
            (f"{len(settled())} of {len(tracks) - confirmed} messages since both were tracked carry a frame's "
             f"stamp and both people", proc.log()[-3000:])
        # Stamped with the frame the estimates are for (not the publication time, which is never
        # a frame's stamp to the nanosecond); the newest of them against the truth at that stamp.
        last = settled()[-1]
        assert last.header.frame_id == "world"
        window = [stamp_nanoseconds(m.header.stamp) for m in tracks[confirmed:]]
        # Stamps never decrease (1 us: a skipped step's stamp has been through float seconds).
        assert all(b >= a - 1000 for a, b in zip(window, window[1:])), window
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
        assert probe.spin_until(lambda: len(tracks[-1].humans) == 0, DEADLINE_S), \
            [len(m.humans) for m in tracks[-10:]]
        ended = len(tracks) - 1
        # Nobody there is not tracker down: the timer keeps publishing (empty arrays).
        assert probe.spin_until(lambda: len(tracks) >= ended + 4, DEADLINE_S), proc.log()[-3000:]
        assert all(len(m.humans) == 0 for m in tracks[ended:])
        # Coasting, after the last frame-driven step: each step's estimates a whole number of
        # Kalman periods later than that frame's stamp (never a publication time), never earlier
        # than the step before; the tracks last through some of them and end within the hit
        # counter's periods -- counted in the stamps, so the pace of the machine does not matter.
        last_frame = max(i for i, m in enumerate(tracks) if stamp_nanoseconds(m.header.stamp) in frame_stamps)
        frame_ns = stamp_nanoseconds(tracks[last_frame].header.stamp)
        coast = tracks[last_frame + 1:]
        steps = [(stamp_nanoseconds(m.header.stamp) - frame_ns) * 1e-9 * RATE_HZ for m in coast]
        assert steps and all(abs(k - round(k)) < 1e-3 and round(k) >= 0 for k in steps), steps
        assert all(round(b) >= round(a) for a, b in zip(steps, steps[1:])), steps
        assert any(len(m.humans) == 2 for m in coast), [len(m.humans) for m in coast]   # coasted
        end = next(k for k, m in zip(steps, coast) if len(m.humans) == 0)
        assert HIT_COUNTER_MAX <= round(end) <= HIT_COUNTER_MAX + 2, (end, steps)
        assert proc.alive(), proc.log()[-3000:]
    finally:
        probe.close()
        proc.stop()
