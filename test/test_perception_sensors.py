"""Per-sensor beam geometry: the synthetic OS0-128 / OS1-128 at 512, 1024 and 2048 columns, and the
renderer built from real metadata files (the rays it casts are the metadata's)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from ratatouille.perception.ouster import (SENSOR_BEAMS, OusterMetadata, Projection, range_image_to_metres,
                                           synthetic_os0_128, synthetic_ouster)
from ratatouille.perception.real_data import DEFAULT_REAL_DIR
from ratatouille.perception.render import Renderer, Scene, SensorModel
from ratatouille.perception.synth_data import make_renderer

REAL = DEFAULT_REAL_DIR
REAL_FILES = ["os0_v301.json", "os0_512_crc.json", "os0_zm.json", "os0_v230_lb.json", "os1_v230_lb.json",
              "os2_v230.json", "posedelta1_s1.json", "posedelta2_s0.json", "posedelta2_s1.json"]


def _rays_from_angles(meta: OusterMetadata):
    """Ray directions (sensor frame) of every destaggered pixel, from the metadata's angles and
    shifts by the documented formula, computed here independently of Projection."""
    h, w = meta.height, meta.width
    u, v = np.meshgrid(np.arange(h), np.arange(w), indexing="ij")
    m = (v - meta.pixel_shift_by_row[u]) % w
    theta = 2 * np.pi * (1 - m / w) - np.radians(meta.azimuth_deg[u])
    phi = np.radians(meta.altitude_deg[u])
    d = np.stack([np.cos(theta) * np.cos(phi), np.sin(theta) * np.cos(phi), np.sin(phi)], -1)
    return d @ meta.lidar_to_sensor[:3, :3].T


def _wall_projects_back(meta: OusterMetadata, sensor_height: float = 0.55):
    ren = Renderer(meta, SensorModel(sensor_height=sensor_height, range_noise_m=0.0, dropout=0.0))
    wall = np.array([[5.0, -30.0, 5.0, 30.0, 4.0, 0.5, 1.0]])                 # the plane x = 5 m
    frame = ren.render(Scene(np.zeros((0, 7)), wall, np.zeros((0, 2))), np.random.default_rng(0))
    pts = Projection(meta).points(range_image_to_metres(frame.range))
    on_wall = np.isfinite(pts[..., 0]) & (pts[..., 0] > 1.0) & (np.abs(pts[..., 2] + sensor_height) > 0.05)
    assert on_wall.sum() > 300
    np.testing.assert_allclose(pts[on_wall, 0], 5.0, atol=0.0045)          # the 4 mm range unit


@pytest.mark.parametrize("prod_line", sorted(SENSOR_BEAMS))
@pytest.mark.parametrize("width", [512, 1024, 2048])
def test_synthetic_sensor_geometry(prod_line, width):
    meta = synthetic_ouster(prod_line, width)
    spec = SENSOR_BEAMS[prod_line]
    assert (meta.height, meta.width, meta.lidar_mode, meta.prod_line) == (128, width, f"{width}x10", prod_line)
    assert meta.altitude_deg[0] == pytest.approx(spec["altitude"][0])
    assert meta.altitude_deg[-1] == pytest.approx(spec["altitude"][1])
    # the four staggered columns: the edge offsets at the top and bottom beams, the horizon ones
    # in the middle, the offsets growing away from the horizon
    assert meta.azimuth_deg[0] == pytest.approx(spec["azimuth_edge"][0], abs=0.01)
    assert meta.azimuth_deg[127] == pytest.approx(spec["azimuth_edge"][3], abs=0.01)
    np.testing.assert_allclose(meta.azimuth_deg[64:68], spec["azimuth_horizon"], atol=0.01)
    col0 = np.abs(meta.azimuth_deg[0:64:4])
    assert np.all(np.diff(col0) <= 0)
    # the shifts compensate the offsets: a destaggered column is one azimuth within a column
    proj = Projection(meta)
    az = np.arctan2(proj.direction[..., 1], proj.direction[..., 0])
    assert np.abs(np.angle(np.exp(1j * (az - az[64][None, :])))).max() < 2 * math.pi / width
    # the renderer casts exactly those rays
    ren = make_renderer(width, sensor=prod_line)
    np.testing.assert_allclose(ren.d, _rays_from_angles(meta), atol=1e-6)
    back = OusterMetadata.from_json(meta.to_json())
    assert back.prod_line == prod_line
    np.testing.assert_array_equal(back.pixel_shift_by_row, meta.pixel_shift_by_row)
    _wall_projects_back(meta)


def test_os0_azimuths_are_the_os0s_not_the_os1s():
    os0, os1 = synthetic_os0_128(1024), synthetic_ouster("OS-1-128", 1024)
    assert np.abs(os0.azimuth_deg[:4]).max() > 10.0 and np.abs(os1.azimuth_deg).max() < 4.5
    assert os0.pixel_shift_by_row[:4].tolist() == [31, 10, -10, -30]
    with pytest.raises(ValueError, match="OS-2-128"):
        synthetic_ouster("OS-2-128")


@pytest.mark.external_data
@pytest.mark.parametrize("name", REAL_FILES)
def test_renderer_beam_geometry_equals_real_metadata(name):
    text = (REAL / "metadata" / name).read_text()
    meta = OusterMetadata.from_json(text)
    raw = json.loads(text)
    ren = make_renderer(meta=meta)
    assert ren.meta.width == meta.width and ren.meta.height == 128
    # the renderer's sensor is the file's: angles, shifts, beam origin, mount
    np.testing.assert_array_equal(ren.meta.altitude_deg, np.asarray(raw.get("beam_altitude_angles")
                                                                    or raw["beam_intrinsics"]["beam_altitude_angles"]))
    np.testing.assert_array_equal(ren.meta.azimuth_deg, meta.azimuth_deg)
    np.testing.assert_array_equal(ren.meta.pixel_shift_by_row, meta.pixel_shift_by_row)
    np.testing.assert_allclose(ren.d, _rays_from_angles(meta), atol=1e-6)
    assert float(ren.n) == pytest.approx(meta.beam_origin_mm / 1000)
    _wall_projects_back(meta)


@pytest.mark.external_data
def test_synthetic_os0_matches_a_real_os0_row_by_row():
    real = OusterMetadata.from_json((REAL / "metadata" / "os0_v301.json").read_text())
    syn = synthetic_os0_128(1024)
    assert np.abs(syn.azimuth_deg - real.azimuth_deg).max() < 0.5
    assert np.abs(syn.pixel_shift_by_row - real.pixel_shift_by_row).max() <= 1
    assert np.abs(syn.altitude_deg - real.altitude_deg).max() < 1.5     # even +-45 vs the unit's +45.2 / -46.1
