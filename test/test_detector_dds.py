"""The detector node as a real process over DDS: detections from good frames; clear, rate-limited
errors and no output for frames without metadata, of the wrong encoding or size, or unpaired."""

from __future__ import annotations

import numpy as np
import pytest

from ros_harness import NodeProcess, Probe, ROOT, unique_domain

from builtin_interfaces.msg import Time  # noqa: E402
from ratatouille_msgs.msg import PersonDetectionArray  # noqa: E402
from sensor_msgs.msg import Image  # noqa: E402
from std_msgs.msg import String  # noqa: E402

from ratatouille.perception.ouster import synthetic_os0_128  # noqa: E402
from ratatouille.perception.render import Renderer, Scene, person_cylinders  # noqa: E402
from ratatouille_nodes.common import LATCHED_QOS, SENSOR_QOS  # noqa: E402

MODEL = ROOT / "models" / "yolox_nano_person.pth"
START_TIMEOUT = 60.0


def _image(arr: np.ndarray, sec: int, encoding: str = "mono16") -> Image:
    msg = Image()
    msg.header.stamp = Time(sec=sec, nanosec=0)
    msg.header.frame_id = "os_sensor"
    msg.height, msg.width = arr.shape
    msg.encoding = encoding
    msg.is_bigendian = 0
    msg.step = 2 * arr.shape[1]
    msg.data = arr.astype("<u2").tobytes()
    return msg


@pytest.fixture(scope="module")
def frame():
    meta = synthetic_os0_128(1024)
    ren = Renderer(meta)
    rng = np.random.default_rng(7_000_001)      # held-out seed space (synth_data: training uses 1)
    body = np.concatenate([person_cylinders(3.0, 0.5, 0.0, 0, rng, ren.ground_z, phase=0.5),
                           person_cylinders(5.0, -2.5, 1.0, 1, rng, ren.ground_z, phase=2.0)])
    wall = np.array([[9.0, -20.0, 9.0, 20.0, 3.0, 0.4, 1.5]])
    return meta, ren.render(Scene(body, wall, np.array([[3.0, 0.5], [5.0, -2.5]])), rng)


@pytest.mark.skipif(not MODEL.exists(), reason="needs the shipped detector model")
def test_detector_node_good_and_malformed_frames(tmp_path, frame):
    meta, f = frame
    domain = unique_domain()
    proc = NodeProcess("detector", domain, tmp_path, params_file=ROOT / "params/detector.yaml",
                       params={"checkpoint": str(MODEL), "error_period": 0.5})
    probe = Probe(domain)
    try:
        out = probe.listen(PersonDetectionArray, "/ratatouille/detections", SENSOR_QOS)
        meta_pub = probe.node.create_publisher(String, "/ouster/metadata", LATCHED_QOS)
        refl_pub = probe.node.create_publisher(Image, "/ouster/reflec_image", SENSOR_QOS)
        rng_pub = probe.node.create_publisher(Image, "/ouster/range_image", SENSOR_QOS)
        ok = probe.spin_until(lambda: (refl_pub.get_subscription_count() > 0 and rng_pub.get_subscription_count() > 0
                                       and meta_pub.get_subscription_count() > 0) or not proc.alive(), START_TIMEOUT)
        assert ok and proc.alive(), proc.log()[-3000:]

        def send(reflec, rng, sec, wait=1.0):
            if reflec is not None:
                refl_pub.publish(reflec)
            if rng is not None:
                rng_pub.publish(rng)
            probe.spin_for(wait)

        # 1. images before any metadata: error, no output
        send(_image(f.reflec, 1), _image(f.range, 1), 1)
        assert not out
        assert "no valid sensor metadata" in proc.log()

        # 2. metadata, then a good pair: one array with both people, placed near their axes
        meta_pub.publish(String(data=meta.to_json()))
        probe.spin_until(lambda: "sensor metadata: 128 beams x 1024" in proc.log(), 10.0)
        send(_image(f.reflec, 2), _image(f.range, 2), 2)
        assert probe.spin_until(lambda: len(out) == 1, 10.0), proc.log()[-3000:]
        msg = out[0]
        assert msg.header.frame_id == "os_sensor" and msg.header.stamp.sec == 2
        pos = np.array([[d.position.x, d.position.y] for d in msg.detections])
        assert len(pos) == 2, pos
        for gt in ([3.0, 0.5], [5.0, -2.5]):
            assert np.min(np.linalg.norm(pos - gt, axis=1)) < 0.2
        assert all(0.0 < d.score <= 1.0 and d.u_max > d.u_min and d.v_max > d.v_min for d in msg.detections)

        # 3. wrong encoding, 4. wrong size, 5. unpaired images: errors, no output
        send(_image(f.reflec, 3, encoding="16UC1"), _image(f.range, 3), 3)
        send(_image(f.reflec[:, :512], 4), _image(f.range[:, :512], 4), 4)
        send(_image(f.reflec, 5), None, 5, wait=0.3)
        send(None, _image(f.range, 6), 6, wait=0.3)
        send(_image(f.reflec, 7), None, 7)
        assert len(out) == 1, [m.header.stamp.sec for m in out]
        log = proc.log()
        assert "reflec image on /ouster/reflec_image rejected: encoding '16UC1', expected 'mono16'" in log
        assert "rejected: size 128 x 512, the metadata says 128 x 1024" in log
        assert "unpaired reflec image at t=5.000 s" in log

        # rate limiting: a burst of 20 bad frames logs only a few errors
        before = log.count("expected 'mono16'")
        for k in range(20):
            refl_pub.publish(_image(f.reflec, 10 + k, encoding="rgb8"))
            probe.spin_for(0.02)
        probe.spin_for(0.3)
        assert proc.log().count("expected 'mono16'") - before <= 3

        # 6. the node survived everything and still detects
        send(_image(f.reflec, 40), _image(f.range, 40), 40)
        assert probe.spin_until(lambda: len(out) == 2, 10.0) and proc.alive()
        assert out[1].header.stamp.sec == 40
    finally:
        probe.close()
        code = proc.stop()
    assert code == 0, proc.log()[-2000:]
