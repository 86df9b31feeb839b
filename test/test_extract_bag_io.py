"""Extraction's reading side on small bags written here, all in this process: which topics a bag
holds and how many messages, decoding and its errors, the bag-level errors, and extract_bag's own
bookkeeping (the bag's name, duration, damage, counts, role names).

(test_bags.py extracts through ``extract_many``, whose workers are other processes; these run the
extraction code of this process.)
"""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from ratatouille.bags.extract import (ExtractConfig, bag_topics, decoded_messages, extract_bag, read_bag,
                                      resolve_topics)
from ratatouille.bags.names import BagError, TopicNames
from ratatouille.bags.types import typestore
from ratatouille.bags.writer import BagWriter
from ratatouille.core.topics import TOPICS, TopicSpec
from test_bags import _synthetic_bag

STORE = typestore()


def T(name):
    return STORE.types[name]


def ser(msg, msgtype):
    return bytes(STORE.serialize_cdr(msg, msgtype))


def stamp(t):
    sec = int(t)
    return T("builtin_interfaces/msg/Time")(sec=sec, nanosec=int(round((t - sec) * 1e9)))


def odom(t, x, frame="world"):
    Pose, Point, Quat = T("geometry_msgs/msg/Pose"), T("geometry_msgs/msg/Point"), T("geometry_msgs/msg/Quaternion")
    PWC, TWC = T("geometry_msgs/msg/PoseWithCovariance"), T("geometry_msgs/msg/TwistWithCovariance")
    Twist, V3 = T("geometry_msgs/msg/Twist"), T("geometry_msgs/msg/Vector3")
    msg = T("nav_msgs/msg/Odometry")(
        header=T("std_msgs/msg/Header")(stamp=stamp(t), frame_id=frame), child_frame_id="base_link",
        pose=PWC(pose=Pose(position=Point(x=x, y=0.0, z=0.0), orientation=Quat(x=0.0, y=0.0, z=0.0, w=1.0)),
                 covariance=np.zeros(36)),
        twist=TWC(twist=Twist(linear=V3(x=0.0, y=0.0, z=0.0), angular=V3(x=0.0, y=0.0, z=0.0)),
                  covariance=np.zeros(36)))
    return ser(msg, "nav_msgs/msg/Odometry")


@pytest.fixture(scope="module")
def bag(tmp_path_factory):
    path = tmp_path_factory.mktemp("bags") / "syn"
    inputs, _ = _synthetic_bag(path)
    return path, inputs


def test_bag_topics_counts_every_message_by_its_stored_name(bag):
    path, inputs = bag
    got = bag_topics(path)
    assert {t: v for t, v in got.items() if v[1]} == {
        "/vtr/loc_path": ("nav_msgs/msg/Path", 1),
        "/vtr/odometry": ("nav_msgs/msg/Odometry", len(inputs["pose"])),
        "/ratatouille/tracks": ("ratatouille_msgs/msg/TrackedHumanArray", len(inputs["tracks"])),
        "platform/cmd_vel": ("geometry_msgs/msg/TwistStamped", len(inputs["cmd"])),
        "/ratatouille/mux/status": ("ratatouille_msgs/msg/MuxStatus", len(inputs["cmd"]))}
    assert all(isinstance(v[0], str) and v[1] == 0 for t, v in got.items() if not v[1])   # declared, no message


def test_read_bag_reports_each_topic_under_the_name_asked_for(bag):
    path, inputs = bag
    msgs, scan = read_bag(path, {"vtr/odometry": "pose", "/vtr/loc_path": "path"})   # slash or not
    assert {m[1] for m in msgs} == {"pose", "path"}
    assert [m[0] for m in msgs] == sorted(m[0] for m in msgs)                        # bag order
    assert sum(m[1] == "pose" for m in msgs) == len(inputs["pose"])
    t, name, msgtype, raw, msg = next(m for m in msgs if m[1] == "pose")
    assert msgtype == "nav_msgs/msg/Odometry" and t == pytest.approx(inputs["pose"][0][0])
    assert msg.pose.pose.position.x == pytest.approx(inputs["pose"][0][2][0]) and isinstance(raw, (bytes, memoryview))
    as_listed, _ = read_bag(path, ["vtr/odometry"])
    assert {m[1] for m in as_listed} == {"vtr/odometry"}
    assert [m[:3] for m in decoded_messages(path, ["/vtr/odometry"])] == [
        (m[0], "/vtr/odometry", m[2]) for m in as_listed]


