"""JackalModel: arcs, limits, command timeout, garbage, time resets (no ROS)."""

import math

import numpy as np
import pytest

from ratatouille.runtime.jackal import JackalConfig, JackalModel


def run(model, v, w, t0, t1, cmd=True):
    """Command (v, w) every 20 ms from t0 to t1 while advancing the model."""
    t = t0
    while t < t1 - 1e-9:
        if cmd:
            model.command(v, w, t)
        t += 0.02
        model.advance_to(t)
    return t


def test_known_arc():
    # Effectively unlimited acceleration so the arc is exact from the first step.
    m = JackalModel(JackalConfig(a_max=1e6, alpha_max=1e6))
    m.advance_to(0.0)
    v, w = 0.5, math.pi / 2.0
    t = run(m, v, w, 0.0, 2.0)  # 100 steps: a half turn of radius v / w
    assert t == pytest.approx(2.0)
    x, y, th = m.pose
    r = v / w
    assert x == pytest.approx(r * math.sin(w * t), abs=1e-9) and y == pytest.approx(r * (1 - math.cos(w * t)), abs=1e-9)
    assert x == pytest.approx(0.0, abs=1e-9) and y == pytest.approx(2 * r, abs=1e-9)
    assert abs(math.remainder(th - math.pi, 2 * math.pi)) < 1e-9
    assert (m.v, m.omega) == (v, w)


def test_acceleration_and_velocity_limits():
    cfg = JackalConfig()
    m = JackalModel(cfg)
    m.advance_to(0.0)
    m.command(10.0, -10.0, 0.0)
    m.advance_to(0.02)
    assert m.v == pytest.approx(cfg.a_max * cfg.dt)           # 0.4 m/s after one 20 ms step
    assert m.omega == pytest.approx(-cfg.alpha_max * cfg.dt)  # 0.5 rad/s
    run(m, 10.0, -10.0, 0.02, 1.0)
    assert m.v == cfg.v_max and m.omega == -cfg.omega_max      # saturated at 2 m/s, 4 rad/s
    prev = m.v
    m.command(-10.0, 0.0, 1.0)
    m.advance_to(1.02)
    assert prev - m.v == pytest.approx(cfg.a_max * cfg.dt)    # deceleration is limited too


def test_stops_after_command_timeout():
    m = JackalModel()
    m.advance_to(0.0)
    t = run(m, 1.0, 0.3, 0.0, 1.0)
    assert m.v == 1.0
    last_cmd = t - 0.02
    # No more commands: keeps going until 0.5 s after the last one, then decelerates to 0.
    m.advance_to(last_cmd + 0.49)
    assert m.v == 1.0
    m.advance_to(last_cmd + 0.5 + 0.2)
    assert (m.v, m.omega) == (0.0, 0.0)
    still = m.pose.copy()
    m.advance_to(last_cmd + 3.0)
    np.testing.assert_array_equal(m.pose, still)


def test_nan_commands_ignored_and_do_not_refresh_timeout():
    m = JackalModel()
    m.advance_to(0.0)
    assert m.command(0.5, 0.0, 0.0)
    assert not m.command(float("nan"), 0.0, 0.1)
    assert not m.command(0.5, float("inf"), 0.1)
    assert not m.command("fast", 0.0, 0.1)
    m.advance_to(0.3)
    assert m.v == 0.5
    for k in range(30):
        m.command(float("nan"), float("nan"), 0.3 + 0.02 * k)
    m.advance_to(0.9)
    assert m.v == 0.0 and np.all(np.isfinite(m.pose))


def test_fixed_steps_independent_of_call_pattern():
    a, b = JackalModel(), JackalModel()
    for m in (a, b):
        m.advance_to(0.0)
        m.command(0.8, -0.4, 0.0)
    a.advance_to(0.4)                       # one late call
    for t in np.arange(0.013, 0.4, 0.013):  # many jittery calls
        b.advance_to(float(t))
    b.advance_to(0.4)
    np.testing.assert_allclose(a.pose, b.pose, atol=1e-12)


def test_time_backwards_and_long_gaps():
    m = JackalModel()
    m.advance_to(100.0)
    run(m, 1.0, 0.0, 100.0, 101.0)
    x = m.pose[0]
    assert m.advance_to(0.5) == 0                 # sim time reset: no motion, command dropped
    assert m.pose[0] == x and m.v == 0.0
    m.advance_to(0.6)
    assert m.pose[0] == x
    m.command(1.0, 0.0, 0.6)
    steps = m.advance_to(1e6)                     # a huge gap is skipped, not replayed
    assert steps <= 1 and np.all(np.isfinite(m.pose))
    assert m.advance_to(float("nan")) == 0


def test_bad_config_rejected():
    for bad in (dict(v_max=0.0), dict(rate_hz=-50.0), dict(cmd_timeout=float("inf"))):
        with pytest.raises(ValueError):
            JackalConfig(**bad)


def test_randomised_commands_stay_within_limits():
    rng = np.random.default_rng(7)
    cfg = JackalConfig()
    m = JackalModel(cfg)
    t = 0.0
    m.advance_to(t)
    for _ in range(3000):
        t += float(rng.exponential(0.02))
        vals = rng.choice([np.nan, np.inf, 1e300, -1e300, 0.0], size=2) if rng.random() < 0.3 \
            else rng.uniform(-5, 5, size=2)
        if rng.random() < 0.7:
            m.command(float(vals[0]), float(vals[1]), t)
        pv, pw = m.v, m.omega
        n = m.advance_to(t)
        assert abs(m.v) <= cfg.v_max and abs(m.omega) <= cfg.omega_max
        assert abs(m.v - pv) <= n * cfg.a_max * cfg.dt + 1e-9
        assert abs(m.omega - pw) <= n * cfg.alpha_max * cfg.dt + 1e-9
        assert np.all(np.isfinite(m.pose))


def test_command_newer_than_the_step_applies_and_rounding_is_not_a_reset():
    m = JackalModel()
    m.advance_to(0.0)
    run(m, 1.0, 0.0, 0.0, 1.0)
    assert m.v == 1.0
    # A command received a moment after the step time the next step ends on: still applies.
    m.command(1.0, 0.0, m.time + 0.0205)
    m.advance_to(m.time + 0.021)
    assert m.v == 1.0
    x = m.pose[0]
    assert m.advance_to(m.time - 1e-9) == 0 and m.v == 1.0 and m.pose[0] == x
