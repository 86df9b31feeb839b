"""The extraction rules one by one, on hand-built message sequences (no bag, no ROS).

Each expected result is written out by hand from the rule in docs/bags.md, so a broken rule
(no e-stop exclusion, no split on a new path, no minimum length, no out-of-order drop, no
frame filter) fails here even when every bag round trip still agrees with itself.
"""

from types import SimpleNamespace as NS

import numpy as np
import pytest

from ratatouille.bags.extract import BagExtraction, ExtractConfig, _episodes, _events, _Replay
from ratatouille.core.messages import tracks_of_msg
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
