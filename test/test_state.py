"""The state builder against hand-computed geometry, flips, and batching."""

import dataclasses

import numpy as np
import pytest
import torch

from ratatouille.core.paths import PathPolyline, circle_path, straight_path
from ratatouille.core.state import (COMMAND_LIMIT, POSITION_LIMIT, WORLD_LIMIT, StateBatch, StateConfig, build_state,
                                    check_state_range, collate_arrays, collate_states, empty_state, flip_action,
                                    flip_state)
from synthetic import random_state


def test_straight_path_nodes_in_robot_frame():
    # Robot at (1, 0.5) facing +90 deg: the path (+x axis) runs to its right, heading -90 deg.
    state, s = build_state(np.array([[1.0, 0.5, np.pi / 2]]), [], straight_path(8.0), np.zeros((0, 2)))
    assert s == pytest.approx(1.0)
    k = np.arange(-5, 20)
    x_world = np.clip(1.0 + 0.2 * k, 0.0, 8.0)
    # world (xw, 0) -> robot frame: x = (0 - 0.5) * 1 ... rotation by -90 deg
    np.testing.assert_allclose(state.path[:, 0], -0.5, atol=1e-6)
    np.testing.assert_allclose(state.path[:, 1], -(x_world - 1.0), atol=1e-6)
    np.testing.assert_allclose(state.path[:, 2], 0.0, atol=1e-6)   # cos(-90 deg)
    np.testing.assert_allclose(state.path[:, 3], -1.0, atol=1e-6)  # sin(-90 deg)


def test_histories_are_left_aligned_and_capped():
    cfg = StateConfig()
    poses = np.column_stack([0.1 * np.arange(14), np.zeros(14), np.zeros(14)])
    tracks = [np.array([[2.0, 1.0], [2.0, 1.5]]), np.zeros((0, 2)), np.tile([[3.0, 0.0]], (12, 1))]
    state, _ = build_state(poses, tracks, straight_path(), np.ones((3, 2)), cfg)
    assert state.robot_len == 10 and state.command_len == 3
    np.testing.assert_allclose(state.robot_history[-1], [0, 0], atol=1e-6)
    np.testing.assert_allclose(state.robot_history[0], [-0.9, 0], atol=1e-6)
    assert state.num_humans == 2                      # the empty track is skipped
    assert list(state.human_len) == [2, 10]
    np.testing.assert_allclose(state.humans[0, :2], [[0.7, 1.0], [0.7, 1.5]], atol=1e-6)
    assert np.all(state.humans[0, 2:] == 0)
    state.validate(cfg)


def test_builder_rejects_nan_inputs():
    with pytest.raises(ValueError, match="robot_poses"):
        build_state(np.array([[np.nan, 0, 0]]), [], straight_path(), np.zeros((0, 2)))
    with pytest.raises(ValueError, match="human track"):
        build_state(np.array([[0, 0, 0.0]]), [np.array([[np.inf, 0.0]])], straight_path(), np.zeros((0, 2)))


def test_projection_hint_keeps_progress_local_on_a_circle():
    path = circle_path(8.0)
    end = path.pose_at([path.length - 0.1])[0]
    assert path.project(end[:2], s_hint=path.length - 0.3) == pytest.approx(path.length - 0.1, abs=0.02)
    start = path.pose_at([0.1])[0]
    assert path.project(start[:2], s_hint=0.0) == pytest.approx(0.1, abs=0.02)


def test_closed_path_wraps():
    square = PathPolyline(np.array([[0, 0], [4, 0], [4, 4], [0, 4.0]]), closed=True)
    assert square.length == pytest.approx(16.0)
    state, s = build_state(np.array([[0.1, 0, 0.0]]), [], square, np.zeros((0, 2)))
    # Nodes behind the start wrap onto the closing edge (x = 0, y > 0 in world).
    assert state.path[0, 1] > 0.5


