"""Bag replay: the ROS-free library (schedule, comparisons, the CI bag through OverrideMux), the
command's errors, and the CI replay of test/data/collect_session against the fake Jackal over DDS."""

from __future__ import annotations

import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ratatouille.bags.extract import BagError
from ratatouille.bags.replay import (COMMAND_TOPIC, MUX_INPUTS, BagMessage, autonomous_source, bag_topics,
                                     commands_of, compare_commands, compare_odometry, comparison_start,
                                     play_schedule, play_time, poses_of, read_messages)
from ratatouille.stack.replay_run import default_window
from ratatouille.bags.types import typestore
from ratatouille.runtime.mux import JoyMapping, MuxConfig, OverrideMux

ROOT = Path(__file__).resolve().parents[1]
DATA_BAG = ROOT / "test" / "data" / "collect_session"
STORE = typestore()


def T(name):
    return STORE.types[name]


def joy_msg(t_recv, stamp, axes=(0.0, 0.0), buttons=(0, 0, 0, 0, 0, 0)):
    sec = int(stamp)
    msg = T("sensor_msgs/msg/Joy")(
        header=T("std_msgs/msg/Header")(stamp=T("builtin_interfaces/msg/Time")(
            sec=sec, nanosec=int(round((stamp - sec) * 1e9))), frame_id=""),
        axes=np.asarray(axes, np.float32), buttons=np.asarray(buttons, np.int32))
    return BagMessage(t_recv, "joy", "sensor_msgs/msg/Joy", b"", msg)


def twist_msg(t_recv, v, w):
    V3 = T("geometry_msgs/msg/Vector3")
    msg = T("geometry_msgs/msg/Twist")(linear=V3(x=v, y=0.0, z=0.0), angular=V3(x=0.0, y=0.0, z=w))
    return BagMessage(t_recv, "/vtr/command", "geometry_msgs/msg/Twist", b"", msg)


# ---------------------------------------------------------------- schedule
def test_play_schedule_steps_the_clock_and_times_messages():
    msgs = [twist_msg(1.003, 0.5, 0.0), joy_msg(1.02, 1.0), joy_msg(1.5, 0.9), twist_msg(1.2, 0.6, 0.1)]
    # Stamped: at the header stamp (<= receipt); a stamp 0.6 s before receipt is no receipt estimate.
    assert play_time(msgs[1]) == pytest.approx(1.0) and play_time(msgs[1], "receipt") == pytest.approx(1.02)
    assert play_time(msgs[2]) == pytest.approx(1.5)
    assert play_time(msgs[0]) == pytest.approx(1.003)          # unstamped: receipt
    steps = play_schedule(msgs, step=0.01, lead_in=0.1)
    times = [s.time for s in steps]
    assert times == sorted(times) and len(set(times)) == len(times)
    assert times[0] == pytest.approx(0.9) and times[-1] >= 1.5
    grid = [t for t in times if abs(t * 100 - round(t * 100)) < 1e-6]
    assert len(grid) == len(times) - 1                    # 1.003 is its own step, between grid steps
    placed = {s.time: [m.time for m in s.messages] for s in steps if s.messages}
    assert placed == {1.0: [1.02], 1.003: [1.003], 1.2: [1.2], 1.5: [1.5]}
    part = play_schedule(msgs, step=0.01, start=1.1, end=1.3)
    assert [m.time for s in part for m in s.messages] == [1.2]
    with pytest.raises(ValueError, match="timing"):
        play_time(msgs[1], "wall")


def test_autonomous_source_and_comparison_start():
    assert autonomous_source({"/vtr/command": ("geometry_msgs/msg/Twist", 10),
                              "/ratatouille/policy/cmd_vel": ("geometry_msgs/msg/TwistStamped", 0)}) == \
        ("/vtr/command", False)
    assert autonomous_source({"/ratatouille/policy/cmd_vel": ("geometry_msgs/msg/TwistStamped", 3)}) == \
        ("/ratatouille/policy/cmd_vel", True)
    with pytest.raises(BagError, match="neither"):
        autonomous_source({"joy": ("sensor_msgs/msg/Joy", 5)}, "b")
    with pytest.raises(BagError, match="both"):
        autonomous_source({"/vtr/command": ("x", 1), "/ratatouille/policy/cmd_vel": ("y", 1)}, "b")
    msgs = [joy_msg(2.0, 2.0), twist_msg(1.0, 0.1, 0.0), twist_msg(3.0, 0.1, 0.0)]
    assert comparison_start(msgs, MUX_INPUTS, 0.5) == pytest.approx(2.5)


