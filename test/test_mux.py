"""OverrideMux: priorities, timeouts, e-stop, limits and garbage inputs, without ROS."""

import math

import numpy as np
import pytest

from ratatouille.runtime.mux import EstopStream, JoyMapping, MuxConfig, MuxOutput, OverrideMux

DEADMAN, TURBO = 4, 5


def joy_msg(lin=0.0, ang=0.0, deadman=True, turbo=False):
    """Axes/buttons as a Jackal controller sends them: axis 1 linear, axis 0 angular."""
    axes = [ang, lin, 0.0, 0.0, 0.0, 0.0]
    buttons = [0] * 12
    buttons[DEADMAN] = int(deadman)
    buttons[TURBO] = int(turbo)
    return axes, buttons


def test_zero_when_nothing_ever_arrived():
    out = OverrideMux().output(0.0)
    assert (out.v, out.omega, out.active_source, out.expert_override, out.estop) == (0.0, 0.0, "none", False, False)
    assert "silent" in out.reason


def test_autonomous_drives_when_alone():
    mux = OverrideMux()
    mux.autonomous(0.4, -0.2, now=1.0)
    out = mux.output(1.1)
    assert (out.v, out.omega, out.active_source, out.expert_override) == (0.4, -0.2, "autonomous", False)


def test_joystick_mapping_as_teleop_twist_joy():
    mux = OverrideMux()
    mux.joy(*joy_msg(lin=1.0, ang=-0.5), now=0.0)
    out = mux.output(0.0)
    assert out.active_source == "joystick" and out.expert_override
    assert out.v == pytest.approx(0.5) and out.omega == pytest.approx(-0.5)   # scale 0.5 / 1.0
    mux.joy(*joy_msg(lin=0.8, ang=0.3, deadman=False, turbo=True), now=0.05)  # turbo alone enables
    out = mux.output(0.05)
    assert out.active_source == "joystick"
    assert out.v == pytest.approx(0.8) and out.omega == pytest.approx(0.3)    # turbo 1.0 / 1.0


def test_joystick_mapping_is_configurable():
    cfg = MuxConfig(joy=JoyMapping(enable_button=0, axis_linear=3, axis_angular=2, scale_linear=0.2,
                                   scale_angular=0.5))
    mux = OverrideMux(cfg)
    mux.joy([0.0, 0.0, 1.0, 1.0], [1], now=0.0)
    out = mux.output(0.0)
    assert (out.v, out.omega) == (pytest.approx(0.2), pytest.approx(0.5))


def test_joystick_wins_whenever_deadman_held_and_autonomous_returns_after_release():
    mux = OverrideMux()
    t = 0.0
    for k in range(40):  # 2 s at 20 Hz, both sources streaming
        mux.autonomous(0.9, 0.5, now=t)
        mux.joy(*joy_msg(lin=0.2, ang=-1.0, deadman=True), now=t + 0.01)
        out = mux.output(t + 0.02)
        assert out.active_source == "joystick" and out.expert_override
        assert (out.v, out.omega) == (pytest.approx(0.1), pytest.approx(-1.0))
        t += 0.05
    # Release: the joystick keeps publishing (joy_node autorepeat) without the deadman.
    mux.joy(*joy_msg(lin=0.2, deadman=False), now=t)
    mux.autonomous(0.9, 0.5, now=t)
    out = mux.output(t + 0.01)
    assert out.active_source == "autonomous" and not out.expert_override
    assert (out.v, out.omega) == (0.9, 0.5)
    assert "released" in out.reason


def test_deadman_with_centred_sticks_is_a_stop_override():
    mux = OverrideMux()
    mux.autonomous(0.9, 0.5, now=0.0)
    mux.joy(*joy_msg(deadman=True), now=0.0)
    out = mux.output(0.1)
    assert (out.v, out.omega, out.active_source, out.expert_override) == (0.0, 0.0, "joystick", True)


def test_autonomous_returns_only_if_fresh_after_release():
    mux = OverrideMux()
    mux.autonomous(0.9, 0.0, now=0.0)
    mux.joy(*joy_msg(lin=0.5), now=0.0)
    mux.joy(*joy_msg(deadman=False), now=0.7)
    out = mux.output(0.7)  # the autonomous command is 0.7 s old: stale
    assert out.active_source == "none" and out.v == 0.0
    mux.autonomous(0.3, 0.0, now=0.75)
    assert mux.output(0.8).active_source == "autonomous"