def test_an_undecodable_message_is_an_error_naming_the_bag_the_topic_and_the_time(tmp_path):
    path = tmp_path / "bad"
    with BagWriter(path, TOPICS, flush_period=1e9) as w:
        w.write("/vtr/odometry", 1_500_000_000, odom(1.5, 0.0))
        w.write("/vtr/odometry", 2_250_000_000, b"\x00\x01\x00\x00garbage")
    with pytest.raises(BagError) as e:
        read_bag(path, ["/vtr/odometry"])
    msg = str(e.value)
    assert msg.startswith(f"{path}: message on /vtr/odometry at 2.250 s does not decode as nav_msgs/msg/Odometry (")
    assert msg.endswith(")") and "Error" in msg.split("(", 1)[1]


def test_bag_level_errors_name_the_bag_and_why(bag, tmp_path):
    missing = tmp_path / "missing"
    with pytest.raises(BagError, match=f"^{missing}: cannot read the bag: no such bag$"):
        bag_topics(missing)
    odd = tmp_path / "odd"
    shutil.copytree(bag[0], odd)
    (odd / "syn_0.mcap").unlink()
    (odd / "syn_0.mcap").mkdir()                             # unreadable as a file: the OS says why
    with pytest.raises(BagError) as e:
        bag_topics(odd)
    assert str(e.value).startswith(f"{odd}: cannot read the bag: IsADirectoryError: ")
    empty = tmp_path / "empty"
    with BagWriter(empty, TOPICS, flush_period=1e9):
        pass
    with pytest.raises(BagError, match=rf"^{empty}: cannot read the bag: no intact chunk \(no chunks\)$"):
        bag_topics(empty)


