"""Bags without ROS: the rosbags-based writer (checkpoints, splits, SIGKILL, full disk),
extraction (round trip, the state node's own bag, broken bags) and the expert joystick."""

from __future__ import annotations

import shutil
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from rosbags.highlevel import AnyReader

from ratatouille.bags.cli import extract_many, summary_lines
from ratatouille.sim.expert_joy import joy_for_command, joy_released
from ratatouille.bags.extract import ExtractConfig, extract_bag
from ratatouille.core.sources import SOURCE_EXPERT, SOURCE_MPC
from ratatouille.core.topics import TOPICS
from ratatouille.bags.types import MSG_DIR, typestore
from ratatouille.bags.writer import BagWriter
from ratatouille.runtime.mux import JoyMapping, MuxConfig, OverrideMux
from ratatouille.core.state_assembly import AssemblerConfig, StateAssembler

ROOT = Path(__file__).resolve().parents[1]
DATA_BAG = ROOT / "test" / "data" / "collect_session"
STORE = typestore()


def ser(msg, msgtype):
    return bytes(STORE.serialize_cdr(msg, msgtype))


def T(name):
    return STORE.types[name]


def stamp(t):
    sec = int(t)
    return T("builtin_interfaces/msg/Time")(sec=sec, nanosec=int(round((t - sec) * 1e9)))


def header(t, frame):
    return T("std_msgs/msg/Header")(stamp=stamp(t), frame_id=frame)


def bool_msg(i):
    return ser(T("std_msgs/msg/Bool")(data=bool(i % 2)), "std_msgs/msg/Bool")


def read_all(bag):
    with AnyReader([Path(bag)]) as reader:          # embedded definitions only: no typestore given
        return list(reader.connections), [(c.topic, t, reader.deserialize(raw, c.msgtype))
                                          for c, t, raw in reader.messages()]


def test_bag_opens_with_anyreader_with_embedded_definitions(tmp_path):
    with BagWriter(tmp_path / "b", TOPICS, flush_period=1e9) as w:
        status = T("ratatouille_msgs/msg/MuxStatus")(
            header=header(1.5, "base_link"), active_source="joystick", expert_override=True, estop=False,
            reason="deadman held", command=T("geometry_msgs/msg/Twist")(
                linear=T("geometry_msgs/msg/Vector3")(x=0.4, y=0.0, z=0.0),
                angular=T("geometry_msgs/msg/Vector3")(x=0.0, y=0.0, z=-0.2)))
        w.write("/ratatouille/mux/status", 1_500_000_000, ser(status, "ratatouille_msgs/msg/MuxStatus"))
    meta = (tmp_path / "b" / "metadata.yaml").read_text()
    assert "storage_identifier: mcap" in meta and "b_0.mcap" in meta and "version: 9" in meta
    conns, msgs = read_all(tmp_path / "b")
    conn = next(c for c in conns if c.topic == "/ratatouille/mux/status")
    assert conn.msgtype == "ratatouille_msgs/msg/MuxStatus"
    own = (MSG_DIR / "MuxStatus.msg").read_text()
    for line in own.splitlines():            # every field of msg_defs/ is in the embedded text
        field = line.split("#")[0].strip()
        if field:
            assert field in conn.msgdef.data
    assert "MSG: geometry_msgs/Twist" in conn.msgdef.data
    (topic, t, m), = msgs
    assert (topic, t, m.active_source, m.expert_override) == ("/ratatouille/mux/status", 1_500_000_000,
                                                                 "joystick", True)
    assert m.command.linear.x == pytest.approx(0.4) and m.command.angular.z == pytest.approx(-0.2)