def test_flip_twice_is_identity_and_flip_negates_y():
    rng = np.random.default_rng(0)
    for _ in range(20):
        s = random_state(rng, int(rng.integers(0, 6)))
        assert flip_state(flip_state(s)).equals(s)
        f = flip_state(s)
        np.testing.assert_array_equal(f.path[:, [0, 2]], s.path[:, [0, 2]])
        np.testing.assert_array_equal(f.path[:, [1, 3]], -s.path[:, [1, 3]])
        np.testing.assert_array_equal(f.humans[..., 1], -s.humans[..., 1])
        np.testing.assert_array_equal(f.command_history[:, 1], -s.command_history[:, 1])
    a = np.array([[0.5, 0.3], [0.2, -0.1]])
    np.testing.assert_array_equal(flip_action(a), [[0.5, -0.3], [0.2, 0.1]])


def test_flip_of_mirrored_world_equals_state_of_mirrored_world():
    """With the robot at the origin facing +x, flipping equals mirroring the world about y = 0."""
    path = circle_path(8.0, clockwise=False)
    tracks = [np.array([[2.0, 1.0], [2.1, 0.8]]), np.array([[-1.0, -2.0]])]
    cmds = np.array([[0.4, 0.3], [0.5, -0.2]])
    pose = np.array([[0.0, 0.0, 0.0]])
    mirror = np.array([1.0, -1.0])
    s, _ = build_state(pose, tracks, path, cmds)
    m, _ = build_state(pose, [t * mirror for t in tracks], PathPolyline(path.points * mirror),
                       cmds * mirror)
    assert flip_state(s).equals(m, atol=1e-6)


def test_collate_pads_and_batch_flip_matches_flip_state():
    rng = np.random.default_rng(1)
    states = [random_state(rng, n) for n in (0, 3, 1)]
    batch = collate_states(states)
    assert batch.humans.shape == (3, 3, 10, 2)
    assert batch.human_mask.sum(1).tolist() == [0, 3, 1]
    which = torch.tensor([True, False, True])
    flipped = batch.flipped(which)
    expect = collate_states([flip_state(states[0]), states[1], flip_state(states[2])])
    for f in ("path", "robot_history", "command_history", "humans"):
        assert torch.equal(getattr(flipped, f), getattr(expect, f)), f
    zero = collate_states([random_state(rng, 0)])
    assert zero.humans.shape[1] == 1 and not zero.human_mask.any()


# ---------------------------------------------------------------- each refusal, each field, by hand
T, P = 10, 25      # the default config's history steps and path nodes


def a_state(n_humans=2):
    """A valid state: robot at the origin facing +x on the x axis, humans ahead of it."""
    tracks = [np.array([[2.0 + i, 1.0], [2.0 + i, 1.5]]) for i in range(n_humans)]
    state, _ = build_state(np.array([[-0.2, 0.0, 0.0], [0.0, 0.0, 0.0]]), tracks, straight_path(),
                           np.array([[0.3, 0.1]]))
    return state


def with_(state, **kw):
    return dataclasses.replace(state, **kw)


def test_state_config_refusals_and_boundaries():
    StateConfig(path_nodes_behind=0, path_nodes_ahead=1, history_steps=1)      # the smallest legal state
    for kw, msg in ((dict(path_nodes_behind=-1), "need path_nodes_behind >= 0 and path_nodes_ahead >= 1"),
                    (dict(path_nodes_ahead=0), "need path_nodes_behind >= 0 and path_nodes_ahead >= 1"),
                    (dict(path_spacing=0.0), "path_spacing and dt must be positive"),
                    (dict(dt=0.0), "path_spacing and dt must be positive"),
                    (dict(history_steps=0), "history_steps must be >= 1")):
        with pytest.raises(ValueError, match=f"^{msg}$"):
            StateConfig(**kw)
    c = StateConfig(path_nodes_behind=3, path_nodes_ahead=7)
    assert c.path_nodes == 10
    assert c.to_dict() == {"path_nodes_behind": 3, "path_nodes_ahead": 7, "path_spacing": 0.2,
                           "history_steps": 10, "dt": 0.25}