def test_stale_joystick_falls_back_like_twist_mux():
    mux = OverrideMux()
    mux.joy(*joy_msg(lin=1.0), now=0.0)
    assert mux.output(0.5).active_source == "joystick"          # exactly at the timeout: fresh
    assert mux.output(0.51).active_source == "none"             # then stale
    mux.autonomous(0.2, 0.0, now=0.6)
    out = mux.output(0.6)
    assert out.active_source == "autonomous" and "joystick stale" in out.reason


def test_zero_when_all_sources_stale():
    mux = OverrideMux(MuxConfig(joy_timeout=0.3, autonomous_timeout=0.2))
    mux.autonomous(0.5, 0.5, now=0.0)
    mux.joy(*joy_msg(lin=1.0), now=0.0)
    assert mux.output(0.25).active_source == "joystick"
    out = mux.output(0.31)
    assert (out.v, out.omega, out.active_source) == (0.0, 0.0, "none")
    assert "joystick stale" in out.reason and "autonomous stale" in out.reason


def test_estop_lock_holds_until_released():
    mux = OverrideMux()
    mux.estop(True, now=0.0)
    for k in range(100):  # 10 s of both sources insisting
        t = 0.1 * k
        mux.autonomous(1.0, 1.0, now=t)
        mux.joy(*joy_msg(lin=1.0, ang=1.0), now=t)
        out = mux.output(t)
        assert (out.v, out.omega, out.active_source, out.estop, out.expert_override) == (0.0, 0.0, "none", True, False)
        assert "e-stop" in out.reason
    mux.estop(False, now=10.0)
    mux.joy(*joy_msg(lin=1.0), now=10.0)
    out = mux.output(10.0)
    assert out.active_source == "joystick" and not out.estop


def test_estop_survives_time_reset_and_heartbeat_mode():
    mux = OverrideMux()
    mux.estop(True, now=100.0)
    mux.autonomous(0.5, 0.0, now=1.0)  # sim time reset
    assert mux.output(1.0).estop
    hb = OverrideMux(MuxConfig(estop_timeout=1.0))
    assert hb.output(0.0).estop                   # no heartbeat yet: locked
    hb.estop(False, now=0.0)
    hb.autonomous(0.5, 0.0, now=0.5)
    assert hb.output(0.5).active_source == "autonomous"
    hb.autonomous(0.5, 0.0, now=1.4)
    out = hb.output(1.5)                          # heartbeat 1.5 s old
    assert out.estop and out.v == 0.0 and "heartbeat" in out.reason


def test_clamps_to_limits_no_reverse_by_default():
    mux = OverrideMux()
    mux.autonomous(5.0, -7.0, now=0.0)
    out = mux.output(0.0)
    assert (out.v, out.omega, out.clamped) == (1.0, -1.0, True)
    mux.joy(*joy_msg(lin=-1.0, ang=1.0, turbo=True), now=0.0)
    out = mux.output(0.0)
    assert (out.v, out.omega) == (0.0, 1.0)       # v_min 0: the action space has no reverse
    rev = OverrideMux(MuxConfig(v_min=-0.5))
    rev.joy(*joy_msg(lin=-1.0, turbo=True), now=0.0)
    assert rev.output(0.0).v == -0.5


def test_nan_and_inf_inputs_are_dropped_and_reported():
    mux = OverrideMux()
    mux.autonomous(0.3, 0.1, now=0.0)
    assert not mux.autonomous(float("nan"), 0.0, now=0.2)
    assert not mux.autonomous(0.1, float("inf"), now=0.3)
    out = mux.output(0.4)
    assert (out.v, out.omega, out.active_source) == (0.3, 0.1, "autonomous")  # the last good one
    assert any("non-finite" in e for e in out.events) and "non-finite" in mux.last_event
    assert mux.output(0.55).active_source == "none"   # NaN did not refresh the source
    assert not mux.joy([float("nan"), 1.0], [0, 0, 0, 0, 1], now=0.6)
    assert not mux.joy(["x"], [1], now=0.6)
    assert mux.output(0.6).active_source == "none"
    assert mux.output(0.6).events == ()               # events are reported once


def test_short_joy_messages_read_zero_and_released():
    mux = OverrideMux()
    assert mux.joy([0.5], [1, 1], now=0.0)            # no axis 1, no button 4
    assert mux.output(0.0).active_source == "none"
    assert mux.joy([], [0, 0, 0, 0, 1], now=0.0)      # deadman, no axes: a stop override
    out = mux.output(0.0)
    assert (out.active_source, out.v, out.omega) == ("joystick", 0.0, 0.0)