def test_split_by_duration_and_size(tmp_path):
    with BagWriter(tmp_path / "d", TOPICS, split_duration=2.0, flush_period=1e9) as w:
        for i in range(50):                              # 5 s of messages at 10 Hz
            w.write("/ratatouille/estop", 1_000_000_000 + i * 100_000_000, bool_msg(i))
    files = sorted(p.name for p in (tmp_path / "d").glob("*.mcap"))
    assert files == ["d_0.mcap", "d_1.mcap", "d_2.mcap"]
    _, msgs = read_all(tmp_path / "d")
    assert [m.data for _, _, m in msgs] == [bool(i % 2) for i in range(50)]

    big = ser(T("std_msgs/msg/String")(data="x" * 20_000), "std_msgs/msg/String")
    from ratatouille.core.topics import topic_spec
    with BagWriter(tmp_path / "s", [topic_spec("/text", "std_msgs/msg/String")], split_size=100_000,
                   flush_period=1e9) as w:
        for i in range(20):
            w.write("/text", 1_000_000_000 + i, big)
    assert len(list((tmp_path / "s").glob("*.mcap"))) >= 3
    assert all(p.stat().st_size < 200_000 for p in (tmp_path / "s").glob("*.mcap"))
    _, msgs = read_all(tmp_path / "s")
    assert len(msgs) == 20


WRITER_SCRIPT = textwrap.dedent("""
    import sys, time, resource, signal
    from ratatouille.bags.writer import BagWriter, BagWriteError
    from ratatouille.core.topics import topic_spec
    from ratatouille.bags.types import typestore
    store = typestore()
    limit = int(sys.argv[2])
    if limit:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)     # EFBIG instead of a signal, as a full disk
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    w = BagWriter(sys.argv[1], [topic_spec("/text", "std_msgs/msg/String")], flush_period=0.2)
    i = 0
    try:
        while True:
            w.write("/text", 1_000_000_000 + i * 10_000_000,
                    bytes(store.serialize_cdr(store.types["std_msgs/msg/String"](data=f"{i:08d}" + "y" * 200),
                                              "std_msgs/msg/String")))
            print(i, time.monotonic(), flush=True)
            i += 1
            time.sleep(0.002)
    except BagWriteError as exc:
        print("ERROR", exc.strerror, flush=True)
        w.close()
        sys.exit(3)
""")


def _run_writer(bag, limit=0):
    return subprocess.Popen([sys.executable, "-c", WRITER_SCRIPT, str(bag), str(limit)], stdout=subprocess.PIPE,
                            text=True, cwd=ROOT)


def test_sigkilled_writer_leaves_a_readable_bag(tmp_path):
    proc = _run_writer(tmp_path / "k")
    lines = []
    t_end = None
    for line in proc.stdout:                   # let it write for 3 s of its own clock
        lines.append(line.split())
        if t_end is None:
            t_end = float(lines[0][1]) + 3.0
        if float(lines[-1][1]) >= t_end:
            break
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    kill_t = float(lines[-1][1])
    _, msgs = read_all(tmp_path / "k")
    got = [int(m.data[:8]) for _, _, m in msgs]
    assert got == list(range(len(got)))        # a prefix, in order, nothing corrupt
    # Everything written more than a second before the kill is in the bag.
    older = [int(i) for i, t in lines if float(t) < kill_t - 1.0]
    assert len(got) > max(older)


def test_full_disk_stops_with_a_clear_error_and_the_bag_intact(tmp_path):
    proc = _run_writer(tmp_path / "f", limit=150_000)
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 3
    err = next(line for line in out.splitlines() if line.startswith("ERROR"))
    assert str(tmp_path / "f") in err and "intact" in err
    _, msgs = read_all(tmp_path / "f")
    got = [int(m.data[:8]) for _, _, m in msgs]
    assert len(got) > 50 and got == list(range(len(got)))