def test_validate_names_the_first_wrong_field():
    cfg = StateConfig()
    s = a_state()
    s.validate(cfg)
    f32 = np.float32
    cases = [
        (dict(path=np.zeros((P - 1, 4), f32)), rf"^state.path has shape \({P - 1}, 4\), expected \({P}, 4\)$"),
        (dict(path=np.zeros((P - 1, 4), f32), robot_history=np.zeros((3, 2), f32)), r"^state.path has shape"),
        (dict(robot_history=np.zeros((T, 3), f32)),
         rf"^state.robot_history has shape \({T}, 3\), expected \({T}, 2\)$"),
        (dict(command_history=np.zeros((T + 1, 2), f32)),
         rf"^state.command_history has shape \({T + 1}, 2\), expected \({T}, 2\)$"),
        (dict(humans=np.zeros((T, 2), f32)), rf"^state.humans has shape \({T}, 2\), expected \(N, {T}, 2\)$"),
        (dict(humans=np.zeros((2, T - 1, 2), f32)),
         rf"^state.humans has shape \(2, {T - 1}, 2\), expected \(N, {T}, 2\)$"),
        (dict(humans=np.zeros((2, T, 3), f32)), r"^state.humans has shape \(2, 10, 3\)"),
        (dict(human_len=np.array([1, 2, 3])), "^state.human_len must have one entry per human$"),
        (dict(robot_len=0), r"^state.robot_len must be in \[1, T\] and command_len in \[0, T\]$"),
        (dict(robot_len=T + 1), r"^state.robot_len must be in \[1, T\]"),
        (dict(command_len=-1), r"^state.robot_len must be in \[1, T\] and command_len in \[0, T\]$"),
        (dict(command_len=T + 1), r"^state.robot_len must be in \[1, T\]"),
        (dict(human_len=np.array([-1, 2])), r"^state.human_len entries must be in \[0, T\]$"),
        (dict(human_len=np.array([2, T + 1])), r"^state.human_len entries must be in \[0, T\]$"),
    ]
    for name in ("path", "robot_history", "command_history", "humans"):
        for bad in (np.nan, np.inf):
            arr = getattr(s, name).copy()
            arr.reshape(-1)[-1] = bad
            cases.append((dict([(name, arr)]), f"^state.{name} contains NaN or inf$"))
    for kw, msg in cases:
        with pytest.raises(ValueError, match=msg):
            with_(s, **kw).validate(cfg)
    for kw in (dict(robot_len=1), dict(robot_len=T), dict(command_len=0), dict(command_len=T),
               dict(human_len=np.array([0, T]))):
        with_(s, **kw).validate(cfg)                                    # the ends of each range are legal
    nobody = with_(s, humans=np.zeros((0, T, 2), f32), human_len=np.zeros(0, np.int64))
    nobody.validate(cfg)


def test_equals_compares_every_field():
    s = a_state()
    assert s.equals(with_(s)) and s.equals(a_state())
    changed = [dict(robot_len=s.robot_len - 1), dict(command_len=s.command_len + 1),
               dict(humans=s.humans[:1], human_len=s.human_len[:1]), dict(human_len=s.human_len - 1)]
    for name in ("path", "robot_history", "command_history", "humans"):
        arr = getattr(s, name).copy()
        arr.reshape(-1)[0] += 0.05
        changed.append(dict([(name, arr)]))
    for kw in changed:
        assert not s.equals(with_(s, **kw)), kw
        assert not with_(s, **kw).equals(s), kw
    near = s.path.copy()
    near[0, 0] += 0.05
    assert s.equals(with_(s, path=near), atol=0.06) and not s.equals(with_(s, path=near), atol=0.04)
    far = with_(s, path=s.path * 0 + 900.0)
    farther = with_(s, path=s.path * 0 + 900.001)
    assert not far.equals(farther)                                      # absolute, not relative
    assert far.equals(farther, atol=0.01)


