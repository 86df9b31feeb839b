"""The safety shield: the most probable mode that keeps its distance, else slower, else a stop."""

from __future__ import annotations

import numpy as np
import pytest

from ratatouille.core.shield import SafetyShield, ShieldConfig, human_forecast
from ratatouille.core.state import StateConfig, empty_state, flip_action, flip_state

DT = StateConfig().dt


def state_with(humans: list[list[tuple[float, float]]]):
    """An empty state plus humans given as histories (oldest first) in the robot frame."""
    s = empty_state()
    t = s.robot_history.shape[0]
    arr = np.zeros((len(humans), t, 2), np.float32)
    for i, h in enumerate(humans):
        arr[i, : len(h)] = h
    s.humans, s.human_len = arr, np.array([len(h) for h in humans], np.int64)
    return s


def chunk(v, w, h=3):
    return np.tile([v, w], (h, 1)).astype(np.float64)


STANDING_AHEAD = [[(1.5, 0.0), (1.5, 0.0)]]   # 0.9 m clearance now; 0.15 m after 0.75 m straight
MODES = np.stack([chunk(1.0, 0.0), chunk(1.0, 1.0), chunk(1.0, -1.0), chunk(0.5, 0.0)])
PROBS = np.array([0.5, 0.2, 0.25, 0.05])


def test_a_mode_into_a_standing_person_is_rejected_for_the_next_safe_one():
    shield = SafetyShield(ShieldConfig(), DT)
    d = shield.decide(PROBS, MODES, state_with(STANDING_AHEAD))
    assert d.action == "switched" and d.intervened
    assert d.mode == 2 and d.rank == 1            # the right turn: the second most probable
    np.testing.assert_array_equal(d.chunk, MODES[2])
    assert d.clearance >= ShieldConfig().margin
    # The straight mode would have come within the margin: that is why it was rejected.
    assert shield.clearances(MODES[:1], *human_forecast(state_with(STANDING_AHEAD)))[0] < ShieldConfig().margin


def test_the_most_probable_mode_is_kept_when_it_is_safe():
    far = state_with([[(6.0, 3.0), (6.0, 3.0)]])
    d = SafetyShield().decide(PROBS, MODES, far)
    assert d.action == "kept" and d.mode == 0 and not d.intervened


def test_with_no_safe_mode_the_speed_is_scaled_and_then_the_robot_stops():
    long = np.stack([chunk(1.0, 0.0, h=5)])            # continuous head: one mode
    ahead = state_with([[(2.0, 0.0), (2.0, 0.0)]])      # 1.25 m of travel would end 0.15 m away
    d = SafetyShield().decide([1.0], long, ahead)
    assert d.action == "scaled" and d.scale == 0.75
    np.testing.assert_allclose(d.chunk, 0.75 * long[0])  # same path, slower: v and omega together
    assert d.clearance >= ShieldConfig().margin
    coming = state_with([[(2.0, 0.0), (1.75, 0.0)]])    # walking at the robot at 1 m/s
    d = SafetyShield().decide([1.0], long, coming)
    assert d.action == "stopped" and d.mode == -1
    np.testing.assert_array_equal(d.chunk, np.zeros((5, 2)))


def test_with_no_humans_the_shield_never_changes_the_policy():
    rng = np.random.default_rng(0)
    shield = SafetyShield()
    for _ in range(50):
        modes = np.column_stack([rng.uniform(0, 1, (27, 3, 1)), rng.uniform(-1, 1, (27, 3, 1))]).reshape(27, 3, 2)
        probs = rng.dirichlet(np.ones(27))
        d = shield.decide(probs, modes, empty_state())
        assert d.action == "kept" and d.mode == int(np.argmax(probs))
        np.testing.assert_array_equal(d.chunk, modes[np.argmax(probs)])


@pytest.mark.parametrize("probs, modes, state, why", [
    (PROBS, MODES * np.nan, state_with(STANDING_AHEAD), "NaN"),
    ([np.nan, 0.2, 0.25, 0.05], MODES, state_with(STANDING_AHEAD), "NaN"),
    ([], np.zeros((0, 3, 2)), state_with(STANDING_AHEAD), "no usable modes"),
    (PROBS[:2], MODES, state_with(STANDING_AHEAD), "no usable modes"),
    (PROBS, MODES, state_with([[(np.nan, 0.0), (1.0, 0.0)]]), "humans contain NaN"),
])
def test_bad_inputs_give_a_stop_not_a_crash(probs, modes, state, why):
    d = SafetyShield().decide(probs, modes, state)
    assert d.action == "stopped" and why in d.reason and not np.any(d.chunk)