# ---------------------------------------------------------------- extraction
def _synthetic_bag(path, n_ticks=40, dt=0.25):
    """A recorded drive along a straight path: pose 20 Hz, tracks 10 Hz, mux 20 Hz (expert after 5 s)."""
    rng = np.random.default_rng(0)
    Odometry, Path_ = T("nav_msgs/msg/Odometry"), T("nav_msgs/msg/Path")
    Pose, PoseStamped = T("geometry_msgs/msg/Pose"), T("geometry_msgs/msg/PoseStamped")
    Point, Quat = T("geometry_msgs/msg/Point"), T("geometry_msgs/msg/Quaternion")
    PWC, TWC = T("geometry_msgs/msg/PoseWithCovariance"), T("geometry_msgs/msg/TwistWithCovariance")
    Twist, V3 = T("geometry_msgs/msg/Twist"), T("geometry_msgs/msg/Vector3")
    TS, Status = T("geometry_msgs/msg/TwistStamped"), T("ratatouille_msgs/msg/MuxStatus")
    TH, THA = T("ratatouille_msgs/msg/TrackedHuman"), T("ratatouille_msgs/msg/TrackedHumanArray")
    msgs = []
    pts = [PoseStamped(header=header(0.0, "world"), pose=Pose(position=Point(x=0.2 * i, y=0.0, z=0.0),
                                                               orientation=Quat(x=0.0, y=0.0, z=0.0, w=1.0)))
           for i in range(60)]
    msgs.append((0.01, "/vtr/loc_path", ser(Path_(header=header(0.0, "world"), poses=pts), "nav_msgs/msg/Path")))
    inputs = {"pose": [], "tracks": [], "cmd": []}
    for k in range(1, int(n_ticks * dt / 0.05)):
        t = round(0.05 * k, 2)
        x, y = 0.4 * t, 0.1 * np.sin(t)
        odo = Odometry(header=header(t, "world"), child_frame_id="base_link",
                       pose=PWC(pose=Pose(position=Point(x=x, y=y, z=0.0), orientation=Quat(x=0.0, y=0.0, z=0.0, w=1.0)),
                                covariance=np.zeros(36)),
                       twist=TWC(twist=Twist(linear=V3(x=0.0, y=0.0, z=0.0), angular=V3(x=0.0, y=0.0, z=0.0)),
                                 covariance=np.zeros(36)))
        msgs.append((t + 0.003, "/vtr/odometry", ser(odo, "nav_msgs/msg/Odometry")))
        inputs["pose"].append((t + 0.003, t, (x, y, 0.0)))
        v, w_ = 0.4 + 0.01 * k % 0.3, float(rng.uniform(-0.3, 0.3))
        expert = t >= 5.0
        tw = Twist(linear=V3(x=v, y=0.0, z=0.0), angular=V3(x=0.0, y=0.0, z=w_))
        msgs.append((t + 0.002, "platform/cmd_vel", ser(TS(header=header(t, "base_link"), twist=tw),
                                                        "geometry_msgs/msg/TwistStamped")))
        msgs.append((t + 0.002, "/ratatouille/mux/status", ser(Status(
            header=header(t, "base_link"), active_source="joystick" if expert else "autonomous",
            expert_override=expert, estop=False, reason="", command=tw), "ratatouille_msgs/msg/MuxStatus")))
        inputs["cmd"].append((t + 0.002, v, w_, SOURCE_EXPERT if expert else SOURCE_MPC))
        if k % 2 == 0:
            humans = {7: (3.0 - 0.1 * t, 1.0), 9: (5.0, -1.0 + 0.05 * t)}
            msgs.append((t + 0.004, "/ratatouille/tracks", ser(THA(header=header(t, "world"), humans=[
                TH(id=i, position=Point(x=p[0], y=p[1], z=0.0), velocity=V3(x=0.0, y=0.0, z=0.0), age=1.0)
                for i, p in humans.items()]), "ratatouille_msgs/msg/TrackedHumanArray")))
            inputs["tracks"].append((t + 0.004, t, humans))
    # Written out of order on purpose: the bag stores them in time order anyway.
    order = rng.permutation(len(msgs))
    with BagWriter(path, TOPICS, flush_period=1e9) as w:
        for i in order:
            t, topic, data = msgs[i]
            w.write(topic, int(round(t * 1e9)), data)
    return inputs, pts