def test_empty_state_is_a_valid_state_at_the_robot():
    for cfg in (StateConfig(), StateConfig(path_nodes_behind=2, path_nodes_ahead=3, history_steps=4)):
        e = empty_state(cfg)
        e.validate(cfg)
        assert e.path.shape == (cfg.path_nodes, 4) and e.path.dtype == np.float32
        np.testing.assert_array_equal(e.path, np.tile([0.0, 0.0, 1.0, 0.0], (cfg.path_nodes, 1)))
        assert e.robot_history.shape == e.command_history.shape == (cfg.history_steps, 2)
        assert e.robot_history.dtype == e.command_history.dtype == e.humans.dtype == np.float32
        assert not e.robot_history.any() and not e.command_history.any()
        assert (e.robot_len, e.command_len, e.num_humans) == (1, 0, 0)
        assert e.humans.shape == (0, cfg.history_steps, 2) and e.human_len.dtype == np.int64


def test_flip_state_mirrors_every_history_and_keeps_the_original():
    s = a_state()
    before = {k: np.copy(v) for k, v in dataclasses.asdict(s).items()}
    f = flip_state(s)
    np.testing.assert_array_equal(f.robot_history, s.robot_history * [1, -1])
    np.testing.assert_array_equal(f.command_history, s.command_history * [1, -1])
    np.testing.assert_array_equal(f.humans, s.humans * [1, -1])
    np.testing.assert_array_equal(f.path, s.path * [1, -1, 1, -1])
    assert (f.robot_len, f.command_len) == (s.robot_len, s.command_len)
    np.testing.assert_array_equal(f.human_len, s.human_len)
    assert f.human_len is not s.human_len
    for k, v in dataclasses.asdict(s).items():
        np.testing.assert_array_equal(v, before[k])                     # the input is untouched
    assert s.command_history[0, 1] == pytest.approx(0.1) and s.robot_history[0, 0] == pytest.approx(-0.2)
    a = np.array([0.5, 0.3])
    assert flip_action(a).tolist() == [0.5, -0.3] and a.tolist() == [0.5, 0.3]
    chunk = [[0.1, 0.2], [0.3, -0.4]]
    assert flip_action(chunk).tolist() == [[0.1, -0.2], [0.3, 0.4]]


def test_path_segment_uses_the_hint_on_a_closed_path():
    # A circle: near the seam the hint decides which end of the arc length the robot is at.
    path = circle_path(8.0)
    near_end = path.pose_at([path.length - 0.05])[0]
    _, s = build_state(near_end[None], [], path, np.zeros((0, 2)), s_hint=path.length - 0.2)
    assert s == pytest.approx(path.length - 0.05, abs=0.02)