def test_a_bag_with_nothing_intact_names_what_was_lost(bag, tmp_path):
    path, _ = bag
    trunc = tmp_path / "trunc"
    shutil.copytree(path, trunc)
    f = trunc / "syn_0.mcap"
    f.write_bytes(f.read_bytes()[: f.stat().st_size // 2])
    with pytest.raises(BagError) as e:
        bag_topics(trunc)
    msg = str(e.value)
    assert msg.startswith(f"{trunc}: cannot read the bag: no intact chunk (") and "truncated" in msg
    assert "no chunks" not in msg


def test_extract_bag_bookkeeping(bag, tmp_path):
    path, inputs = bag
    res = extract_bag(path)
    first = 0.01                                             # the path, first in the bag
    last = max(max(p[0] for p in inputs["pose"]), max(c[0] for c in inputs["cmd"]),
               max(t[0] for t in inputs["tracks"]))
    assert res.bag == str(path) and res.duration == pytest.approx(last - first)
    assert res.damage == [] and res.out_of_order == 0 and res.skipped == {}
    assert res.ticks == len(np.arange(inputs["pose"][0][0], last + 1e-9, 0.25))
    assert res.samples == sum(len(e.states) for e in res.episodes) > 30
    # A destroyed summary and footer: every chunk is still read, and the loss is reported.
    damaged = tmp_path / "damaged"
    shutil.copytree(path, damaged)
    g = damaged / "syn_0.mcap"
    data = bytearray(g.read_bytes())
    data[-300:] = bytes(np.random.default_rng(1).integers(0, 256, 300, dtype=np.uint8))
    g.write_bytes(bytes(data))
    hurt = extract_bag(damaged)
    assert hurt.damage and hurt.samples == res.samples and hurt.bag == str(damaged)


def test_extract_bag_counts_out_of_order_and_foreign_frames(tmp_path):
    path = tmp_path / "ooo"
    inputs, _ = _synthetic_bag(path)
    extra = tmp_path / "ooo2"
    # The same drive, plus one pose stamped in the past and one in another frame (both received late).
    with BagWriter(extra, TOPICS, flush_period=1e9) as w:
        from ratatouille.bags.extract import read_bag as rb
        msgs, _ = rb(path, [s.name for s in TOPICS])
        for t, topic, _, raw, _ in msgs:
            w.write(topic, int(round(t * 1e9)), bytes(raw))
        w.write("/vtr/odometry", int(4.0e9), odom(1.0, 0.4))
        w.write("/vtr/odometry", int(4.01e9), odom(4.01, 1.6, frame="odom"))
    res = extract_bag(extra)
    assert res.out_of_order == 1 and res.skipped == {"pose_frame": 1}


def test_extract_bag_reads_the_roles_by_the_names_it_is_given(bag, tmp_path):
    path, inputs = bag
    renamed = tmp_path / "renamed"
    msgs, _ = read_bag(path, [s.name for s in TOPICS])
    specs = list(TOPICS) + [TopicSpec("/robot_odom", "nav_msgs/msg/Odometry", "sensor", "renamed pose")]
    with BagWriter(renamed, specs, flush_period=1e9) as w:
        for t, topic, _, raw, _ in msgs:
            w.write("/robot_odom" if topic == "/vtr/odometry" else topic, int(round(t * 1e9)), bytes(raw))
    with pytest.raises(BagError, match=f"^{renamed}: .*pose"):
        resolve_topics(renamed)                              # the default name has no messages here
    names = TopicNames(topics={"pose": "/robot_odom"})
    assert resolve_topics(renamed, names=names).topics["pose"] == "/robot_odom"
    res = extract_bag(renamed, names=names)
    assert res.samples == extract_bag(path).samples


def test_resolve_topics_requires_tracks_only_when_the_assembler_does(bag, tmp_path):
    path, _ = bag
    no_tracks = tmp_path / "no_tracks"
    msgs, _ = read_bag(path, [s.name for s in TOPICS])
    with BagWriter(no_tracks, TOPICS, flush_period=1e9) as w:
        for t, topic, _, raw, _ in msgs:
            if topic != "/ratatouille/tracks":
                w.write(topic, int(round(t * 1e9)), bytes(raw))
    with pytest.raises(BagError, match=f"^{no_tracks}: .*tracks"):
        resolve_topics(no_tracks)
    from ratatouille.core.state_assembly import AssemblerConfig
    relaxed = ExtractConfig(assembler=AssemblerConfig(require_tracks=False))
    assert resolve_topics(no_tracks, relaxed).topics["pose"] == "/vtr/odometry"


# ---------------------------------------------------------------- drives with a timing of their own
def drive_bag(path, seconds=8.0, keep_pose=lambda k: True, keep_cmd=lambda t: True, ns=0):
    """A drive along a straight path, pose 20 Hz (received 3 ms after its stamp), executed command and
    mux status 20 Hz (2 ms), tracks 10 Hz; ``ns`` nanoseconds added to every stamp (a real clock)."""
    Path_, PoseStamped = T("nav_msgs/msg/Path"), T("geometry_msgs/msg/PoseStamped")
    Pose, Point, Quat = T("geometry_msgs/msg/Pose"), T("geometry_msgs/msg/Point"), T("geometry_msgs/msg/Quaternion")
    Twist, V3 = T("geometry_msgs/msg/Twist"), T("geometry_msgs/msg/Vector3")
    TS, Status = T("geometry_msgs/msg/TwistStamped"), T("ratatouille_msgs/msg/MuxStatus")
    TH, THA = T("ratatouille_msgs/msg/TrackedHuman"), T("ratatouille_msgs/msg/TrackedHumanArray")
    Header = T("std_msgs/msg/Header")

    def hdr(t, frame):
        sec = int(t)
        return Header(stamp=T("builtin_interfaces/msg/Time")(sec=sec, nanosec=int(round((t - sec) * 1e9)) + ns),
                      frame_id=frame)

    pts = [PoseStamped(header=hdr(0.0, "world"), pose=Pose(position=Point(x=0.2 * i, y=0.0, z=0.0),
                                                            orientation=Quat(x=0.0, y=0.0, z=0.0, w=1.0)))
           for i in range(80)]
    with BagWriter(path, TOPICS, flush_period=1e9) as w:
        w.write("/vtr/loc_path", int(0.01e9), ser(Path_(header=hdr(0.0, "world"), poses=pts), "nav_msgs/msg/Path"))
        for k in range(1, int(seconds / 0.05)):
            t = round(0.05 * k, 2)
            rt = int(round(t * 1e9)) + ns
            if keep_pose(k):
                w.write("/vtr/odometry", rt + 3_000_000, odom_ns(t, 0.4 * t, ns))
            if keep_cmd(t):
                tw = Twist(linear=V3(x=0.5, y=0.0, z=0.0), angular=V3(x=0.0, y=0.0, z=0.1))
                w.write("platform/cmd_vel", rt + 2_000_000,
                        ser(TS(header=hdr(t, "base_link"), twist=tw), "geometry_msgs/msg/TwistStamped"))
                w.write("/ratatouille/mux/status", rt + 2_000_000, ser(Status(
                    header=hdr(t, "base_link"), active_source="autonomous", expert_override=False, estop=False,
                    reason="", command=tw), "ratatouille_msgs/msg/MuxStatus"))
            if k % 2 == 0:
                w.write("/ratatouille/tracks", rt + 4_000_000, ser(THA(header=hdr(t, "world"), humans=[
                    TH(id=7, position=Point(x=0.4 * t + 3.0, y=1.0, z=0.0), velocity=V3(x=0.0, y=0.0, z=0.0),
                       age=1.0)]), "ratatouille_msgs/msg/TrackedHumanArray"))
    return path


def odom_ns(t, x, ns):
    Pose, Point, Quat = T("geometry_msgs/msg/Pose"), T("geometry_msgs/msg/Point"), T("geometry_msgs/msg/Quaternion")
    PWC, TWC = T("geometry_msgs/msg/PoseWithCovariance"), T("geometry_msgs/msg/TwistWithCovariance")
    Twist, V3 = T("geometry_msgs/msg/Twist"), T("geometry_msgs/msg/Vector3")
    sec = int(t)
    st = T("builtin_interfaces/msg/Time")(sec=sec, nanosec=int(round((t - sec) * 1e9)) + ns)
    msg = T("nav_msgs/msg/Odometry")(
        header=T("std_msgs/msg/Header")(stamp=st, frame_id="world"), child_frame_id="base_link",
        pose=PWC(pose=Pose(position=Point(x=x, y=0.0, z=0.0), orientation=Quat(x=0.0, y=0.0, z=0.0, w=1.0)),
                 covariance=np.zeros(36)),
        twist=TWC(twist=Twist(linear=V3(x=0.0, y=0.0, z=0.0), angular=V3(x=0.0, y=0.0, z=0.0)),
                  covariance=np.zeros(36)))
    return ser(msg, "nav_msgs/msg/Odometry")


def test_states_are_counted_per_tick(tmp_path):
    # The first tick (at the first pose, 0.053 s) comes before the first tracks message (0.104 s): no
    # state there (tracks are required); every later tick has fresh inputs.
    res = extract_bag(drive_bag(tmp_path / "d"))
    assert res.ticks == len(np.arange(0.053, 7.954 + 1e-9, 0.25)) and res.states == res.ticks - 1


def test_an_arrival_just_after_a_tick_counts_for_the_next_one(tmp_path):
    # Only the poses received in the tie window after each tick (ticks run every 0.25 s from the first
    # pose, 0.053 s, and the poses kept arrive exactly then): each reaches the node after its tick,
    # so the next tick uses it. Dropping such arrivals would leave every tick without a pose.
    res = extract_bag(drive_bag(tmp_path / "d", keep_pose=lambda k: k % 5 == 1))
    assert res.states == res.ticks - 1 and res.samples > 20


def test_a_gap_in_executed_commands_splits_the_episode(tmp_path):
    whole = extract_bag(drive_bag(tmp_path / "whole"))
    # 1 s without a command (twice the command timeout) in the middle of the drive.
    cut = extract_bag(drive_bag(tmp_path / "cut", keep_cmd=lambda t: not 3.0 <= t < 4.0))
    assert len(whole.episodes) == 1 and len(cut.episodes) == 2
    assert cut.samples < whole.samples


def test_status_and_ticks_are_matched_to_the_nanosecond(tmp_path):
    res = extract_bag(drive_bag(tmp_path / "ns", ns=123))
    assert res.samples == extract_bag(drive_bag(tmp_path / "plain")).samples > 20
