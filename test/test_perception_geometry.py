"""Ouster metadata, pixel -> 3-D against analytic geometry, the box -> position rule, the renderer."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from ratatouille.perception.ouster import (DEFAULT_LIDAR_TO_SENSOR, MetadataError, OusterMetadata, Projection,
                                           box_position, range_image_to_metres, synthetic_os0_128)
from ratatouille.perception.render import Renderer, Scene, SensorModel, person_cylinders, random_scene


def _plain_meta(width=1024, beams=16, n_mm=0.0, l2s=None):
    """Synthetic beams: altitudes -45..45, no azimuth offsets, no shifts."""
    b2l = np.eye(4)
    b2l[0, 3] = n_mm
    return OusterMetadata(np.linspace(45, -45, beams), np.zeros(beams), np.zeros(beams, np.int64), width, b2l,
                          np.eye(4) if l2s is None else l2s, f"{width}x10")


def test_metadata_round_trip_and_errors():
    meta = synthetic_os0_128(2048)
    back = OusterMetadata.from_json(meta.to_json())
    assert back.width == 2048 and back.height == 128
    np.testing.assert_allclose(back.altitude_deg, meta.altitude_deg)
    np.testing.assert_array_equal(back.pixel_shift_by_row, meta.pixel_shift_by_row)
    d = json.loads(meta.to_json())
    del d["pixel_shift_by_row"]
    with pytest.raises(MetadataError, match="pixel_shift_by_row"):
        OusterMetadata.from_json(json.dumps(d))
    d = json.loads(meta.to_json())
    d["lidar_mode"] = "fast"
    with pytest.raises(MetadataError, match="lidar_mode"):
        OusterMetadata.from_json(json.dumps(d))
    d = json.loads(meta.to_json())
    d["beam_azimuth_angles"] = d["beam_azimuth_angles"][:-1]
    with pytest.raises(MetadataError, match="one entry per beam"):
        OusterMetadata.from_json(json.dumps(d))
    with pytest.raises(MetadataError, match="not JSON"):
        OusterMetadata.from_json("{oops")
    # nested sections as newer firmware writes them are found too
    d = json.loads(meta.to_json())
    d = {"beam_intrinsics": {k: d.pop(k) for k in ("beam_altitude_angles", "beam_azimuth_angles",
                                                   "beam_to_lidar_transform")},
         "lidar_data_format": {"pixel_shift_by_row": d.pop("pixel_shift_by_row")},
         "config_params": {"lidar_mode": d.pop("lidar_mode")}}
    assert OusterMetadata.from_json(json.dumps(d)).width == 2048


def test_pixel_to_point_matches_spherical_geometry():
    w = 1024
    proj = Projection(_plain_meta(w))
    alt = np.linspace(45, -45, 16)
    for row, col, r in [(0, 0, 3.0), (5, 100, 7.5), (15, 700, 1.2), (8, 512, 20.0)]:
        p = proj.point(row, col, r)
        theta = 2 * math.pi * (1 - col / w)                       # encoder angle, lidar frame
        phi = math.radians(alt[row])
        expected = r * np.array([math.cos(theta) * math.cos(phi), math.sin(theta) * math.cos(phi), math.sin(phi)])
        np.testing.assert_allclose(p, expected, atol=1e-9)


def test_standard_mount_looks_forward_in_the_middle_column():
    proj = Projection(_plain_meta(1024, beams=3, l2s=DEFAULT_LIDAR_TO_SENSOR))   # altitudes 45, 0, -45
    np.testing.assert_allclose(proj.point(1, 512, 4.0), [4.0, 0.0, 0.03618], atol=1e-9)   # ahead
    np.testing.assert_allclose(proj.point(1, 256, 4.0), [0.0, 4.0, 0.03618], atol=1e-9)   # left
    np.testing.assert_allclose(proj.point(1, 768, 4.0), [0.0, -4.0, 0.03618], atol=1e-9)  # right
    np.testing.assert_allclose(proj.point(1, 0, 4.0), [-4.0, 0.0, 0.03618], atol=1e-9)    # behind
    up = proj.point(0, 512, 2.0)
    assert math.degrees(math.atan2(up[2] - 0.03618, up[0])) == pytest.approx(45.0)


def test_beam_origin_offset_and_azimuth_offsets():
    """With beam origin radius n and azimuth offsets, the point is r - n along the beam from the
    beam origin, which sits n from the lidar axis at the encoder angle."""
    w, n = 1024, 0.02767
    meta = synthetic_os0_128(w)
    meta.lidar_to_sensor = np.eye(4)
    proj = Projection(meta)
    for row, col in [(0, 10), (1, 300), (66, 512), (127, 1000)]:
        r = 5.0
        p = proj.point(row, col, r)
        m = (col - meta.pixel_shift_by_row[row]) % w
        theta_e = 2 * math.pi * (1 - m / w)
        origin = n * np.array([math.cos(theta_e), math.sin(theta_e), 0.0])
        assert np.linalg.norm(p - origin) == pytest.approx(r - n, abs=1e-9)
        beam_az = theta_e - math.radians(meta.azimuth_deg[row])
        assert math.atan2(p[1] - origin[1], p[0] - origin[0]) == pytest.approx(
            math.atan2(math.sin(beam_az), math.cos(beam_az)), abs=1e-9)
    # destaggering aligns the rows: a column is one azimuth within the shift rounding
    az = np.arctan2(proj.direction[..., 1], proj.direction[..., 0])
    spread = np.abs(np.angle(np.exp(1j * (az - az[64][None, :]))))
    assert spread.max() < 2 * math.pi / w


def test_rendered_wall_projects_back_onto_the_wall():
    meta = synthetic_os0_128(1024)
    ren = Renderer(meta, SensorModel(range_noise_m=0.0, dropout=0.0))
    wall = np.array([[5.0, -30.0, 5.0, 30.0, 4.0, 0.5, 1.0]])                 # the plane x = 5 m ahead
    frame = ren.render(Scene(np.zeros((0, 7)), wall, np.zeros((0, 2))), np.random.default_rng(0))
    pts = Projection(meta).points(range_image_to_metres(frame.range))
    on_wall = np.abs(pts[..., 2] + ren.model.sensor_height) > 0.05        # not the ground
    on_wall &= np.isfinite(pts[..., 0]) & (pts[..., 0] > 1.0)
    assert on_wall.sum() > 1000
    np.testing.assert_allclose(pts[on_wall, 0], 5.0, atol=0.004)            # the 4 mm range unit
    ground = np.isfinite(pts[..., 2]) & (pts[..., 0] < 4.9)
    np.testing.assert_allclose(pts[ground, 2], -ren.model.sensor_height, atol=0.004)


@pytest.mark.parametrize("x, y", [(3.0, 0.5), (6.5, -2.0), (-2.0, 4.0), (9.0, 1.0)])
def test_box_position_finds_the_body_axis_in_front_of_a_wall(x, y):
    meta = synthetic_os0_128(1024)
    ren = Renderer(meta)
    rng = np.random.default_rng(3)
    body = person_cylinders(x, y, 0.3, 0, rng, ren.ground_z, phase=1.0)
    wall_x = np.hypot(x, y) + 1.0
    ang = math.atan2(y, x)
    c, s = math.cos(ang), math.sin(ang)
    wall = np.array([[wall_x * c - 10 * s, wall_x * s + 10 * c, wall_x * c + 10 * s, wall_x * s - 10 * c,
                      3.0, 0.4, 1.0]])
    frame = ren.render(Scene(body, wall, np.array([[x, y]])), rng)
    assert len(frame.boxes) == 1 and not frame.box_ignore[0]
    p = box_position(frame.boxes[0], range_image_to_metres(frame.range), Projection(meta))
    assert np.hypot(p[0] - x, p[1] - y) < 0.1


def test_box_without_returns_gives_nan():
    meta = synthetic_os0_128(1024)
    p = box_position([10, 10, 30, 60], np.zeros((128, 1024), np.float32), Projection(meta))
    assert np.all(np.isnan(p))


def test_renderer_frames_are_plausible_and_seeded():
    ren = Renderer(synthetic_os0_128(1024))
    f1 = ren.render(random_scene(np.random.default_rng(5), ren.ground_z), np.random.default_rng(6))
    f2 = ren.render(random_scene(np.random.default_rng(5), ren.ground_z), np.random.default_rng(6))
    assert f1.reflec.dtype == np.uint16 and f1.range.shape == (128, 1024)
    np.testing.assert_array_equal(f1.range, f2.range)
    np.testing.assert_array_equal(f1.boxes, f2.boxes)
    missing = (f1.range == 0).mean()
    assert 0.01 < missing < 0.9                      # sky, dropouts and dark far surfaces
    # a person far beyond range is not seen; one close by fills many rows
    rng = np.random.default_rng(0)
    far = ren.render(Scene(person_cylinders(80.0, 0, 0, 0, rng, ren.ground_z), np.zeros((0, 7)),
                           np.array([[80.0, 0]])), rng)
    assert len(far.boxes) == 0
    near = ren.render(Scene(person_cylinders(1.5, 0, 0, 0, rng, ren.ground_z), np.zeros((0, 7)),
                            np.array([[1.5, 0]])), rng)
    u0, v0, u1, v1 = near.boxes[0]
    assert v1 - v0 > 50 and 480 < (u0 + u1) / 2 < 544   # ahead = the middle columns


# ---------------------------------------------------------------- metadata layouts (legacy firmware 2.x)
#: Real sensors' metadata files (ouster-sdk's test recordings), kept beside the repository, not in it.
REAL_METADATA = Path(__file__).resolve().parents[2] / "shared" / "real_ouster" / "metadata"


def _legacy_layout(modern: dict) -> dict:
    """A flat ouster-ros metadata dict rewritten the way firmware 2.x (before 2.5) lays it out."""
    d = dict(modern)
    b2l = np.asarray(d.pop("beam_to_lidar_transform"), float).reshape(4, 4)
    only_radius = np.eye(4)
    only_radius[0, 3] = b2l[0, 3]
    assert np.array_equal(b2l, only_radius), "the legacy layout can only say n along x"
    d["lidar_origin_to_beam_origin_mm"] = float(b2l[0, 3])
    width = int(d["lidar_mode"].split("x")[0])
    d["data_format"] = {"pixel_shift_by_row": d.pop("pixel_shift_by_row"), "columns_per_frame": width,
                        "pixels_per_column": len(d["beam_altitude_angles"]), "column_window": [0, width - 1]}
    return d


def _same_geometry(a: OusterMetadata, b: OusterMetadata, rng_seed: int = 3) -> None:
    pa, pb = Projection(a), Projection(b)
    np.testing.assert_allclose(pa.direction, pb.direction, rtol=0, atol=1e-9)     # unit vectors per pixel
    np.testing.assert_allclose(pa.origin, pb.origin, rtol=0, atol=1e-9)
    ranges = np.random.default_rng(rng_seed).uniform(0.3, 40.0, (a.height, a.width))
    ranges[::7, ::5] = 0.0                                                          # no return
    xa, xb = pa.points(ranges), pb.points(ranges)
    assert np.array_equal(np.isnan(xa), np.isnan(xb))
    np.testing.assert_allclose(xa[~np.isnan(xa)], xb[~np.isnan(xb)], rtol=0, atol=1e-9)


def test_legacy_layout_parses_to_the_same_pixel_geometry():
    modern = json.loads(synthetic_os0_128(1024).to_json())
    legacy = _legacy_layout(modern)
    assert "beam_to_lidar_transform" not in legacy and "pixel_shift_by_row" not in legacy
    a, b = OusterMetadata.from_json(json.dumps(modern)), OusterMetadata.from_json(json.dumps(legacy))
    assert (b.width, b.height, b.beam_origin_mm) == (a.width, a.height, a.beam_origin_mm)
    _same_geometry(a, b)
    # neither the transform nor the legacy radius: the transform is named as missing
    del legacy["lidar_origin_to_beam_origin_mm"]
    with pytest.raises(MetadataError, match="lacks beam_to_lidar_transform"):
        OusterMetadata.from_json(json.dumps(legacy))
    bad = _legacy_layout(modern)
    bad["data_format"]["columns_per_frame"] = 2048
    with pytest.raises(MetadataError, match="columns_per_frame 2048 disagrees with lidar_mode '1024x10'"):
        OusterMetadata.from_json(json.dumps(bad))


@pytest.mark.external_data
@pytest.mark.parametrize("name", ["os0_v230_lb", "os1_v230_lb"])
def test_real_legacy_metadata_matches_its_current_layout(name):
    """Firmware 2.3.0 files (OS0-128, OS1-128) and ouster-sdk's re-serialisation of each in the
    current layout give the same pixel geometry."""
    legacy_file, sdk_file = REAL_METADATA / f"{name}.json", REAL_METADATA / f"{name}.sdk.json"
    if not legacy_file.exists():
        pytest.skip("no real Ouster metadata beside the repository")
    legacy_text = legacy_file.read_text()
    raw = json.loads(legacy_text)
    assert "beam_to_lidar_transform" not in raw and "pixel_shift_by_row" in raw["data_format"]
    legacy, modern = OusterMetadata.from_json(legacy_text), OusterMetadata.from_json(sdk_file.read_text())
    assert legacy.height == 128 and legacy.width == 1024
    assert legacy.beam_origin_mm == pytest.approx(raw["lidar_origin_to_beam_origin_mm"])
    _same_geometry(legacy, modern)


def test_current_layout_projection_is_the_documented_formula():
    """The projection of a current-layout file, against the module doc's formulas written afresh."""
    sdk = REAL_METADATA / "os0_v301.sdk.json"
    meta = OusterMetadata.from_json(sdk.read_text()) if sdk.exists() else synthetic_os0_128(1024)
    h, w = meta.height, meta.width
    proj = Projection(meta)
    u, v = np.meshgrid(np.arange(h), np.arange(w), indexing="ij")
    m = (v - meta.pixel_shift_by_row[u]) % w
    theta_e = 2 * np.pi * (1 - m / w)
    theta_a = -2 * np.pi * meta.azimuth_deg[u] / 360
    phi = 2 * np.pi * meta.altitude_deg[u] / 360
    n = math.hypot(meta.beam_to_lidar[0, 3], meta.beam_to_lidar[2, 3]) / 1000
    r = 7.3
    lidar = ((r - n) * np.stack([np.cos(theta_e + theta_a) * np.cos(phi), np.sin(theta_e + theta_a) * np.cos(phi),
                                 np.sin(phi)], -1)
             + n * np.stack([np.cos(theta_e), np.sin(theta_e), 0 * theta_e], -1)
             + np.array([0, 0, meta.beam_to_lidar[2, 3] / 1000]))
    sensor = lidar @ meta.lidar_to_sensor[:3, :3].T + meta.lidar_to_sensor[:3, 3] / 1000
    np.testing.assert_allclose(proj.points(np.full((h, w), r)), sensor, rtol=0, atol=1e-12)
    # and back: sensor_to_lidar undoes lidar_to_sensor_transform (os_sensor -> os_lidar)
    np.testing.assert_allclose(meta.sensor_to_lidar(sensor), lidar, rtol=0, atol=1e-12)