def test_check_state_range_names_each_field_and_checks_only_valid_rows():
    s = a_state()
    check_state_range(s)
    lim = POSITION_LIMIT

    def setp(name, index, value):
        arr = getattr(s, name).copy()
        arr[index] = value
        return with_(s, **{name: arr})
    cases = [
        (setp("path", (0, 0), 1.5 * lim),
         "^state path positions reach 1.5e[+]03, beyond the documented 1000 m from the robot$"),
        (setp("path", (3, 1), -1.5 * lim), "^state path positions reach 1.5e[+]03"),
        (setp("path", (0, 2), 1.5), r"^state path headings reach 1.5, beyond the documented 1 \(cos, sin\)$"),
        (setp("robot_history", (0, 0), 2 * lim),
         "^state robot_history reach 2e[+]03, beyond the documented 1000 m from the robot$"),
        (setp("command_history", (0, 1), 2 * COMMAND_LIMIT),
         "^state command_history reach 200, beyond the documented 100 m/s or rad/s$"),
        (setp("humans", (1, 0, 0), 3 * lim),
         r"^state humans\[1\] reach 3e[+]03, beyond the documented 1000 m from the robot$"),
        (setp("path", (0, 0), np.nan), "^state path positions contain NaN or inf$"),
        (setp("robot_history", (s.robot_len - 1, 1), np.inf), "^state robot_history contain NaN or inf$"),
        (setp("robot_history", (T - 1, 1), np.inf), "^state robot_history contain NaN or inf$"),        # padding too
        (setp("command_history", (T - 1, 0), np.nan), "^state command_history contain NaN or inf$"),
        (setp("humans", (0, T - 1, 0), np.nan), "^state humans contain NaN or inf$"),
        (setp("humans", (0, 0, 1), np.nan), r"^state humans\[0\] contain NaN or inf$"),
    ]
    for state, msg in cases:
        with pytest.raises(ValueError, match=msg):
            check_state_range(state)
    # Rows past each length are not range-checked (only for finiteness), nor padded humans.
    check_state_range(setp("robot_history", (T - 1, 0), 5 * lim))
    check_state_range(setp("command_history", (T - 1, 0), 5 * COMMAND_LIMIT))
    check_state_range(setp("humans", (0, T - 1, 0), 5 * lim))
    check_state_range(with_(setp("humans", (1, 0, 0), 5 * lim), human_len=np.array([2, 0])))
    check_state_range(setp("path", (0, 0), lim * (1 + 1e-7)))          # float rounding at the limit
    check_state_range(setp("path", (0, 2), -1.0))


def test_build_state_refusals_say_what_and_how_far():
    pose = np.array([[0.0, 0.0, 0.0]])
    none = np.zeros((0, 2))
    cases = [
        (dict(robot_poses=np.zeros((0, 3))), "^robot_poses must be a non-empty \\(L, 3\\) array of finite values$"),
        (dict(robot_poses=[[0.0, np.inf, 0.0]]), "^robot_poses must be a non-empty"),
        (dict(robot_poses=[[2e6, 0.0, 0.0]]),
         "^robot_poses reach 2e[+]06 m from the world origin, beyond the documented 1e[+]06 m$"),
        (dict(path=PathPolyline(np.array([[0.0, 0.0], [0.0, -3e6]]))), "^path points reach 3e[+]06 m from the world"),
        (dict(commands=[[0.1, np.nan]]), "^commands contain NaN or inf$"),
        (dict(commands=[[0.1, -101.0]]), "^command_history reach 101, beyond the documented 100 m/s or rad/s$"),
        (dict(human_tracks=[[[1.0, 1.0]], [[np.nan, 1.0]]]), "^a human track contains NaN or inf$"),
        (dict(human_tracks=[[[1.0, 4e6]]]), "^a human track's points reach 4e[+]06 m from the world origin"),
        (dict(human_tracks=[[[1.0, 2e3]]]), r"^state humans\[0\] reach 2e[+]03, beyond the documented 1000 m"),
    ]
    for kw, msg in cases:
        args = {"robot_poses": pose, "human_tracks": [], "path": straight_path(), "commands": none, **kw}
        with pytest.raises(ValueError, match=msg):
            build_state(**args)
    # At the limits exactly: accepted.
    edge = PathPolyline(np.array([[WORLD_LIMIT, 0.0], [WORLD_LIMIT, 5.0]]))
    state, _ = build_state(np.array([WORLD_LIMIT, 0.0, 0.0]), [[[WORLD_LIMIT, 1.0]]], edge,
                           [[COMMAND_LIMIT, -COMMAND_LIMIT]])
    assert state.robot_len == 1 and state.num_humans == 1              # one flat (3,) pose is one pose
    assert state.command_history[0].tolist() == [COMMAND_LIMIT, -COMMAND_LIMIT]


