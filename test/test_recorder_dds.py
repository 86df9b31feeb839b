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


def test_recorder_writes_full_names_offered_qos_and_type_hashes(tmp_path):
    """In a robot namespace, as `ros2 bag record`: full names, each topic's publishers' offered QoS
    (a topic without messages too), the RIHS01 hash in every MCAP channel; and the offers make a
    `ros2 bag play`-style publisher of the latched path reach a late transient-local subscriber."""
    import yaml
    from geometry_msgs.msg import TwistStamped
    from nav_msgs.msg import Path as PathMsg
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from rosbags.rosbag2.storage_mcap import McapReader
    from geometry_msgs.msg import Twist
    from sensor_msgs.msg import Joy

    from ratatouille.bags.qos import playback_qos
    from ratatouille.bags.replay import bag_offers, read_messages
    from ratatouille.bags.types import msgdef_and_hash
    from ratatouille_nodes.common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS

    ns = "/j100_0000"
    domain = unique_domain()
    bag = tmp_path / "robot"
    probe = Probe(domain, "robot_probe")
    n = probe.node
    path_pub = n.create_publisher(PathMsg, "/vtr/loc_path", LATCHED_QOS)
    path = PathMsg()
    path.header.frame_id = "world"
    path_pub.publish(path)                           # latched before the recorder exists
    joy_pub = n.create_publisher(Joy, f"{ns}/joy", SENSOR_QOS)
    cmd_pub = n.create_publisher(TwistStamped, f"{ns}/platform/cmd_vel", RELIABLE_QOS)
    n.create_publisher(Twist, "/vtr/command", RELIABLE_QOS)         # a publisher that never sends
    rec = NodeProcess("recorder", domain, tmp_path, remaps={"__ns": ns},
                      params={"bag": str(bag), "topics": ["joy", "/vtr/loc_path", "platform/cmd_vel",
                                                          "/vtr/command"], "flush_period_s": 0.5})
    try:
        assert probe.spin_until(lambda: cmd_pub.get_subscription_count() >= 1 and joy_pub.get_subscription_count() >= 1,
                                timeout=60.0), rec.log()
        probe.spin_for(1.0)
        for _ in range(10):
            joy_pub.publish(Joy())
            cmd_pub.publish(TwistStamped())
            probe.spin_for(0.1)
        probe.spin_for(1.5)                          # flushes: the silent topic's offers from the graph
    finally:
        code = rec.stop()
    assert code == 0, rec.log()
    assert "[j100_0000.recorder]: recording 4 topics" in rec.log()   # log lines carry the node's name
    meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    topics = {t["topic_metadata"]["name"]: t for t in meta["topics_with_message_count"]}
    assert set(topics) == {f"{ns}/joy", "/vtr/loc_path", f"{ns}/platform/cmd_vel", "/vtr/command"}
    offers = {k: t["topic_metadata"]["offered_qos_profiles"] for k, t in topics.items()}
    assert [o["durability"] for o in offers["/vtr/loc_path"]] == ["transient_local"]
    assert [o["reliability"] for o in offers[f"{ns}/joy"]] == ["best_effort"]
    assert [(o["reliability"], o["durability"]) for o in offers[f"{ns}/platform/cmd_vel"]] == [("reliable", "volatile")]
    assert topics["/vtr/command"]["message_count"] == 0
    assert [(o["reliability"], o["durability"]) for o in offers["/vtr/command"]] == [("reliable", "volatile")]
    assert offers["/vtr/loc_path"][0]["deadline"] == {"sec": 9223372036, "nsec": 854775807}   # infinite
    assert topics[f"{ns}/joy"]["message_count"] >= 5
    # MCAP channels: rosbag2's metadata keys, the type hash included
    reader = McapReader(next(bag.glob("*.mcap")))
    reader.open()
    try:
        channels = {c.topic: c.metadata for c in reader.channels.values()}
    finally:
        reader.close()
    assert set(channels) == {f"{ns}/joy", "/vtr/loc_path", f"{ns}/platform/cmd_vel"}   # topics with messages
    digest = msgdef_and_hash("nav_msgs/msg/Path")[1]
    assert b"topic_type_hash" in channels["/vtr/loc_path"] and digest.encode() in channels["/vtr/loc_path"]
    assert b"transient_local" in channels["/vtr/loc_path"]
    assert len(read_messages(bag, ["/vtr/loc_path"])) == 1
    # ros2 bag play's QoS from these offers: latched, so a subscriber that joins later gets the path
    q = playback_qos(bag_offers(bag)["/vtr/loc_path"])
    assert q.latched and q.reliability == "reliable"
    player = n.create_publisher(PathMsg, "/replayed_path", QoSProfile(
        depth=q.depth, reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL))
    player.publish(read_messages(bag, ["/vtr/loc_path"])[0].raw)
    probe.spin_for(0.3)
    late = probe.listen(PathMsg, "/replayed_path", LATCHED_QOS)
    try:
        assert probe.spin_until(lambda: len(late) == 1, 20.0)
        assert late[0].header.frame_id == "world"
    finally:
        probe.close()
