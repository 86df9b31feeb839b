"""The sim bridge's simulated Ouster over DDS: latched metadata and paired mono16 images that
project back onto the simulator's humans (what the perception stack's detector consumes)."""

from __future__ import annotations

import numpy as np

from ros_harness import NodeProcess, Probe, ROOT, unique_domain

from ratatouille_msgs.msg import TrackedHumanArray  # noqa: E402
from sensor_msgs.msg import Image  # noqa: E402
from std_msgs.msg import String  # noqa: E402

from ratatouille.perception.ouster import OusterMetadata, Projection, range_image_to_metres  # noqa: E402
from ratatouille_nodes.common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS  # noqa: E402


def test_sim_bridge_publishes_ouster_frames(tmp_path):
    domain = unique_domain()
    proc = NodeProcess("sim_bridge", domain, tmp_path, params_file=ROOT / "params/sim_bridge.yaml",
                       params={"publish_images": True, "publish_detections": False, "ready_timeout": 30.0,
                               "scenario": "straight_s1_d3"})
    probe = Probe(domain)
    try:
        meta = probe.listen(String, "/ouster/metadata", LATCHED_QOS)
        refl = probe.listen(Image, "/ouster/reflec_image", SENSOR_QOS)
        rng = probe.listen(Image, "/ouster/range_image", SENSOR_QOS)
        gt = probe.listen(TrackedHumanArray, "/ratatouille/humans_gt", RELIABLE_QOS)

        def paired():
            stamps = {(m.header.stamp.sec, m.header.stamp.nanosec) for m in refl}
            return [m for m in rng if (m.header.stamp.sec, m.header.stamp.nanosec) in stamps]

        ok = probe.spin_until(lambda: meta and len(paired()) >= 3 and gt or not proc.alive(), 60.0)
        assert ok and proc.alive(), proc.log()[-3000:]
        md = OusterMetadata.from_json(meta[0].data)
        assert (md.height, md.width) == (128, 1024)
        for m in refl[:2] + rng[:2]:
            assert m.encoding == "mono16" and (m.height, m.width) == (128, 1024) and m.header.frame_id == "os_sensor"
            assert m.step == 2048 and len(m.data) == 2 * 128 * 1024
        # the range image holds the humans: every ground-truth human (the robot waits at the start,
        # sensor frame = world frame shifted to the start pose) has returns within 0.3 m of its axis
        r = paired()[-1]
        ranges = range_image_to_metres(np.frombuffer(bytes(r.data), dtype="<u2").reshape(128, 1024))
        pts = Projection(md).points(ranges)
        pts = pts[np.isfinite(pts[..., 0])]
        humans = np.array([[h.position.x, h.position.y] for h in gt[-1].humans])
        assert len(humans) >= 3
        start = np.zeros(2)               # straight path: starts at the origin heading +x
        for h in humans - start:
            if np.hypot(*h) < 15.0:
                near = np.hypot(pts[:, 0] - h[0], pts[:, 1] - h[1]) < 0.3
                assert near.sum() > 5, h
    finally:
        probe.close()
        proc.stop()