def test_build_state_types_and_lengths():
    state, _ = build_state([[0.0, 0.0, 0.0]], [[[1.0, 0.5]], np.zeros((0, 2))], straight_path(), [])
    assert state.path.dtype == state.robot_history.dtype == state.command_history.dtype == np.float32
    assert state.humans.dtype == np.float32 and state.human_len.dtype == np.int64
    assert (state.robot_len, state.command_len, state.num_humans) == (1, 0, 1)
    np.testing.assert_allclose(state.humans[0, 0], [1.0, 0.5])
    cmds = np.column_stack([np.arange(12.0), -np.arange(12.0)])        # more than T: the last T, in order
    state, _ = build_state([[0.0, 0.0, 0.0]], [], straight_path(), cmds)
    assert state.command_len == T
    np.testing.assert_array_equal(state.command_history[:, 0], np.arange(2.0, 12.0))


def test_collate_arrays_pads_and_types():
    with pytest.raises(ValueError, match="^cannot collate an empty list of states$"):
        collate_arrays([])
    a, b = a_state(0), a_state(2)
    out = collate_arrays([a, b])
    assert {k: v.dtype for k, v in out.items()} == {
        "path": np.float32, "robot_history": np.float32, "robot_len": np.int64, "command_history": np.float32,
        "command_len": np.int64, "humans": np.float32, "human_len": np.int64}
    assert out["humans"].shape == (2, 2, T, 2) and out["human_len"].tolist() == [[0, 0], [2, 2]]
    np.testing.assert_array_equal(out["humans"][1], b.humans)
    assert not out["humans"][0].any()
    assert out["robot_len"].tolist() == [2, 2] and out["command_len"].tolist() == [1, 1]
    np.testing.assert_array_equal(out["path"][1], b.path)
    np.testing.assert_array_equal(out["command_history"][0], a.command_history)
    np.testing.assert_array_equal(out["robot_history"][1], b.robot_history)
    alone = collate_arrays([a])
    assert alone["humans"].shape == (1, 1, T, 2) and alone["human_len"].tolist() == [[0]]   # at least one row


def test_state_batch_views_device_and_flip_of_all_and_of_the_bev():
    states = [a_state(1), a_state(2)]
    batch = collate_states(states)
    assert batch.batch_size == 2 and batch.human_mask.tolist() == [[True, False], [True, True]]
    assert batch.path.dtype == torch.float32 and batch.robot_len.dtype == torch.int64
    moved = batch.to("cpu")
    assert moved.bev is None and torch.equal(moved.humans, batch.humans)
    every = batch.flipped()
    want = collate_states([flip_state(s) for s in states])
    for f in ("path", "robot_history", "command_history", "humans", "robot_len", "command_len", "human_len"):
        assert torch.equal(getattr(every, f), getattr(want, f)), f
    assert every.bev is None
    bev = torch.arange(2 * 1 * 3 * 4, dtype=torch.float32).reshape(2, 1, 3, 4)
    with_bev = StateBatch(*(getattr(batch, f) for f in ("path", "robot_history", "robot_len", "command_history",
                                                        "command_len", "humans", "human_len")), bev=bev)
    assert torch.equal(with_bev.to("cpu").bev, bev)
    f = with_bev.flipped(torch.tensor([False, True]))
    assert torch.equal(f.bev[0], bev[0]) and torch.equal(f.bev[1], bev[1].flip(-1))   # mirrored left-right
    assert torch.equal(with_bev.flipped().bev, bev.flip(-1))
    assert torch.equal(bev, torch.arange(24, dtype=torch.float32).reshape(2, 1, 3, 4))  # the input is untouched