# ---------------------------------------------------------------- comparisons
def _steps(changes, t_end, period=0.05):
    """Command rows every ``period`` holding the value of the latest change."""
    rows = []
    for k in range(int(round(t_end / period)) + 1):
        t = round(k * period, 9)
        v, w = [c[1:] for c in changes if c[0] <= t + 1e-12][-1]
        rows.append((t, v, w))
    return np.array(rows)


def test_compare_commands_window_both_directions_and_exact_values():
    changes = [(0.0, 0.5, 0.0), (1.0, 0.8, -0.3), (2.0, 0.2, 0.6)]
    rec = _steps(changes, 3.0)
    same = compare_commands(rec, rec.copy(), t_from=0.2)
    assert same.ok and same.same_stamp == same.count and same.max_dv == 0 and same.max_domega == 0
    # The replay saw the change at 1.0 one timer tick late: within a 50 ms window, not at its stamp.
    late = _steps([(0.0, 0.5, 0.0), (1.05, 0.8, -0.3), (2.0, 0.2, 0.6)], 3.0)
    c = compare_commands(rec, late, t_from=0.2, window=0.05)
    assert c.ok and c.matched_share == 1.0 and c.same_stamp == c.count - 1
    assert not compare_commands(rec, late, t_from=0.2, window=0.0).ok
    # A missed override (the second command never given): recorded commands unmatched.
    missed = _steps([(0.0, 0.5, 0.0), (2.0, 0.2, 0.6)], 3.0)
    c = compare_commands(rec, missed, t_from=0.2)
    assert not c.ok and c.matched == c.count - 20 and c.max_dv == pytest.approx(0.3)
    assert c.max_domega == pytest.approx(0.3)
    # A command the session never gave, between equal ones: the replay side catches it.
    extra = np.vstack([rec, [[1.52, 0.9, 0.9]]])
    c = compare_commands(rec, extra, t_from=0.2)
    assert c.matched == c.count and c.replay_matched == c.replayed - 1 and not c.ok
    # Values are compared exactly (a rounding guard only): 1e-6 off is a different command.
    off = rec.copy()
    off[30, 1] += 1e-6
    assert not compare_commands(rec, off, t_from=0.2).ok


def _drive(t, omega_of_t, v=1.0, start=(0.0, 0.0, 0.0)):
    """Integrate a unicycle at 1 kHz and return (t, x, y, yaw) rows at ``t``."""
    fine = np.arange(0.0, t[-1] + 1e-3, 1e-3)
    x, y, th = start
    out = []
    for tk in fine:
        out.append((tk, x, y, th))
        th_mid = th + 0.5e-3 * omega_of_t(tk)
        x, y, th = x + v * 1e-3 * math.cos(th_mid), y + v * 1e-3 * math.sin(th_mid), th + 1e-3 * omega_of_t(tk)
    out = np.array(out)
    idx = np.searchsorted(out[:, 0], t - 1e-9)
    return out[idx]


def test_compare_odometry_motion_since_start_segments_and_drift():
    t = np.round(np.arange(0.0, 20.0, 0.02), 9)
    rec = _drive(t, lambda s: 0.3 * math.sin(0.5 * s))
    # The same motion in another odometry frame: no difference.
    c, s_ = math.cos(1.0), math.sin(1.0)
    moved = rec.copy()
    moved[:, 1], moved[:, 2] = 5 + c * rec[:, 1] - s_ * rec[:, 2], -2 + s_ * rec[:, 1] + c * rec[:, 2]
    moved[:, 3] = rec[:, 3] + 1.0
    same = compare_odometry(rec, moved, t_from=1.0)
    assert same.max_position_error < 1e-9 and same.max_segment_error < 1e-9 and same.max_yaw_error < 1e-9
    assert same.distance == pytest.approx(18.98, abs=1e-3)           # 1 m/s from 1.0 to 19.98 s
    # A yaw-rate step seen 30 ms late: a small heading slip that drifts along the path, while
    # every 1 s of motion stays close.
    slip = _drive(t, lambda s: 0.3 * math.sin(0.5 * s) + (1.0 if 5.03 <= s < 6.0 else 0.0))
    ref = _drive(t, lambda s: 0.3 * math.sin(0.5 * s) + (1.0 if 5.0 <= s < 6.0 else 0.0))
    c = compare_odometry(ref, slip, t_from=1.0)
    assert 0.02 < c.max_yaw_error < 0.04 and c.max_segment_error < 0.05 and c.max_position_error > 0.2
    # A wrong command for a second (another source): decimetres within that second.
    wrong = _drive(t, lambda s: 0.3 * math.sin(0.5 * s) + (0.5 if 8.0 <= s < 9.0 else 0.0))
    assert compare_odometry(rec, wrong, t_from=1.0).max_segment_error > 0.2


