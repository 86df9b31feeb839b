"""The recorder node over real DDS: SIGKILLed mid-recording, its bag still opens with rosbags'
AnyReader and holds every message its checkpoints had put on disk before the kill.

No test here passes or fails on a sleep being long enough: they wait, with generous deadlines,
for what the recorder writes (``metadata.yaml``, replaced atomically at every checkpoint)."""

from __future__ import annotations

import signal
from pathlib import Path

import yaml

from ros_harness import NodeProcess, Probe, unique_domain

from rosbags.highlevel import AnyReader

ROOT = Path(__file__).resolve().parents[1]

#: How long the recorder may take to start, hear a publisher or checkpoint on a loaded machine:
#: a deadline, not a pace (it checkpoints every ``flush_period_s``).
DEADLINE_S = 60.0


def on_disk(bag: Path) -> dict:
    """The bag's last checkpoint as ``metadata.yaml`` says: topic -> (message count, offers);
    {} before the first. The file is replaced atomically, and only after the MCAP data it counts."""
    try:
        meta = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    except FileNotFoundError:
        return {}
    return {t["topic_metadata"]["name"]: (t["message_count"], t["topic_metadata"]["offered_qos_profiles"])
            for t in meta["topics_with_message_count"]}


def test_sigkilled_recorder_node_leaves_a_readable_bag(tmp_path):
    from geometry_msgs.msg import Twist

    from ratatouille_nodes.common import RELIABLE_QOS

    domain = unique_domain()
    bag = tmp_path / "killed"
    rec = NodeProcess("recorder", domain, tmp_path, params_file=ROOT / "params" / "recorder.yaml",
                      params={"bag": str(bag), "topics": ["/vtr/command"], "flush_period_s": 1.0})
    probe = Probe(domain, "mpc_probe")
    pub = probe.node.create_publisher(Twist, "/vtr/command", RELIABLE_QOS)
    sent = {"n": 0, "warm": 0}

    def send(numbered: bool) -> None:
        """One message: warm-up ones carry -1, the counted ones 0, 1, 2, ..."""
        msg = Twist()
        msg.linear.x = float(sent["n"]) if numbered else -1.0
        pub.publish(msg)
        sent["n" if numbered else "warm"] += 1
        probe.spin_for(0.05)    # 20 Hz: the recorder's depth-10 queue rides out a 0.5 s stall

    def count() -> int:
        return on_disk(bag).get("/vtr/command", (0, None))[0]

    def until(predicate, numbered: bool) -> bool:
        """Keep sending until ``predicate()`` or DEADLINE_S (False)."""
        return probe.spin_until(lambda: bool(predicate() or send(numbered)), DEADLINE_S)

    try:
        assert probe.spin_until(lambda: pub.get_subscription_count() >= 1, timeout=DEADLINE_S), rec.log()
        # Matched both ways (the recorder has received from this publisher) before counting: a
        # warm-up message in a checkpoint proves it, where a sleep would only make it likely.
        assert until(lambda: count() > 0, numbered=False), (sent, rec.log())
        # Counted messages until a checkpoint holds some, then until a later one holds more:
        # the bag is checkpointed while recording, not only at the end.
        assert until(lambda: count() > sent["warm"], numbered=True), (sent, rec.log())
        first = count()
        assert until(lambda: count() > first, numbered=True), (first, sent, rec.log())
        for _ in range(10):                          # more, which the kill may catch unflushed
            send(numbered=True)
        flushed = count()                            # on disk before the kill: must survive it
        assert rec.alive(), rec.log()
        rec.proc.send_signal(signal.SIGKILL)
        rec.proc.wait(timeout=DEADLINE_S)
    finally:
        rec.stop()
        probe.close()
    assert rec.proc.returncode == -signal.SIGKILL
    with AnyReader([bag]) as reader:                 # the embedded definitions, no typestore given
        got = [int(reader.deserialize(raw, c.msgtype).linear.x) for c, _, raw in reader.messages()]
    assert len(got) >= flushed, (len(got), flushed)  # every checkpointed message survives the kill
    warm = [k for k in got if k < 0]
    assert got[:len(warm)] == warm and 0 < len(warm) <= sent["warm"]     # the warm-up first
    counted = got[len(warm):]
    assert counted == list(range(len(counted)))      # then a prefix, in order, nothing corrupt
    assert 0 < len(counted) <= sent["n"]


def test_recorder_writes_full_names_offered_qos_and_type_hashes(tmp_path):
    """In a robot namespace, as `ros2 bag record`: full names, each topic's publishers' offered QoS
    (a topic without messages too), the RIHS01 hash in every MCAP channel; and the offers make a
    `ros2 bag play`-style publisher of the latched path reach a late transient-local subscriber."""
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
    sent = {"n": 0}

    def send() -> None:
        joy_pub.publish(Joy())
        cmd_pub.publish(TwistStamped())
        sent["n"] += 1
        probe.spin_for(0.1)

    def recorded() -> bool:
        """A checkpoint holds 5 joys, a command, the latched path and the silent topic's offers."""
        disk = on_disk(bag)
        return (len(disk) == 4 and disk[f"{ns}/joy"][0] >= 5 and disk[f"{ns}/platform/cmd_vel"][0] >= 1
                and disk["/vtr/loc_path"][0] == 1 and bool(disk["/vtr/command"][1]))

    try:
        assert probe.spin_until(lambda: cmd_pub.get_subscription_count() >= 1 and joy_pub.get_subscription_count() >= 1,
                                timeout=DEADLINE_S), rec.log()
        # Keep publishing until a checkpoint shows it all (the silent topic's offers come from
        # the graph at a flush): what the recorder wrote decides, not how long the test waited.
        assert probe.spin_until(lambda: bool(recorded() or send()), DEADLINE_S), (sent, on_disk(bag), rec.log())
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
    assert 5 <= topics[f"{ns}/joy"]["message_count"] <= sent["n"]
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
    late = probe.listen(PathMsg, "/replayed_path", LATCHED_QOS)     # created after the publish: late
    try:
        assert probe.spin_until(lambda: len(late) == 1, 20.0)
        assert late[0].header.frame_id == "world"
    finally:
        probe.close()
