"""Receding horizon and ACT-style temporal ensembling of action chunks."""

import numpy as np
import pytest

from ratatouille.core.chunk_execution import ChunkExecutionConfig, ChunkExecutor


def _chunks(seed, n=8, h=3):
    return np.random.default_rng(seed).uniform(-1, 1, (n, h, 2))


def test_receding_horizon_executes_the_first_action_of_each_new_chunk():
    ex = ChunkExecutor()
    assert ex.config.mode == "receding"
    for c in _chunks(0):
        np.testing.assert_array_equal(ex.step(c), c[0])


def test_ensemble_matches_hand_computed_exponential_weights():
    m = 0.7
    ex = ChunkExecutor(ChunkExecutionConfig(mode="ensemble", ensemble_m=m))
    chunks = _chunks(1, n=6, h=3)
    for k, c in enumerate(chunks):
        got = ex.step(c)
        # Predictions made at steps k-2, k-1, k cover step k; oldest gets weight exp(0).
        idx = [j for j in range(max(0, k - 2), k + 1)]
        acts = np.array([chunks[j][k - j] for j in idx])
        w = np.exp(-m * np.arange(len(idx)))
        np.testing.assert_allclose(got, (w[:, None] * acts).sum(0) / w.sum(), atol=1e-12)


def test_ensemble_of_a_constant_plan_is_that_plan_and_m_zero_is_the_mean():
    ex = ChunkExecutor(ChunkExecutionConfig(mode="ensemble", ensemble_m=2.0))
    for _ in range(5):
        np.testing.assert_allclose(ex.step(np.tile([0.4, -0.2], (3, 1))), [0.4, -0.2])
    ex = ChunkExecutor(ChunkExecutionConfig(mode="ensemble", ensemble_m=0.0))
    ex.step(np.array([[1.0, 1.0], [0.0, 0.0]]))
    np.testing.assert_allclose(ex.step(np.array([[1.0, 1.0], [0.0, 0.0]])), [0.5, 0.5])
    # The first chunk has length 2, so at the third step it no longer takes part.
    np.testing.assert_allclose(ex.step(np.array([[1.0, 1.0], [0.0, 0.0]])), [0.5, 0.5])


def test_gap_in_stamps_discards_old_predictions():
    ex = ChunkExecutor(ChunkExecutionConfig(mode="ensemble", ensemble_m=0.0))
    ex.step(np.tile([1.0, 0.0], (3, 1)), stamp=0.0)
    ex.step(np.tile([1.0, 0.0], (3, 1)), stamp=0.25)
    # 1 s later: the old chunks do not line up with this step any more.
    np.testing.assert_allclose(ex.step(np.tile([0.2, 0.3], (3, 1)), stamp=1.25), [0.2, 0.3])
    # Time going backwards resets too.
    np.testing.assert_allclose(ex.step(np.tile([0.6, 0.0], (3, 1)), stamp=0.5), [0.6, 0.0])


def test_bad_chunks_and_configs_are_rejected():
    ex = ChunkExecutor(ChunkExecutionConfig(mode="ensemble"))
    with pytest.raises(ValueError, match="NaN"):
        ex.step(np.array([[np.nan, 0.0]]))
    with pytest.raises(ValueError, match="shape"):
        ex.step(np.zeros((3,)))
    # Nothing was recorded by the failed calls.
    np.testing.assert_allclose(ex.step(np.array([[0.3, 0.1]])), [0.3, 0.1])
    with pytest.raises(ValueError, match="mode"):
        ChunkExecutionConfig(mode="chunk")
    with pytest.raises(ValueError):
        ChunkExecutionConfig(ensemble_m=-1.0)


def _ensemble():
    return ChunkExecutor(ChunkExecutionConfig(mode="ensemble", ensemble_m=0.0, dt=0.25))


@pytest.mark.parametrize("gap, kept", [(0.0, True), (0.2, True), (0.375, True), (0.376, False), (-0.01, False)])
def test_gap_rule_at_its_boundaries(gap, kept):
    """Older predictions count only while steps stay within 1.5 periods (0.375 s) and go forward;
    a repeated stamp (gap 0) is a step, not a reset."""
    ex = _ensemble()
    ex.step(np.array([[1.0, 0.0], [1.0, 0.0]]), stamp=10.0)
    got = ex.step(np.array([[0.0, 0.0], [0.0, 0.0]]), stamp=10.0 + gap)
    np.testing.assert_allclose(got, [0.5, 0.0] if kept else [0.0, 0.0])


def test_stamps_work_again_after_a_reset_and_large_times():
    ex = _ensemble()
    ex.step(np.ones((2, 2)), stamp=1.7e9)
    ex.reset()
    np.testing.assert_allclose(ex.step(np.zeros((2, 2)), stamp=1.7e9 + 0.25), [0.0, 0.0])
    np.testing.assert_allclose(ex.step(np.ones((2, 2)), stamp=1.7e9 + 0.5), [0.5, 0.5])


def test_integer_chunks_are_read_as_floats():
    ex = _ensemble()
    ex.step(np.array([[1, 0], [1, 0]]))
    np.testing.assert_allclose(ex.step(np.array([[0, 1], [0, 1]])), [0.5, 0.5])


@pytest.mark.parametrize("bad", [np.zeros((3, 3)), np.zeros((0, 2)), np.zeros(2)])
def test_malformed_chunk_shapes_are_refused_with_the_shape(bad):
    with pytest.raises(ValueError, match=r"action chunk must have shape \(H, 2\), got"):
        _ensemble().step(bad)


def test_bad_settings_name_the_setting():
    with pytest.raises(ValueError, match="ensemble_m must be a finite number >= 0"):
        ChunkExecutionConfig(ensemble_m=float("nan"))
    with pytest.raises(ValueError, match="dt must be positive"):
        ChunkExecutionConfig(dt=0.0)
    with pytest.raises(ValueError, match="action chunk contains NaN or inf"):
        _ensemble().step(np.array([[np.nan, 0.0]]))
