"""Sampling live inputs at the state period into the policy state (ROS-free).

:class:`StateAssembler` is what the ROS state node runs every ``dt`` (0.25 s). It holds the
latest input of each kind (robot pose, executed command, tracks, taught path) as the callbacks
deliver them and, at each :meth:`StateAssembler.assemble` tick, samples them into histories at
the state period and calls :func:`ratatouille.core.state.build_state` -- the one state builder -- on
those histories. Nothing else is computed here, so the state equals ``build_state`` on the same
sampled inputs exactly.

Sampling rules (where the issue is silent):

* Pose: the latest pose received (no interpolation), kept if its stamp is within
  ``pose_timeout`` (0.5 s) of the tick; otherwise the tick returns no state and every history is
  cleared (it would no longer be at the state period).
* Command: the command in force at the tick, i.e. the latest executed command if it is younger
  than ``command_timeout`` (0.5 s, the Jackal controller's own timeout, after which the platform
  stops), else (0, 0). No command is recorded before the first one ever arrives (as the
  simulator's empty history at the start of an episode).
* Tracks: each live track id appends its current position. A track **missing** at a tick
  **ends**: its history is dropped, and if the id comes back it starts a new history. The
  builder has no notion of gaps, so a gap would silently squeeze time; the tracker already
  bridges short misses by coasting its Kalman prediction. Tracks older than ``tracks_timeout``
  (0.5 s) are stale: with ``require_tracks`` (default) the tick returns no state and the track
  histories are cleared; without it, the humans are simply absent.
* Ticks: a tick more than 1.5 ``dt`` after the previous one (a stall) clears every history; a
  tick before the previous one (time went backwards, e.g. a simulator reset) clears everything,
  including the path progress hint.
* Range: a state whose inputs or numbers leave the documented range
  (:func:`ratatouille.core.state.check_state_range`: world coordinates within ``WORLD_LIMIT``,
  robot-frame positions within ``POSITION_LIMIT``, commands within ``COMMAND_LIMIT``, all
  finite) is refused: the tick returns no state, the reason names the field, and every history
  is cleared (the bad sample would otherwise linger in the next ``history_steps`` states).
* Path progress: the arc length returned by the builder is passed back as ``s_hint`` at the next
  tick and reset when a new path arrives.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from .paths import PathPolyline
from .state import PolicyState, StateConfig, build_state


@dataclass(frozen=True)
class AssemblerConfig:
    """Timeouts of :class:`StateAssembler` (seconds); ``state`` gives the period and lengths."""

    state: StateConfig = StateConfig()
    pose_timeout: float = 0.5
    command_timeout: float = 0.5
    tracks_timeout: float = 0.5
    require_tracks: bool = True
    max_tick_gap_factor: float = 1.5

    def __post_init__(self) -> None:
        if min(self.pose_timeout, self.command_timeout, self.tracks_timeout) <= 0:
            raise ValueError("timeouts must be positive")


@dataclass
class SampledInputs:
    """The histories handed to :func:`build_state` at one tick (world frame, oldest first)."""

    robot_poses: np.ndarray            # (L, 3)
    human_tracks: dict                 # id -> (L_i, 2)
    commands: np.ndarray               # (L_c, 2)
    s_hint: float | None


@dataclass
class Assembly:
    """Result of one tick: a state, or None and the reason why not."""

    state: PolicyState | None
    reason: str = ""
    inputs: SampledInputs | None = None
    s: float | None = None

    @property
    def ok(self) -> bool:
        return self.state is not None


class StateAssembler:
    """Keeps the input histories at the state period and builds the policy state.

    Parameters
    ----------
    config : AssemblerConfig
    """

    def __init__(self, config: AssemblerConfig = AssemblerConfig()):
        self.config = config
        t = config.state.history_steps
        self._poses: deque = deque(maxlen=t)
        self._commands: deque = deque(maxlen=t)
        self._tracks: dict[int, deque] = {}
        self._pose: tuple[float, np.ndarray] | None = None
        self._command: tuple[float, np.ndarray] | None = None
        self._latest_tracks: tuple[float, dict] | None = None
        self._path: PathPolyline | None = None
        self._s: float | None = None
        self._last_tick: float | None = None

    # ------------------------------------------------------------------ inputs
    def set_path(self, path: PathPolyline | None) -> None:
        """Set (or clear) the taught path; progress restarts from a global projection."""
        self._path = path
        self._s = None

    def update_pose(self, stamp: float, pose) -> None:
        """Record the robot's world pose (x, y, theta) at ``stamp``; non-finite poses raise."""
        pose = np.asarray(pose, dtype=np.float64).reshape(3)
        if not np.all(np.isfinite(pose)):
            raise ValueError(f"robot pose contains NaN or inf: {pose.tolist()}")
        self._pose = (float(stamp), pose)

    def update_command(self, stamp: float, v: float, omega: float) -> None:
        """Record the executed command (v, omega) received at ``stamp``; non-finite raise."""
        cmd = np.array([v, omega], dtype=np.float64)
        if not np.all(np.isfinite(cmd)):
            raise ValueError(f"executed command contains NaN or inf: {cmd.tolist()}")
        self._command = (float(stamp), cmd)

    def update_tracks(self, stamp: float, tracks: dict) -> list[int]:
        """Record the live tracks ``{id: (x, y)}`` (world frame) at ``stamp``.

        Tracks with non-finite positions are dropped; their ids are returned.
        """
        clean, bad = {}, []
        for tid, xy in tracks.items():
            xy = np.asarray(xy, dtype=np.float64).reshape(2)
            if np.all(np.isfinite(xy)):
                clean[int(tid)] = xy
            else:
                bad.append(int(tid))
        self._latest_tracks = (float(stamp), clean)
        return bad

    def clear_history(self, progress: bool = False) -> None:
        """Drop every history (and the path progress hint when ``progress``)."""
        self._poses.clear()
        self._commands.clear()
        self._tracks.clear()
        if progress:
            self._s = None

    # ------------------------------------------------------------------ tick
    def assemble(self, now: float) -> Assembly:
        """Sample the inputs at tick ``now`` and build the state.

        Returns
        -------
        Assembly
            ``state`` is None, with ``reason`` saying why, when the pose is missing or stale,
            the tracks are stale (with ``require_tracks``), there is no path, or the state
            would leave the documented range.
        """
        c = self.config
        dt = c.state.dt
        if self._last_tick is not None:
            gap = now - self._last_tick
            if gap < 0:
                self.clear_history(progress=True)
            elif gap > c.max_tick_gap_factor * dt:
                self.clear_history()
        self._last_tick = now

        if self._pose is None:
            return Assembly(None, "no robot pose received yet")
        age = now - self._pose[0]
        if age > c.pose_timeout:
            self.clear_history()
            return Assembly(None, f"robot pose is stale ({age:.2f} s old > {c.pose_timeout} s)")
        self._poses.append(self._pose[1].copy())

        if self._command is not None:
            fresh = now - self._command[0] <= c.command_timeout
            self._commands.append(self._command[1].copy() if fresh else np.zeros(2))

        tracks_reason = ""
        if self._latest_tracks is None:
            tracks_reason = "no tracks received yet"
        elif now - self._latest_tracks[0] > c.tracks_timeout:
            tracks_reason = (f"tracks are stale ({now - self._latest_tracks[0]:.2f} s old > "
                             f"{c.tracks_timeout} s)")
        current = {} if tracks_reason else self._latest_tracks[1]
        for tid in list(self._tracks):
            if tid not in current:
                del self._tracks[tid]          # a track missing at a tick ends
        for tid, xy in current.items():
            self._tracks.setdefault(tid, deque(maxlen=c.state.history_steps)).append(xy.copy())
        if tracks_reason and c.require_tracks:
            return Assembly(None, tracks_reason)

        if self._path is None:
            return Assembly(None, "no taught path received yet")

        inputs = SampledInputs(
            robot_poses=np.array(self._poses),
            human_tracks={tid: np.array(h) for tid, h in sorted(self._tracks.items())},
            commands=np.array(self._commands).reshape(-1, 2),
            s_hint=self._s,
        )
        try:
            state, s = build_state(inputs.robot_poses, list(inputs.human_tracks.values()), self._path,
                                   inputs.commands, c.state, s_hint=inputs.s_hint)
        except ValueError as exc:         # inputs beyond the documented range: no state, say why
            self.clear_history(progress=True)     # and none of them lingers in later states
            return Assembly(None, f"state refused: {exc}", inputs)
        self._s = s
        return Assembly(state, "", inputs, s)