@pytest.mark.parametrize("mode, reason", [
    ("0x10", "0 columns"), ("-1024x10", "-1024 columns"), ("1048576x10", "1048576 columns"),
    ("1024x15", "15 Hz"), ("1024x0", "0 Hz"), ("1024", "not COLUMNSxRATE"), ("1024x10x2", "not COLUMNSxRATE"),
    ("x10", "not COLUMNSxRATE")])
def test_lidar_mode_outside_the_sane_bounds_is_refused(mode, reason):
    """Metadata that would size the images (and the network) absurdly is refused by the parser,
    before a projection or a network is made for it."""
    d = json.loads(synthetic_os0_128(1024).to_json())
    d["lidar_mode"] = mode
    with pytest.raises(MetadataError, match=reason):
        OusterMetadata.from_json(json.dumps(d))


@pytest.mark.parametrize("mode", ["512x10", "512x20", "1024x10", "1024x20", "2048x10"])
def test_lidar_modes_within_the_bounds_parse(mode):
    d = json.loads(synthetic_os0_128(int(mode.split("x")[0])).to_json())
    d["lidar_mode"] = mode
    assert OusterMetadata.from_json(json.dumps(d)).width == int(mode.split("x")[0])


def test_beam_counts_and_shifts_outside_the_bounds_are_refused():
    d = json.loads(synthetic_os0_128(1024).to_json())
    big = {k: d[k] * 8 for k in ("beam_altitude_angles", "beam_azimuth_angles", "pixel_shift_by_row")}  # 1024 beams
    with pytest.raises(MetadataError, match="1024 beams"):
        OusterMetadata.from_json(json.dumps({**d, **big}))
    few = {k: d[k][:20] for k in big}
    with pytest.raises(MetadataError, match="20 beams"):
        OusterMetadata.from_json(json.dumps({**d, **few}))
    shifted = dict(d, pixel_shift_by_row=[5000] * 128)
    with pytest.raises(MetadataError, match="pixel_shift_by_row has shifts of 5000"):
        OusterMetadata.from_json(json.dumps(shifted))
    huge = dict(d, pixel_shift_by_row=[10 ** 30] * 128)
    with pytest.raises(MetadataError, match="pixel_shift_by_row is not numeric"):
        OusterMetadata.from_json(json.dumps(huge))
