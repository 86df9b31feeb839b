"""The state assembler samples live inputs and equals build_state on the same histories."""

import numpy as np
import pytest

from ratatouille.core.paths import circle_path, straight_path
from ratatouille.core.state import build_state
from ratatouille.core.state_assembly import AssemblerConfig, StateAssembler

DT = 0.25


def _scenario(seed, ticks=16):
    """Per tick: pose, command, tracks {id: xy}; ids appear, disappear and come back."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(ticks):
        t = k * DT
        pose = np.array([0.8 * t, 0.05 * np.sin(t), 0.02 * t]) + rng.normal(0, 0.01, 3)
        cmd = rng.uniform([0, -1], [1, 1])
        tracks = {1: np.array([3.0 - 0.5 * t, 1.0]), 4: np.array([5.0, -2.0 + 0.3 * t])}
        if 5 <= k < 8:
            del tracks[4]                        # id 4 missing for three ticks: it ends
        if k >= 3:
            tracks[7] = np.array([1.0 + 0.1 * k, -1.0]) + rng.normal(0, 0.02, 2)
        out.append((t, pose, cmd, tracks))
    return out


@pytest.mark.parametrize("path", [straight_path(20.0), circle_path(8.0)], ids=["straight", "circle"])
def test_assembler_equals_build_state_on_the_same_sampled_inputs(path):
    cfg = AssemblerConfig()
    asm = StateAssembler(cfg)
    asm.set_path(path)
    poses, cmds, hist, s_hint = [], [], {}, None
    for t, pose, cmd, tracks in _scenario(0):
        # Inputs arrive between ticks (stamped slightly before the tick).
        asm.update_pose(t - 0.03, pose)
        asm.update_command(t - 0.07, *cmd)
        asm.update_tracks(t - 0.05, tracks)
        got = asm.assemble(t)
        assert got.ok, got.reason
        # The same histories by hand: the pose and command in force, tracks that end when missing.
        poses.append(pose)
        cmds.append(cmd)
        hist = {i: hist.get(i, []) + [xy] for i, xy in tracks.items()}
        want, s_hint = build_state(np.array(poses[-10:]), [np.array(hist[i][-10:]) for i in sorted(hist)],
                                   path, np.array(cmds[-10:]), cfg.state, s_hint=s_hint)
        for f in ("path", "robot_history", "command_history", "humans", "human_len"):
            np.testing.assert_array_equal(getattr(got.state, f), getattr(want, f), err_msg=f)
        assert (got.state.robot_len, got.state.command_len) == (want.robot_len, want.command_len)
        assert got.s == s_hint
    # Id 4 ended at tick 5 and restarted at tick 8: 8 samples since; id 1 is capped at 10.
    assert list(got.inputs.human_tracks) == [1, 4, 7]
    assert [len(h) for h in got.inputs.human_tracks.values()] == [10, 8, 10]
    got.state.validate(cfg.state)


def test_missing_and_stale_inputs_give_no_state_with_a_reason():
    asm = StateAssembler()
    assert asm.assemble(0.0).reason == "no robot pose received yet"
    asm.update_pose(0.0, [0.0, 0.0, 0.0])
    asm.update_tracks(0.0, {})
    r = asm.assemble(0.25)
    assert r.state is None and r.reason == "no taught path received yet"
    asm.set_path(straight_path())
    assert asm.assemble(0.5).ok
    # Pose older than 0.5 s: no state, and the histories restart.
    r = asm.assemble(0.75)
    assert r.state is None and "robot pose is stale" in r.reason
    asm.update_pose(1.0, [0.2, 0.0, 0.0])
    asm.update_tracks(1.0, {})
    r = asm.assemble(1.0)
    assert r.ok and r.state.robot_len == 1
    # Tracks stale: no state (the tracker is down, so humans would be missing silently).
    asm.update_pose(1.25, [0.4, 0.0, 0.0])
    r = asm.assemble(1.75)
    assert r.state is None and "tracks are stale" in r.reason
    # ... unless tracks are optional: then the humans are just absent.
    asm = StateAssembler(AssemblerConfig(require_tracks=False))
    asm.set_path(straight_path())
    asm.update_pose(0.0, [0.0, 0.0, 0.0])
    r = asm.assemble(0.0)
    assert r.ok and r.state.num_humans == 0


def test_command_in_force_times_out_to_zero_and_none_before_the_first():
    asm = StateAssembler(AssemblerConfig(require_tracks=False))
    asm.set_path(straight_path())
    for k in range(3):
        asm.update_pose(k * DT, [0.1 * k, 0.0, 0.0])
        assert asm.assemble(k * DT).state.command_len == 0
    asm.update_command(0.5, 0.7, 0.1)
    cmds = []
    for k in range(3, 8):
        asm.update_pose(k * DT, [0.1 * k, 0.0, 0.0])
        cmds.append(asm.assemble(k * DT).inputs.commands[-1].tolist())
    # In force at 0.75 and 1.0 (<= 0.5 s old), then the platform has stopped: zero.
    np.testing.assert_allclose(cmds, [[0.7, 0.1], [0.7, 0.1], [0, 0], [0, 0], [0, 0]])


def test_stalls_and_backward_time_clear_the_histories():
    asm = StateAssembler(AssemblerConfig(require_tracks=False))
    asm.set_path(straight_path())
    for k in range(4):
        asm.update_pose(k * DT, [0.1 * k, 0.0, 0.0])
        r = asm.assemble(k * DT)
    assert r.state.robot_len == 4
    asm.update_pose(1.5, [0.5, 0.0, 0.0])
    assert asm.assemble(1.5).state.robot_len == 1        # 0.75 s stall > 1.5 dt
    asm.update_pose(1.75, [0.6, 0.0, 0.0])
    assert asm.assemble(1.75).state.robot_len == 2
    asm.update_pose(0.0, [0.0, 0.0, 0.0])
    r = asm.assemble(0.0)                                 # simulator reset
    assert r.state.robot_len == 1 and r.inputs.s_hint is None


def test_bad_values_are_rejected_at_the_door():
    asm = StateAssembler()
    with pytest.raises(ValueError, match="pose"):
        asm.update_pose(0.0, [np.nan, 0.0, 0.0])
    with pytest.raises(ValueError, match="command"):
        asm.update_command(0.0, np.inf, 0.0)
    assert asm.update_tracks(0.0, {1: [0.0, np.nan], 2: [1.0, 1.0]}) == [1]
    asm.update_pose(0.0, [0.0, 0.0, 0.0])
    asm.set_path(straight_path())
    r = asm.assemble(0.0)
    assert r.ok and list(r.inputs.human_tracks) == [2]


_FLOAT32_MAX = float(np.finfo(np.float32).max)


def _ready(asm, t, pose=(0.0, 0.0, 0.0), tracks=None, cmd=(0.3, 0.0)):
    asm.update_pose(t, pose)
    asm.update_command(t, *cmd)
    asm.update_tracks(t, {1: (2.0, 0.5)} if tracks is None else tracks)
    return asm.assemble(t)


@pytest.mark.parametrize("case, reason", [
    ("pose", "robot_poses reach"), ("track", "human track's points reach"), ("path", "path points reach"),
    ("command", "command_history reach"), ("far_human", "humans\\[0\\] reach"),
    ("far_path", "path positions reach")])
def test_huge_coordinates_give_no_state_with_a_reason_never_inf_or_nan(case, reason):
    """Poses, path points, tracks or commands near float32 overflow: the tick refuses the state
    with a reason naming the field (once they published states with inf / NaN)."""
    path = straight_path(20.0)
    pose, tracks, cmd = (0.0, 0.0, 0.0), None, (0.3, 0.0)
    if case == "pose":
        pose = (0.9 * _FLOAT32_MAX, -0.9 * _FLOAT32_MAX, 0.0)
    elif case == "track":
        tracks = {1: (2.0, 0.5), 2: (0.99 * _FLOAT32_MAX, 1.0)}
    elif case == "path":
        from ratatouille.core.paths import PathPolyline
        path = PathPolyline(np.array([[0.0, 0.0], [1.0, 0.0], [0.5 * _FLOAT32_MAX, 0.5 * _FLOAT32_MAX]]))
    elif case == "command":
        cmd = (1e39, 0.0)
    elif case == "far_human":
        tracks = {1: (5e3, 0.0)}        # within the world limit, beyond the robot-frame one
    elif case == "far_path":
        pose = (0.0, 5e3, 0.0)          # 5 km off the taught path
    asm = StateAssembler()
    asm.set_path(path)
    got = _ready(asm, 0.0, pose, tracks, cmd)
    assert not got.ok and got.state is None
    assert got.reason.startswith("state refused:") and __import__("re").search(reason, got.reason), got.reason
    # the same assembler builds a good state again once the inputs are sane
    asm.set_path(straight_path(20.0))
    good = _ready(asm, DT)
    assert good.ok, good.reason
    for f in ("path", "robot_history", "command_history", "humans"):
        assert np.all(np.isfinite(getattr(good.state, f))), f


def test_check_state_range_names_the_field():
    from ratatouille.core.state import POSITION_LIMIT, StateConfig, check_state_range, empty_state
    s = empty_state(StateConfig())
    check_state_range(s)
    s.path[3, 0] = np.float32(np.inf)
    with pytest.raises(ValueError, match="path positions contain NaN or inf"):
        check_state_range(s)
    s = empty_state(StateConfig())
    s.robot_history[0, 1] = 2 * POSITION_LIMIT
    with pytest.raises(ValueError, match="robot_history reach 2e\\+03"):
        check_state_range(s)


def test_a_new_path_restarts_progress_from_a_global_projection():
    """After 12 ticks along a straight path the progress hint is near 8 m; the next path starts
    where the robot is. Its state must be built from a fresh projection (robot at s = 0 of
    the new path, its first path node ahead at the robot), not from the old hint."""
    asm = StateAssembler(AssemblerConfig(require_tracks=False))
    asm.set_path(straight_path(20.0))
    for k in range(12):
        t = k * DT
        asm.update_pose(t, [0.7 * k, 0.0, 0.0])
        got = asm.assemble(t)
        assert got.ok, got.reason
    assert got.s > 5.0
    here = 0.7 * 11
    # The new taught path: a 90-degree turn to the left starting at the robot.
    new = straight_path(10.0)
    new = type(new)(np.array([[here, 0.0]]) + new.points[:, ::-1])
    asm.set_path(new)
    t = 12 * DT
    asm.update_pose(t, [here, 0.0, 0.0])
    got = asm.assemble(t)
    assert got.ok, got.reason
    poses = np.array(got.inputs.robot_poses)
    want, s = build_state(poses, [], new, got.inputs.commands, AssemblerConfig().state, s_hint=None)
    np.testing.assert_array_equal(got.state.path, want.path)
    assert got.s == s and s < 0.5


def test_progress_hint_keeps_the_robot_on_its_leg_of_a_hairpin():
    """Out along y = 0 and back along y = 0.6: on the way back, drifting to y = 0.28 puts the
    robot nearer the outbound leg. With the hint (the previous tick's arc length) it stays on
    the return leg; a fresh global projection would jump 10 m back."""
    from ratatouille.core.paths import PathPolyline

    out = np.column_stack([np.linspace(0, 10, 51), np.zeros(51)])
    back = np.column_stack([np.linspace(10, 0, 51), np.full(51, 0.6)])
    path = PathPolyline(np.vstack([out, back[0:1] * [1, 0] + [0, 0.3], back]))
    asm = StateAssembler(AssemblerConfig(require_tracks=False))
    asm.set_path(path)
    # Drive out along y = 0 and back along y = 0.6, 0.5 m per tick.
    trip = [(x, 0.0, 0.0) for x in np.arange(0.0, 10.0, 0.5)] + [(10.2, 0.3, np.pi / 2)]
    trip += [(x, 0.6, np.pi) for x in np.arange(10.0, 3.9, -0.5)]
    for k, pose in enumerate(trip):
        asm.update_pose(k * DT, pose)
        got = asm.assemble(k * DT)
        assert got.ok, got.reason
    s_before = got.s
    k = len(trip)
    asm.update_pose(k * DT, (3.6, 0.28, np.pi))
    got = asm.assemble(k * DT)
    assert got.ok and s_before > 15.0
    assert got.s > 15.0, f"projected onto the outbound leg (s = {got.s:.2f})"
    assert got.inputs.s_hint == s_before
    want, s = build_state(got.inputs.robot_poses, [], path, got.inputs.commands, AssemblerConfig().state,
                          s_hint=s_before)
    np.testing.assert_array_equal(got.state.path, want.path)
    # Histories stay bounded by the state's length, whatever the run time.
    assert len(got.inputs.robot_poses) == AssemblerConfig().state.history_steps


def test_a_refused_state_also_clears_the_progress_hint():
    asm = StateAssembler(AssemblerConfig(require_tracks=False))
    asm.set_path(straight_path(20.0))
    for k in range(4):
        asm.update_pose(k * DT, [0.5 * k, 0.0, 0.0])
        assert asm.assemble(k * DT).ok
    asm.update_pose(4 * DT, [5e6, 0.0, 0.0])            # beyond the documented range: refused
    assert not asm.assemble(4 * DT).ok
    asm.update_pose(5 * DT, [2.5, 0.0, 0.0])
    assert asm.assemble(5 * DT).inputs.s_hint is None


def test_a_repeated_tick_time_is_not_a_reset_and_a_gap_of_exactly_the_limit_is_not_a_stall():
    asm = StateAssembler(AssemblerConfig(require_tracks=False))
    asm.set_path(straight_path())
    asm.update_pose(0.0, [0.0, 0.0, 0.0])
    asm.assemble(0.0)
    asm.update_pose(0.25, [0.1, 0.0, 0.0])
    first = asm.assemble(0.25)
    assert asm.assemble(0.25).inputs.s_hint == first.s           # same time again: no reset
    asm.update_pose(0.625, [0.2, 0.0, 0.0])
    assert asm.assemble(0.625).state.robot_len == 4              # 0.375 s = 1.5 dt: kept


@pytest.mark.parametrize("field", ["pose_timeout", "command_timeout", "tracks_timeout"])
def test_each_timeout_must_be_positive(field):
    with pytest.raises(ValueError, match="timeouts must be positive"):
        AssemblerConfig(**{field: 0.0})


def test_stale_tracks_reason_gives_their_age():
    asm = StateAssembler()
    asm.set_path(straight_path())
    asm.update_tracks(1.0, {})
    asm.update_pose(1.75, [0.0, 0.0, 0.0])
    assert asm.assemble(1.75).reason == "tracks are stale (0.75 s old > 0.5 s)"


# ---------------------------------------------------------------------------- prediction to the tick
WALKER_V = np.array([0.8, -0.3])


def _walker(t):
    """A person walking a straight line at WALKER_V (world frame)."""
    return np.array([3.0, 1.0]) + WALKER_V * t


def _predicting(cfg=None):
    asm = StateAssembler(cfg or AssemblerConfig())
    asm.set_path(straight_path(20.0))
    return asm


def test_prediction_moves_only_the_newest_position_to_its_tick():
    """Tracks estimated 0.03-0.24 s before each tick (a LiDAR period plus the pipeline): the
    newest position is moved to the tick; the older samples of the history stay where they were
    observed (the estimate each earlier tick sampled), one per tick."""
    asm = _predicting()
    ages = [0.03, 0.24, 0.11, 0.18, 0.07, 0.2, 0.15, 0.05, 0.22, 0.1, 0.13, 0.19]
    for k, age in enumerate(ages):
        tick, stamp = 10.0 + k * DT, 10.0 + k * DT - age
        asm.update_pose(tick, [0.1 * k, 0.0, 0.0])
        asm.update_tracks(stamp, {5: _walker(stamp)}, {5: WALKER_V})
        got = asm.assemble(tick)
        assert got.ok, got.reason
        assert got.tracks_age == pytest.approx(age) and got.prediction_s == pytest.approx(age)
        assert got.unpredicted == []
        hist = got.inputs.human_tracks[5]
        first = max(0, k - 9)
        observed = [_walker(10.0 + j * DT - ages[j]) for j in range(first, k)]
        np.testing.assert_allclose(hist, np.array(observed + [_walker(tick)]).reshape(-1, 2), rtol=0, atol=1e-12)
    # ... and the state is build_state on those positions (robot frame at the tick).
    want, _ = build_state(got.inputs.robot_poses, [np.array(observed + [_walker(tick)])], straight_path(20.0),
                          got.inputs.commands, AssemblerConfig().state, s_hint=got.inputs.s_hint)
    np.testing.assert_array_equal(got.state.humans, want.humans)


def test_prediction_off_takes_the_positions_as_received():
    asm = _predicting(AssemblerConfig(predict_tracks_to_tick=False))
    for k in range(4):
        tick, stamp = k * DT, k * DT - 0.2
        asm.update_pose(tick, [0.0, 0.0, 0.0])
        asm.update_tracks(stamp, {5: _walker(stamp)}, {5: WALKER_V})
        got = asm.assemble(tick)
        assert got.prediction_s == 0.0 and got.tracks_age == pytest.approx(0.2)
    np.testing.assert_array_equal(got.inputs.human_tracks[5], [_walker(k * DT - 0.2) for k in range(4)])
    # Positions only (no velocities: the call before prediction existed): taken as received too.
    asm = _predicting()
    asm.update_pose(1.0, [0.0, 0.0, 0.0])
    asm.update_tracks(0.8, {5: _walker(0.8)})
    got = asm.assemble(1.0)
    assert got.ok and got.prediction_s == 0.0
    np.testing.assert_array_equal(got.inputs.human_tracks[5], [_walker(0.8)])


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_a_non_finite_velocity_leaves_that_track_unpredicted_and_named(bad):
    asm = _predicting()
    for k in range(3):
        tick, stamp = k * DT, k * DT - 0.1
        asm.update_pose(tick, [0.0, 0.0, 0.0])
        bad_ids = asm.update_tracks(stamp, {5: _walker(stamp), 6: (4.0, 2.0)}, {5: WALKER_V, 6: (0.5, bad)})
        assert bad_ids == []                          # the position is fine: the track stays
        got = asm.assemble(tick)
        assert got.ok and got.unpredicted == [6]
        assert np.all(np.isfinite(got.state.humans))
    np.testing.assert_array_equal(got.inputs.human_tracks[6], [[4.0, 2.0]] * 3)
    np.testing.assert_allclose(got.inputs.human_tracks[5][-1], _walker(2 * DT), atol=1e-12)


def test_prediction_stops_at_max_prediction_s_either_way():
    cfg = AssemblerConfig(tracks_timeout=2.0, max_prediction_s=0.5)
    asm = _predicting(cfg)
    asm.update_pose(10.0, [0.0, 0.0, 0.0])
    asm.update_tracks(8.8, {5: _walker(8.8)}, {5: WALKER_V})     # 1.2 s old: moved 0.5 s only
    got = asm.assemble(10.0)
    assert got.ok and got.prediction_s == 0.5 and got.tracks_age == pytest.approx(1.2)
    np.testing.assert_allclose(got.inputs.human_tracks[5][-1], _walker(9.3), atol=1e-12)
    asm.update_pose(10.25, [0.0, 0.0, 0.0])
    asm.update_tracks(11.05, {5: _walker(11.05)}, {5: WALKER_V})  # stamped 0.8 s after the tick
    got = asm.assemble(10.25)
    assert got.prediction_s == -0.5
    np.testing.assert_allclose(got.inputs.human_tracks[5][-1], _walker(10.55), atol=1e-12)
    # Within the cap the move is the whole age.
    asm.update_pose(10.5, [0.0, 0.0, 0.0])
    asm.update_tracks(10.05, {5: _walker(10.05)}, {5: WALKER_V})
    np.testing.assert_allclose(asm.assemble(10.5).inputs.human_tracks[5][-1], _walker(10.5), atol=1e-12)


@pytest.mark.parametrize("value", [0.0, -0.1, float("nan"), float("inf")])
def test_max_prediction_s_must_be_a_positive_finite_time(value):
    with pytest.raises(ValueError, match="max_prediction_s"):
        AssemblerConfig(max_prediction_s=value)


def test_a_huge_velocity_gives_a_refused_state_not_a_crash():
    asm = _predicting()
    asm.update_pose(1.0, [0.0, 0.0, 0.0])
    asm.update_tracks(0.9, {5: (1.0, 1.0)}, {5: (1e300, 0.0)})
    got = asm.assemble(1.0)
    assert got.state is None and got.reason.startswith("state refused")


# ---------------------------------------------------------------- the tick's fast paths (issue 16)
def _random_tracks(rng, t):
    """Tracks of every length from empty to past the history, some of them far from the origin."""
    return [rng.normal(0.0, 10.0 ** rng.integers(0, 5), (int(rng.integers(0, 2 * t)), 2)) for _ in range(6)]


def test_the_humans_in_one_pass_equal_the_humans_track_by_track():
    """build_state's humans, transformed and checked in one pass, equal the track-by-track
    builder's bit for bit, and a bad track raises the error the track-by-track builder raises."""
    from ratatouille.core.state import _humans_in_robot_frame, _humans_one_by_one

    rng = np.random.default_rng(16)
    t = 10
    for _ in range(200):
        tracks = _random_tracks(rng, t)
        pose = np.array([*rng.normal(0, 50, 2), rng.uniform(-np.pi, np.pi)])
        fast, fast_len = _humans_in_robot_frame(tracks, pose, t)
        slow, slow_len = _humans_one_by_one(tracks, pose, t)
        assert fast.dtype == slow.dtype == np.float32 and fast_len.dtype == slow_len.dtype == np.int64
        assert fast.shape == slow.shape and np.array_equal(fast, slow) and np.array_equal(fast_len, slow_len)
    empty, empty_len = _humans_in_robot_frame([np.zeros((0, 2))], np.zeros(3), t)
    assert empty.shape == (0, t, 2) and empty.dtype == np.float32 and empty_len.shape == (0,)
    pose = np.zeros(3)
    for bad in ([np.ones((3, 2)), np.array([[2e6, 0.0]]), np.array([[np.nan, 0.0]])],
                [np.ones((3, 2)), np.array([[np.inf, 0.0]]), np.array([[2e6, 0.0]])],
                [np.array([[np.nan, 0.0]]), np.ones(3)]):
        with pytest.raises(ValueError) as slow_error:
            _humans_one_by_one(bad, pose, t)
        with pytest.raises(ValueError) as fast_error:
            _humans_in_robot_frame(bad, pose, t)
        assert str(fast_error.value) == str(slow_error.value)


def test_the_whole_array_range_check_agrees_with_the_field_by_field_one():
    """check_state_range accepts in a few whole-array operations exactly the states the
    field-by-field rule accepts (which still names the field of every other state)."""
    from ratatouille.core.state import (COMMAND_LIMIT, POSITION_LIMIT, StateConfig, _check_field_by_field,
                                        _in_range, empty_state)

    rng = np.random.default_rng(4)
    t = StateConfig().history_steps
    accepted = refused = 0
    for k in range(600):
        s = empty_state(StateConfig())
        n = int(rng.integers(0, 4))
        s.humans = rng.uniform(-1, 1, (n, t, 2)).astype(np.float32)
        s.human_len = rng.integers(-1, t + 2, n).astype(np.int64)
        s.robot_len, s.command_len = int(rng.integers(1, t + 1)), int(rng.integers(0, t + 1))
        s.command_history[:] = rng.uniform(-1, 1, (t, 2))
        field = rng.choice(["path", "robot_history", "command_history", "humans", "none"])
        arr = getattr(s, field) if field != "none" else None
        if arr is not None and arr.size:
            index = tuple(int(rng.integers(0, d)) for d in arr.shape)
            arr[index] = rng.choice([np.nan, np.inf, 2 * POSITION_LIMIT, 2 * COMMAND_LIMIT, 1.5,
                                     POSITION_LIMIT * (1 + 5e-7)])
        try:
            _check_field_by_field(s)
        except ValueError:
            assert not _in_range(s)
            refused += 1
        else:
            assert _in_range(s)
            accepted += 1
    assert accepted > 100 and refused > 100


def test_predicting_every_track_at_once_equals_predicting_each():
    from ratatouille.core.state_assembly import _predict_all, _predict_each, predict_tracks

    rng = np.random.default_rng(7)
    for _ in range(200):
        n = int(rng.integers(1, 12))
        positions = {int(i): rng.normal(0, 100, 2) for i in rng.choice(1000, n, replace=False)}
        velocities = {i: rng.normal(0, 2, 2) for i in positions}
        horizon = float(rng.uniform(-0.5, 0.5))
        fast = _predict_all(positions, velocities, horizon)
        slow, bad = _predict_each(positions, velocities, horizon)
        assert fast is not None and not bad and list(fast) == list(slow)
        assert all(np.array_equal(fast[i], slow[i]) and fast[i].dtype == slow[i].dtype for i in slow)
    # What the one-pass rule leaves to the track-by-track one: a missing or non-finite velocity.
    positions = {1: np.zeros(2), 2: np.ones(2)}
    assert _predict_all(positions, {1: np.ones(2)}, 0.1) is None
    assert _predict_all(positions, {1: np.ones(2), 2: np.array([np.nan, 0.0])}, 0.1) is None
    out, bad, horizon = predict_tracks(positions, {1: np.ones(2), 2: np.array([np.nan, 0.0])}, 1.0, 1.2, 0.5)
    assert bad == [2] and np.array_equal(out[2], np.ones(2)) and np.allclose(out[1], 0.2)