def test_record_extract_round_trip(tmp_path):
    inputs, pts = _synthetic_bag(tmp_path / "syn")
    res = extract_bag(tmp_path / "syn")
    assert not res.error and res.recorded_states == 0
    (ep,) = res.episodes
    # Reference: the assembler fed the same inputs, ticking every 0.25 s from the first pose.
    from ratatouille.core.paths import PathPolyline
    asm = StateAssembler(ExtractConfig().assembler)
    asm.set_path(PathPolyline(np.array([[p.pose.position.x, p.pose.position.y] for p in pts])))
    # In receipt order; poses and tracks timed by their stamps, commands by receipt.
    events = sorted([(rt, "pose", (t, v)) for rt, t, v in inputs["pose"]]
                    + [(rt, "tracks", (t, v)) for rt, t, v in inputs["tracks"]]
                    + [(c[0], "cmd", c) for c in inputs["cmd"]], key=lambda e: e[0])
    t0 = inputs["pose"][0][0]
    ticks = t0 + 0.25 * np.arange(int((events[-1][0] - t0) / 0.25) + 1)
    states, cmd_at, i = {}, {}, 0
    last_cmd = None
    for t in ticks:
        while i < len(events) and events[i][0] < t - 1e-6:
            _, kind, v = events[i]
            if kind == "pose":
                asm.update_pose(*v)
            elif kind == "tracks":
                asm.update_tracks(*v)
            else:
                asm.update_command(v[0], v[1], v[2])
                last_cmd = v
            i += 1
        a = asm.assemble(float(t))
        states[round(float(t), 6)] = a.state
        cmd_at[round(float(t), 6)] = last_cmd
    assert len(ep.states) >= 30
    from ratatouille.bags.extract import states_equal
    for s, a, src, t in zip(ep.states, ep.actions, ep.sources, ep.times):
        ref = states[round(float(t), 6)]
        assert states_equal(s, ref)
        nxt = cmd_at[round(float(t) + 0.25, 6)]            # the command in force at the next tick
        assert tuple(a) == pytest.approx((nxt[1], nxt[2]))
        assert src == nxt[3]
    assert set(ep.sources.tolist()) == {SOURCE_MPC, SOURCE_EXPERT}
    assert ep.states[-1].num_humans == 2


@pytest.mark.skipif(not DATA_BAG.exists(), reason="test/data bag missing")
def test_state_node_bag_extracts_to_its_published_states():
    # The CI bag's state node took tracks as received (it predates predict_tracks_to_tick), so
    # its states are rebuilt with prediction off, as `ratatouille extract --no-predict-tracks`.
    unpredicted = ExtractConfig(assembler=AssemblerConfig(predict_tracks_to_tick=False))
    res = extract_bag(DATA_BAG, unpredicted)
    # The recorder joined the DDS graph a little after the state node: the first states' histories
    # reach before the bag's first messages, so they are not compared (at most the 10-step history
    # plus a timeout: 2.75 s of states). Every later published state is rebuilt exactly.
    assert 0 < res.unverifiable_states <= 12
    assert res.recorded_states >= 90
    assert res.matched_states == res.recorded_states
    # By hand: a state is verifiable from the latest first message of the inputs plus its 9 ticks of
    # history and the longest timeout; every published state falls on a tick.
    from ratatouille.bags.extract import read_inputs, resolve_topics
    from ratatouille.core.messages import stamp_seconds
    cfg = unpredicted.with_topics(resolve_topics(DATA_BAG, unpredicted))
    data = read_inputs(DATA_BAG, cfg)
    a = cfg.assembler
    start = max(data[t][0][0] for t in (cfg.pose_topic, cfg.tracks_topic, cfg.command_topic, cfg.path_topic))
    verifiable = start + (a.state.history_steps - 1) * a.state.dt + max(a.pose_timeout, a.tracks_timeout,
                                                                         a.command_timeout)
    stamps = [stamp_seconds(m.header.stamp) for _, m in data[cfg.state_topic]]
    assert res.unverifiable_states == sum(s < verifiable for s in stamps)
    assert res.recorded_states == sum(s >= verifiable for s in stamps)
    # A few of them needed another arrival order of the messages within the tie window than the default.
    assert res.disambiguated == 3
    assert res.samples >= 30 and 0 < res.expert_samples < res.samples
    # The default (today's state node) moves the humans to each tick and nothing else: the same
    # samples, actions and robot, path and command histories; humans moved by at most their
    # speed times their age (the simulator's people walk under 1.5 m/s, tracks under 0.15 s old).
    now = extract_bag(DATA_BAG)
    assert now.samples == res.samples and now.recorded_states == res.recorded_states
    assert now.matched_states < now.recorded_states       # the bag's node did not predict: states with people differ
    moved = []
    for a, b in zip(res.episodes, now.episodes):
        np.testing.assert_array_equal(a.times, b.times)
        np.testing.assert_array_equal(a.actions, b.actions)
        for x, y in zip(a.states, b.states):
            for f in ("path", "robot_history", "command_history", "human_len"):
                np.testing.assert_array_equal(getattr(x, f), getattr(y, f))
            if x.num_humans:
                moved.append(float(np.abs(x.humans - y.humans).max()))
    assert moved and 0.0 < max(moved) < 1.5 * 0.15


