"""The realistic worlds' primitives (boxes, porous objects, glass) and scenes, and the Ouster exposure."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from ratatouille.perception.clutter import SETTINGS, realistic_scene
from ratatouille.perception.ouster import Projection, range_image_to_metres, synthetic_os0_128
from ratatouille.perception.render import GLASS_PASS, Renderer, Scene, SensorModel, ouster_exposure
from ratatouille.perception.synth_data import REALISTIC_SENSOR, make_realistic_frames

EXACT = SensorModel(range_noise_m=0.0, dropout=0.0)


def _render(scene, meta=None):
    meta = meta or synthetic_os0_128(1024)
    ren = Renderer(meta, EXACT)
    f = ren.render(scene, np.random.default_rng(0))
    return f, Projection(meta).points(range_image_to_metres(f.range))


def _scene(cyl=None, walls=None, boxes=None, glass=None, porosity=None):
    return Scene(np.zeros((0, 7)) if cyl is None else np.asarray(cyl, float),
                 np.zeros((0, 7)) if walls is None else np.asarray(walls, float), np.zeros((0, 2)),
                 boxes=None if boxes is None else np.asarray(boxes, float),
                 wall_glass=None if glass is None else np.asarray(glass, float),
                 cyl_porosity=None if porosity is None else np.asarray(porosity, float))


def test_a_turned_box_projects_back_onto_its_faces():
    yaw = 0.4
    box = [[4.0, 1.0, 0.5, 1.0, -0.55, 1.0, yaw, 0.5, -1, 0.0]]
    _, pts = _render(_scene(boxes=box))
    c, s = np.cos(yaw), np.sin(yaw)
    lx = (pts[..., 0] - 4.0) * c + (pts[..., 1] - 1.0) * s
    ly = -(pts[..., 0] - 4.0) * s + (pts[..., 1] - 1.0) * c
    on = np.isfinite(lx) & (pts[..., 2] > -0.5) & (np.abs(lx) < 0.6) & (np.abs(ly) < 1.1)
    assert on.sum() > 200
    # every such point lies on a face: |x| = 0.5 or |y| = 1 (or the top), within the 4 mm unit
    face = np.minimum(np.minimum(np.abs(np.abs(lx[on]) - 0.5), np.abs(np.abs(ly[on]) - 1.0)),
                      np.abs(pts[..., 2][on] - 1.0))
    assert face.max() < 0.006


def test_porous_objects_and_glass_let_rays_through_to_the_wall_behind():
    wall = [[6.0, -20.0, 6.0, 20.0, 3.0, 0.4, 1.0]]
    solid, _ = _render(_scene(walls=wall, cyl=[[3.0, 0.0, 1.0, -0.55, 2.0, 0.3, -1]]))
    porous, _ = _render(_scene(walls=wall, cyl=[[3.0, 0.0, 1.0, -0.55, 2.0, 0.3, -1]], porosity=[0.6]))
    solid_pts = Projection(synthetic_os0_128(1024)).points(range_image_to_metres(solid.range))
    crown = (range_image_to_metres(solid.range) > 0) & (range_image_to_metres(solid.range) < 4.2) \
        & (solid_pts[..., 2] > -0.5)
    # rays through the crown go on to what is behind it (the wall, the ground, or the sky: no return)
    p, q = porous.range[crown], solid.range[crown]
    through = p != q
    assert crown.sum() > 300 and 0.5 < through.mean() < 0.7
    assert np.all((p == 0) | (p >= q))
    # a window band in a wall: most rays pass (nothing behind: no return), the rest return weakly
    glazed, _ = _render(_scene(walls=wall, glass=[[0.5, 2.5, 1.0]]))
    plain, pts = _render(_scene(walls=wall))
    band = np.isfinite(pts[..., 0]) & (pts[..., 0] > 5.9) & (pts[..., 2] > -0.05 + 0.05) & (pts[..., 2] < 1.9)
    assert band.sum() > 300
    assert (glazed.range[band] == 0).mean() == pytest.approx(GLASS_PASS, abs=0.05)


def test_ouster_exposure_is_one_gain_per_frame_clipped():
    rng = np.random.default_rng(1)
    raw = rng.integers(1, 120, (128, 512))
    valid = np.ones(raw.shape, bool)
    for seed in range(6):
        img = ouster_exposure(raw, valid, np.random.default_rng(seed))
        ok = img < 65535
        ratio = img[ok] / raw[ok]
        assert ratio.max() - ratio.min() < 1.0 / raw[ok].min() * 2 + 1e-6 * ratio.max() + 1   # rounding only
        sat = (img == 65535).mean()
        assert sat == 0.0 or 0.04 < sat < 0.11


@pytest.mark.parametrize("setting", SETTINGS)
def test_realistic_scenes_are_seeded_and_label_only_people(setting):
    g = -0.55
    a = realistic_scene(np.random.default_rng(4), g, setting, max_people=8)
    b = realistic_scene(np.random.default_rng(4), g, setting, max_people=8)
    np.testing.assert_array_equal(a.cylinders, b.cylinders)
    np.testing.assert_array_equal(a.boxes, b.boxes)
    owners = set(a.cylinders[:, 6].astype(int).tolist()) | set(a.boxes[:, 8].astype(int).tolist())
    assert owners <= {-1} | set(range(len(a.people)))
    assert len(a.boxes) + len(a.walls) > 3                     # clutter is there


def test_realistic_frames_mix_sensors_and_carry_people():
    frames = make_realistic_frames(3, 12, sim_share=0.0)
    widths = {f.range.shape[1] for f in frames}
    assert widths <= {512, 1024, 2048} and 1024 in widths
    assert sum(int((~f.box_ignore).sum()) for f in frames) >= 10
    assert REALISTIC_SENSOR.exposure == "ouster"


def test_sensor_shares_reweight_the_realistic_sensors(tmp_path):
    """``--sensor-shares`` (a detector run weighted to the OS1-128's 2,048-column frames): the
    default keeps the table's shares (and so the very frames of earlier sets); all weight on one
    sensor renders every frame with it; malformed weights are refused before any rendering."""
    from ratatouille.perception.synth_data import REALISTIC_SENSORS, sensor_shares

    np.testing.assert_allclose(sensor_shares(""), [s[3] for s in REALISTIC_SENSORS])
    np.testing.assert_allclose(sensor_shares("3,1,1,1,1").sum(), 1.0)
    a = make_realistic_frames(3, 3, sim_share=0.0)
    assert [f.range.shape[1] for f in a] == [512, 1024, 2048]    # set 3's sensors before the option
    b = make_realistic_frames(3, 3, sim_share=0.0, shares="6,1,1,1,1")     # the table's, unnormalised
    for fa, fb in zip(a, b):
        np.testing.assert_array_equal(fa.range, fb.range)
    only_2048 = make_realistic_frames(3, 3, sim_share=0.0, shares="0,0,0,1,1")
    assert {f.range.shape[1] for f in only_2048} == {2048}
    for bad in ("1,1", "1,1,1,1,x", "0,0,0,0,0", "1,1,1,1,-1", "1,1,1,1,nan"):
        with pytest.raises(ValueError, match="sensor shares"):
            sensor_shares(bad)
    # train-detector refuses them before rendering anything: malformed, or for the v1 world
    from ratatouille.perception.train_config import DetectorTrainConfig
    from ratatouille.perception.train_detector import train_detector

    threads = torch.get_num_threads()
    with pytest.raises(ValueError, match="sensor shares"):
        train_detector(DetectorTrainConfig(world="realistic", sensor_shares="1,2", threads=threads + 1), tmp_path / "a")
    with pytest.raises(ValueError, match="realistic world's sensors"):
        train_detector(DetectorTrainConfig(world="v1", sensor_shares="1,1,1,1,1", threads=threads + 1), tmp_path / "b")
    with pytest.raises(ValueError, match="world must be 'v1' or 'realistic'"):
        train_detector(DetectorTrainConfig(world="v2", threads=threads + 1), tmp_path / "c")
    # nothing was started: no run directory, and the test process keeps its torch threads
    assert not any((tmp_path / d).exists() for d in "abc") and torch.get_num_threads() == threads


def test_group_share_puts_more_people_in_groups_and_defaults_to_the_cited_sets(tmp_path):
    """``--group-share``: the default draws the very scenes of earlier sets; a larger share puts
    more of the people within a group's spacing of another; shares out of range are refused."""
    from ratatouille.perception.clutter import GROUP_SHARE
    from ratatouille.perception.train_config import DetectorTrainConfig
    from ratatouille.perception.train_detector import train_detector

    def neighbours(share):
        near = total = 0
        for seed in range(40):
            people = np.asarray(realistic_scene(np.random.default_rng(seed), -0.55, "street",
                                                group_share=share).people).reshape(-1, 2)
            d = np.hypot(*(people[:, None] - people[None]).transpose(2, 0, 1)) + np.eye(len(people)) * 99
            near += int((d.min(axis=1) < 1.5).sum()) if len(people) > 1 else 0
            total += len(people)
        return near / max(total, 1)

    # The people of 20 default scenes, as drawn before the option existed (digest of their
    # positions rounded to 1 um, computed with that code).
    import hashlib
    digest = hashlib.sha256()
    for seed in range(20):
        people = realistic_scene(np.random.default_rng(seed), -0.55, group_share=GROUP_SHARE).people
        digest.update(np.round(np.asarray(people, dtype=np.float64).reshape(-1, 2), 6).tobytes())
    assert digest.hexdigest() == "0728d437e34d4d5957029e3c38971de794d1db359d4f253ccdb28411f8555ec3"
    assert neighbours(0.6) > neighbours(GROUP_SHARE) + 0.1 > neighbours(0.0) + 0.1
    for bad in (-0.1, 0.8):
        with pytest.raises(ValueError, match="group_share"):
            realistic_scene(np.random.default_rng(0), -0.55, group_share=bad)
    # train-detector refuses before it starts: out of range, or for the v1 world
    threads = torch.get_num_threads()
    with pytest.raises(ValueError, match="group_share must be"):
        train_detector(DetectorTrainConfig(world="realistic", group_share=0.8, threads=threads + 1), tmp_path / "a")
    with pytest.raises(ValueError, match="realistic world's groups"):
        train_detector(DetectorTrainConfig(world="v1", group_share=0.5, threads=threads + 1), tmp_path / "b")
    assert not any((tmp_path / d).exists() for d in "ab") and torch.get_num_threads() == threads
