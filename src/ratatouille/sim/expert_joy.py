"""The simulator's expert as the person holding the joystick (ROS-free; sim_bridge wraps it).

Data collection as in the paper: the MPC drives and a person overrides it with a joystick
when people require it. In simulation that person is the existing mix driver
(:class:`ratatouille.sim.drivers.MixDriver`: the privileged expert judges the MPC's plan and
takes over past its cost threshold, hands back after it stays calm); nothing here plans.
:class:`ExpertJoystick` turns each of its decisions into what a joystick would send: while the
expert drives, the deadman held and the axes set so that the mux's teleop mapping
(:class:`ratatouille.runtime.mux.JoyMapping`, as teleop_twist_joy) gives back the expert's (v, omega);
otherwise every button released (the mux falls back to the MPC).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ratatouille.core.sources import SOURCE_EXPERT
from ratatouille.runtime.mux import JoyMapping
from ..sim.drivers import MixDriver
from ..sim.world import World


def joy_for_command(v: float, omega: float, mapping: JoyMapping = JoyMapping()) -> tuple[list, list]:
    """Axes and buttons that ``mapping`` maps to (v, omega), deadman held.

    The turbo button is held as well when (v, omega) exceeds the normal scales (the expert
    drives up to 1 m/s, the Jackal's normal scale is 0.5 m/s); out-of-range commands saturate
    at full deflection, as a stick does.
    """
    turbo = abs(v) > mapping.scale_linear + 1e-9 or abs(omega) > mapping.scale_angular + 1e-9
    s_lin = mapping.scale_linear_turbo if turbo else mapping.scale_linear
    s_ang = mapping.scale_angular_turbo if turbo else mapping.scale_angular
    n_axes = max(mapping.axis_linear, mapping.axis_angular) + 1
    axes = [0.0] * n_axes
    axes[mapping.axis_linear] = float(np.clip(v / s_lin, -1.0, 1.0))
    axes[mapping.axis_angular] = float(np.clip(omega / s_ang, -1.0, 1.0))
    buttons = [0] * (max(mapping.enable_button, mapping.enable_turbo_button, 0) + 1)
    if mapping.enable_button >= 0:
        buttons[mapping.enable_button] = 1
    if turbo and mapping.enable_turbo_button >= 0:
        buttons[mapping.enable_turbo_button] = 1
    return axes, buttons


def joy_released(mapping: JoyMapping = JoyMapping()) -> tuple[list, list]:
    """Centred sticks, every button up: the joystick hands control back."""
    n_axes = max(mapping.axis_linear, mapping.axis_angular) + 1
    return [0.0] * n_axes, [0] * (max(mapping.enable_button, mapping.enable_turbo_button, 0) + 1)


@dataclass
class JoyDecision:
    override: bool
    v: float
    omega: float
    axes: list
    buttons: list


class ExpertJoystick:
    """The mix driver's takeover decisions on ``world``, as joystick messages.

    Parameters
    ----------
    world : World
        The running episode (the expert sees its true human states).
    mapping : JoyMapping
        The mux's joystick mapping (its parameters), so the inversion is exact.
    driver : MixDriver, optional
        The takeover rule and expert (default: the mix driver's defaults).
    """

    def __init__(self, world: World, mapping: JoyMapping = JoyMapping(), driver: MixDriver | None = None):
        self.world, self.mapping = world, mapping
        self.driver = driver or MixDriver()
        self.driver.start(world)
        self.current = JoyDecision(False, 0.0, 0.0, *joy_released(mapping))
        self.steps = self.overrides = 0

    def decide(self) -> JoyDecision:
        """Run the rule on the world as it is now (call once per world step)."""
        d = self.driver.act_batch([self.world])[0]
        self.steps += 1
        if d.source == SOURCE_EXPERT:
            self.overrides += 1
            v, w = float(d.action[0]), float(d.action[1])
            self.current = JoyDecision(True, v, w, *joy_for_command(v, w, self.mapping))
        else:
            self.current = JoyDecision(False, 0.0, 0.0, *joy_released(self.mapping))
        return self.current
