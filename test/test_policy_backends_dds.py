"""The policy node on each inference backend, as real processes over DDS (LOCALHOST, unique
domains): ONNX Runtime (the default, two callback threads) and torch (the reference, one
callback thread) publish the chunk the torch library computes, for a crowd and for nobody."""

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
            "torch": {"backend": "torch", "callback_threads": 1, "shield.enabled": False}}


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