def test_inputs_are_read_as_float64_whatever_their_dtype():
    poses = np.array([[0.3, 0.1, 0.7], [0.5, 0.2, 0.9]], np.float32)
    tracks = [np.array([[2.0, 1.0], [2.1, 1.2]], np.float32)]
    cmds = np.array([[0.3, 0.1]], np.float32)
    as32, _ = build_state(poses, tracks, circle_path(8.0), cmds)
    as64, _ = build_state(poses.astype(np.float64), [t.astype(np.float64) for t in tracks], circle_path(8.0),
                          cmds.astype(np.float64))
    assert as32.equals(as64)                # float32 inputs: the float64 values they hold, computed in float64


def test_no_humans_still_has_int64_lengths():
    state, _ = build_state([[0.0, 0.0, 0.0]], [], straight_path(), [])
    assert state.human_len.dtype == np.int64 and state.human_len.shape == (0,)
    assert state.humans.dtype == np.float32 and state.humans.shape == (0, T, 2)


def test_a_heading_is_no_world_coordinate():
    state, _ = build_state([[1.0, 0.0, 3.0e6]], [], straight_path(), [])   # absurd but finite: no position
    assert state.robot_len == 1


def test_the_hint_keeps_the_robot_on_its_branch_of_a_hairpin():
    # Out along y = 0 and back along y = 0.3: at (2, 0.2) the way back is nearer (0.1 m), but a robot
    # that was at s = 2 on the way out is still on it.
    hairpin = PathPolyline(np.array([[0.0, 0.0], [5.0, 0.0], [5.0, 0.3], [0.0, 0.3]]))
    _, free = build_state([[2.0, 0.2, 0.0]], [], hairpin, [])
    _, hinted = build_state([[2.0, 0.2, 0.0]], [], hairpin, [], s_hint=2.1)
    assert free == pytest.approx(5.0 + 0.3 + 3.0) and hinted == pytest.approx(2.0)


def test_check_state_range_reaches_every_valid_human_row():
    s = a_state()
    far = 2 * POSITION_LIMIT
    for n in (5, T):                                                  # longer than 2, and the full history
        humans = np.zeros((1, T, 2), np.float32)
        humans[0, n - 1, 0] = far
        with pytest.raises(ValueError, match=r"^state humans\[0\] reach"):
            check_state_range(with_(s, humans=humans, human_len=np.array([n])))
    many = np.zeros((T + 2, T, 2), np.float32)                        # more humans than history steps
    many[T + 1, 0, 1] = far
    with pytest.raises(ValueError, match=rf"^state humans\[{T + 1}\] reach"):
        check_state_range(with_(s, humans=many, human_len=np.ones(T + 2, np.int64)))
    heading = s.path.copy()
    heading[2, 2] = np.nan
    with pytest.raises(ValueError, match="^state path headings contain NaN or inf$"):
        check_state_range(with_(s, path=heading))
    edge = s.path.astype(np.float64)
    edge[0, 0] = POSITION_LIMIT * (1 + 1e-6)                          # exactly the tolerance: not beyond
    check_state_range(with_(s, path=edge))


def test_collate_makes_int64_lengths_from_any_integer():
    a = with_(a_state(1), robot_len=np.int32(2), command_len=np.int32(1))   # as a message's int32 fields
    out = collate_arrays([a, a])
    assert out["robot_len"].dtype == np.int64 and out["command_len"].dtype == np.int64
    assert out["robot_len"].tolist() == [2, 2] and out["command_len"].tolist() == [1, 1]


def test_a_batch_moves_and_flips_on_its_device():
    batch = collate_states([a_state(1), a_state(2)])
    bev = torch.zeros(2, 1, 3, 4)
    batch = StateBatch(*(getattr(batch, f) for f in ("path", "robot_history", "robot_len", "command_history",
                                                     "command_len", "humans", "human_len")), bev=bev)
    meta = batch.to("meta")                                           # a device of its own, without data
    assert {getattr(meta, f).device.type for f in ("path", "robot_history", "robot_len", "command_history",
                                                   "command_len", "humans", "human_len", "bev")} == {"meta"}
    flipped = meta.flipped(torch.tensor([True, False], device="meta"))   # no tensor left on the CPU
    assert flipped.path.device.type == "meta" and flipped.bev.device.type == "meta"


