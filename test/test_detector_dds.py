"""The detector node as a real process over DDS: detections from good frames; clear, rate-limited
errors and no output for frames without metadata, of the wrong encoding or size, or unpaired."""

from __future__ import annotations

import contextlib
import json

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
START_TIMEOUT = 60.0     # also bounds valid metadata: the detector traces and freezes its network then


def _image(arr: np.ndarray, sec: int, encoding: str = "mono16") -> Image:
    msg = Image()
    msg.header.stamp = Time(sec=sec, nanosec=0)
    msg.header.frame_id = "os_lidar"           # as ouster-ros stamps its images
    msg.height, msg.width = arr.shape
    msg.encoding = encoding
    msg.is_bigendian = 0
    msg.step = 2 * arr.shape[1]
    msg.data = arr.astype("<u2").tobytes()
    return msg


@contextlib.contextmanager
def detector_io(tmp_path, **params):
    """The detector node started with ``params``, a probe publishing its three inputs and
    listening to its detections; on exit, the node must stop cleanly on SIGINT."""
    domain = unique_domain()
    proc = NodeProcess("detector", domain, tmp_path, params_file=ROOT / "params/detector.yaml",
                       params={"checkpoint": str(MODEL), **params})
    probe = Probe(domain)
    try:
        out = probe.listen(PersonDetectionArray, "/ratatouille/detections", SENSOR_QOS)
        pubs = [probe.node.create_publisher(String, "/ouster/metadata", LATCHED_QOS),
                probe.node.create_publisher(Image, "/ouster/reflec_image", SENSOR_QOS),
                probe.node.create_publisher(Image, "/ouster/range_image", SENSOR_QOS)]
        ok = probe.spin_until(lambda: all(p.get_subscription_count() > 0 for p in pubs) or not proc.alive(),
                              START_TIMEOUT)
        assert ok and proc.alive(), proc.log()[-3000:]
        yield (proc, probe, out, *pubs)
    finally:
        probe.close()
        code = proc.stop()
    assert code == 0, proc.log()[-2000:]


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
    with detector_io(tmp_path, error_period=0.5) as (proc, probe, out, meta_pub, refl_pub, rng_pub):

        stamp = iter(range(1, 10_000))

        def send(reflec=None, rng=None, encoding="mono16", wait=0.7):
            """One scan (best effort: large images can be lost on a busy machine; callers retry)."""
            sec = next(stamp)
            if reflec is not None:
                refl_pub.publish(_image(reflec, sec, encoding))
            if rng is not None:
                rng_pub.publish(_image(rng, sec))
            probe.spin_for(wait)
            return sec

        def until(predicate, attempt, tries=6):
            for _ in range(tries):
                if predicate():
                    return True
                attempt()
            return probe.spin_until(predicate, 2.0)

        # 1. images before any metadata: error, no output
        assert until(lambda: "no valid sensor metadata" in proc.log(), lambda: send(f.reflec, f.range))
        assert not out

        # 1b. metadata without a required field: named in the error, still no output
        bad = json.loads(meta.to_json())
        del bad["beam_altitude_angles"]
        meta_pub.publish(String(data=json.dumps(bad)))
        assert probe.spin_until(lambda: "metadata lacks beam_altitude_angles" in proc.log(), 10.0), proc.log()
        send(f.reflec, f.range)
        assert not out

        # 2. metadata, then a good pair: one array with both people, placed near their axes
        meta_pub.publish(String(data=meta.to_json()))
        assert probe.spin_until(lambda: "sensor metadata: 128 beams x 1024" in proc.log(), START_TIMEOUT), proc.log()
        assert until(lambda: len(out) >= 1, lambda: send(f.reflec, f.range)), proc.log()[-3000:]
        msg = out[0]
        assert msg.header.frame_id == "os_sensor"  # where the positions are: not the images' os_lidar
        pos = np.array([[d.position.x, d.position.y] for d in msg.detections])
        assert len(pos) == 2, pos
        for gt in ([3.0, 0.5], [5.0, -2.5]):
            assert np.min(np.linalg.norm(pos - gt, axis=1)) < 0.2
        assert all(0.0 < d.score <= 1.0 and d.u_max > d.u_min and d.v_max > d.v_min for d in msg.detections)
        n_good = len(out)

        # 3. wrong encoding, 4. wrong size, 5. unpaired images: errors, no output
        assert until(lambda: "reflec image on /ouster/reflec_image rejected: encoding '16UC1', expected 'mono16'"
                     in proc.log(), lambda: send(f.reflec, f.range, encoding="16UC1"))
        assert until(lambda: "rejected: size 128 x 512, the metadata says 128 x 1024" in proc.log(),
                     lambda: send(f.reflec[:, :512], f.range[:, :512]))

        def unpaired():
            send(reflec=f.reflec, wait=0.2)
            send(rng=f.range, wait=0.2)
            send(reflec=f.reflec, wait=0.2)
            send(rng=f.range, wait=0.6)
        assert until(lambda: "unpaired" in proc.log() and "no range image with its stamp" in proc.log(), unpaired)
        probe.spin_for(0.5)
        assert len(out) == n_good, [m.header.stamp.sec for m in out]

        # rate limiting: a burst of 20 bad frames within 0.4 s logs at most a couple of errors
        before = proc.log().count("expected 'mono16'")
        for k in range(20):
            refl_pub.publish(_image(f.reflec, 500 + k, encoding="rgb8"))
            probe.spin_for(0.02)
        probe.spin_for(0.3)
        assert proc.log().count("expected 'mono16'") - before <= 2

        # 6. the node survived everything and still detects
        assert until(lambda: len(out) > n_good, lambda: send(f.reflec, f.range)) and proc.alive()
        assert len(out[-1].detections) == 2


