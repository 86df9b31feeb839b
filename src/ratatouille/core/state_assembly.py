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
* Tracks: each live track id appends its position at the tick. The tracks message is an
  estimate for its stamp (the detection frame the tracker last used), up to a LiDAR period
  plus the pipeline's latency before the tick; with ``predict_tracks_to_tick`` (default) each
  track is moved from that stamp to the tick with its own velocity, the tracker's
  constant-velocity motion model (:func:`predict_tracks`), so a state at time t holds the humans
  at t, as the simulator's states the policy was trained on do. Only the newest position is
  moved: the older samples of a history stay where they were observed, one per tick, so the
  spacing stays ``dt``. The extrapolation is at most
  ``max_prediction_s`` (0.5 s, the default ``tracks_timeout``: any track fresh enough to be used
  is moved all the way, and a longer ``tracks_timeout`` does not extrapolate further than that);
  a track without a velocity, or with a non-finite one, keeps its estimated position (its id is
  in :attr:`Assembly.unpredicted`, for the caller to log). Off, the positions are taken as
  received (the behaviour before issue 16). A track **missing** at a tick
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

import math
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from .paths import PathPolyline
from .state import PolicyState, StateConfig, build_state


@dataclass(frozen=True)
class AssemblerConfig:
    """Timeouts of :class:`StateAssembler` (seconds); ``state`` gives the period and lengths.

    ``predict_tracks_to_tick`` moves every track from its estimate's stamp to the tick with its
    velocity, by at most ``max_prediction_s`` seconds (either way); see the module docstring.
    """

    state: StateConfig = StateConfig()
    pose_timeout: float = 0.5
    command_timeout: float = 0.5
    tracks_timeout: float = 0.5
    require_tracks: bool = True
    max_tick_gap_factor: float = 1.5
    predict_tracks_to_tick: bool = True
    max_prediction_s: float = 0.5

    def __post_init__(self) -> None:
        if min(self.pose_timeout, self.command_timeout, self.tracks_timeout) <= 0:
            raise ValueError("timeouts must be positive")
        if not (math.isfinite(self.max_prediction_s) and self.max_prediction_s > 0):
            raise ValueError(f"max_prediction_s must be a positive number of seconds, got {self.max_prediction_s}")


def predict_tracks(positions: dict, velocities: dict | None, stamp: float, tick: float,
                   max_prediction_s: float) -> tuple[dict, list[int], float]:
    """Each track moved from its estimate's ``stamp`` to ``tick`` at constant velocity.

    Parameters
    ----------
    positions : dict
        ``{id: (2,) array}``, world frame (m), the estimates for ``stamp``.
    velocities : dict or None
        ``{id: (2,) array}`` (m/s, world frame); an id without one (or None for all) is not
        moved; a non-finite velocity is not used.
    stamp, tick : float
        Seconds on the same clock.
    max_prediction_s : float
        The largest extrapolation: ``tick - stamp`` is clipped to ``[-max, max]``.

    Returns
    -------
    predicted : dict
        ``{id: (2,) array}`` at the tick (new arrays).
    unpredicted : list of int
        Ids whose velocity was not finite (kept at their estimated position).
    horizon : float
        The extrapolation applied (s), ``tick - stamp`` after clipping.
    """
    horizon = float(np.clip(tick - stamp, -max_prediction_s, max_prediction_s))
    velocities = velocities or {}
    fast = _predict_all(positions, velocities, horizon)
    if fast is not None:
        return fast, [], horizon
    out, bad = _predict_each(positions, velocities, horizon)
    return out, bad, horizon


def _predict_each(positions: dict, velocities: dict, horizon: float) -> tuple[dict, list[int]]:
    """:func:`predict_tracks`'s positions and unpredicted ids, track by track."""
    out, bad = {}, []
    for tid, xy in positions.items():
        v = velocities.get(tid)
        if v is None:
            out[tid] = np.array(xy, dtype=np.float64)
        elif not np.all(np.isfinite(v)):
            out[tid] = np.array(xy, dtype=np.float64)
            bad.append(tid)
        else:
            out[tid] = np.asarray(xy, dtype=np.float64) + horizon * np.asarray(v, dtype=np.float64)
    return out, bad