def test_collate_one_is_collate_arrays_of_one_state():
    """The policy node's one-state batch equals collate_arrays([state]): same keys in the same
    order, values, dtypes, shapes and C order, for every crowd size and the input dtypes a state
    may hold (float64 arrays, int32 lengths)."""
    from ratatouille.core.state import PolicyState, collate_one

    rng = np.random.default_rng(5)
    config = StateConfig()
    t, p = config.history_steps, config.path_nodes
    for n in (0, 1, 3, 7):
        for float_type, len_type in ((np.float32, np.int64), (np.float64, np.int32)):
            s = PolicyState(rng.normal(size=(p, 4)).astype(float_type), rng.normal(size=(t, 2)).astype(float_type),
                            int(rng.integers(1, t + 1)), rng.normal(size=(t, 2)).astype(float_type),
                            int(rng.integers(0, t + 1)), rng.normal(size=(n, t, 2)).astype(float_type),
                            rng.integers(0, t + 1, n).astype(len_type))
            want, got = collate_arrays([s]), collate_one(s)
            assert list(got) == list(want)
            for k in want:
                assert got[k].dtype == want[k].dtype and got[k].shape == want[k].shape, k
                assert np.array_equal(got[k], want[k]) and got[k].flags.c_contiguous, k
                assert not np.shares_memory(got[k], getattr(s, k) if hasattr(s, k) else np.zeros(1)), k
    s = empty_state(config)
    s.path = np.asfortranarray(rng.normal(size=(p, 4)))            # a view in another order
    assert np.array_equal(collate_one(s)["path"], collate_arrays([s])["path"])
    assert collate_one(s)["path"].flags.c_contiguous


def test_the_path_constants_kept_give_the_numbers_recomputed_at_every_call():
    """PathPolyline keeps each segment's squared length, length and heading from construction;
    project and pose_at give bit for bit what recomputing them at each call gives."""
    rng = np.random.default_rng(11)
    for k in range(60):
        pts = np.cumsum(rng.normal(0, 1.0, (int(rng.integers(2, 200)), 2)), axis=0) + rng.normal(0, 1e3, 2)
        path = PathPolyline(pts, closed=bool(k % 2))
        a, seg, cum = path.points[:-1], path._seg, path._cum
        for _ in range(10):
            p = path.points[int(rng.integers(len(path.points)))] + rng.normal(0, 2.0, 2)
            hint = None if rng.random() < 0.3 else float(rng.uniform(0, path.length))
            seg_len2 = np.einsum("ij,ij->i", seg, seg)
            t = np.clip(np.einsum("ij,ij->i", p - a, seg) / seg_len2, 0.0, 1.0)
            d2 = np.sum((a + t[:, None] * seg - p) ** 2, axis=1)
            s_all = cum[:-1] + t * np.sqrt(seg_len2)
            if hint is not None:
                gap = np.abs(s_all - hint)
                if path.closed:
                    gap = np.minimum(gap, path.length - gap)
                near = (gap <= 2.0) | ((cum[:-1] <= hint + 2.0) & (cum[1:] >= hint - 2.0))
                if np.any(near):
                    d2 = np.where(near, d2, np.inf)
            assert path.project(p, s_hint=hint) == float(s_all[int(np.argmin(d2))])
            s = rng.uniform(-1.0, path.length + 1.0, int(rng.integers(1, 40)))
            w = path._wrap(s)
            i = np.clip(np.searchsorted(cum, w, side="right") - 1, 0, len(seg) - 1)
            xy = path.points[i] + ((w - cum[i]) / (cum[i + 1] - cum[i]))[:, None] * seg[i]
            want = np.column_stack([xy, np.arctan2(seg[i][:, 1], seg[i][:, 0])])
            assert np.array_equal(path.pose_at(s), want)