def test_out_of_order_and_stale_stamps():
    mux = OverrideMux()
    assert mux.autonomous(0.5, 0.0, now=10.0, stamp=9.95)
    assert not mux.autonomous(0.9, 0.0, now=10.05, stamp=9.90)   # older than the last accepted
    assert mux.output(10.05).v == 0.5
    assert not mux.autonomous(0.9, 0.0, now=10.1, stamp=9.0)     # stale on arrival
    assert mux.autonomous(0.7, 0.0, now=10.1, stamp=0.0)         # unstamped: accepted
    assert mux.autonomous(0.6, 0.0, now=10.1, stamp=10.9)        # another clock, ahead within tolerance
    assert not mux.autonomous(0.6, 0.0, now=10.1, stamp=12.0)    # ahead beyond the 1 s tolerance: dropped
    assert "in the future" in mux.last_event
    assert mux.autonomous(0.4, 0.0, now=10.2, stamp=10.15)       # source clock was reset vs last 10.9
    assert mux.output(10.2).v == 0.4


def test_time_going_backwards_resets_sources():
    mux = OverrideMux()
    mux.autonomous(0.5, 0.0, now=50.0)
    assert mux.output(50.1).active_source == "autonomous"
    out = mux.output(0.1)                                  # sim time restarted
    assert out.active_source == "none" and any("backwards" in e for e in out.events)
    mux.autonomous(0.2, 0.0, now=0.2, stamp=0.2)
    assert mux.output(0.25).v == 0.2


def test_bad_config_rejected():
    for bad in (dict(joy_timeout=0.0), dict(v_min=0.1), dict(v_max=-1.0), dict(omega_max=float("nan")),
                dict(estop_timeout=-1.0)):
        with pytest.raises(ValueError):
            MuxConfig(**bad)
    with pytest.raises(ValueError, match="unknown"):
        MuxConfig.from_flat({"bogus": 1})
    cfg = MuxConfig.from_flat({"scale_linear": 0.3, "v_max": 0.8})
    assert cfg.joy.scale_linear == 0.3 and cfg.v_max == 0.8


def _garbage(rng):
    r = rng.random()
    if r < 0.2:
        return float(rng.choice([np.nan, np.inf, -np.inf]))
    if r < 0.4:
        return float(rng.choice([-1.0, 1.0]) * 10.0 ** rng.uniform(0, 300))
    return float(rng.uniform(-3, 3))


def test_randomised_inputs_never_nan_over_limit_or_stale():
    """Fuzz: bursts, silences, garbage values, jittered and backward time; check each output
    against an independent oracle of what is fresh."""
    rng = np.random.default_rng(1234)
    cfg = MuxConfig()
    for episode in range(60):
        mux = OverrideMux(cfg)
        t = float(rng.uniform(0, 1000))
        last_joy = last_auto = None   # (time, engaged) of accepted messages, per the oracle
        locked = False
        for _ in range(300):
            kind = rng.random()
            if kind < 0.03:                     # time goes backwards
                t_new = max(0.0, t - float(rng.uniform(0.01, 100)))
                if t_new < t:
                    last_joy = last_auto = None
                t = t_new
            elif kind < 0.10:                   # silence
                t += float(rng.uniform(0.3, 2.0))
            else:
                t += float(rng.exponential(0.02))
            n_events = int(rng.integers(0, 6))  # bursts of several messages at once
            for _ in range(n_events):
                e = rng.random()
                if e < 0.45:
                    axes = [_garbage(rng) for _ in range(int(rng.integers(0, 6)))]
                    buttons = [int(rng.integers(0, 2)) for _ in range(int(rng.integers(0, 8)))]
                    if mux.joy(axes, buttons, now=t):
                        engaged = any(i < len(buttons) and buttons[i] for i in (DEADMAN, TURBO))
                        last_joy = (t, engaged)
                elif e < 0.9:
                    stamp = None if rng.random() < 0.5 else t - float(rng.uniform(-0.1, 0.8))
                    if mux.autonomous(_garbage(rng), _garbage(rng), now=t, stamp=stamp):
                        last_auto = t
                elif e < 0.95:
                    was_locked, locked = locked, bool(rng.random() < 0.5)
                    mux.estop(locked, now=t)
                    if was_locked and not locked:
                        last_joy = last_auto = None     # a release: nothing older resumes
            out = mux.output(t)
            assert math.isfinite(out.v) and math.isfinite(out.omega)
            assert cfg.v_min <= out.v <= cfg.v_max and -cfg.omega_max <= out.omega <= cfg.omega_max
            assert out.active_source in ("joystick", "autonomous", "none")
            joy_fresh = last_joy is not None and t - last_joy[0] <= cfg.joy_timeout
            auto_fresh = last_auto is not None and t - last_auto <= cfg.autonomous_timeout
            if locked:
                expected = "none"
            elif joy_fresh and last_joy[1]:
                expected = "joystick"
            elif auto_fresh:
                expected = "autonomous"
            else:
                expected = "none"
            assert out.active_source == expected, (episode, t, out)
            assert out.estop == locked and out.expert_override == (expected == "joystick")
            if expected == "none":
                assert (out.v, out.omega) == (0.0, 0.0)


