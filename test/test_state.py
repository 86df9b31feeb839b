"""The state builder against hand-computed geometry, flips, and batching."""

import numpy as np
import pytest
import torch

from ratatouille.core.paths import PathPolyline, circle_path, straight_path
from ratatouille.core.state import StateConfig, build_state, collate_states, flip_action, flip_state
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
