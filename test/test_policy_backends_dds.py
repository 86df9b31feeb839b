"""The policy node on each inference backend, as real processes over DDS (LOCALHOST, unique
domains): ONNX Runtime (the default, one callback thread) and torch (the reference, on two
callback threads) publish the chunk the torch library computes, for a crowd and for nobody."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from ros_harness import NodeProcess, Probe, ROOT, unique_domain

from ratatouille_msgs.msg import ActionChunk, PolicyState as PolicyStateMsg  # noqa: E402

from ratatouille.core.messages import policy_state_to_msg  # noqa: E402
from ratatouille.core.paths import straight_path  # noqa: E402
from ratatouille.core.state import build_state  # noqa: E402
from ratatouille.policy import PolicyConfig, RatatouillePolicy, save_policy  # noqa: E402
from ratatouille_nodes.common import RELIABLE_QOS  # noqa: E402

START_TIMEOUT = 60.0   # two processes start together on a busy 2-core machine
# The shield off: this compares the network output, not its safety decisions (test_nodes_dds.py).
BACKENDS = {"onnxruntime": {"backend": "onnxruntime", "shield.enabled": False},
            "torch": {"backend": "torch", "callback_threads": 2, "shield.enabled": False}}


@pytest.fixture(scope="module")
def nodes(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("policy_backends")
    policy = RatatouillePolicy(PolicyConfig(), torch.Generator().manual_seed(11)).eval()
    checkpoint = save_policy(tmp / "policy.pt", policy)     # no .onnx beside it: exported at start-up
    procs, probes = {}, {}
    try:
        for name, params in BACKENDS.items():
            (tmp / name).mkdir()
            domain = unique_domain()
            procs[name] = NodeProcess("policy", domain, tmp / name, params_file=ROOT / "params/policy.yaml",
                                      params={"checkpoint": str(checkpoint), **params})
            probes[name] = Probe(domain, name=f"probe_{name}")
        yield policy, procs, probes
    finally:
        for p in probes.values():
            p.close()
        for p in procs.values():
            p.stop()


def _state(probe: Probe, humans: int):
    rng = np.random.default_rng(humans)
    poses = np.column_stack([np.linspace(0, 1.5, 6), rng.normal(0, 0.05, 6), rng.normal(0, 0.05, 6)])
    tracks = [np.column_stack([np.linspace(4 + i, 3 + i, 4), np.full(4, rng.uniform(-1, 1))]) for i in range(humans)]
    state, _ = build_state(poses, tracks, straight_path(10.0), rng.uniform([0, -1], [1, 1], (5, 2)))
    msg = PolicyStateMsg()
    msg.header.stamp = probe.node.get_clock().now().to_msg()
    msg.header.frame_id = "base_link"
    policy_state_to_msg(state, msg)
    return msg, state


@pytest.mark.parametrize("backend", sorted(BACKENDS))
def test_each_backend_publishes_the_reference_chunk(nodes, backend):
    policy, procs, probes = nodes
    proc, probe = procs[backend], probes[backend]
    pub = probe.node.create_publisher(PolicyStateMsg, "/ratatouille/state", RELIABLE_QOS)
    chunks = probe.listen(ActionChunk, "/ratatouille/policy/action_chunk", RELIABLE_QOS)
    assert probe.spin_until(lambda: pub.get_subscription_count() > 0, START_TIMEOUT), proc.log()[-3000:]
    for humans in (3, 0):
        deadline_left = START_TIMEOUT
        while True:     # re-stamped and re-sent until answered: the node may still be loading
            msg, state = _state(probe, humans)
            pub.publish(msg)
            if probe.spin_until(lambda: any(c.header.stamp == msg.header.stamp for c in chunks), 0.4):
                break
            deadline_left -= 0.4
            assert deadline_left > 0 and proc.alive(), proc.log()[-3000:]
        got = [c for c in chunks if c.header.stamp == msg.header.stamp][-1]
        want = policy.predict_action_chunk(state)
        np.testing.assert_allclose(np.column_stack([got.v, got.omega]), want, atol=1e-4)
    log = proc.log()
    assert f"on {backend}" in log, log[-2000:]
    assert proc.alive()


def test_a_bev_policy_sees_the_crowd_in_the_range_image(tmp_path):
    """A SCAND checkpoint: the node builds the BEV from the newest range image (the library's
    bev_from_scan on the same image), and stops when no scan is near the state's stamp."""
    from sensor_msgs.msg import Image
    from std_msgs.msg import String

    from ratatouille.learn.presets import make_config
    from ratatouille.perception.bev import bev_from_scan
    from ratatouille.perception.ouster import Projection
    from ratatouille.perception.render import Scene, person_cylinders
    from ratatouille.perception.synth_data import make_renderer
    from ratatouille.policy.inference import TorchInference
    from ratatouille_nodes.common import LATCHED_QOS, SENSOR_QOS
    from geometry_msgs.msg import TwistStamped

    config = make_config("scand", "smoke").policy
    policy = RatatouillePolicy(config, torch.Generator().manual_seed(3)).eval()
    checkpoint = save_policy(tmp_path / "scand.pt", policy)
    renderer = make_renderer(1024)
    people = np.concatenate([person_cylinders(2.5, 0.4, 0.0, 0, np.random.default_rng(0), renderer.ground_z),
                             person_cylinders(4.0, -1.5, 1.0, 1, np.random.default_rng(1), renderer.ground_z)])
    frame = renderer.render(Scene(people, np.zeros((0, 7)), np.array([[2.5, 0.4], [4.0, -1.5]]), 0.2),
                            np.random.default_rng(2))
    want_bev = bev_from_scan(frame.range, Projection(renderer.meta), config.bev, ground_z=renderer.ground_z)
    assert want_bev.sum() >= 4

    (tmp_path / "log").mkdir()
    domain = unique_domain()
    proc = NodeProcess("policy", domain, tmp_path / "log", params_file=ROOT / "params/policy.yaml",
                       params={"checkpoint": str(checkpoint), "shield.enabled": False,
                               "ground_z": float(renderer.ground_z)})
    probe = Probe(domain, name="probe_bev")
    try:
        pub = probe.node.create_publisher(PolicyStateMsg, "/ratatouille/state", RELIABLE_QOS)
        meta_pub = probe.node.create_publisher(String, "/ouster/metadata", LATCHED_QOS)
        range_pub = probe.node.create_publisher(Image, "/ouster/range_image", SENSOR_QOS)
        chunks = probe.listen(ActionChunk, "/ratatouille/policy/action_chunk", RELIABLE_QOS)
        cmds = probe.listen(TwistStamped, "/ratatouille/policy/cmd_vel", RELIABLE_QOS)
        assert probe.spin_until(lambda: pub.get_subscription_count() > 0 and range_pub.get_subscription_count() > 0,
                                START_TIMEOUT), proc.log()[-3000:]
        meta_pub.publish(String(data=renderer.meta.to_json()))

        # no scan yet: a fresh state gets a zero command and the reason. A state is restamped and
        # sent again every few seconds: on a loaded machine one can reach the node more than 0.5 s
        # after its stamp, and a stale state is refused before the scan is looked for.
        for _ in range(6):
            msg, state = _state(probe, 2)
            pub.publish(msg)
            if probe.spin_until(lambda: "no LiDAR scan" in proc.log(), 5.0):
                break
        assert "no LiDAR scan" in proc.log(), proc.log()[-3000:]
        assert not chunks

        def scan_msg():
            m = Image()
            m.header.stamp = probe.node.get_clock().now().to_msg()
            m.header.frame_id = "os_lidar"
            m.height, m.width = frame.range.shape
            m.encoding, m.is_bigendian, m.step = "mono16", 0, 2 * frame.range.shape[1]
            m.data = frame.range.astype("<u2").tobytes()
            return m

        deadline_left = START_TIMEOUT
        while True:     # scans and states until a chunk answers a state (best-effort images may drop)
            range_pub.publish(scan_msg())
            probe.spin_for(0.1)
            msg, state = _state(probe, 2)
            pub.publish(msg)
            if probe.spin_until(lambda: any(c.header.stamp == msg.header.stamp for c in chunks), 0.4):
                break
            deadline_left -= 0.5
            assert deadline_left > 0 and proc.alive(), proc.log()[-3000:]
        got = [c for c in chunks if c.header.stamp == msg.header.stamp][-1]
        want = TorchInference(policy).infer(state, want_bev)[1][:, 0]
        np.testing.assert_allclose(np.column_stack([got.v, got.omega]), want, atol=1e-4)
        # the image, not the state's people, is what it sees: the state's own cast differs
        assert np.abs(TorchInference(policy).infer(state)[1][:, 0] - want).max() > 1e-5
        assert cmds and proc.alive()
    finally:
        probe.close()
        proc.stop()