def test_broken_bags_error_naming_the_file_and_the_rest_goes_on(tmp_path):
    _synthetic_bag(tmp_path / "good")
    trunc = tmp_path / "trunc"
    shutil.copytree(tmp_path / "good", trunc)
    f = trunc / "good_0.mcap"
    f.write_bytes(f.read_bytes()[: f.stat().st_size // 2])
    garbage = tmp_path / "garbage"
    shutil.copytree(tmp_path / "good", garbage)
    g = garbage / "good_0.mcap"
    data = bytearray(g.read_bytes())
    data[-300:] = bytes(np.random.default_rng(1).integers(0, 256, 300, dtype=np.uint8))   # summary + footer
    g.write_bytes(bytes(data))
    badmeta = tmp_path / "badmeta"
    shutil.copytree(tmp_path / "good", badmeta)
    (badmeta / "metadata.yaml").write_text("rosbag2_bagfile_information: {version: [")
    nometa = tmp_path / "nometa"
    shutil.copytree(tmp_path / "good", nometa)
    (nometa / "metadata.yaml").unlink()
    results = extract_many([trunc, garbage, tmp_path / "good", nometa, tmp_path / "missing", badmeta], workers=2)
    errors = [r.error for r in results]
    # The synthetic bag is one chunk: cut in half nothing is intact, and the loss is named.
    assert str(trunc) in errors[0] and "no intact chunk" in errors[0] and "truncated" in errors[0]
    # A destroyed summary and footer lose nothing: the chunks are read sequentially.
    assert errors[1] == "" and results[1].samples == results[2].samples and results[1].damage
    assert errors[2] == "" and results[2].samples > 30 and not results[2].damage
    assert str(nometa) in errors[3] and "metadata" in errors[3]
    assert str(tmp_path / "missing") in errors[4]
    assert str(badmeta) in errors[5] and "YAML" in errors[5]
    lines, summary = summary_lines(results)
    assert summary["failed"] == 4 and summary["samples"] == 2 * results[2].samples
    assert sum(line.startswith("ERROR") for line in lines) == 4


def test_expert_joystick_inverts_the_mux_mapping():
    mapping = JoyMapping()
    mux = OverrideMux(MuxConfig(joy=mapping))
    for i, (v, w) in enumerate([(0.3, -0.2), (0.9, 0.5), (0.02, -1.0), (0.5, 1.0)]):
        axes, buttons = joy_for_command(v, w, mapping)
        assert buttons[mapping.enable_button] == 1
        mux.joy(axes, buttons, 1.0 + i)
        out = mux.output(1.0 + i)
        assert out.active_source == "joystick" and out.expert_override
        assert (out.v, out.omega) == pytest.approx((v, w))
    mux.joy(*joy_released(mapping), 10.0)
    mux.autonomous(0.7, 0.1, 10.0)
    assert mux.output(10.0).active_source == "autonomous"