def test_rounding_sized_backward_steps_are_not_resets():
    # Callback and timer at the same sim tick can differ by float rounding.
    mux = OverrideMux()
    t = 1797136000.123456
    mux.autonomous(0.5, 0.0, now=t + 1e-7)
    out = mux.output(t)
    assert out.active_source == "autonomous" and out.events == ()
    mux.autonomous(0.5, 0.0, now=t + 0.05)
    assert mux.output(t + 0.05 - 2e-7).active_source == "autonomous"


# ---------------------------------------------------------------- one e-stop stream from several subscriptions
def test_estop_stream_applies_each_message_once_in_publication_order():
    from ratatouille.runtime.mux import EstopStream

    # A latched publisher's release then lock, heard through two subscriptions whose callbacks
    # interleave: the late copy of the release must not unlock.
    s = EstopStream()
    release, lock = (False, 100, 1), (True, 200, 2)
    applied = [m[0] for m in (release, lock, release, lock) if s.accept(*m)]
    assert applied == [False, True] and s.duplicates == 2
    # A latched publisher's history (an old lock) arriving after a newer live message: a lock is
    # applied anyway (the safe side), an old release is not.
    s = EstopStream()
    assert s.accept(False, 500, 7)
    assert s.accept(True, 300, 3)             # older lock: applied
    assert not s.accept(False, 400, 4)        # older release: a newer message has spoken
    assert s.stale_releases == 1
    assert s.accept(False, 600, 8)            # a new release unlocks
    # no source timestamp from the middleware: everything is applied
    s = EstopStream()
    assert all(s.accept(v, 0, 1) for v in (True, True, False))


def test_estop_stream_memory_is_bounded():
    from ratatouille.runtime.mux import EstopStream

    s = EstopStream(memory=8)
    for i in range(1, 100):
        assert s.accept(True, i, i)
    assert len(s._seen) == 8 and not s.accept(True, 99, 99)


def test_deadman_wins_with_a_lagging_joystick_clock():
    """Stamps 5 s old (a joystick laptop whose clock lags): the joystick is judged by receipt
    time, so the expert takes over at every output; the stamp is only reported."""
    mux = OverrideMux()
    wins = 0
    for k in range(40):
        t = 100.0 + 0.05 * k
        assert mux.autonomous(0.9, 0.5, now=t, stamp=t)
        assert mux.joy(*joy_msg(lin=-0.2, ang=0.3), now=t, stamp=t - 5.0)
        assert "5.000 s old" in mux.last_joy_stamp_note
        out = mux.output(t)
        wins += out.active_source == "joystick" and out.expert_override
    assert wins == 40
    assert any("judged by receipt time" in e for e in out.events)
    # out-of-order, future and non-finite joystick stamps are accepted too (reported)
    assert mux.joy(*joy_msg(lin=0.2), now=102.1, stamp=1e9)
    assert "in the future" in mux.last_joy_stamp_note
    assert mux.joy(*joy_msg(lin=0.2), now=102.1, stamp=float("nan"))
    assert mux.output(102.1).active_source == "joystick"
    # and the joystick still times out by receipt time
    assert mux.output(102.1 + 0.6).active_source == "none"


def test_autonomous_stamps_far_in_the_future_are_dropped():
    mux = OverrideMux()
    for ahead in (1e6, 5.0, 1.01):
        assert not mux.autonomous(0.5, 0.0, now=10.0, stamp=10.0 + ahead)
        assert "in the future" in mux.last_event
    assert mux.output(10.0).active_source == "none"
    assert mux.autonomous(0.5, 0.0, now=10.0, stamp=10.9)      # within the tolerance
    assert mux.output(10.0).active_source == "autonomous"
    strict = OverrideMux(MuxConfig(future_stamp_tolerance=0.1))
    assert not strict.autonomous(0.5, 0.0, now=10.0, stamp=10.2)
    with pytest.raises(ValueError, match="future_stamp_tolerance"):
        MuxConfig(future_stamp_tolerance=0.0)


