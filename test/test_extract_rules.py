"""The extraction rules one by one, on hand-built message sequences (no bag, no ROS).

Each expected result is written out by hand from the rule in docs/bags.md, so a broken rule
(no e-stop exclusion, no split on a new path, no minimum length, no out-of-order drop, no
frame filter) fails here even when every bag round trip still agrees with itself.
"""

from types import SimpleNamespace as NS

import numpy as np
import pytest

from ratatouille.bags.extract import (BagExtraction, ExtractConfig, _episodes, _events, _Replay, _tick, _ticks,
                                      _verifiable_from, agreement, states_equal)
from ratatouille.core.messages import policy_state_to_msg, tracks_of_msg
from ratatouille.core.paths import PathPolyline
from ratatouille.core.sources import SOURCE_EXPERT, SOURCE_MPC
from ratatouille.core.state_assembly import AssemblerConfig, StateAssembler
from synthetic import random_state

DT = 0.25
CFG = ExtractConfig()


def _status(source="autonomous", estop=False):
    return NS(active_source=source, estop=estop)


def _run(n, statuses=None, paths=None, states=None):
    """``n`` ticks; the command answering tick k is stamped 10 + k; per-tick status and path id."""
    rng = np.random.default_rng(0)
    ticks = DT * np.arange(n)
    statuses = statuses or [_status()] * n
    paths = paths or [1] * n
    built, status = [], {}
    for k in range(n):
        stamp = 10.0 + k
        state = random_state(rng, 1) if states is None or states[k] else None
        built.append((state, (ticks[k], 0.1 * k, -0.01 * k, stamp), paths[k]))
        status[round(stamp, 6)] = statuses[k]
    return ticks, built, status


def _lengths(episodes):
    return [len(e.states) for e in episodes]


def test_a_clean_run_is_one_episode_of_the_next_ticks_commands():
    ticks, built, status = _run(8)
    (ep,) = _episodes(ticks, built, status, CFG)
    assert len(ep.states) == 7                       # the last tick has no next command
    # Sample k is answered by the command executed at tick k + 1.
    np.testing.assert_allclose(ep.actions[:, 0], 0.1 * np.arange(1, 8))
    assert ep.sources.tolist() == [SOURCE_MPC] * 7
    np.testing.assert_allclose(ep.times, ticks[:7])


def test_estop_samples_are_excluded_and_split_the_episode():
    st = [_status()] * 12
    st = st[:6] + [_status(estop=True)] + st[7:]
    ticks, built, status = _run(12, statuses=st)
    eps = _episodes(ticks, built, status, CFG)
    # Command 6 came under e-stop: sample 5 is dropped; samples 0-4 and 6-10 remain.
    assert _lengths(eps) == [5, 5]
    assert eps[1].times[0] == ticks[6]


def test_joystick_is_expert_and_nothing_active_is_no_sample():
    st = [_status("joystick")] * 5 + [_status("none")] + [_status("autonomous")] * 6
    ticks, built, status = _run(12, statuses=st)
    eps = _episodes(ticks, built, status, CFG)
    assert _lengths(eps) == [4, 6]
    assert eps[0].sources.tolist() == [SOURCE_EXPERT] * 4 and eps[1].sources.tolist() == [SOURCE_MPC] * 6


def test_a_new_path_splits_the_episode():
    ticks, built, status = _run(12, paths=[1] * 6 + [2] * 6)
    eps = _episodes(ticks, built, status, CFG)
    assert _lengths(eps) == [5, 5]      # the tick whose next command follows the new path is cut


def test_episodes_shorter_than_the_minimum_are_dropped():
    cfg = ExtractConfig(min_episode_samples=4)
    st = [_status()] * 4 + [_status(estop=True)] + [_status()] * 8
    ticks, built, status = _run(13, statuses=st)
    # Samples 0-2 (3 < 4) are dropped; 4-11 (8) are kept.
    assert _lengths(_episodes(ticks, built, status, cfg)) == [8]
    assert _lengths(_episodes(ticks, built, status, ExtractConfig(min_episode_samples=3))) == [3, 8]


