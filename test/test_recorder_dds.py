"""The recorder node over real DDS: SIGKILLed mid-recording, its bag still opens with rosbags'
AnyReader and holds every message up to about a second (one checkpoint) before the kill."""

from __future__ import annotations

import signal
import time
from pathlib import Path

import pytest

from ros_harness import NodeProcess, Probe, unique_domain

from rosbags.highlevel import AnyReader

ROOT = Path(__file__).resolve().parents[1]


def test_sigkilled_recorder_node_leaves_a_readable_bag(tmp_path):
    from geometry_msgs.msg import Twist

    from ratatouille_nodes.common import RELIABLE_QOS

    domain = unique_domain()
    bag = tmp_path / "killed"
    rec = NodeProcess("recorder", domain, tmp_path, params_file=ROOT / "params" / "recorder.yaml",
                      params={"bag": str(bag), "topics": ["/vtr/command"], "flush_period_s": 1.0})
    probe = Probe(domain, "mpc_probe")
    pub = probe.node.create_publisher(Twist, "/vtr/command", RELIABLE_QOS)
    try:
        assert probe.spin_until(lambda: pub.get_subscription_count() >= 1, timeout=60.0), rec.log()
        probe.spin_for(0.5)                          # matched both ways before counting
        sent = []                                    # (index, wall time of publish)
        t_end = time.monotonic() + 4.0
        i = 0
        while time.monotonic() < t_end:
            msg = Twist()
            msg.linear.x = float(i)
            pub.publish(msg)
            sent.append((i, time.monotonic()))
            i += 1
            probe.spin_for(0.02)
        assert rec.alive(), rec.log()
        rec.proc.send_signal(signal.SIGKILL)
        kill_t = time.monotonic()
        rec.proc.wait(timeout=10)
    finally:
        rec.stop()
        probe.close()
    assert rec.proc.returncode == -signal.SIGKILL
    with AnyReader([bag]) as reader:                 # the embedded definitions, no typestore given
        got = [int(reader.deserialize(raw, c.msgtype).linear.x) for c, _, raw in reader.messages()]
    assert got == list(range(len(got)))              # a prefix, in order, nothing corrupt
    # One checkpoint per second: everything sent 1.5 s before the kill (the flush period plus
    # delivery on a loaded machine) is on disk.
    older = [k for k, t in sent if t < kill_t - 1.5]
    assert older and len(got) > max(older)