@pytest.mark.parametrize("source", ["joystick", "autonomous"])
def test_estop_release_moves_nothing_until_a_new_message(source):
    """Commands received while locked (or before the lock) are not resumed after the release."""
    def send(mux, t):
        if source == "joystick":
            return mux.joy(*joy_msg(lin=0.8), now=t)
        return mux.autonomous(0.8, 0.0, now=t)

    mux = OverrideMux()
    assert send(mux, 0.0)
    assert mux.output(0.0).active_source == source
    mux.estop(True, now=0.05)
    for k in range(5):                         # the source insists while locked
        send(mux, 0.1 + 0.05 * k)
        assert mux.output(0.1 + 0.05 * k).estop
    mux.estop(False, now=0.4)
    moving = [mux.output(0.4 + 0.02 * k) for k in range(10)]   # within the 0.5 s timeout of the last command
    assert [o.v for o in moving] == [0.0] * 10
    assert all(o.active_source == "none" and not o.estop for o in moving)
    assert "nothing new since the e-stop release" in moving[0].reason
    assert send(mux, 0.65)                     # a new message after the release drives
    out = mux.output(0.65)
    assert out.active_source == source and out.v > 0.0


def test_heartbeat_resuming_is_a_release():
    hb = OverrideMux(MuxConfig(estop_timeout=0.5))
    hb.estop(False, now=0.0)
    hb.autonomous(0.5, 0.0, now=0.1)
    assert hb.output(0.1).active_source == "autonomous"
    hb.autonomous(0.5, 0.0, now=0.7)           # heartbeat missing: locked, this one is not resumed
    assert hb.output(0.7).estop
    hb.estop(False, now=0.8)                   # the heartbeat resumes
    assert hb.output(0.8).active_source == "none"
    hb.autonomous(0.5, 0.0, now=0.85)
    assert hb.output(0.85).active_source == "autonomous"
    # a repeated release while unlocked is no release: fresh commands keep driving
    hb.estop(False, now=0.9)
    assert hb.output(0.9).active_source == "autonomous"


def test_estop_initially_locked_holds_until_the_first_release():
    """With estop_initially_locked the robot stays still before any e-stop message, whatever the
    sources send; the default (unlocked) drives. (Ignoring the option must fail here.)"""
    locked = OverrideMux(MuxConfig(estop_initially_locked=True))
    free = OverrideMux()
    for mux in (locked, free):
        mux.autonomous(0.5, 0.1, now=0.0)
        mux.joy(*joy_msg(lin=1.0), now=0.0)
    out = locked.output(0.05)
    assert (out.v, out.omega, out.estop, out.active_source) == (0.0, 0.0, True, "none")
    assert free.output(0.05).active_source == "joystick"
    locked.estop(False, now=0.1)
    locked.joy(*joy_msg(lin=1.0), now=0.2)
    out = locked.output(0.2)
    assert out.active_source == "joystick" and not out.estop and out.v > 0.0


def test_dropped_messages_say_exactly_why():
    """The event text for each kind of drop (what the node logs), with the numbers in it."""
    mux = OverrideMux()
    assert mux.autonomous(0.5, 0.0, now=10.0, stamp=10.0)
    assert not mux.autonomous(0.5, 0.0, now=10.1, stamp=9.9)
    assert mux.last_event == ("autonomous message dropped: out of order (stamp 9.900 s older than the last "
                              "accepted 10.000 s)")
    assert not mux.autonomous(0.5, 0.0, now=11.0, stamp=10.3)
    assert mux.last_event == "autonomous message dropped: stale on arrival (stamp 0.700 s old, timeout 0.5 s)"
    assert not mux.autonomous(0.5, 0.0, now=11.0, stamp=12.5)
    assert mux.last_event == "autonomous message dropped: stamp 1.500 s in the future (tolerance 1.0 s)"
    assert not mux.autonomous(0.5, 0.0, now=11.0, stamp=float("nan"))
    assert mux.last_event == "autonomous message dropped: non-finite stamp nan"
    mux.output(5.0)
    assert mux.last_event == "time went backwards by 6.000 s (sim time reset?): all sources reset to stale"
    assert mux.output(float("inf")).reason == "no usable time: zero"
    assert mux.last_event == "ignored a non-finite time inf"


def test_stamp_boundaries_are_inclusive_where_the_rule_says_within():
    mux = OverrideMux()
    assert mux.autonomous(0.5, 0.0, now=10.0, stamp=9.5)             # exactly the 0.5 s timeout: fresh
    assert mux.autonomous(0.5, 0.0, now=10.0, stamp=11.0)            # exactly 1.0 s ahead: accepted
    assert not OverrideMux().autonomous(0.5, 0.0, now=10.0, stamp=11.001)
    assert mux.autonomous(0.4, 0.0, now=10.0, stamp=11.0)            # a repeated stamp is not out of order
    assert OverrideMux().autonomous(0.4, 0.0, now=10.0, stamp=0.0)   # 0 = unstamped: judged by receipt
    assert OverrideMux().autonomous(0.4, 0.0, now=10.0, stamp=1.0) is False   # a real, old stamp