def test_a_tick_gap_and_a_missing_state_split():
    ticks, built, status = _run(12, states=[True] * 5 + [False] + [True] * 6)
    assert _lengths(_episodes(ticks, built, status, CFG)) == [5, 5]
    ticks, built, status = _run(12)
    ticks = ticks.copy()
    ticks[6:] += 1.0                                   # a 1.25 s gap before tick 6
    # Sample 5 would be answered across the gap: cut; 0-4 and 6-10 remain.
    assert _lengths(_episodes(ticks, built, status, CFG)) == [5, 5]


# ---------------------------------------------------------------- events from messages
def _stamp(t):
    return NS(sec=int(t), nanosec=int(round((t - int(t)) * 1e9)))


def _odom(t, x, frame="world"):
    return NS(header=NS(stamp=_stamp(t), frame_id=frame),
              pose=NS(pose=NS(position=NS(x=x, y=0.0, z=0.0), orientation=NS(x=0.0, y=0.0, z=0.0, w=1.0))))


def _tracks(t, frame="world", velocity=(0.0, 0.0)):
    return NS(header=NS(stamp=_stamp(t), frame_id=frame),
              humans=[NS(id=3, position=NS(x=1.0, y=2.0), velocity=NS(x=velocity[0], y=velocity[1], z=0.0))])


def _path(frame="world"):
    poses = [NS(pose=NS(position=NS(x=float(x), y=0.0))) for x in range(5)]
    return NS(header=NS(stamp=_stamp(0.0), frame_id=frame), poses=poses)


def _data(pose=(), tracks=(), path=(), command=()):
    return {CFG.pose_topic: list(pose), CFG.tracks_topic: list(tracks), CFG.path_topic: list(path),
            CFG.command_topic: list(command), CFG.status_topic: [], CFG.state_topic: []}


def test_messages_in_another_frame_are_skipped_and_counted():
    data = _data(pose=[(1.0, _odom(1.0, 0.0)), (1.1, _odom(1.1, 0.1, frame="odom"))],
                 tracks=[(1.0, _tracks(1.0, frame="base_link")), (1.2, _tracks(1.2))],
                 path=[(0.5, _path(frame="map_other")), (0.6, _path())])
    result = BagExtraction("x")
    ev = _events(data, CFG, result)
    assert result.skipped == {"path_frame": 1, "pose_frame": 1, "tracks_frame": 1}
    assert [(t, kind) for t, _, kind, _ in ev] == [(0.6, "path"), (1.0, "pose"), (1.2, "tracks")]


def test_out_of_order_poses_are_dropped_by_their_stamps():
    # Received in bag order 1.0, 1.1, 1.2 but stamped 1.0, 1.25, 1.2: the third is older.
    data = _data(pose=[(1.0, _odom(1.0, 0.0)), (1.1, _odom(1.25, 0.1)), (1.2, _odom(1.2, 0.2))])
    result = BagExtraction("x")
    ev = _events(data, CFG, result)
    assert result.out_of_order == 1
    assert [payload[0] for _, _, kind, payload in ev if kind == "pose"] == [1.0, 1.25]


def test_non_finite_inputs_are_ignored_like_the_node_does():
    node = _Replay(AssemblerConfig(require_tracks=False))
    node.apply("path", np.array([[0.0, 0.0], [5.0, 0.0]]))
    node.apply("pose", (1.0, (0.0, 0.0, 0.0)))
    node.apply("pose", (1.1, (float("nan"), 0.0, 0.0)))     # dropped: the last good pose stays
    node.apply("tracks", (1.1, {3: (float("inf"), 0.0), 4: (1.0, 1.0)}))
    got = node.asm.assemble(1.2)
    assert got.ok, got.reason
    np.testing.assert_allclose(got.inputs.robot_poses[-1], [0.0, 0.0, 0.0])
    assert list(got.inputs.human_tracks) == [4]
    # A path that is not a polyline clears it: no state, with a reason.
    node.apply("path", np.array([[0.0, 0.0]]))
    assert not node.asm.assemble(1.45).ok