# ---------------------------------------------------------------- the CI bag through the mux, no ROS
def _mux_on_schedule(messages, config: MuxConfig, timing: str, period: float = 0.05) -> np.ndarray:
    """What OverrideMux commands when fed the player's schedule as the node is: at each clock
    value its timer (on the ``period`` grid) first, then every accepted input publishes."""
    mux = OverrideMux(config)
    out = []
    for step in play_schedule(messages, 0.01, timing, lead_in=0.5):
        t = step.time
        if abs(t / period - round(t / period)) < 1e-6:
            o = mux.output(t)
            out.append((t, o.v, o.omega))
        for m in step.messages:
            if m.topic == "joy":
                s = m.msg.header.stamp
                ok = mux.joy(m.msg.axes.tolist(), m.msg.buttons.tolist(), t, s.sec + 1e-9 * s.nanosec)
            elif m.topic == "/vtr/command":
                ok = mux.autonomous(m.msg.linear.x, m.msg.angular.z, t)
            else:
                continue
            if ok:
                o = mux.output(t)
                out.append((t, o.v, o.omega))
    return np.array(out)


@pytest.mark.skipif(not DATA_BAG.exists(), reason="test/data bag missing")
def test_ci_bag_inputs_through_the_mux_give_the_recorded_commands():
    timing = "stamp"
    msgs = read_messages(DATA_BAG, MUX_INPUTS + (COMMAND_TOPIC,))
    inputs = [m for m in msgs if m.topic in MUX_INPUTS]
    recorded = commands_of(msgs)
    t_from = comparison_start(inputs, MUX_INPUTS, 0.5)
    # The recorder lagged the session's mux by up to 90 ms (stamped topics): the window.
    window = default_window(msgs, t_from)
    assert window == pytest.approx(0.1)
    c = compare_commands(recorded, _mux_on_schedule(inputs, MuxConfig(), timing), t_from, window=window)
    assert c.count > 500 and c.ok, c
    assert c.max_dv == 0.0 and c.max_domega == 0.0
    # Not a tautology: a mux with another turbo scale (the expert drives in turbo) differs.
    other = MuxConfig(joy=JoyMapping(scale_linear_turbo=0.9))
    assert not compare_commands(recorded, _mux_on_schedule(inputs, other, timing), t_from, window=window).ok