def test_event_buffer_is_bounded_and_emptied_by_each_output():
    mux = OverrideMux()
    for k in range(100):
        mux.autonomous(float("nan"), 0.0, now=1.0)
    events = mux.output(1.0).events
    assert len(events) == 32 and all("non-finite" in e for e in events)
    assert mux.output(1.1).events == ()


@pytest.mark.parametrize("kwargs", [{"autonomous_timeout": 0.0}, {"joy_timeout": 0.0}, {"v_max": 0.0, "v_min": 0.0},
                                    {"omega_max": -0.1}, {"estop_timeout": -1.0}, {"v_min": 0.1}])
def test_each_limit_is_checked(kwargs):
    if kwargs == {"v_max": 0.0, "v_min": 0.0}:
        MuxConfig(**kwargs)                                          # zero speed limits are legal (a parked robot)
        MuxConfig(omega_max=0.0)
        return
    with pytest.raises(ValueError, match="must be|need v_min"):
        MuxConfig(**kwargs)


# ---------------------------------------------------------------- each status and text, each boundary
def test_each_output_status_says_exactly_why():
    mux = OverrideMux()
    assert mux.output(0.0) == MuxOutput(0.0, 0.0, "none", False, False,
                                        "no fresh source (joystick silent, autonomous silent): zero")
    mux.autonomous(0.4, 0.1, now=0.0)
    assert mux.output(0.0) == MuxOutput(0.4, 0.1, "autonomous", False, False, "autonomous (joystick silent)")
    mux.autonomous(3.0, 0.1, now=0.1)
    assert mux.output(0.1) == MuxOutput(1.0, 0.1, "autonomous", False, False,
                                        "autonomous (joystick silent) (clamped)", True)
    mux.joy(*joy_msg(lin=0.5, ang=0.2), now=0.1)
    assert mux.output(0.1) == MuxOutput(0.25, 0.2, "joystick", True, False, "joystick: deadman held, expert overrides")
    mux.joy(*joy_msg(lin=-0.5, ang=0.2), now=0.2)         # no reverse by default
    assert mux.output(0.2) == MuxOutput(0.0, 0.2, "joystick", True, False,
                                        "joystick: deadman held, expert overrides (clamped)", True)
    mux.joy(*joy_msg(lin=0.5, deadman=False), now=0.3)
    assert mux.output(0.3) == MuxOutput(1.0, 0.1, "autonomous", False, False, "autonomous: deadman released (clamped)",
                                        True)
    mux.autonomous(0.3, 0.0, now=0.3)
    assert mux.output(0.3) == MuxOutput(0.3, 0.0, "autonomous", False, False, "autonomous: deadman released")
    assert mux.output(0.9) == MuxOutput(0.0, 0.0, "none", False, False,
                                        "no fresh source (joystick stale (0.60 s > 0.5 s), autonomous stale "
                                        "(0.60 s > 0.5 s)): zero")
    mux.joy(*joy_msg(lin=0.5, deadman=False), now=1.0)
    assert mux.output(1.0) == MuxOutput(0.0, 0.0, "none", False, False,
                                        "no fresh source (joystick deadman released, autonomous stale "
                                        "(0.70 s > 0.5 s)): zero")
    mux.estop(True, now=1.0)
    assert mux.output(1.0) == MuxOutput(0.0, 0.0, "none", False, True, "e-stop locked: zero")
    hb = OverrideMux(MuxConfig(estop_timeout=0.25))
    assert hb.output(0.0) == MuxOutput(0.0, 0.0, "none", False, True, "e-stop heartbeat missing (> 0.25 s): zero")


def test_clamped_flags_either_axis_and_only_when_clamped():
    mux = OverrideMux()
    for (v, w), want in (((0.5, 0.5), (0.5, 0.5, False)), ((1.5, 0.5), (1.0, 0.5, True)),
                         ((0.5, -1.5), (0.5, -1.0, True)), ((1.0, -1.0), (1.0, -1.0, False))):
        mux.autonomous(v, w, now=0.0)
        out = mux.output(0.0)
        assert (out.v, out.omega, out.clamped) == want, (v, w)


