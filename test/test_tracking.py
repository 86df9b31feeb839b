"""World-frame norfair tracking: straight walkers, ids, velocity in m/s, bad frames."""

import numpy as np
import pytest

from ratatouille.runtime.tracking import HumanTracker, TrackerConfig, sensor_to_world


def _walkers(t):
    """Ground truth of three people walking straight lines (world frame), (3, 2)."""
    starts = np.array([[2.0, 3.0], [6.0, -2.0], [-1.0, -1.0]])
    vels = np.array([[1.0, 0.0], [0.0, 0.6], [0.5, 0.5]])
    return starts + t * vels, vels


def _robot(t):
    """The robot drives a gentle arc so the sensor-frame detections move with it."""
    return np.array([0.5 * t, 0.1 * t * t, 0.3 * t])


def _to_sensor(world_xy, pose, mount_xyz=(0.0, 0.0, 0.0), mount_yaw=0.0):
    c, s = np.cos(pose[2]), np.sin(pose[2])
    d = world_xy - pose[:2]
    base = np.column_stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]])
    base -= np.asarray(mount_xyz[:2])
    cm, sm = np.cos(mount_yaw), np.sin(mount_yaw)
    sensor = np.column_stack([cm * base[:, 0] + sm * base[:, 1], -sm * base[:, 0] + cm * base[:, 1]])
    return np.column_stack([sensor, np.full(len(sensor), 0.9 - mount_xyz[2])])


def _run(tracker, steps, rate, rng, noise=0.05, drop=0.0, mount=((0.0, 0.0, 0.0), 0.0)):
    log = []
    for k in range(steps):
        t = k / rate
        gt, vel = _walkers(t)
        pose = _robot(t)
        det = _to_sensor(gt, pose, *mount)
        det[:, :2] += rng.normal(0.0, noise, (len(det), 2))
        det = det[rng.uniform(size=len(det)) >= drop]
        log.append((t, gt, vel, tracker.step(t, det, pose)))
    return log


def _match(tracks, gt):
    """Ground-truth index of each track (nearest)."""
    return {tr.id: int(np.argmin(np.linalg.norm(gt - tr.position, axis=1))) for tr in tracks}


def test_sensor_to_world_applies_mount_and_pose():
    pose = np.array([1.0, 2.0, np.pi / 2])
    # Sensor 0.3 m ahead of base_link, yawed 90 deg left; a point 1 m ahead of the sensor.
    out = sensor_to_world(np.array([[1.0, 0.0, 0.5]]), pose, (0.3, 0.0, 0.4), (0.0, 0.0, np.pi / 2))
    # In base_link: (0.3, 1.0); rotated by the robot's 90 deg: (-1.0, 0.3) + (1, 2).
    np.testing.assert_allclose(out, [[0.0, 2.3]], atol=1e-12)


@pytest.mark.parametrize("drop", [0.0, 0.2])
def test_straight_walkers_tracked_within_error_and_keep_their_ids(drop):
    rng = np.random.default_rng(3)
    mount = ((0.2, 0.05, 0.5), 0.1)
    cfg = TrackerConfig(sensor_xyz=mount[0], sensor_rpy=(0.0, 0.0, mount[1]))
    log = _run(HumanTracker(cfg), 80, cfg.rate_hz, rng, drop=drop, mount=mount)
    first = None
    pos_err, vel_err = [], []
    for k, (t, gt, vel, out) in enumerate(log):
        if k < 2:
            assert out.tracks == []               # confirmed after initialization_delay + 1 hits
            continue
        if k == 2:
            continue
        ids = _match(out.tracks, gt)
        assert len(out.tracks) == 3
        assert sorted(ids.values()) == [0, 1, 2]      # one track per person
        if first is None:
            first = ids
        assert ids == first                           # ids never swap or change
        if k >= 20:                                   # after 2 s the filter has converged
            for tr in out.tracks:
                pos_err.append(np.linalg.norm(tr.position - gt[ids[tr.id]]))
                vel_err.append(np.linalg.norm(tr.velocity - vel[ids[tr.id]]))
    assert np.mean(pos_err) < 0.05 and np.max(pos_err) < 0.15
    assert np.mean(vel_err) < 0.12 and np.max(vel_err) < 0.35   # m/s: velocity scaled by the rate
    last = log[-1][3].tracks
    assert all(tr.age == pytest.approx(log[-1][0] - log[2][0], abs=0.11) for tr in last)