@pytest.mark.skipif(not MODEL.exists(), reason="needs the shipped detector model")
def test_every_scan_published_back_to_back_is_detected(tmp_path, frame):
    """A scan's two 256 KiB images published back to back from one participant both arrive.

    With Fast DDS's default 512 KiB shared-memory segment the second image overwrote the first
    before the detector took it, and nearly every scan went unpaired; ``params/fastdds.xml``
    (set by ``ratatouille.runtime.middleware``) sizes the segment for several scans.
    """
    meta, f = frame
    with detector_io(tmp_path) as (proc, probe, out, meta_pub, refl_pub, rng_pub):
        meta_pub.publish(String(data=meta.to_json()))
        assert probe.spin_until(lambda: "sensor metadata: 128 beams" in proc.log(), START_TIMEOUT), proc.log()[-3000:]
        scans = 10
        for sec in range(1, scans + 1):
            refl_pub.publish(_image(f.reflec, sec))
            rng_pub.publish(_image(f.range, sec))
            probe.spin_for(0.4)
        probe.spin_until(lambda: len(out) >= scans, 3.0)
        detected = sorted({m.header.stamp.sec for m in out})
        assert len(detected) >= scans - 1, (detected, proc.log()[-2000:])


@pytest.mark.skipif(not MODEL.exists(), reason="needs the shipped detector model")
def test_detector_node_lives_through_absurd_lidar_modes(tmp_path, frame):
    """lidar_mode "0x10" (once a torch conv error), "-1024x10" (negative dimensions) and
    "1048576x10" (a 1 GiB allocation) each get one clear logged line; the node lives and detects
    once good metadata comes back."""
    meta, f = frame
    with detector_io(tmp_path, error_period=0.0) as (proc, probe, out, meta_pub, refl_pub, rng_pub):
        for k, mode in enumerate(["0x10", "-1024x10", "1048576x10"]):
            bad = json.loads(meta.to_json())
            bad["lidar_mode"] = mode
            meta_pub.publish(String(data=json.dumps(bad)))
            assert probe.spin_until(lambda: f"lidar_mode '{mode}'" in proc.log() or not proc.alive(), 20.0), \
                proc.log()[-3000:]
            assert proc.alive(), proc.log()[-3000:]
            refl_pub.publish(_image(f.reflec, 100 + k))
            rng_pub.publish(_image(f.range, 100 + k))
            probe.spin_for(0.5)
        assert not out and proc.alive()
        assert "Traceback" not in proc.log(), proc.log()[-3000:]
        meta_pub.publish(String(data=meta.to_json()))
        assert probe.spin_until(lambda: "sensor metadata: 128 beams x 1024" in proc.log(), START_TIMEOUT), proc.log()
        for sec in range(200, 206):
            refl_pub.publish(_image(f.reflec, sec))
            rng_pub.publish(_image(f.range, sec))
            if probe.spin_until(lambda: len(out) > 0, 1.0):
                break
        assert out and len(out[-1].detections) == 2