def test_joystick_axes_are_clipped_to_full_deflection_before_scaling():
    # Wide limits, so the mux's own clamp cannot hide a deflection beyond [-1, 1].
    mux = OverrideMux(MuxConfig(v_min=-2.0, v_max=2.0, omega_max=3.0))
    for lin, ang, want in ((2.0, 3.0, (0.5, 1.0)), (-2.0, -3.0, (-0.5, -1.0)), (0.4, -0.6, (0.2, -0.6))):
        assert mux.joy(*joy_msg(lin=lin, ang=ang), now=0.0)
        out = mux.output(0.0)
        assert (out.v, out.omega) == pytest.approx(want) and out.clamped is False, (lin, ang)


def test_unusable_time_gives_a_zero_that_keeps_the_lock_and_the_events():
    mux = OverrideMux()
    assert mux.joy(*joy_msg(lin=1.0), now=float("nan")) is False
    assert mux.autonomous(0.5, 0.0, now=float("inf")) is False
    out = mux.output(float("nan"))
    assert out == MuxOutput(0.0, 0.0, "none", False, False, "no usable time: zero", False,
                            ("ignored a non-finite time nan", "ignored a non-finite time inf",
                             "ignored a non-finite time nan"))
    mux.estop(True, now=1.0)
    assert mux.output(float("nan")).estop is True
    assert OverrideMux().output("soon").reason == "no usable time: zero"     # not a number at all
    assert OverrideMux().output(None).reason == "no usable time: zero"


def test_events_since_the_last_output_come_with_a_locked_output():
    mux = OverrideMux()
    mux.estop(True, now=0.0)
    assert not mux.autonomous(float("nan"), 0.0, now=0.1)
    out = mux.output(0.1)
    assert out.estop and out.events == ("autonomous command dropped: non-finite (v=nan, omega=0.0)",)


def test_non_numbers_are_dropped_not_raised():
    mux = OverrideMux()
    assert mux.autonomous(None, 0.0, now=1.0) is False
    assert mux.last_event == "autonomous command dropped: non-finite (v=None, omega=0.0)"
    assert mux.autonomous("fast", 0.0, now=1.0) is False
    assert mux.output(1.0).active_source == "none"


def test_joystick_drops_say_exactly_why():
    mux = OverrideMux()
    assert mux.last_event == "" and mux.last_joy_stamp_note == ""           # nothing happened yet
    assert not mux.joy([1.0, float("nan")], [0, 0, 0, 0, 1], now=0.0)
    assert mux.last_event == "joystick message dropped: non-finite axes (linear nan, angular 1.0)"
    assert not mux.joy(["x"], [1], now=0.0)
    assert mux.last_event.startswith("joystick message dropped: malformed axes/buttons (") and "'x'" in mux.last_event


def test_joystick_stamp_notes_and_their_boundaries():
    mux = OverrideMux()
    for stamp in (None, 0.0, 10.0, 9.5, 11.0):           # unstamped; now; exactly 0.5 s old; exactly 1 s ahead
        assert mux.joy(*joy_msg(lin=0.2), now=10.0, stamp=stamp)
        assert mux.last_joy_stamp_note == "", stamp
    assert mux.output(10.0).events == ()                 # nothing to report
    assert mux.joy(*joy_msg(lin=0.2), now=10.0, stamp=1.0)            # a real (old) stamp, not "unstamped"
    assert mux.last_joy_stamp_note == "joystick stamp 9.000 s old: its clock lags? (accepted: judged by receipt time)"
    assert mux.joy(*joy_msg(lin=0.2), now=10.0, stamp=12.5)
    assert mux.last_joy_stamp_note == "joystick stamp 2.500 s in the future (accepted: judged by receipt time)"
    assert mux.joy(*joy_msg(lin=0.2), now=10.0, stamp=float("inf"))
    assert mux.last_joy_stamp_note == "joystick stamp inf is not finite (accepted: judged by receipt time)"
    assert mux.output(10.0).events == (
        "joystick stamp 9.000 s old: its clock lags? (accepted: judged by receipt time)",
        "joystick stamp 2.500 s in the future (accepted: judged by receipt time)",
        "joystick stamp inf is not finite (accepted: judged by receipt time)")


def test_a_repeated_stamp_within_the_window_is_accepted():
    mux = OverrideMux()
    assert mux.autonomous(0.5, 0.0, now=10.0, stamp=9.9)
    assert mux.autonomous(0.4, 0.0, now=10.05, stamp=9.9)     # the same stamp again: not out of order
    assert mux.output(10.05).v == 0.4