def test_empty_frames_coast_and_tracks_expire():
    cfg = TrackerConfig()
    tracker = HumanTracker(cfg)
    rng = np.random.default_rng(0)
    log = _run(tracker, 20, cfg.rate_hz, rng, noise=0.02)
    assert len(log[-1][3].tracks) == 3
    # Three empty frames: tracks coast along their velocity.
    for k in range(20, 23):
        out = tracker.step(k / cfg.rate_hz, np.zeros((0, 3)), _robot(k / cfg.rate_hz))
        assert len(out.tracks) == 3 and out.dropped == []
    gt, _ = _walkers(22 / cfg.rate_hz)
    ids = _match(out.tracks, gt)
    for tr in out.tracks:
        assert np.linalg.norm(tr.position - gt[ids[tr.id]]) < 0.15
    # None is an empty frame too; after hit_counter_max silent steps every track is gone.
    for k in range(23, 23 + 2 * cfg.hit_counter_max):
        out = tracker.step(k / cfg.rate_hz, None, None)
    assert out.tracks == []


def test_nan_detections_are_dropped_with_a_reason():
    tracker = HumanTracker()
    for k in range(6):
        det = np.array([[2.0 + 0.1 * k, 1.0, 0.0], [np.nan, 1.0, 0.0], [3.0, np.inf, 0.0]])
        out = tracker.step(k * 0.1, det, np.zeros(3))
        assert len(out.dropped) == 2 and all("non-finite" in r for r in out.dropped)
    assert len(out.tracks) == 1
    assert np.all(np.isfinite(out.tracks[0].position)) and np.all(np.isfinite(out.tracks[0].velocity))
    # A frame without a valid pose cannot be placed in the world: dropped, tracks coast.
    out = tracker.step(0.6, np.array([[2.6, 1.0, 0.0]]), np.array([np.nan, 0.0, 0.0]))
    assert out.dropped == ["detection 0: no valid robot pose"] and len(out.tracks) == 1


def test_time_jumps_coast_short_gaps_and_reset_on_long_or_backward_ones():
    cfg = TrackerConfig()
    tracker = HumanTracker(cfg)
    for k in range(10):                      # walker at 1 m/s along x
        out = tracker.step(k * 0.1, np.array([[k * 0.1, 0.0]]), np.zeros(3))
    (tr,) = out.tracks
    # Called twice within one period: skipped, nothing changes.
    assert tracker.step(0.92, np.array([[0.95, 0.0]]), np.zeros(3)).event == "skipped (too early)"
    # A 0.3 s gap is coasted step by step, so the velocity stays in m/s and the id holds.
    out = tracker.step(1.2, np.array([[1.2, 0.0]]), np.zeros(3))
    assert out.event == "coasted 2"
    assert [t.id for t in out.tracks] == [tr.id]
    assert out.tracks[0].velocity[0] == pytest.approx(1.0, abs=0.15)
    # Backwards: reset; the new track gets a fresh id, never a reused one.
    out = tracker.step(0.0, np.array([[0.0, 0.0]]), np.zeros(3))
    assert out.event.startswith("reset") and out.tracks == []
    for k in range(1, 4):
        out = tracker.step(k * 0.1, np.array([[k * 0.1, 0.0]]), np.zeros(3))
    assert [t.id for t in out.tracks] == [tr.id + 1]
    # Far forward: reset as well.
    assert tracker.step(100.0, None, None).event.startswith("reset")


