"""People composited into (real or fixture) scans: a pasted person's pixel is never behind the
background's range at that pixel; what is in front of them stays; labels are their visible pixels."""

from __future__ import annotations

import numpy as np
import pytest

from ratatouille.perception.composite import Background, composite, composite_frames, place_people
from ratatouille.perception.ouster import Projection, range_image_to_metres, synthetic_os0_128
from ratatouille.perception.real_data import DEFAULT_REAL_DIR, RealScan, exposure_gain, load_scans
from ratatouille.perception.render import Renderer, Scene, SensorModel

REAL = DEFAULT_REAL_DIR
GAIN = 500.0


def fixture_scan() -> RealScan:
    """A tiny made-up 'real' scan: floor, a wall 4.5 m ahead, a pole at 2 m straight ahead."""
    meta = synthetic_os0_128(512)
    ren = Renderer(meta, SensorModel(dropout=0.0))
    pole = np.array([[2.0, 0.0, 0.12, -0.55, 1.6, 0.6, -1]])
    wall = np.array([[4.5, -20.0, 4.5, 20.0, 3.0, 0.3, 1.0]])
    frame = ren.render(Scene(pole, wall, np.zeros((0, 2))), np.random.default_rng(1))
    raw = np.clip(frame.reflec // 1000, 1, 60).astype(np.uint8)
    raw[frame.range == 0] = 0
    reflec = (raw.astype(np.float64) * GAIN).astype(np.uint16)
    return RealScan("fixture", meta, reflec, frame.range, raw)


def _check_occlusion(bg_range: np.ndarray, out_range: np.ndarray):
    changed = out_range != bg_range
    # every changed pixel is nearer than the background there, or the background had no return
    assert np.all((bg_range[changed] == 0) | (out_range[changed] < bg_range[changed]))
    # so nowhere is the result farther than a background return
    has = bg_range > 0
    assert np.all(out_range[has] <= bg_range[has])
    return changed


def test_exposure_gain_is_recovered():
    assert exposure_gain(fixture_scan()) == pytest.approx(GAIN)


def test_person_behind_a_pole_is_hidden_by_it_and_hides_the_wall():
    scan = fixture_scan()
    bg = Background.of(scan)
    assert bg.ground_z == pytest.approx(-0.55, abs=0.05)
    rng = np.random.default_rng(0)
    frame = composite(bg, [(3.0, 0.0, -0.55), (3.2, 1.2, -0.55)], rng)
    changed = _check_occlusion(scan.range, frame.range)
    assert changed.sum() > 100
    pts = Projection(scan.meta).points(range_image_to_metres(frame.range))
    # changed pixels are on a person: within a body's half-width of one of the two axes
    d = np.min(np.stack([np.hypot(pts[..., 0] - x, pts[..., 1] - y) for x, y in ((3.0, 0.0), (3.2, 1.2))]), axis=0)
    assert np.all(d[changed] < 0.45)
    # the pole in front (background within 2.3 m, above the floor) is untouched
    bg_m = range_image_to_metres(scan.range)
    pole = (bg_m > 0) & (bg_m < 2.3) & (np.abs(pts[..., 1]) < 0.3) & (pts[..., 0] > 1.5) & (pts[..., 2] > -0.4)
    assert pole.sum() > 20 and not np.any(changed & pole)
    # the wall behind both people is hidden where they stand: their pixels are ~3 m, not 4.5 m
    assert np.all(bg_m[changed & (bg_m > 0)] > range_image_to_metres(frame.range)[changed & (bg_m > 0)])
    # pasted reflectivity goes through the scan's exposure (raw x gain)
    assert np.all(frame.reflec[changed] % int(GAIN) == 0)
    # both people are labelled; the one behind the pole is split by it but keeps one box
    assert sorted(set(frame.box_person.tolist())) == [0, 1]
    assert len(frame.boxes) == 2


def test_a_person_fully_behind_the_wall_leaves_the_scan_unchanged():
    scan = fixture_scan()
    bg = Background.of(scan)
    frame = composite(bg, [(6.0, 0.5, -0.55)], np.random.default_rng(0))
    np.testing.assert_array_equal(frame.range, scan.range)
    np.testing.assert_array_equal(frame.reflec, scan.reflec)
    assert len(frame.boxes) == 0


def test_people_are_placed_on_seen_ground_and_clear_of_obstacles():
    scan = fixture_scan()
    bg = Background.of(scan)
    spots = place_people(bg, np.random.default_rng(3), 10)
    assert len(spots) >= 5
    for x, y, gz in spots:
        assert x < 4.5 - 0.2                   # in front of the wall, where the floor is seen
        assert np.hypot(x - 2.0, y) > 0.3      # not inside the pole
        assert gz == pytest.approx(-0.55, abs=0.1)


@pytest.mark.external_data
def test_compositing_into_the_real_scans_is_occlusion_consistent():
    scans = load_scans(REAL)
    assert len(scans) == 7
    bgs = [Background.of(s) for s in scans]
    frames = composite_frames(bgs, 14, seed=5, max_people=6, empty_share=0.0)
    labelled = 0
    for i, f in enumerate(frames):
        _check_occlusion(bgs[i % 7].scan.range, f.range)
        labelled += int((~f.box_ignore).sum())
    assert labelled >= 20