def test_a_person_already_too_close_does_not_freeze_the_robot():
    """Closer than the margin now: a mode that moves away is safe, one that closes in is not."""
    beside = state_with([[(0.0, 0.75), (0.0, 0.75)]])   # 0.15 m clearance on the left
    modes = np.stack([chunk(0.5, 1.0), chunk(0.5, -1.0)])
    d = SafetyShield().decide([0.7, 0.3], modes, beside)
    assert d.action == "switched" and d.mode == 1       # turning right, away from them


def test_the_decision_of_a_mirrored_world_is_the_mirrored_decision():
    rng = np.random.default_rng(1)
    shield = SafetyShield()
    for _ in range(20):
        humans = [[tuple(p), tuple(p + rng.normal(0, 0.1, 2))] for p in rng.uniform([-1, -3], [4, 3], (4, 2))]
        s = state_with(humans)
        modes = np.column_stack([rng.uniform(0.2, 1, (9, 3, 1)), rng.uniform(-1, 1, (9, 3, 1))]).reshape(9, 3, 2)
        probs = rng.dirichlet(np.ones(9))
        a, b = shield.decide(probs, modes, s), shield.decide(probs, flip_action(modes), flip_state(s))
        assert (a.action, a.mode, a.scale) == (b.action, b.mode, b.scale)
        np.testing.assert_allclose(b.chunk, flip_action(a.chunk), atol=1e-12)


def test_disabled_the_shield_passes_the_most_probable_mode_through():
    d = SafetyShield(ShieldConfig(enabled=False)).decide(PROBS, MODES, state_with(STANDING_AHEAD))
    assert d.action == "kept" and d.mode == 0


@pytest.mark.parametrize("field, value", [("margin", -0.1), ("scales", (0.5, 0.75)), ("substeps", 0),
                                          ("scales", (1.0,))])
def test_bad_settings_are_refused(field, value):
    with pytest.raises(ValueError, match=field):
        ShieldConfig(**{field: value})


def test_the_rollout_is_the_unicycle_model_step_by_step():
    """The batched rollout equals integrating each action in turn with core.geometry.unicycle_step."""
    from ratatouille.core.geometry import unicycle_step

    shield = SafetyShield(ShieldConfig(substeps=2), DT)
    rng = np.random.default_rng(3)
    modes = np.column_stack([rng.uniform(0, 1, (5, 4, 1)), rng.uniform(-1, 1, (5, 4, 1))]).reshape(5, 4, 2)
    modes[0, :, 1] = 0.0                                   # the straight-line branch too
    pose, want = np.zeros((5, 3)), []
    for j in range(4):
        for f in (0.5, 1.0):
            want.append(unicycle_step(pose, modes[:, j, 0], modes[:, j, 1], f * DT)[:, :2])
        pose = unicycle_step(pose, modes[:, j, 0], modes[:, j, 1], DT)
    np.testing.assert_allclose(shield.rollout(modes), np.stack(want, axis=1), atol=1e-12)


def test_the_rollout_reuses_its_last_substep_as_the_action_step():
    """rollout takes each action's end from its last substep (tau = dt exactly): bit for bit the
    positions of the two-call formula (unicycle_step at dt, then at every substep)."""
    from ratatouille.core.geometry import unicycle_step

    rng = np.random.default_rng(3)
    for substeps in (1, 2, 3, 5):
        shield = SafetyShield(ShieldConfig(substeps=substeps), dt=DT)
        modes = np.stack([rng.uniform([-0.2, -1.5], [1.2, 1.5], (3, 2)) for _ in range(27)])
        modes[0, :, 1] = 0.0                                 # the straight-line branch
        modes[1, :, 1] = 1e-7
        m, h, _ = modes.shape
        v, w = modes[..., 0], modes[..., 1]
        heading = np.concatenate([np.zeros((m, 1)), np.cumsum(w * DT, axis=1)[:, :-1]], axis=1)
        at_start = np.zeros((m, h, 3))
        at_start[..., 2] = heading
        step = unicycle_step(at_start, v, w, DT)[..., :2]
        start = np.cumsum(step, axis=1) - step
        tau = np.arange(1, substeps + 1) / substeps * DT
        sub = unicycle_step(at_start[:, :, None, :], v[..., None], w[..., None], tau)
        want = (start[:, :, None, :] + sub[..., :2]).reshape(m, h * substeps, 2)
        assert np.array_equal(shield.rollout(modes), want)
