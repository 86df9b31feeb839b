"""The override mux: the expert's joystick supersedes the autonomous source, with an e-stop lock.

ROS-free: the ``override_mux`` node feeds it plain values and the node clock's time, so
every decision is a deterministic function of the inputs and ``now`` (tested without ROS).

Semantics follow the Jackal's twist_mux (docs/background.md, section 6) with the differences the
project needs:

* priority: e-stop lock > joystick (while its deadman is held) > autonomous source
  (the MPC while collecting, the policy when deployed);
* a source is *fresh* for ``timeout`` seconds after its last accepted message (receipt
  time, as twist_mux), then stale;
* unlike twist_mux, when no source is fresh the mux outputs an explicit zero command, and
  every output carries a :class:`MuxOutput` status (active source, whether the expert
  overrides, e-stop, a human-readable reason);
* outputs are clamped to the limits; non-finite inputs are dropped (the source counts as
  not updated) and reported;
* time going backwards (a simulation-time reset) clears every source's freshness rather
  than trusting receipt times from the "future"; the e-stop lock survives the reset;
* the joystick is judged by receipt time only: its header stamps are reported (an event
  saying how old or how far ahead they are, e.g. a joystick laptop whose clock lags) but never
  make the mux drop it, so the deadman always wins while held;
* the autonomous source's stamps are checked: out of order, stale on arrival (older than its
  timeout) or more than ``future_stamp_tolerance`` ahead of the mux's clock is dropped;
* after an e-stop release (a False after a lock, or a heartbeat that resumes) nothing moves
  until a source sends a new message: commands received before the release (while locked,
  or before the lock) are never resumed.

The joystick is mapped as ROS 2 teleop_twist_joy maps a sensor_msgs/Joy: holding the
enable (deadman) button drives with the normal scales, holding the turbo button drives
with the turbo scales (in teleop_twist_joy the turbo button enables on its own too),
releasing both hands control back.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields, replace
from typing import Sequence

#: Values of :attr:`MuxOutput.active_source`.
SOURCES = ("joystick", "autonomous", "none")


@dataclass(frozen=True)
class JoyMapping:
    """How a sensor_msgs/Joy becomes (v, omega), as teleop_twist_joy does.

    Parameters
    ----------
    enable_button : int
        Deadman button index (4 = L1 on the Jackal's controller).  Negative: none, so the
        joystick can never drive (``require_enable_button`` of teleop_twist_joy is
        deliberately not offered: an override without a deadman is unsafe).
    enable_turbo_button : int
        Turbo button index (5 = R1); held, it drives with the turbo scales. Negative: none.
    axis_linear, axis_angular : int
        Axes for forward speed (1: left stick up/down) and yaw rate (0: left stick left/right).
    scale_linear, scale_linear_turbo : float
        m/s at full deflection, normal and turbo.
    scale_angular, scale_angular_turbo : float
        rad/s at full deflection, normal and turbo.
    """

    enable_button: int = 4
    enable_turbo_button: int = 5
    axis_linear: int = 1
    axis_angular: int = 0
    scale_linear: float = 0.5
    scale_linear_turbo: float = 1.0
    scale_angular: float = 1.0
    scale_angular_turbo: float = 1.0


@dataclass(frozen=True)
class MuxConfig:
    """Timeouts and output limits of the override mux.

    Parameters
    ----------
    joy : JoyMapping
        Joystick mapping.
    joy_timeout, autonomous_timeout : float
        Seconds a source stays fresh after its last accepted message (0.5 s, as the
        Jackal's twist_mux).
    estop_timeout : float
        When > 0 the e-stop is a heartbeat: without an e-stop message for this long the
        mux locks. 0 (default): the last e-stop message holds forever (a latched topic).
    estop_initially_locked : bool
        Lock state before any e-stop message arrives (default unlocked, so a stack without
        an operator console still drives).
    v_min, v_max : float
        Output linear-speed limits, m/s. ``v_min`` defaults to 0 because the policy's
        action space has no reverse (v in [0, v_max]): a reversing expert command would be
        a demonstration the policy cannot imitate and would be recorded as the executed
        command. Set it negative to let the expert back the robot out by hand.
    omega_max : float
        Output yaw-rate limit, rad/s (symmetric).
    future_stamp_tolerance : float
        Seconds an autonomous command's stamp may be ahead of the mux's clock (clock skew
        between machines); beyond it the command is dropped (a stamp 1e6 s ahead is a broken
        clock, not a command from now). > 0.
    """

    joy: JoyMapping = field(default_factory=JoyMapping)
    joy_timeout: float = 0.5
    autonomous_timeout: float = 0.5
    estop_timeout: float = 0.0
    estop_initially_locked: bool = False
    v_min: float = 0.0
    v_max: float = 1.0
    omega_max: float = 1.0
    future_stamp_tolerance: float = 1.0

    def __post_init__(self):
        for name in ("joy_timeout", "autonomous_timeout", "estop_timeout", "v_min", "v_max", "omega_max",
                     "future_stamp_tolerance"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ValueError(f"mux option {name} must be a finite number, got {value!r}")
        if self.joy_timeout <= 0 or self.autonomous_timeout <= 0:
            raise ValueError(f"mux timeouts must be > 0 s, got joy_timeout={self.joy_timeout}, "
                             f"autonomous_timeout={self.autonomous_timeout}")
        if self.estop_timeout < 0:
            raise ValueError(f"estop_timeout must be >= 0 (0 = latched), got {self.estop_timeout}")
        if not self.v_min <= 0.0 <= self.v_max:
            # Zero must be a legal output: it is what the mux sends when it has nothing.
            raise ValueError(f"need v_min <= 0 <= v_max, got v_min={self.v_min}, v_max={self.v_max}")
        if self.omega_max < 0:
            raise ValueError(f"omega_max must be >= 0, got {self.omega_max}")
        if self.future_stamp_tolerance <= 0:
            raise ValueError(f"future_stamp_tolerance must be > 0 s, got {self.future_stamp_tolerance}")
        for f in fields(JoyMapping):
            value = getattr(self.joy, f.name)
            if f.name.startswith("scale") and not math.isfinite(value):
                raise ValueError(f"joystick {f.name} must be finite, got {value!r}")

    @classmethod
    def from_flat(cls, d: dict) -> "MuxConfig":
        """Build from one flat mapping holding both mux and :class:`JoyMapping` keys."""
        d = dict(d)
        joy_keys = {f.name for f in fields(JoyMapping)}
        mux_keys = {f.name for f in fields(cls)} - {"joy"}
        bad = sorted(set(d) - joy_keys - mux_keys)
        if bad:
            raise ValueError(f"unknown mux option(s) {bad}")
        joy = JoyMapping(**{k: d.pop(k) for k in list(d) if k in joy_keys})
        return replace(cls(joy=joy), **d)


@dataclass(frozen=True)
class MuxOutput:
    """One output command with its status.

    Attributes
    ----------
    v, omega : float
        The command (always finite and within the limits).
    active_source : str
        ``"joystick"``, ``"autonomous"`` or ``"none"`` (zero command).
    expert_override : bool
        The joystick's deadman is held and it is driving.
    estop : bool
        The e-stop lock is engaged.
    reason : str
        Human readable: why this source, or why zero.
    clamped : bool
        The selected command was outside the limits and was clamped.
    events : tuple of str
        Inputs dropped, time resets and the like since the previous output (for logging).
    """

    v: float
    omega: float
    active_source: str
    expert_override: bool
    estop: bool
    reason: str
    clamped: bool = False
    events: tuple = ()


@dataclass
class _Source:
    """Last accepted command of one source; ``received`` is the mux time of acceptance."""

    name: str
    timeout: float
    v: float = 0.0
    omega: float = 0.0
    received: float | None = None
    last_stamp: float | None = None
    engaged: bool = True  # joystick only: deadman (or turbo) held in the last message
    seq: int = 0          # the mux's input counter at acceptance (compared with the last release)

    def age(self, now: float) -> float | None:
        return None if self.received is None else now - self.received

    def fresh(self, now: float) -> bool:
        age = self.age(now)
        return age is not None and 0.0 <= age <= self.timeout

    def reset(self) -> None:
        self.received, self.last_stamp = None, None


def _finite(*values) -> bool:
    try:
        return all(math.isfinite(float(x)) for x in values)
    except (TypeError, ValueError):
        return False


class OverrideMux:
    """Joystick-over-autonomous command mux with an e-stop lock.

    Feed it with :meth:`joy`, :meth:`autonomous` and :meth:`estop`, each with the current
    time ``now`` (seconds, the node clock), and call :meth:`output` at the output rate.
    It never reads a clock, so it is a deterministic function of its inputs.

    Parameters
    ----------
    config : MuxConfig, optional
        Timeouts, limits and the joystick mapping.
    """

    #: Backward time steps up to this (s) are rounding, not a clock reset.
    TIME_TOLERANCE = 1e-3

    def __init__(self, config: MuxConfig | None = None):
        self.config = config or MuxConfig()
        self._joy = _Source("joystick", self.config.joy_timeout, engaged=False)
        self._auto = _Source("autonomous", self.config.autonomous_timeout)
        self._locked = bool(self.config.estop_initially_locked)
        self._estop_received: float | None = None
        self._seq = 0                  # counts inputs, to order them against e-stop releases
        self._release_seq = 0          # the counter at the last release: older commands never resume
        self._last_now: float | None = None
        self._events: list[str] = []
        #: The latest event text (why the last input was dropped), for the caller's log.
        self.last_event = ""
        #: What the last joystick message's stamp said ("" when unremarkable): reported, never
        #: a reason to drop it.
        self.last_joy_stamp_note = ""

    # ------------------------------------------------------------------ time
    def _advance(self, now: float) -> float | None:
        """Track ``now`` and return the time to use; on a real backward jump forget every
        source's freshness.

        A step back smaller than :attr:`TIME_TOLERANCE` is float rounding (seconds as a
        double near 1.8e9 resolve only ~0.2 us; sim-time callbacks and timers share a
        tick), not a reset: time is held at the last value instead. Returns None (and
        records why) when ``now`` itself is unusable.
        """
        if not _finite(now):
            self._event(f"ignored a non-finite time {now!r}")
            return None
        now = float(now)
        if self._last_now is not None and now < self._last_now:
            if self._last_now - now <= self.TIME_TOLERANCE:
                return self._last_now
            # A sim-time reset (or a clock jump): receipt times are now in the future and
            # stamps incomparable, so nothing is fresh until it speaks again. The e-stop
            # lock is a latched state, not a stream, so it is kept (a heartbeat e-stop
            # restarts its timeout at the new time).
            self._event(f"time went backwards by {self._last_now - now:.3f} s (sim time reset?): "
                        "all sources reset to stale")
            self._joy.reset()
            self._auto.reset()
            if self._estop_received is not None:
                self._estop_received = now
        self._last_now = now
        return now

    def _event(self, text: str) -> None:
        self.last_event = text
        # Bounded, so a flood of garbage between outputs cannot grow memory.
        if len(self._events) < 32:
            self._events.append(text)

    def _stamp_ok(self, src: _Source, stamp: float | None, now: float) -> bool:
        """Reject out-of-order and stale-on-arrival stamped messages (stamp 0/None: unstamped)."""
        if stamp is None or stamp == 0.0:
            return True
        if not _finite(stamp):
            self._event(f"{src.name} message dropped: non-finite stamp {stamp!r}")
            return False
        stamp = float(stamp)
        if src.last_stamp is not None and stamp < src.last_stamp:
            if src.last_stamp > now + src.timeout:
                # The remembered stamp is from the future of our clock: the source's
                # clock was reset. Start over from this message.
                src.last_stamp = None
            else:
                self._event(f"{src.name} message dropped: out of order (stamp {stamp:.3f} s "
                            f"older than the last accepted {src.last_stamp:.3f} s)")
                return False
        if now - stamp > src.timeout:
            self._event(f"{src.name} message dropped: stale on arrival (stamp {now - stamp:.3f} s old, "
                        f"timeout {src.timeout} s)")
            return False
        if stamp - now > self.config.future_stamp_tolerance:
            self._event(f"{src.name} message dropped: stamp {stamp - now:.3f} s in the future "
                        f"(tolerance {self.config.future_stamp_tolerance} s)")
            return False
        # A stamp slightly ahead of our clock (another clock, small skew) is accepted:
        # freshness is judged by receipt time, as twist_mux does.
        return True

    def _joy_stamp_note(self, stamp: float | None, now: float) -> str:
        """What a joystick stamp says, for the report only (the joystick is judged by receipt time)."""
        if stamp is None or stamp == 0.0:
            return ""
        if not _finite(stamp):
            return f"joystick stamp {stamp!r} is not finite (accepted: judged by receipt time)"
        lag = now - float(stamp)
        if lag > self._joy.timeout:
            return f"joystick stamp {lag:.3f} s old: its clock lags? (accepted: judged by receipt time)"
        if -lag > self.config.future_stamp_tolerance:
            return f"joystick stamp {-lag:.3f} s in the future (accepted: judged by receipt time)"
        return ""

    def _locked_at(self, now: float) -> bool:
        """The lock in force at ``now``: the latched e-stop, or a missing heartbeat."""
        if self._locked:
            return True
        if self.config.estop_timeout > 0:
            age = None if self._estop_received is None else now - self._estop_received
            return age is None or not 0.0 <= age <= self.config.estop_timeout
        return False

    def _usable(self, src: _Source, now: float) -> bool:
        """Fresh, and received after the last e-stop release."""
        return src.fresh(now) and src.seq > self._release_seq

    # ------------------------------------------------------------------ inputs
    def joy(self, axes: Sequence[float], buttons: Sequence[int], now: float,
            stamp: float | None = None) -> bool:
        """A sensor_msgs/Joy's content; returns whether it was accepted.

        Missing axes read 0 and missing buttons read released, as teleop_twist_joy.
        """
        now = self._advance(now)
        if now is None:
            return False
        m = self.config.joy
        try:
            axes = [float(a) for a in axes]
            buttons = [int(b) for b in buttons]
        except (TypeError, ValueError, OverflowError) as exc:
            self._event(f"joystick message dropped: malformed axes/buttons ({exc})")
            return False

        def axis(i: int) -> float:
            return axes[i] if 0 <= i < len(axes) else 0.0

        def button(i: int) -> bool:
            return 0 <= i < len(buttons) and buttons[i] != 0

        a_lin, a_ang = axis(m.axis_linear), axis(m.axis_angular)
        if not _finite(a_lin, a_ang):
            self._event(f"joystick message dropped: non-finite axes (linear {a_lin}, angular {a_ang})")
            return False
        self.last_joy_stamp_note = self._joy_stamp_note(stamp, now)
        if self.last_joy_stamp_note:
            self._event(self.last_joy_stamp_note)
        turbo, enable = button(m.enable_turbo_button), button(m.enable_button)
        if turbo:
            s_lin, s_ang = m.scale_linear_turbo, m.scale_angular_turbo
        else:
            s_lin, s_ang = m.scale_linear, m.scale_angular
        # Axes are [-1, 1] by the Joy contract; clip so a broken driver cannot ask for more
        # than full deflection.
        self._joy.v = s_lin * min(max(a_lin, -1.0), 1.0)
        self._joy.omega = s_ang * min(max(a_ang, -1.0), 1.0)
        self._joy.engaged = turbo or enable
        self._joy.received = float(now)
        self._seq += 1
        self._joy.seq = self._seq
        return True

    def autonomous(self, v: float, omega: float, now: float, stamp: float | None = None) -> bool:
        """A command of the autonomous source; returns whether it was accepted."""
        now = self._advance(now)
        if now is None:
            return False
        if not _finite(v, omega):
            self._event(f"autonomous command dropped: non-finite (v={v}, omega={omega})")
            return False
        if not self._stamp_ok(self._auto, stamp, now):
            return False
        self._auto.v, self._auto.omega = float(v), float(omega)
        self._auto.received = float(now)
        self._seq += 1
        self._auto.seq = self._seq
        if stamp:
            self._auto.last_stamp = float(stamp)
        return True

    def estop(self, locked: bool, now: float) -> None:
        """The e-stop lock: True locks (zero output) until a False arrives.

        A release (a False while locked, or a heartbeat resuming) makes every command received
        so far unusable: nothing moves until a source sends a new one.
        """
        now = self._advance(now)
        if now is None:
            return
        was_locked = self._locked_at(now)
        self._locked = bool(locked)
        self._estop_received = float(now)
        if was_locked and not self._locked_at(now):
            self._release_seq = self._seq
            self._event("e-stop released: waiting for a new command from a source")

    # ------------------------------------------------------------------ output
    def _describe(self, src: _Source, now: float) -> str:
        age = src.age(now)
        if age is None:
            return f"{src.name} silent"
        if src.fresh(now) and src.seq <= self._release_seq:
            return f"{src.name}: nothing new since the e-stop release"
        return f"{src.name} stale ({age:.2f} s > {src.timeout} s)"

    def output(self, now: float) -> MuxOutput:
        """The command to publish at ``now``, with its status; always finite and in limits."""
        now = self._advance(now)
        events, self._events = tuple(self._events), []
        c = self.config
        if now is None:
            return MuxOutput(0.0, 0.0, "none", False, self._locked, "no usable time: zero", events=events)

        locked = self._locked_at(now)
        why_locked = "e-stop locked" if self._locked else f"e-stop heartbeat missing (> {c.estop_timeout} s)"
        if locked:
            return MuxOutput(0.0, 0.0, "none", False, True, f"{why_locked}: zero", events=events)

        joy_fresh = self._usable(self._joy, now)
        if joy_fresh and self._joy.engaged:
            v, w, clamped = self._clamp(self._joy.v, self._joy.omega)
            reason = "joystick: deadman held, expert overrides" + (" (clamped)" if clamped else "")
            return MuxOutput(v, w, "joystick", True, False, reason, clamped, events)

        if self._usable(self._auto, now):
            v, w, clamped = self._clamp(self._auto.v, self._auto.omega)
            if joy_fresh:
                lead = "autonomous: deadman released"
            else:
                lead = f"autonomous ({self._describe(self._joy, now)})"
            return MuxOutput(v, w, "autonomous", False, False, lead + (" (clamped)" if clamped else ""),
                             clamped, events)

        joy_state = ("joystick deadman released" if joy_fresh
                     else self._describe(self._joy, now))
        reason = f"no fresh source ({joy_state}, {self._describe(self._auto, now)}): zero"
        return MuxOutput(0.0, 0.0, "none", False, False, reason, events=events)

    def _clamp(self, v: float, omega: float) -> tuple[float, float, bool]:
        c = self.config
        cv = min(max(v, c.v_min), c.v_max)
        cw = min(max(omega, -c.omega_max), c.omega_max)
        return cv, cw, (cv != v or cw != omega)


class EstopStream:
    """The e-stop messages of every publisher, heard through several subscriptions, as one stream.

    No single subscription hears every e-stop publisher: a transient-local one does not match a
    volatile publisher (Clearpath's ``platform/emergency_stop``), a volatile one matches both
    kinds but misses the message a latched publisher sent before it joined (an operator's
    latched lock while the mux restarts), a reliable one does not match a best-effort publisher.
    So the node subscribes thrice (transient local, volatile reliable, volatile best effort) and
    feeds each message here with its publisher's source timestamp and sequence number:

    * the same message heard a second time (same timestamp and sequence number) is dropped, so a
      stale copy of a release can never be applied after the lock that followed it;
    * a release older (source timestamp) than the newest message applied is dropped: a newer
      message has spoken (a latched publisher's history can arrive after a live message);
    * a lock is applied whenever it is new, older or not (the safe side: a stale lock stops the
      robot until the next release).

    ``source_ns`` 0 means the middleware gave no timestamp: the message is applied (no
    de-duplication is possible, and dropping could lose a lock).
    """

    def __init__(self, memory: int = 256):
        self._seen: dict = {}               # (source_ns, sequence) -> None, insertion-ordered
        self._memory = int(memory)
        self.newest_ns: int | None = None
        self.duplicates = 0
        self.stale_releases = 0

    def accept(self, locked: bool, source_ns: int, sequence: int = 0) -> bool:
        """Whether this message should be applied (see the class doc)."""
        source_ns = int(source_ns or 0)
        if source_ns <= 0:
            return True
        key = (source_ns, int(sequence or 0))
        if key in self._seen:
            self.duplicates += 1
            return False
        self._seen[key] = None
        if len(self._seen) > self._memory:
            self._seen.pop(next(iter(self._seen)))
        if not locked and self.newest_ns is not None and source_ns < self.newest_ns:
            self.stale_releases += 1
            return False
        self.newest_ns = source_ns if self.newest_ns is None else max(self.newest_ns, source_ns)
        return True