# ---------------------------------------------------------------- bad input
def test_broken_bags_give_an_error_naming_the_file(tmp_path):
    with pytest.raises(BagError, match=str(tmp_path / "missing")):
        bag_topics(tmp_path / "missing")
    broken = tmp_path / "broken"
    shutil.copytree(DATA_BAG, broken)
    f = next(broken.glob("*.mcap"))
    full = f.read_bytes()
    f.write_bytes(full[: len(full) // 3])      # a third: the intact chunks are read (salvage)
    assert 0 < len(read_messages(broken, MUX_INPUTS)) < len(read_messages(DATA_BAG, MUX_INPUTS))
    f.write_bytes(full[:300])                  # inside the first chunk: nothing usable
    with pytest.raises(BagError, match=f"{broken}.*no intact chunk"):
        read_messages(broken, MUX_INPUTS)


def test_replay_command_reports_bad_bags_without_a_traceback(tmp_path):
    def run(bag):
        return subprocess.run([sys.executable, "-m", "ratatouille.cli", "replay", str(bag), "--out",
                               str(tmp_path / "out")], capture_output=True, text=True, cwd=ROOT, timeout=120)

    r = run(tmp_path / "nope")
    assert r.returncode == 1 and r.stderr.startswith(f"ERROR {tmp_path / 'nope'}: cannot read the bag")
    assert "Traceback" not in r.stderr
    # A bag with no autonomous source to play (a state-node-only recording).
    from ratatouille.core.topics import topic_spec
    from ratatouille.bags.writer import BagWriter
    with BagWriter(tmp_path / "states_only", [topic_spec("/ratatouille/estop")], flush_period=1e9) as w:
        w.write("/ratatouille/estop", 1_000_000_000,
                bytes(STORE.serialize_cdr(T("std_msgs/msg/Bool")(data=False), "std_msgs/msg/Bool")))
    r = run(tmp_path / "states_only")
    assert r.returncode == 1 and "autonomous-source topics" in r.stderr and str(tmp_path / "states_only") in r.stderr
    assert "Traceback" not in r.stderr


# ---------------------------------------------------------------- CI replay over DDS
def _replay(tmp_path, **kw):
    pytest.importorskip("rclpy")
    from ros_harness import unique_domain

    from ratatouille.stack.replay_run import replay_bag
    return replay_bag(DATA_BAG, tmp_path / "replay", domain=unique_domain(), **kw)


def _check(report, min_distance):
    c, o = report.commands, report.odometry
    assert c.ok, "\n".join(report.lines())
    assert c.max_dv == 0.0 and c.max_domega == 0.0
    assert o is not None and o.distance > min_distance
    assert report.odometry_ok, "\n".join(report.lines())
    # The replayed mux chose the recorded sources: both the MPC and the expert drove.
    statuses = read_messages(report.replay_bag, ("/ratatouille/mux/status",))
    sources = {m.msg.active_source for m in statuses if c.t_from <= m.time <= c.t_to}
    assert {"joystick", "autonomous"} <= sources
    # And the fake Jackal moved: its own odometry covers the recorded distance.
    rep = poses_of(read_messages(report.replay_bag, ("platform/odom",)))
    inside = rep[(rep[:, 0] >= c.t_from) & (rep[:, 0] <= c.t_to)]
    assert np.hypot(*np.diff(inside[:, 1:3], axis=0).T).sum() == pytest.approx(o.distance, rel=0.02)


@pytest.mark.skipif(not DATA_BAG.exists(), reason="test/data bag missing")
def test_ci_bag_replays_against_the_fake_jackal(tmp_path):
    # 8 s around the expert's first takeover (10.0 s) and hand-back (13.0 s), and its second
    # takeover (14.3 s): every mux decision of the session, in a third of its length.
    report = _replay(tmp_path, start_s=9.0, duration_s=7.0)
    _check(report, min_distance=5.0)


@pytest.mark.slow
@pytest.mark.skipif(not DATA_BAG.exists(), reason="test/data bag missing")
def test_ci_bag_replays_whole_against_the_fake_jackal(tmp_path):
    report = _replay(tmp_path)
    _check(report, min_distance=20.0)


@pytest.mark.skipif(not DATA_BAG.exists(), reason="test/data bag missing")
def test_ci_bag_at_receipt_times_adds_a_transient():
    # Why the player defaults to header stamps: at the recorder's receipt times the expert's
    # 10.00 s takeover plays 10 ms late, so the MPC command of 10.00 s holds for one clock step,
    # which the session's mux never commanded (the DDS replay at stamps meets the same when the
    # mux takes the takeover after the next clock step). Every recorded command is still given.
    msgs = read_messages(DATA_BAG, MUX_INPUTS + (COMMAND_TOPIC,))
    inputs = [m for m in msgs if m.topic in MUX_INPUTS]
    t_from = comparison_start(inputs, MUX_INPUTS, 0.5)
    replayed = _mux_on_schedule(inputs, MuxConfig(), "receipt")
    window = default_window(msgs, t_from)
    c = compare_commands(commands_of(msgs), replayed, t_from, window=window, min_duration=0.01)
    assert c.matched == c.count and c.replay_matched == c.replayed - 1
    # Held 10 ms, under one platform step: the default comparison leaves it out.
    assert compare_commands(commands_of(msgs), replayed, t_from, window=window).ok
