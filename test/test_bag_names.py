"""Bags from any recorder: roles found after normalising the leading slash and a robot namespace,
per-role overrides, missing roles named, and a `ros2 bag record`-style copy of the CI session
(full names, the Clearpath namespace, offered QoS) extracting and replaying as the original."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from ratatouille.bags.cli import extract_many
from ratatouille.bags.extract import BagError, bag_topics, extract_bag, states_equal
from ratatouille.bags.names import TopicNames, candidates, find_namespace, load_topic_file, resolve, topic_names
from ratatouille.bags.qos import TABLE_OFFERS, playback_qos
from ratatouille.bags.replay import (COMMAND_TOPIC, MUX_INPUTS, REPLAY_ROLES, bag_offers, commands_of,
                                     compare_commands, comparison_start, read_messages, resolve_replay_topics)
from ratatouille.bags.writer import BagWriter
from ratatouille.core.topics import BAG_ROLES, BY_NAME, TopicSpec
from ratatouille.runtime.mux import MuxConfig
from ratatouille.stack.replay_run import default_window

ROOT = Path(__file__).resolve().parents[1]
DATA_BAG = ROOT / "test" / "data" / "collect_session"
NS = "j100_0000"
needs_bag = pytest.mark.skipif(not DATA_BAG.exists(), reason="test/data bag missing")


# ---------------------------------------------------------------- names, without bags
def _have(*names, count=5):
    return {n: ("std_msgs/msg/Bool", count) for n in names}


def test_candidates_follow_ros_name_resolution():
    assert candidates("platform/cmd_vel", NS) == [f"/{NS}/platform/cmd_vel", "/platform/cmd_vel"]
    assert candidates("platform/cmd_vel") == ["/platform/cmd_vel"]
    assert candidates("/vtr/odometry", f"/{NS}/") == ["/vtr/odometry", f"/{NS}/vtr/odometry"]


def test_namespace_found_from_the_bag():
    rel = [n for n in BAG_ROLES.values() if not n.startswith("/")]
    assert find_namespace([f"/{NS}/platform/cmd_vel", f"/{NS}/platform/odom", "/vtr/odometry"], rel) == NS
    # Clearpath's joystick lies one level deeper: it must not pull the namespace with it.
    assert find_namespace([f"/{NS}/joy_teleop/joy", f"/{NS}/platform/cmd_vel", f"/{NS}/platform/odom"], rel) == NS
    assert find_namespace(["platform/cmd_vel", "joy", "/vtr/odometry"], rel) == ""       # the short names
    assert find_namespace(["/platform/cmd_vel", f"/{NS}/platform/cmd_vel"], rel) == ""  # a tie: no namespace
    with pytest.raises(ValueError, match="several namespaces"):
        find_namespace(["/a/platform/cmd_vel", "/b/platform/cmd_vel"], rel)


def test_resolve_normalises_slash_and_namespace_and_prefers_messages():
    roles = {"command": "platform/cmd_vel", "pose": "/vtr/odometry", "joy": "joy"}
    r = resolve("b", _have(f"/{NS}/platform/cmd_vel", "/vtr/odometry", f"/{NS}/joy"), roles)
    assert r.namespace == NS
    assert r.topics == {"command": f"/{NS}/platform/cmd_vel", "pose": "/vtr/odometry", "joy": f"/{NS}/joy"}
    assert r.rename()[f"/{NS}/platform/cmd_vel"] == "platform/cmd_vel"
    # the project's short names and ros2 bag record's full names are the same topics
    assert resolve("b", _have("platform/cmd_vel", "joy"), roles).topics["command"] == "platform/cmd_vel"
    assert resolve("b", _have("/platform/cmd_vel"), roles).topics["command"] == "/platform/cmd_vel"
    # an optional role that is absent is None; a required one is an error naming it
    assert resolve("b", _have("/platform/cmd_vel"), roles).topics["pose"] is None
    with pytest.raises(BagError) as e:
        resolve("bagname", _have("/platform/cmd_vel", "/other/thing"), roles, required=("pose", "joy"))
    msg = str(e.value)
    assert msg.startswith("bagname: missing role 'pose': no topic /vtr/odometry")
    assert "role 'joy': no topic /joy" in msg and "--topic ROLE=NAME" in msg
    assert "the bag has: /other/thing (Bool, 5), /platform/cmd_vel (Bool, 5)" in msg
    # present without messages counts as missing for a required role
    with pytest.raises(BagError, match="role 'pose': /vtr/odometry has no messages"):
        resolve("b", {"/vtr/odometry": ("nav_msgs/msg/Odometry", 0)}, roles, required=("pose",))


def test_overrides_from_the_command_line_and_a_yaml_file(tmp_path):
    f = tmp_path / "topics.yaml"
    f.write_text(yaml.safe_dump({"namespace": NS, "topics": {"joy": "joy_teleop/joy", "command": "/x/cmd"}}))
    names = topic_names(None, ["command=/y/cmd"], str(f))          # the command line wins over the file
    assert names == TopicNames(NS, {"joy": "joy_teleop/joy", "command": "/y/cmd"})
    r = resolve("b", _have(f"/{NS}/joy_teleop/joy", "/y/cmd", f"/{NS}/joy"), {"joy": "joy", "command": "c"}, names)
    assert r.topics == {"joy": f"/{NS}/joy_teleop/joy", "command": "/y/cmd"}
    assert topic_names("", [], str(f)).namespace == ""             # --namespace '' : none
    with pytest.raises(ValueError, match="unknown bag role"):
        topic_names(None, ["comand=/a"])
    with pytest.raises(ValueError, match="ROLE=NAME"):
        topic_names(None, ["command"])
    f.write_text("topics: {joy: joy}\nextra: 1\n")
    with pytest.raises(ValueError, match="holds 'namespace' and 'topics'"):
        load_topic_file(f)


def test_robot_topic_file_names_known_roles():
    names = load_topic_file(ROOT / "params/robot/jackal_j100/bag_topics.yaml")
    assert names.namespace == NS and names.topics["joy"] == "joy_teleop/joy"
    assert names.topics["estop"] == "platform/emergency_stop"


# ---------------------------------------------------------------- the ros2 bag record way
def record_style_copy(src: Path, dst: Path, namespace: str = NS, rename: dict | None = None) -> Path:
    """The session of ``src`` as ``ros2 bag record`` on the robot stores it: full names (relative
    ones under ``/namespace``), only topics that had publishers, each with its publishers' offered
    QoS; the same messages (raw CDR) at the same times."""
    from rosbags.rosbag2 import Reader

    rename = rename or {}
    with Reader(src) as reader:
        conns = [c for c in reader.connections if c.msgcount > 0]
        full = {c.topic: rename.get(c.topic, c.topic if c.topic.startswith("/") else f"/{namespace}/{c.topic}")
                for c in conns}
        specs, offers = [], {}
        for c in conns:
            qos = BY_NAME[c.topic].qos
            specs.append(TopicSpec(full[c.topic], c.msgtype, qos, ""))
            offers[full[c.topic]] = [TABLE_OFFERS[qos]]
        with BagWriter(dst, specs, flush_period=1e9, offered_qos=offers,
                       custom_data={"recorder": "ros2 bag record (test copy)"}) as w:
            for c, t, raw in reader.messages(connections=conns):
                w.write(full[c.topic], t, bytes(raw))
    return dst


@pytest.fixture(scope="module")
def record_style(tmp_path_factory):
    return record_style_copy(DATA_BAG, tmp_path_factory.mktemp("robot") / "session")


@pytest.fixture(scope="module")
def short_extraction():
    return extract_bag(DATA_BAG)


@needs_bag
def test_record_style_bag_has_full_names_and_offers(record_style):
    topics = bag_topics(record_style)
    assert f"/{NS}/platform/cmd_vel" in topics and f"/{NS}/joy" in topics and "/vtr/odometry" in topics
    assert "platform/cmd_vel" not in topics and "/ratatouille/estop" not in topics   # no publisher: not recorded
    meta = yaml.safe_load((record_style / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    offered = {t["topic_metadata"]["name"]: t["topic_metadata"]["offered_qos_profiles"]
               for t in meta["topics_with_message_count"]}
    assert offered["/vtr/loc_path"][0]["durability"] == "transient_local"
    assert offered[f"/{NS}/joy"][0]["reliability"] == "best_effort"
    # ros2 bag play's choice from those offers: the latched path is played latched
    offers = bag_offers(record_style)
    assert playback_qos(offers["/vtr/loc_path"]).latched
    assert not playback_qos(offers[f"/{NS}/platform/cmd_vel"]).latched
    assert playback_qos(bag_offers(DATA_BAG)["/vtr/loc_path"]) is None   # the old recorder wrote no offers


@needs_bag
def test_record_style_bag_extracts_the_same_samples(record_style, short_extraction):
    ref = short_extraction
    got = extract_bag(record_style)                      # the namespace found from the bag
    assert ref.samples >= 30 and got.samples == ref.samples and len(got.episodes) == len(ref.episodes)
    for a, b in zip(ref.episodes, got.episodes):
        np.testing.assert_array_equal(a.times, b.times)
        np.testing.assert_array_equal(a.actions, b.actions)
        np.testing.assert_array_equal(a.sources, b.sources)
        assert all(states_equal(x, y) for x, y in zip(a.states, b.states))
    assert (got.recorded_states, got.matched_states) == (ref.recorded_states, ref.matched_states)
    # the same with the namespace given, and through the multi-bag entry point
    named = extract_many([record_style], names=TopicNames(namespace=NS))[0]
    assert not named.error and named.samples == ref.samples


@needs_bag
def test_record_style_bag_without_its_namespace_names_the_missing_role(record_style):
    with pytest.raises(BagError) as e:
        extract_bag(record_style, names=TopicNames(namespace=""))
    msg = str(e.value)
    assert msg.startswith(f"{record_style}: missing role 'command': no topic /platform/cmd_vel")
    assert f"/{NS}/platform/cmd_vel (TwistStamped, 1470)" in msg      # the topics the bag does have
    # a robot whose executed command is elsewhere: --topic names it
    moved = record_style_copy(DATA_BAG, record_style.parent / "moved", rename={"platform/cmd_vel": "/base/cmd"})
    with pytest.raises(BagError, match="role 'command'"):
        extract_bag(moved)
    assert extract_bag(moved, names=TopicNames(topics={"command": "/base/cmd"})).samples == extract_bag(
        record_style).samples


@needs_bag
def test_extract_command_reports_missing_roles(tmp_path, record_style):
    from rosbags.rosbag2 import Reader

    no_tracks = tmp_path / "no_tracks"
    with Reader(record_style) as reader:
        conns = [c for c in reader.connections if c.topic != "/ratatouille/tracks"]
        with BagWriter(no_tracks, [TopicSpec(c.topic, c.msgtype, "reliable", "") for c in conns],
                       flush_period=1e9) as w:
            for c, t, raw in reader.messages(connections=conns):
                w.write(c.topic, t, bytes(raw))
    r = subprocess.run([sys.executable, "-m", "ratatouille.cli", "extract", str(no_tracks), str(record_style),
                        "--out", str(tmp_path / "d.npz"), "--namespace", NS], capture_output=True, text=True,
                       cwd=ROOT, timeout=300)
    assert r.returncode == 1, r.stderr                   # one bag failed
    err = [ln for ln in r.stderr.splitlines() if ln.startswith("ERROR")]
    assert len(err) == 1 and err[0].startswith(f"ERROR {no_tracks}: missing role 'tracks'"), r.stderr
    assert "Traceback" not in r.stderr
    summary = json.loads(r.stdout.strip().splitlines()[-1])
    assert summary["failed"] == 1 and summary["samples"] > 30 and (tmp_path / "d.npz").exists()


@needs_bag
def test_record_style_bag_replays_through_the_mux_like_the_original(record_style):
    # ROS-free: the renamed roles give the same mux inputs, which give the recorded commands.
    roles = resolve_replay_topics(record_style)
    assert roles.topics["joy"] == f"/{NS}/joy" and roles.topics["mpc_command"] == "/vtr/command"
    assert roles.topics["policy_command"] is None and roles.topics["estop"] is None
    assert set(roles.topics) == set(REPLAY_ROLES)
    msgs = read_messages(record_style, roles.rename())
    orig = read_messages(DATA_BAG, MUX_INPUTS + (COMMAND_TOPIC,))
    assert [(m.time, m.topic, m.raw) for m in msgs if m.topic in MUX_INPUTS + (COMMAND_TOPIC,)] == \
        [(m.time, m.topic, m.raw) for m in orig]
    from test_replay import _mux_on_schedule
    inputs = [m for m in msgs if m.topic in MUX_INPUTS]
    t_from = comparison_start(inputs, MUX_INPUTS, 0.5)
    c = compare_commands(commands_of(msgs), _mux_on_schedule(inputs, MuxConfig(), "stamp"), t_from,
                         window=default_window(msgs, t_from))
    assert c.count > 500 and c.ok, c
    with pytest.raises(BagError, match="missing role 'command'"):
        resolve_replay_topics(record_style, TopicNames(namespace=""))


@needs_bag
def test_record_style_bag_replays_against_the_fake_jackal(tmp_path, record_style):
    pytest.importorskip("rclpy")
    from ros_harness import unique_domain

    from ratatouille.stack.replay_run import replay_bag
    report = replay_bag(record_style, tmp_path / "replay", domain=unique_domain(), start_s=9.0, duration_s=7.0)
    assert report.commands.ok and report.odometry_ok, "\n".join(report.lines())
    assert report.commands.count > 100 and report.odometry.distance > 5.0
    # the replay's own recorder wrote full names
    assert "/platform/cmd_vel" in bag_topics(report.replay_bag)