@pytest.mark.parametrize("predict", [True, False])
def test_tracks_are_predicted_to_the_tick_as_the_state_node_does(predict):
    """Extraction hands a tracks message to the assembler as the state node does (header stamp,
    ``tracks_of_msg``), so with the same setting both predict it to the tick alike."""
    cfg = ExtractConfig(assembler=AssemblerConfig(predict_tracks_to_tick=predict))
    msg = _tracks(1.0, velocity=(0.5, -0.2))
    data = _data(pose=[(1.19, _odom(1.19, 0.0))], tracks=[(1.05, msg)], path=[(0.5, _path())])
    replay = _Replay(cfg.assembler)
    for _, _, kind, payload in _events(data, cfg, BagExtraction("x")):
        replay.apply(kind, payload)
    node = StateAssembler(cfg.assembler)          # the state node's calls, in its order
    node.set_path(PathPolyline(np.array([[float(x), 0.0] for x in range(5)])))
    node.update_tracks(1.0, *tracks_of_msg(msg))
    node.update_pose(1.19, (0.0, 0.0, 0.0))
    got, want = replay.asm.assemble(1.25), node.assemble(1.25)
    assert got.ok and want.ok
    assert got.state.equals(want.state, atol=0.0)
    moved = (0.5 * 0.25, -0.2 * 0.25) if predict else (0.0, 0.0)
    np.testing.assert_allclose(got.inputs.human_tracks[3][-1], [1.0 + moved[0], 2.0 + moved[1]], atol=1e-12)


def test_extraction_predicts_tracks_by_default_like_the_state_node():
    from ratatouille.bags.cli import add_subcommand
    import argparse

    assert CFG.assembler.predict_tracks_to_tick and AssemblerConfig().predict_tracks_to_tick
    parser = argparse.ArgumentParser()
    add_subcommand(parser.add_subparsers())
    assert not parser.parse_args(["extract", "b", "--out", "o.npz"]).no_predict_tracks
    assert parser.parse_args(["extract", "b", "--out", "o.npz", "--no-predict-tracks"]).no_predict_tracks


# ---------------------------------------------------------------- more rules, each by hand


def _parked(n_samples_moving=5, parked=3):
    """``parked`` leading states whose whole robot history is at the robot, then moving ones."""
    rng = np.random.default_rng(3)
    states = []
    for k in range(parked + n_samples_moving):
        s = random_state(rng, 1, history=3)
        if k < parked:
            s.robot_history[:] = 0.0
        states.append(s)
    return states


def test_leading_parked_samples_are_dropped_and_a_parked_run_is_no_episode():
    states = _parked()
    ticks, built, status = _run(len(states) + 1)
    built = [(states[k] if k < len(states) else built[k][0], built[k][1], built[k][2]) for k in range(len(built))]
    (ep,) = _episodes(ticks, built, status, CFG)
    assert len(ep.states) == 5 and ep.times[0] == ticks[3]         # the 3 parked ones went
    still = [s for s in _parked(n_samples_moving=0, parked=6)]
    ticks, built, status = _run(7)
    built = [(still[k] if k < 6 else built[k][0], built[k][1], built[k][2]) for k in range(7)]
    assert _episodes(ticks, built, status, CFG) == []
    # A history that moved 1 mm is a demonstration.
    s = random_state(np.random.default_rng(4), 0, history=2)
    s.robot_history[:] = 0.0
    s.robot_history[0, 0] = 2e-3
    ticks, built, status = _run(6)
    built = [(s, b[1], b[2]) for b in built]
    assert _lengths(_episodes(ticks, built, status, CFG)) == [5]


def test_episode_arrays_and_a_gap_of_exactly_the_limit():
    ticks, built, status = _run(6)
    (ep,) = _episodes(ticks, built, status, CFG)
    assert ep.sources.dtype == np.uint8 and ep.actions.shape == (5, 2) and ep.times.dtype == np.float64
    ticks = ticks.copy()
    ticks[3:] += 0.125                                   # a 0.375 s step: exactly 1.5 dt, not a gap
    assert _lengths(_episodes(ticks, built, status, CFG)) == [5]


def test_the_status_is_found_by_a_nanosecond_stamp():
    ticks, built, status = _run(6)
    ns = 0.123456789
    built = [(b[0], (b[1][0], b[1][1], b[1][2], b[1][3] + ns), b[2]) for b in built]
    status = {round(10.0 + k + ns, 6): _status("joystick") for k in range(6)}
    (ep,) = _episodes(ticks, built, status, CFG)
    assert ep.sources.tolist() == [SOURCE_EXPERT] * 5


def _cmd(t, v=0.3, w=0.0, stamped=True):
    twist = NS(linear=NS(x=v, y=0.0, z=0.0), angular=NS(x=0.0, y=0.0, z=w))
    return NS(header=NS(stamp=_stamp(t), frame_id="base_link"), twist=twist) if stamped else twist