def _predict_all(positions: dict, velocities: dict, horizon: float) -> dict | None:
    """:func:`predict_tracks`'s positions when every track has a finite (2,) velocity, in one
    array operation (element-wise, so each track gets the numbers it gets alone); None otherwise
    (the track-by-track rule decides)."""
    if not positions or len(velocities) < len(positions):
        return None
    ids = list(positions)
    try:
        v = np.array([velocities[tid] for tid in ids], dtype=np.float64)
        xy = np.array([positions[tid] for tid in ids], dtype=np.float64)
    except (KeyError, ValueError):
        return None
    if v.shape != (len(ids), 2) or xy.shape != (len(ids), 2) or not np.isfinite(v).all():
        return None
    return dict(zip(ids, xy + horizon * v))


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
    #: tick minus the stamp of the tracks sampled (their age before prediction), None without tracks
    tracks_age: float | None = None
    #: how far the tracks were moved in time (s): 0 with prediction off or without velocities
    prediction_s: float = 0.0
    #: ids sampled at their estimated position because their velocity was not finite
    unpredicted: list = field(default_factory=list)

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
        self._latest_tracks: tuple[float, dict, dict | None] | None = None   # stamp, positions, velocities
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

    def update_tracks(self, stamp: float, tracks: dict, velocities: dict | None = None) -> list[int]:
        """Record the live tracks ``{id: (x, y)}`` (world frame), estimates for ``stamp``.

        ``velocities`` ``{id: (vx, vy)}`` (m/s, world frame) lets the tick predict them (with
        ``predict_tracks_to_tick``); a track without one is taken as it is. Tracks with
        non-finite positions are dropped; their ids are returned. A non-finite velocity is kept
        and reported at the tick (:attr:`Assembly.unpredicted`), its track not predicted.
        """
        clean, bad = {}, []
        for tid, xy in tracks.items():
            xy = np.asarray(xy, dtype=np.float64).reshape(2)
            if np.all(np.isfinite(xy)):
                clean[int(tid)] = xy
            else:
                bad.append(int(tid))
        vel = None
        if velocities is not None:
            vel = {int(tid): np.asarray(v, dtype=np.float64).reshape(2) for tid, v in velocities.items()
                   if int(tid) in clean}
        self._latest_tracks = (float(stamp), clean, vel)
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
        current, at_tick, unpredicted, horizon, tracks_age = {}, {}, [], 0.0, None
        if not tracks_reason:
            stamp, current, velocities = self._latest_tracks
            at_tick = current
            tracks_age = now - stamp
            if c.predict_tracks_to_tick:
                at_tick, unpredicted, horizon = predict_tracks(current, velocities, stamp, now,
                                                               c.max_prediction_s)
                if velocities is None or not current:
                    horizon = 0.0
        extra = dict(tracks_age=tracks_age, prediction_s=horizon, unpredicted=unpredicted)
        for tid in list(self._tracks):
            if tid not in current:
                del self._tracks[tid]          # a track missing at a tick ends
        # The history keeps each tick's positions as observed; only the newest is moved to the tick.
        for tid, xy in current.items():
            self._tracks.setdefault(tid, deque(maxlen=c.state.history_steps)).append(xy.copy())
        if tracks_reason and c.require_tracks:
            return Assembly(None, tracks_reason, **extra)

        if self._path is None:
            return Assembly(None, "no taught path received yet", **extra)

        human_tracks = {}
        for tid, h in sorted(self._tracks.items()):
            track = np.array(h)
            track[-1] = at_tick.get(tid, track[-1])
            human_tracks[tid] = track
        inputs = SampledInputs(
            robot_poses=np.array(self._poses),
            human_tracks=human_tracks,
            commands=np.array(self._commands).reshape(-1, 2),
            s_hint=self._s,
        )
        try:
            state, s = build_state(inputs.robot_poses, list(inputs.human_tracks.values()), self._path,
                                   inputs.commands, c.state, s_hint=inputs.s_hint)
        except ValueError as exc:         # inputs beyond the documented range: no state, say why
            self.clear_history(progress=True)     # and none of them lingers in later states
            return Assembly(None, f"state refused: {exc}", inputs, **extra)
        self._s = s
        return Assembly(state, "", inputs, s, **extra)