def test_each_step_says_when_its_estimates_are_for():
    """The frame's stamp when it is placed in the world; coasting adds the Kalman steps; stamps
    never go back; a reset restarts from the step's time."""
    cfg = TrackerConfig()
    tracker = HumanTracker(cfg)
    # Frames stamped 40 ms before the step that uses them (the detector's latency).
    for k in range(5):
        out = tracker.step(k * 0.1 + 0.04, np.array([[2.0 + 0.1 * k, 0.0]]), np.zeros(3), stamp=k * 0.1)
        assert out.stamp == pytest.approx(k * 0.1)
    # Frames stop: the timer's steps coast, one period each (two at once over a 0.2 s gap).
    assert tracker.step(0.54, None, None).stamp == pytest.approx(0.5)
    assert tracker.step(0.74, None, None).stamp == pytest.approx(0.7)
    # A frame without a valid pose cannot time the estimates either: coasted.
    out = tracker.step(0.84, np.array([[2.8, 0.0]]), None, stamp=0.3)
    assert out.stamp == pytest.approx(0.8)
    # A late frame stamped before the coasted estimates: their time stays (stamps only grow).
    assert tracker.step(0.94, np.array([[2.9, 0.0]]), np.zeros(3), stamp=0.75).stamp == pytest.approx(0.8)
    assert tracker.step(1.04, np.array([[3.0, 0.0]]), np.zeros(3), stamp=1.0).stamp == pytest.approx(1.0)
    # Too early: skipped, the previous time; backwards: reset, the new step's own time.
    assert tracker.step(1.05, None, None).stamp == pytest.approx(1.0)
    assert tracker.step(0.2, None, None).stamp == pytest.approx(0.2)
    # Without stamps (the old calls) the first step's time is its own.
    assert HumanTracker(cfg).step(3.0, np.array([[1.0, 0.0]]), np.zeros(3)).stamp == 3.0


def test_the_estimates_are_the_people_at_the_stamp():
    """Frames arriving 60 ms after they were taken: the tracks match the walkers at the step's
    stamp, not at the step's time, and moving them on with their velocity finds the walkers later."""
    cfg = TrackerConfig()
    tracker = HumanTracker(cfg)
    rng = np.random.default_rng(1)
    err_stamp, err_step, err_pred = [], [], []
    for k in range(60):
        taken = k / cfg.rate_hz
        gt, _ = _walkers(taken)
        pose = _robot(taken)
        det = _to_sensor(gt, pose)
        det[:, :2] += rng.normal(0.0, 0.01, (len(det), 2))
        out = tracker.step(taken + 0.06, det, pose, stamp=taken)
        if k < 20:
            continue
        ids = _match(out.tracks, gt)
        later, _ = _walkers(out.stamp + 0.2)
        for tr in out.tracks:
            err_stamp.append(np.linalg.norm(tr.position - gt[ids[tr.id]]))
            err_step.append(np.linalg.norm(tr.position - _walkers(taken + 0.06)[0][ids[tr.id]]))
            err_pred.append(np.linalg.norm(tr.position + 0.2 * tr.velocity - later[ids[tr.id]]))
    assert np.median(err_stamp) < 0.02 < np.median(err_step)
    assert np.median(err_pred) < 0.03


@pytest.mark.parametrize("n", [1, 3, 5])
def test_a_track_is_reported_after_n_consecutive_detections(n):
    """Latency of the confirm_hits gate: a person seen every step is reported at step
    max(N, initialization_delay + 1) - 1, i.e. N - 1 periods after the first detection."""
    cfg = TrackerConfig(confirm_hits=n, initialization_delay=0)
    tracker = HumanTracker(cfg)
    first = None
    for k in range(10):
        out = tracker.step(k * cfg.period, np.array([[3.0, 1.0, 0.0]]), np.zeros(3))
        if out.tracks and first is None:
            first = k
    assert first == n - 1
    assert (first * cfg.period) == pytest.approx((n - 1) / cfg.rate_hz)


def test_a_flickering_false_positive_never_becomes_a_track():
    """Seen in two steps out of three at one place: norfair alone would confirm it, N = 3 does not."""
    pattern = [True, True, False] * 10
    for n, expect in ((1, True), (3, False)):
        cfg = TrackerConfig(confirm_hits=n, initialization_delay=2)
        tracker = HumanTracker(cfg)
        seen = False
        for k, on in enumerate(pattern):
            out = tracker.step(k * cfg.period, np.array([[4.0, -1.0, 0.0]]) if on else None, np.zeros(3))
            seen |= bool(out.tracks)
        assert seen == expect, n


def test_a_miss_restarts_the_count_but_not_for_a_reported_track():
    cfg = TrackerConfig(confirm_hits=3, initialization_delay=0)
    tracker = HumanTracker(cfg)
    det = np.array([[2.0, 0.0, 0.0]])
    seq = [det, det, None, det, det, det, None, det]
    reported = [bool(tracker.step(k * cfg.period, d, np.zeros(3)).tracks) for k, d in enumerate(seq)]
    assert reported == [False, False, False, False, False, True, True, True]
    with pytest.raises(ValueError, match="confirm_hits"):
        TrackerConfig(confirm_hits=0)
