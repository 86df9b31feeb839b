"""World-frame human tracking with norfair (ROS-free; the tracker node is a thin shell).

Pipeline per tracker step (called at a fixed rate, default 10 Hz):

1. person detections in the sensor frame (``os_sensor``), (N, 3) or (N, 2) metres,
2. -> ``base_link`` through the sensor mount (x, y, z, roll, pitch, yaw; default identity),
3. -> ``world`` (the Teach & Repeat frame) through the robot pose (x, y, theta),
4. -> ``norfair.Tracker.update`` with one ``Detection(points=[[x, y]])`` per person and the
   ``"euclidean"`` distance (threshold in metres).

norfair's Kalman filter advances by dt = 1 per ``update`` (docs/background.md, section 9), so its state is in
metres and metres *per step*: :class:`HumanTracker` calls it once per period, coasts missed periods
with empty updates, and scales the velocity by the rate to report m/s. The filter is built here
(:class:`MetricKalmanFilterFactory`) with a constant-velocity model whose noise is stated in
metres and m/s^2, instead of norfair's pixel-sized defaults (its filterpy factory adds a 1 m^2
position random walk per step).

Each step's estimates are for one time, :attr:`TrackerStep.stamp`: the stamp of the frame it
used (the filter's update puts the position at the measurement), or, for a step without a frame
or whose frame has no valid robot pose (coasting), the previous estimate's time plus the Kalman
steps taken (``now`` after a reset). Stamps never decrease between resets (a frame stamped
before the previous estimate gives that estimate's time). The tracker node stamps its tracks
with it, so the state node can predict each track from there to its tick.

Robustness: empty frames coast the tracks; detections with NaN/inf are dropped with a reason; a
step that comes too early is skipped, a short gap is coasted step by step, and a long gap or a
backwards time jump resets the tracker (ids keep increasing, never reused).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from filterpy.kalman import KalmanFilter
from norfair import Detection, Tracker
from norfair.filter import FilterFactory

from ratatouille.core.geometry import robot_to_world, rotation_rpy


@dataclass(frozen=True)
class TrackerConfig:
    """Settings of :class:`HumanTracker`.

    Parameters
    ----------
    rate_hz : float
        Tracker steps per second; the Kalman step is ``1 / rate_hz`` seconds.
    distance_threshold : float
        Largest detection-to-track distance (metres) that can match.
    hit_counter_max : int
        norfair hit counter cap: a confirmed track survives about this many steps unmatched.
    initialization_delay : int
        norfair: a new track is confirmed (gets an id) after ``initialization_delay + 1`` matches.
    confirm_hits : int
        N: a track is reported (and so enters the policy state) only once it has been matched to
        a detection in ``confirm_hits`` consecutive tracker steps; a miss before that (an empty
        or coasted step) starts the count again. Once reported it stays until norfair drops it.
        It costs ``confirm_hits - 1`` tracker periods of latency for a new person (0.2 s at the
        default 3 and 10 Hz; docs/perception.md), and it keeps out a false positive that does
        not come back in N frames running (not one that does: a detector firing on the same
        clutter every frame is a track after N frames whatever N is).
    measurement_std : float
        Detection position noise (metres, per axis).
    accel_std : float
        Process noise: white acceleration (m/s^2, per axis) of the constant-velocity model.
    initial_speed_std : float
        Prior standard deviation of a new track's speed (m/s, per axis).
    max_gap_s : float
        A gap longer than this since the last step (or time going backwards) resets the tracker.
    max_range : float
        Detections farther than this from the sensor (metres) are dropped.
    sensor_xyz, sensor_rpy : tuple of float
        Sensor mount in ``base_link``: translation (m) and roll, pitch, yaw (rad).
    """

    rate_hz: float = 10.0
    distance_threshold: float = 1.0
    hit_counter_max: int = 10
    initialization_delay: int = 2
    confirm_hits: int = 3
    measurement_std: float = 0.1
    accel_std: float = 1.0
    initial_speed_std: float = 1.0
    max_gap_s: float = 1.0
    max_range: float = 50.0
    sensor_xyz: tuple = (0.0, 0.0, 0.0)
    sensor_rpy: tuple = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        if self.rate_hz <= 0 or self.distance_threshold <= 0:
            raise ValueError("rate_hz and distance_threshold must be positive")
        if not 0 <= self.initialization_delay < self.hit_counter_max:
            raise ValueError("need 0 <= initialization_delay < hit_counter_max (norfair)")
        if not 1 <= self.confirm_hits <= 1000:
            raise ValueError(f"confirm_hits must be in 1..1000, got {self.confirm_hits}")
        if self.measurement_std <= 0 or self.accel_std <= 0 or self.initial_speed_std <= 0:
            raise ValueError("noise standard deviations must be positive")
        if len(self.sensor_xyz) != 3 or len(self.sensor_rpy) != 3:
            raise ValueError("sensor_xyz and sensor_rpy need 3 values each")

    @property
    def period(self) -> float:
        return 1.0 / self.rate_hz


class MetricKalmanFilterFactory(FilterFactory):
    """norfair filter factory: constant velocity in metres, one step = one tracker period.

    State ``(x, y, vx, vy)`` with velocities in metres per step. The process noise is the
    discrete white-acceleration model with ``sigma_a = accel_std * period**2`` (m/step^2).
    """

    def __init__(self, measurement_std: float, accel_std: float, initial_speed_std: float,
                 period: float):
        self.r = measurement_std ** 2
        self.q = (accel_std * period ** 2) ** 2
        self.p_vel = (initial_speed_std * period) ** 2

    def create_filter(self, initial_detection: np.ndarray) -> KalmanFilter:
        dim_z = initial_detection.size
        kf = KalmanFilter(dim_x=2 * dim_z, dim_z=dim_z)
        eye = np.eye(dim_z)
        kf.F = np.block([[eye, eye], [np.zeros_like(eye), eye]])
        kf.H = np.hstack([eye, np.zeros_like(eye)])
        kf.R = self.r * eye
        kf.Q = self.q * np.block([[eye / 4.0, eye / 2.0], [eye / 2.0, eye]])
        kf.P = np.block([[self.r * eye, np.zeros_like(eye)], [np.zeros_like(eye), self.p_vel * eye]])
        kf.x = np.zeros((2 * dim_z, 1))
        kf.x[:dim_z, 0] = initial_detection.ravel()
        return kf


@dataclass
class Track:
    """One confirmed track in the world frame."""

    id: int
    position: np.ndarray   # (2,) metres
    velocity: np.ndarray   # (2,) m/s
    age: float             # seconds since it was confirmed


@dataclass
class TrackerStep:
    """What one :meth:`HumanTracker.step` did."""

    tracks: list[Track]
    dropped: list[str] = field(default_factory=list)   # one reason per dropped detection
    event: str = ""        # "", "skipped (too early)", "coasted N", "reset (...)"
    stamp: float | None = None   # the time the estimates are for (s); see the module docstring


def sensor_to_world(points: np.ndarray, robot_pose: np.ndarray, sensor_xyz=(0.0, 0.0, 0.0),
                    sensor_rpy=(0.0, 0.0, 0.0)) -> np.ndarray:
    """World (x, y) of sensor-frame points.

    Parameters
    ----------
    points : array_like, shape (N, 3) or (N, 2)
        Points in the sensor frame (z = 0 when only (x, y) is given).
    robot_pose : array_like, shape (3,)
        World (x, y, theta) of ``base_link``.
    sensor_xyz, sensor_rpy : sequence of float
        The sensor mount in ``base_link``.

    Returns
    -------
    numpy.ndarray, shape (N, 2)
    """
    p = np.asarray(points, dtype=np.float64).reshape(len(points), -1)
    if p.shape[1] == 2:
        p = np.column_stack([p, np.zeros(len(p))])
    base = p @ rotation_rpy(*sensor_rpy).T + np.asarray(sensor_xyz, dtype=np.float64)
    return robot_to_world(base[:, :2], np.asarray(robot_pose, dtype=np.float64))


class HumanTracker:
    """norfair tracking of people in the world frame at a fixed rate.

    Parameters
    ----------
    config : TrackerConfig

    Examples
    --------
    >>> tracker = HumanTracker(TrackerConfig())
    >>> out = tracker.step(0.0, np.array([[2.0, 0.0, 0.0]]), np.zeros(3))
    >>> out.tracks   # confirmed after initialization_delay + 1 matched steps
    []
    """

    def __init__(self, config: TrackerConfig = TrackerConfig()):
        self.config = config
        self._id_offset = 0
        self._max_id = 0
        self._last_time: float | None = None
        self._estimate_time: float | None = None
        self._confirmed_at: dict[int, float] = {}
        self._new_tracker()

    def _new_tracker(self) -> None:
        c = self.config
        self._id_offset = self._max_id   # ids never repeat across resets
        self._confirmed_at = {}
        self._tracker = Tracker(
            distance_function="euclidean",
            distance_threshold=c.distance_threshold,
            hit_counter_max=c.hit_counter_max,
            initialization_delay=c.initialization_delay,
            filter_factory=MetricKalmanFilterFactory(c.measurement_std, c.accel_std,
                                                     c.initial_speed_std, c.period),
        )

    def reset(self) -> None:
        """Forget every track (new ids continue after the last one handed out)."""
        self._new_tracker()
        self._last_time = None
        self._estimate_time = None

    def step(self, now: float, detections: np.ndarray | None, robot_pose: np.ndarray | None,
             stamp: float | None = None) -> TrackerStep:
        """Advance the tracker to time ``now`` with one frame of detections.

        Parameters
        ----------
        now : float
            Time of this step in seconds (the node's clock; sim time with ``use_sim_time``).
        detections : array_like, shape (N, 3) or (N, 2), or None
            People in the sensor frame; None or N = 0 for an empty frame (tracks coast).
        robot_pose : array_like, shape (3,), or None
            World pose of ``base_link`` when the frame was taken; None (or non-finite) means
            the frame cannot be placed in the world: its detections are dropped.
        stamp : float, optional
            When the frame was taken (its header stamp): the time this step's estimates are
            for when the frame has a valid ``robot_pose``; otherwise (None, or no pose) the
            previous estimates' time plus the Kalman steps taken, or ``now`` after a reset.

        Returns
        -------
        TrackerStep
        """
        c = self.config
        event = ""
        coast = 0
        if self._last_time is not None:
            gap = now - self._last_time
            if gap < 0 or gap > c.max_gap_s:
                self.reset()
                event = f"reset (time jumped by {gap:+.3f} s)"
            else:
                steps = int(round(gap * c.rate_hz))
                if steps == 0:
                    return TrackerStep(self.tracks(now), [], "skipped (too early)", self._estimate_time)
                coast = steps - 1
        placed = robot_pose is not None and bool(np.all(np.isfinite(robot_pose)))
        if stamp is not None and placed:
            # A frame placed in the world (its stamp on the pose's clock) times the estimates;
            # never before the previous ones (a late frame after coasting), so stamps only grow.
            self._estimate_time = float(stamp) if self._estimate_time is None else max(float(stamp),
                                                                                       self._estimate_time)
        elif self._estimate_time is None:
            self._estimate_time = float(now)
        else:
            self._estimate_time += (coast + 1) * c.period
        for _ in range(coast):
            self._tracker.update(None)
            self._count_hits(())
        if coast:
            event = f"coasted {coast}"
        self._last_time = now

        points, dropped = self._world_points(detections, robot_pose)
        dets = [Detection(points=p[None, :]) for p in points]
        self._tracker.update(dets)
        self._count_hits(dets)
        return TrackerStep(self.tracks(now), dropped, event, self._estimate_time)

    def _count_hits(self, dets) -> None:
        """Consecutive matched steps of each not yet reported track (``confirm_hits``).

        An object norfair matched (or created) this step holds one of this step's detections as
        its ``last_detection``."""
        this_step = {id(d) for d in dets}
        for obj in self._tracker.tracked_objects:
            if getattr(obj, "_rat_confirmed", False):
                continue
            streak = getattr(obj, "_rat_streak", 0) + 1 if id(obj.last_detection) in this_step else 0
            obj._rat_streak = streak
            obj._rat_confirmed = streak >= self.config.confirm_hits

    def _world_points(self, detections, robot_pose) -> tuple[np.ndarray, list[str]]:
        c = self.config
        if detections is None:
            return np.zeros((0, 2)), []
        det = np.asarray(detections, dtype=np.float64)
        det = det.reshape(len(det), -1) if det.size else np.zeros((0, 3))
        if len(det) == 0:
            return np.zeros((0, 2)), []
        if robot_pose is None or not np.all(np.isfinite(robot_pose)):
            return np.zeros((0, 2)), [f"detection {i}: no valid robot pose" for i in range(len(det))]
        dropped = []
        keep = np.ones(len(det), dtype=bool)
        for i, row in enumerate(det):
            if not np.all(np.isfinite(row)):
                keep[i] = False
                dropped.append(f"detection {i}: non-finite position {row.tolist()}")
            elif np.linalg.norm(row) > c.max_range:
                keep[i] = False
                dropped.append(f"detection {i}: beyond max_range {c.max_range} m")
        return sensor_to_world(det[keep], np.asarray(robot_pose, dtype=np.float64),
                               c.sensor_xyz, c.sensor_rpy), dropped

    def tracks(self, now: float) -> list[Track]:
        """The confirmed live tracks (position in metres, velocity in m/s)."""
        out = []
        live = set()
        for obj in self._tracker.get_active_objects():
            if not getattr(obj, "_rat_confirmed", False):
                continue                       # not yet matched confirm_hits steps running
            tid = int(obj.id) + self._id_offset
            live.add(tid)
            self._max_id = max(self._max_id, tid)
            since = self._confirmed_at.setdefault(tid, now)
            out.append(Track(id=tid, position=obj.estimate[0].copy(),
                             velocity=obj.estimate_velocity[0] * self.config.rate_hz,
                             age=max(0.0, now - since)))
        for tid in list(self._confirmed_at):
            if tid not in live:
                del self._confirmed_at[tid]
        return sorted(out, key=lambda t: t.id)