def test_event_counts_order_and_commands_without_a_header():
    data = _data(pose=[(1.0, _odom(1.0, 0.0)), (1.1, _odom(1.1, 0.1, frame="odom")),
                       (1.2, _odom(1.2, 0.2, frame="odom")),
                       (1.3, _odom(1.3, 0.3)), (1.4, _odom(1.3, 0.4)),           # the same stamp again: in order
                       (1.5, _odom(1.2, 0.5)), (1.6, _odom(1.25, 0.6)),          # two older ones: dropped
                       (1.7, _odom(1.7, 0.7))],                                  # and the stream goes on
                 path=[(0.1, _path(frame="map")), (0.2, _path(frame="map")), (0.3, _path())],
                 command=[(1.05, _cmd(1.0, stamped=False)), (1.15, _cmd(1.1))])
    result = BagExtraction("x")
    ev = _events(data, CFG, result)
    assert result.skipped == {"path_frame": 2, "pose_frame": 2} and result.out_of_order == 2
    poses = [payload for _, _, kind, payload in ev if kind == "pose"]
    assert [p[0] for p in poses] == pytest.approx([1.0, 1.3, 1.3, 1.7])
    cmds = [payload for _, _, kind, payload in ev if kind == "command"]
    assert cmds[0] == (1.05, 0.3, 0.0, 1.05)                                  # no header: the receipt time
    assert cmds[1][:3] == (1.15, 0.3, 0.0) and cmds[1][3] == pytest.approx(1.1)   # else its stamp
    assert [(t, kind) for t, _, kind, _ in ev][:3] == [(0.3, "path"), (1.0, "pose"), (1.05, "command")]


def test_messages_received_at_the_same_time_keep_their_bag_order():
    data = _data(command=[(2.0, _cmd(2.0, v=0.9)), (2.0, _cmd(2.0, v=0.1))], pose=[(2.0, _odom(2.0, 0.0))],
                 path=[(2.0, _path())])
    ev = _events(data, CFG, BagExtraction("x"))
    assert [kind for _, _, kind, _ in ev] == ["path", "pose", "command", "command"]   # the path first
    assert [p[1] for _, _, kind, p in ev if kind == "command"] == [0.9, 0.1]          # the later one last


def test_each_path_message_is_a_new_path_and_a_clone_shares_it():
    node = _Replay(AssemblerConfig(require_tracks=False))
    assert node.clone().asm._path is None
    ids = [node.path_id]
    for _ in range(3):
        node.apply("path", np.array([[0.0, 0.0], [5.0, 0.0]]))         # the same path again is a new one
        ids.append(node.path_id)
    assert len(set(ids)) == 4
    node.apply("pose", (1.0, (0.0, 0.0, 0.0)))
    twin = node.clone()
    assert twin.asm is not node.asm and twin.asm._path is node.asm._path     # the path is shared, not copied
    twin.apply("pose", (1.1, (1.0, 0.0, 0.0)))
    twin.apply("command", (1.1, 0.2, 0.0, 1.1))
    assert node.asm._pose[0] == 1.0 and node.cmd is None and twin.cmd == (1.1, 0.2, 0.0, 1.1)


def test_agreement_counts_each_part_and_compares_in_float32():
    rng = np.random.default_rng(6)
    a = random_state(rng, 2, history=4)
    assert agreement(None, a) == 0 and not states_equal(None, a)
    assert agreement(a, a) == 4 and states_equal(a, a)
    import dataclasses
    tiny = dataclasses.replace(a, path=a.path.astype(np.float64) * (1 + 1e-10))   # below float32's resolution
    assert states_equal(tiny, a) and states_equal(a, tiny)
    moved = a.path.copy()
    moved[0, 0] += 0.01
    assert agreement(dataclasses.replace(a, path=moved), a) == 3
    for kw in (dict(robot_len=a.robot_len - 1), dict(command_len=a.command_len - 1),
               dict(human_len=a.human_len - 1)):
        assert agreement(dataclasses.replace(a, **kw), a) == 3, kw      # the length alone differs
    fewer = dataclasses.replace(a, humans=a.humans[:1], human_len=a.human_len[:1])
    assert agreement(fewer, a) == 3                                       # another shape is not equal