def test_source_clock_reset_boundary_and_a_dropped_message_after_it():
    # The remembered stamp exactly one timeout ahead of the clock is not (yet) a clock reset.
    mux = OverrideMux()
    assert mux.autonomous(0.5, 0.0, now=10.0, stamp=10.5)
    assert not mux.autonomous(0.4, 0.0, now=10.0, stamp=10.25)
    assert mux.last_event.startswith("autonomous message dropped: out of order")
    # Beyond it the source's clock was reset: the old stamp is forgotten, even when the message
    # that revealed it is then dropped (stale), so the next one is judged afresh.
    mux = OverrideMux()
    assert mux.autonomous(0.5, 0.0, now=10.0, stamp=10.9)
    assert not mux.autonomous(0.4, 0.0, now=10.1, stamp=9.0)
    assert mux.last_event.startswith("autonomous message dropped: stale on arrival")
    assert mux.autonomous(0.3, 0.0, now=10.2, stamp=10.15)
    assert mux.output(10.2).v == 0.3


def test_backward_step_of_exactly_the_tolerance_is_rounding():
    mux = OverrideMux()
    mux.autonomous(0.5, 0.0, now=OverrideMux.TIME_TOLERANCE)
    out = mux.output(0.0)                                 # 1e-3 s back: held, not a reset
    assert out.active_source == "autonomous" and out.events == ()


def test_heartbeat_restarts_at_a_time_reset_and_its_timeout_is_inclusive():
    hb = OverrideMux(MuxConfig(estop_timeout=0.5))
    hb.estop(False, now=1.0)
    hb.autonomous(0.5, 0.0, now=1.0)
    assert not hb.output(1.5).estop                       # exactly 0.5 s: still alive
    assert hb.output(1.5001).estop
    hb = OverrideMux(MuxConfig(estop_timeout=0.5))
    hb.estop(False, now=100.0)
    out = hb.output(2.0)                                  # sim time reset: the heartbeat's timeout restarts now
    assert not out.estop and any("backwards" in e for e in out.events)
    assert not hb.output(2.5).estop and hb.output(2.6).estop


def test_a_release_is_an_event_and_old_commands_read_stale_once_stale():
    mux = OverrideMux()
    mux.autonomous(0.5, 0.0, now=0.0)
    mux.estop(True, now=0.05)
    mux.estop(False, now=0.1)
    assert mux.last_event == "e-stop released: waiting for a new command from a source"
    out = mux.output(0.1)
    assert out.events == ("e-stop released: waiting for a new command from a source",)
    assert out.reason == "no fresh source (joystick silent, autonomous: nothing new since the e-stop release): zero"
    assert mux.output(0.6).reason == "no fresh source (joystick silent, autonomous stale (0.60 s > 0.5 s)): zero"


def test_config_refusals_name_the_option_and_the_value():
    with pytest.raises(ValueError, match=r"^mux option omega_max must be a finite number, got nan$"):
        MuxConfig(omega_max=float("nan"))
    with pytest.raises(ValueError, match=r"^mux option v_max must be a finite number, got '1'$"):
        MuxConfig(v_max="1")
    with pytest.raises(ValueError, match=r"^joystick scale_linear must be finite, got inf$"):
        MuxConfig(joy=JoyMapping(scale_linear=float("inf")))
    with pytest.raises(ValueError, match=r"^joystick scale_angular_turbo must be finite, got nan$"):
        MuxConfig(joy=JoyMapping(scale_angular_turbo=float("nan")))
    MuxConfig(joy=JoyMapping(enable_button=-1))          # a negative index is legal: no button
    with pytest.raises(ValueError, match=r"^unknown mux option\(s\) \['joy'\]$"):
        MuxConfig.from_flat({"joy": JoyMapping()})       # flat means flat: the mapping's keys, not a mapping


def test_estop_stream_keys_sequences_and_counts():
    s = EstopStream()
    assert s.accept(True, 100)
    assert not s.accept(True, 100, 0)                     # no sequence = sequence 0: the same message
    assert s.accept(True, 100, 1)                         # the same stamp, another sequence: a new message
    assert s.accept(False, 100, 2)                        # a release as new as the newest: applied
    assert s.accept(True, 1, 1) and not s.accept(True, 1, 1)   # 1 ns is a timestamp (only <= 0 is none)
    s = EstopStream()
    assert s.accept(True, 500, 5)
    assert not s.accept(False, 300, 3) and not s.accept(False, 400, 4)
    assert s.stale_releases == 2 and s.duplicates == 0


def test_estop_stream_remembers_the_last_256_messages_by_default():
    s = EstopStream()
    for i in range(1, 258):                               # 257 messages: the first is forgotten
        assert s.accept(True, i, i)
    assert s.accept(True, 1, 1)                           # (a lock: applied although old)
    assert not s.accept(True, 257, 257)
