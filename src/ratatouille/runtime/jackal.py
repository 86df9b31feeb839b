"""A kinematic Clearpath Jackal: unicycle motion with the platform controller's limits.

ROS-free; the ``fake_jackal`` node wraps it. The defaults are the Jackal's
``jackal_velocity_controller`` limits from Clearpath's ``jackal_control/config/control.yaml``
(diff_drive_controller): linear.x max velocity 2.0 m/s and max acceleration 20.0 m/s^2,
angular.z max velocity 4.0 rad/s and max acceleration 25.0 rad/s^2, with min values
defaulting to -max (so the platform itself can reverse; the override mux is what keeps the
policy's commands non-negative). The command timeout is 0.5 s, as docs/background.md, section 5 gives
for the Jazzy platform controller (the older ROS 1 control.yaml used 0.25 s).

The model integrates at a fixed step (``1 / rate_hz``, 50 Hz by default) with the exact
constant-(v, omega) arc of :func:`ratatouille.sim.world.unicycle_step`, the simulator's
integrator, so the fake platform and the simulator move a robot identically.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ratatouille.core.geometry import unicycle_step, wrap_angle


@dataclass(frozen=True)
class JackalConfig:
    """Limits and rates of the fake platform.

    Parameters
    ----------
    v_max : float
        Linear speed limit, m/s (both directions).
    a_max : float
        Linear acceleration limit, m/s^2 (both directions).
    omega_max : float
        Yaw-rate limit, rad/s.
    alpha_max : float
        Yaw acceleration limit, rad/s^2.
    cmd_timeout : float
        Seconds after the last accepted command at which the target drops to zero.
    rate_hz : float
        Integration rate; each step is ``1 / rate_hz`` seconds.
    max_catch_up : float
        Longest gap, s, :meth:`JackalModel.advance_to` integrates step by step; a longer
        gap (a paused process) is skipped without motion, bounding the work per call.
    """

    v_max: float = 2.0
    a_max: float = 20.0
    omega_max: float = 4.0
    alpha_max: float = 25.0
    cmd_timeout: float = 0.5
    rate_hz: float = 50.0
    max_catch_up: float = 1.0

    def __post_init__(self):
        for name in ("v_max", "a_max", "omega_max", "alpha_max", "cmd_timeout", "rate_hz", "max_catch_up"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
                raise ValueError(f"Jackal option {name} must be a finite number > 0, got {value!r}")

    @property
    def dt(self) -> float:
        return 1.0 / self.rate_hz


class JackalModel:
    """Unicycle with velocity/acceleration limits and a command timeout.

    Parameters
    ----------
    config : JackalConfig, optional
        Limits and rates.
    pose : sequence of 3 floats, optional
        Initial (x, y, yaw) in the odometry frame.
    """

    #: Backward time steps up to this (s) are rounding, not a clock reset.
    TIME_TOLERANCE = 1e-3

    def __init__(self, config: JackalConfig | None = None, pose=(0.0, 0.0, 0.0)):
        self.config = config or JackalConfig()
        self.pose = np.asarray(pose, dtype=np.float64).reshape(3).copy()
        self.v = 0.0        # current (limited) velocities, base_link frame
        self.omega = 0.0
        self.time: float | None = None   # model time of the last step
        self._cmd = (0.0, 0.0)
        self._cmd_time: float | None = None

    def command(self, v: float, omega: float, now: float) -> bool:
        """Set the target velocity at time ``now``; non-finite commands are ignored (False).

        An ignored command does not refresh the timeout, so garbage alone stops the robot.
        """
        try:
            v, omega, now = float(v), float(omega), float(now)
        except (TypeError, ValueError):
            return False
        if not (math.isfinite(v) and math.isfinite(omega) and math.isfinite(now)):
            return False
        c = self.config
        self._cmd = (min(max(v, -c.v_max), c.v_max), min(max(omega, -c.omega_max), c.omega_max))
        self._cmd_time = now
        return True

    def commanded(self, now: float) -> tuple[float, float]:
        """The target velocity at ``now``: the last command, or zero once it timed out.

        A command received after ``now`` still applies: steps run on the model's fixed
        grid, which lags the clock by up to one step, and the command is the newest intent.
        """
        if self._cmd_time is None or now - self._cmd_time > self.config.cmd_timeout:
            return 0.0, 0.0
        return self._cmd

    def step(self, now: float) -> None:
        """One fixed step of ``dt`` ending at ``now``: ramp toward the target, then move."""
        c = self.config
        dt = c.dt
        tv, tw = self.commanded(now)
        self.v += min(max(tv - self.v, -c.a_max * dt), c.a_max * dt)
        self.omega += min(max(tw - self.omega, -c.alpha_max * dt), c.alpha_max * dt)
        # Exactly zero when stopped, so odometry shows a still robot, not 1e-17 m/s drift.
        if tv == 0.0 and abs(self.v) < 1e-12:
            self.v = 0.0
        if tw == 0.0 and abs(self.omega) < 1e-12:
            self.omega = 0.0
        self.pose = unicycle_step(self.pose, self.v, self.omega, dt)
        self.time = now

    def advance_to(self, now: float) -> int:
        """Integrate in fixed steps up to ``now`` (the node clock); returns the step count.

        Fixed steps keep the motion independent of timer jitter: a late timer takes two
        steps, an early one none. Time going backwards (a sim-time reset) restarts the
        model clock at ``now`` without moving, and drops the command (its time is gone).
        """
        try:
            now = float(now)
        except (TypeError, ValueError):
            return 0
        if not math.isfinite(now):
            return 0
        c = self.config
        if self.time is not None and self.time - self.TIME_TOLERANCE <= now < self.time:
            # The fixed grid may sit a rounding error ahead of the clock: not a reset.
            return 0
        if self.time is None or now < self.time:
            if self.time is not None:
                self._cmd_time = None
                self.v = self.omega = 0.0
            self.time = now
            return 0
        if now - self.time > c.max_catch_up:
            # Too long a gap to replay (a stopped process): jump without motion.
            self.time = now - c.dt
        n = 0
        # Small tolerance: a 50 Hz timer fires at 19.999... ms, which should still step.
        while self.time + c.dt <= now + 1e-6 * c.dt:
            self.step(self.time + c.dt)
            n += 1
        return n

    @property
    def yaw(self) -> float:
        return float(wrap_angle(self.pose[2]))