def test_the_roles_and_the_topics_of_a_config():
    cfg = ExtractConfig()
    assert cfg.roles() == {"pose": cfg.pose_topic, "tracks": cfg.tracks_topic, "path": cfg.path_topic,
                           "command": cfg.command_topic, "status": cfg.status_topic, "state": cfg.state_topic}
    assert cfg.required_roles() == ("pose", "path", "command", "status", "tracks")
    assert ExtractConfig(assembler=AssemblerConfig(require_tracks=False)).required_roles() == (
        "pose", "path", "command", "status")
    from ratatouille.bags.names import Resolved
    got = cfg.with_topics(Resolved(topics={"pose": "/robot/odom", "tracks": None}, namespace="/robot"))
    assert got.pose_topic == "/robot/odom" and got.tracks_topic == cfg.tracks_topic      # unresolved: kept


def test_the_first_verifiable_tick():
    a = AssemblerConfig(pose_timeout=0.4, command_timeout=0.3, tracks_timeout=0.2)
    cfg = ExtractConfig(assembler=a)
    reach = 9 * 0.25
    data = _data(pose=[(2.0, None)], tracks=[(2.5, None)], command=[(1.0, None)], path=[(0.5, None)])
    data[cfg.status_topic] = [(9.0, None)]                     # status and states do not count
    data[cfg.state_topic] = [(9.5, None)]
    assert _verifiable_from(data, cfg) == pytest.approx(2.5 + reach + 0.4)
    for timeouts in (dict(tracks_timeout=0.9), dict(command_timeout=0.8)):
        c = ExtractConfig(assembler=AssemblerConfig(**{"pose_timeout": 0.1, "command_timeout": 0.1,
                                                       "tracks_timeout": 0.1, **timeouts}))
        assert _verifiable_from(data, c) == pytest.approx(2.5 + reach + max(timeouts.values())), timeouts
    empty = _data(pose=[(2.0, None)])                          # inputs the bag lacks do not count either
    assert _verifiable_from(empty, cfg) == pytest.approx(2.0 + reach + 0.4)
    assert _verifiable_from(_data(), cfg) == float("inf")


# ---------------------------------------------------------------- ticks
def _state_msg(t):
    return NS(header=NS(stamp=_stamp(t)))


def _events_from(first_pose, last):
    return [(first_pose, 1, "pose", None), (last, 1, "command", None)]


def test_ticks_every_dt_from_the_first_pose_without_recorded_states():
    ev = [(0.5, 0, "path", None), (1.0, 1, "pose", None), (1.3, 1, "command", None), (2.1, 1, "pose", None)]
    ticks, rec = _ticks(_data(), ev, CFG)
    np.testing.assert_allclose(ticks, [1.0, 1.25, 1.5, 1.75, 2.0])
    assert rec == {}
    ticks, rec = _ticks(_data(), [(0.5, 0, "path", None)], CFG)               # no pose: no tick
    assert ticks.shape == (0,) and rec == {}


def test_ticks_are_the_recorded_states_with_the_skipped_ones_and_both_ends():
    ns = 0.123456789                                        # a real clock's stamps, to the nanosecond
    stamps = [10.0 + ns, 10.25 + ns, 11.0 + ns, 11.25 + ns]  # 10.5 and 10.75 skipped
    data = _data()
    data[CFG.state_topic] = [(s + 0.001, _state_msg(s)) for s in reversed(stamps)]   # any order in the bag
    ev = _events_from(9.5 + ns, 11.8)
    ticks, rec = _ticks(data, ev, CFG)
    want = [9.25, 9.5, 9.75, 10.0, 10.25, 10.5, 10.75, 11.0, 11.25, 11.5]      # then to the last event (11.8)
    np.testing.assert_allclose(ticks, np.array(want) + ns, atol=1e-9)
    assert sorted(rec) == [3, 4, 7, 8]
    assert [round(stamp_s(rec[i]), 9) for i in (3, 4, 7, 8)] == [round(s, 9) for s in stamps]
    # Ignored when asked to (a bag of another node's states, say).
    ticks, rec = _ticks(data, ev, ExtractConfig(use_recorded_ticks=False))
    assert rec == {} and ticks[0] == 9.5 + ns


def stamp_s(msg):
    from ratatouille.core.messages import stamp_seconds
    return stamp_seconds(msg.header.stamp)


def test_tick_boundaries_before_the_first_and_after_the_last_state():
    data = _data()
    data[CFG.state_topic] = [(10.0, _state_msg(10.0)), (10.25, _state_msg(10.25))]
    # The first pose exactly two periods before the first state; the last event exactly two after the last.
    ticks, rec = _ticks(data, _events_from(9.5, 10.75), CFG)
    np.testing.assert_allclose(ticks, [9.25, 9.5, 9.75, 10.0, 10.25, 10.5, 10.75])
    assert sorted(rec) == [3, 4]


# ---------------------------------------------------------------- one tick, and which arrivals the node saw
def _replay_with_history():
    node = _Replay(AssemblerConfig(require_tracks=False))
    node.apply("path", np.array([[float(x), 0.0] for x in range(10)]))
    for k in range(4):
        t = 0.25 * k
        node.apply("pose", (t, (0.1 * k, 0.0, 0.0)))
        node.apply("command", (t, 0.3, 0.0, t))
        node.asm.assemble(t)
    return node


def _msg_of(state):
    msg = NS()
    policy_state_to_msg(state, msg)
    return msg


def test_a_tick_without_a_recorded_state_takes_the_arrivals_before_it():
    t = 1.0
    amb = [(t - 0.01, 1, "pose", (t - 0.01, (0.35, 0.0, 0.0))), (t - 1e-6, 1, "pose", (t - 1e-6, (0.9, 0.0, 0.0))),
           (t + 0.01, 1, "pose", (t + 0.01, (0.5, 0.0, 0.0)))]
    node, state, before = _tick(_replay_with_history(), amb, t, None)
    assert before == amb[:1]                                # at the tick's clock value (1 us) or later: after it
    assert node.asm._pose[1][0] == 0.35 and state is not None


def test_a_recorded_state_says_which_arrivals_the_node_saw():
    t = 1.0
    late = (t + 0.01, 1, "pose", (t + 0.01, (0.5, 0.0, 0.0)))
    early = (t - 0.01, 1, "pose", (t - 0.01, (0.35, 0.0, 0.0)))
    amb = [early, late]
    trial = _replay_with_history()
    for e in amb:
        trial.apply(e[2], e[3])
    target = trial.asm.assemble(t).state                    # the node had both before it ticked
    node, state, before = _tick(_replay_with_history(), amb, t, _msg_of(target))
    assert before == amb and states_equal(state, target)
    trial = _replay_with_history()                          # ... or neither
    target = trial.asm.assemble(t).state
    node, state, before = _tick(_replay_with_history(), amb, t, _msg_of(target))
    assert before == [] and states_equal(state, target)


def test_when_several_orders_give_the_recorded_state_the_default_is_kept():
    # Two repeats of the command in force (same values): every arrival order gives the same state, so
    # the default order (the one before the tick) is the one reported.
    t = 1.0
    amb = [(t - 0.01, 1, "command", (t - 0.01, 0.3, 0.0, t - 0.01)),
           (t - 0.005, 1, "command", (t - 0.005, 0.3, 0.0, t - 0.005)),
           (t + 0.01, 1, "command", (t + 0.01, 0.3, 0.0, t + 0.01))]
    trial = _replay_with_history()
    trial.apply("pose", (t - 0.02, (0.4, 0.0, 0.0)))
    target = trial.asm.assemble(t).state
    node = _replay_with_history()
    node.apply("pose", (t - 0.02, (0.4, 0.0, 0.0)))
    mixed = amb + [(t + 0.015, 1, "pose", (t + 0.015, (0.4, 0.0, 0.0)))]     # a repeat of the pose, too
    _, state, before = _tick(node, mixed, t, _msg_of(target))
    assert states_equal(state, target) and before == amb[:2]


def test_the_closest_order_is_kept_when_none_gives_the_recorded_state():
    t = 1.0
    amb = [(t + 0.01, 1, "pose", (t + 0.01, (0.5, 0.0, 0.0)))]
    other = _replay_with_history()
    other.apply("pose", (t - 0.01, (0.45, 0.0, 0.0)))       # a pose the bag does not have
    target = other.asm.assemble(t).state
    _, state, before = _tick(_replay_with_history(), amb, t, _msg_of(target))
    assert state is not None and agreement(state, target) == 2    # commands and humans equal; path, robot not
    assert before == []                                     # the default, first among equally close ones
