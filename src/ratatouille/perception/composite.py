"""Rendered people composited into real Ouster scans, with range-consistent occlusion.

A real scan has no people; this puts some in. Each person is built of the renderer's cylinders
(:func:`~.render.person_cylinders`), ray-cast with the scan's own sensor geometry (its metadata:
beam angles, pixel shifts, beam origin), standing on the scan's ground where it is seen, and
merged pixel by pixel:

* where the person's range is shorter than the scan's (or the scan has no return), the person
  replaces the pixel: a person hides what is behind them;
* where the scan's range is shorter, the scan stays: whatever is in front hides the person.

So a pasted person's pixel is never behind the background's range at that pixel (tested). The
person's reflectivity is their albedo as calibrated reflectivity (about ``100 x albedo``, what an
Ouster reports for a diffuse target), put through the scan's own exposure (ouster-ros's image is
the raw reflectivity times one gain per frame, clipped: :func:`~.real_data.exposure_gain`), with
the renderer's speckle, range noise and missing returns. Labels are the renderer's boxes of the
person's visible pixels, with the same *ignore* rule for fragments.

Where people may stand: a spot whose ground the scan sees (so there is a line of sight to it and
free space), with no scan points inside the body's volume (no person inside a wall or a car). The
ground height is the local one under the feet (the scan's floor, road or verge).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from .ouster import RANGE_UNIT_M, Projection, range_image_to_metres
from .real_data import RealScan, exposure_gain
from .render import CYL_FIELDS, Frame, Renderer, Scene, SensorModel, person_boxes, person_cylinders, person_look


@dataclass
class Background:
    """A scan prepared for compositing: its points, ground and exposure."""

    scan: RealScan
    renderer: Renderer
    points: np.ndarray          # (N, 3) valid points (sensor frame)
    ground_z: float             # typical ground height (fallback where none is seen locally)
    gain: float                 # raw reflectivity -> 16-bit image

    @classmethod
    def of(cls, scan: RealScan, model: SensorModel = SensorModel()) -> "Background":
        proj = Projection(scan.meta)
        pts = proj.points(range_image_to_metres(scan.range))
        pts = pts[np.isfinite(pts[..., 0])].astype(np.float32)
        gz = _ground_estimate(pts)
        gain = exposure_gain(scan)
        if not np.isfinite(gain):
            # no raw reflectivity: a gain that puts a 50 % target at the scan's 95th percentile
            valid = scan.reflec[scan.range > 0]
            gain = float(np.percentile(valid, 95)) / 50.0 if valid.size else 65535 / 100.0
        ren = Renderer(scan.meta, replace(model, sensor_height=-gz))
        return cls(scan, ren, pts, gz, max(gain, 1.0))

    def local_ground(self, x: float, y: float, radius: float = 0.6, min_points: int = 5) -> float | None:
        """Ground height under (x, y): the 20th percentile of the low points within ``radius``, or
        None where the scan sees no ground there."""
        p = self.points
        near = (np.abs(p[:, 0] - x) < radius) & (np.abs(p[:, 1] - y) < radius)
        q = p[near]
        q = q[(np.hypot(q[:, 0] - x, q[:, 1] - y) < radius) & (q[:, 2] < -0.2)]
        if len(q) < min_points:
            return None
        z = q[:, 2]
        z = z[z <= np.percentile(z, 50)]              # the floor, not what stands on it
        return float(np.percentile(z, 20))

    def body_is_free(self, x: float, y: float, ground_z: float, radius: float = 0.35, height: float = 1.8,
                     max_points: int = 2) -> bool:
        """No scan points inside a person-sized column at (x, y) (above the ankles)."""
        p = self.points
        near = (np.abs(p[:, 0] - x) < radius) & (np.abs(p[:, 1] - y) < radius)
        q = p[near]
        inside = (np.hypot(q[:, 0] - x, q[:, 1] - y) < radius) & (q[:, 2] > ground_z + 0.15) \
            & (q[:, 2] < ground_z + height)
        return int(inside.sum()) <= max_points


def _ground_estimate(points: np.ndarray) -> float:
    """The ground height: the densest 5 cm band of low points 1-15 m away, each point weighted by
    its squared horizontal distance (capped at 10 m): points on a plane thin out as 1/d^2, so a
    vehicle's own roof or bonnet near the sensor does not outweigh the road, and the cap and the
    15 m limit keep rising terrain far away from outweighing it either. -0.55 m when too little
    is seen."""
    h = np.hypot(points[:, 0], points[:, 1])
    sel = (h > 1.0) & (h < 15.0) & (points[:, 2] < -0.2)
    if sel.sum() < 20:
        return -0.55
    hist, edges = np.histogram(points[sel, 2], bins=np.arange(-4.0, -0.15, 0.05),
                               weights=np.minimum(h[sel], 10.0) ** 2)
    return float(edges[np.argmax(hist)] + 0.025)


def place_people(bg: Background, rng: np.random.Generator, count: int, r_min: float = 0.7, r_max: float = 20.0,
                 tries: int = 60, spacing: float = 0.55, ground_tolerance: float = 0.6) -> list[tuple[float, float, float]]:
    """Up to ``count`` standing spots (x, y, ground z) where the scan sees free ground (within
    ``ground_tolerance`` of the scan's ground height: not on a table or a vehicle's roof)."""
    spots: list[tuple[float, float, float]] = []
    for _ in range(count):
        for _ in range(tries):
            d = r_min + (r_max - r_min) * rng.random() ** 1.5          # denser near, as in random_scene
            a = rng.uniform(-np.pi, np.pi)
            x, y = d * math.cos(a), d * math.sin(a)
            if any(math.hypot(x - sx, y - sy) < spacing for sx, sy, _ in spots):
                continue
            gz = bg.local_ground(x, y)
            if gz is None or abs(gz - bg.ground_z) > ground_tolerance or not bg.body_is_free(x, y, gz):
                continue
            spots.append((x, y, gz))
            break
    return spots


def composite(bg: Background, spots, rng: np.random.Generator, looks=None, groups: bool = False) -> Frame:
    """The scan with a person at each spot (x, y, ground z), and their labels."""
    ren, scan, m = bg.renderer, bg.scan, bg.renderer.model
    cyl, people = [], []
    for i, (x, y, gz) in enumerate(spots):
        body = looks[i] if looks is not None else person_look(rng)
        moving = rng.random() < 0.7
        cyl.append(person_cylinders(x, y, rng.uniform(-np.pi, np.pi), i, rng, gz, phase=rng.uniform(0, 2 * np.pi),
                                    moving=moving, body=body))
        people.append((x, y))
    people_arr = np.asarray(people, dtype=np.float64).reshape(-1, 2)
    cylinders = np.concatenate(cyl, axis=0) if cyl else np.zeros((0, CYL_FIELDS))
    scene = Scene(cylinders, np.zeros((0, 7)), people_arr)
    t, albedo, owner = ren.trace(scene, ground=False)
    h, w = t.shape
    hit = np.isfinite(t) & (owner >= 0)
    rng_m = t + ren.n + rng.normal(0.0, m.range_noise_m, (h, w)).astype(np.float32)
    max_range = m.max_range_at_10pct * np.sqrt(np.clip(albedo, 1e-3, None) / 0.1)
    returned = hit & (rng_m >= m.min_range) & (rng_m <= max_range) & (rng.random((h, w)) >= m.dropout)
    person_counts = np.clip(np.round(rng_m / RANGE_UNIT_M), 1, 65535)
    bg_counts = scan.range.astype(np.float64)
    # the occlusion rule: the person only where nothing of the scan is in front
    visible = returned & ((bg_counts == 0) | (person_counts < bg_counts))
    out_range = np.where(visible, person_counts, bg_counts).astype(np.uint16)
    raw = np.clip(100.0 * albedo * (1.0 + m.speckle * rng.standard_normal((h, w))), 0, 255)
    out_reflec = np.where(visible, np.clip(np.round(raw) * bg.gain, 0, 65535), scan.reflec).astype(np.uint16)
    # a person hit but hidden behind the scan's surface, or lost to a missing return, is not labelled
    vis_owner = np.where(visible, owner, -1)
    ground_z = float(np.median([s[2] for s in spots])) if len(spots) else bg.ground_z
    boxes, who, ignore = person_boxes(vis_owner, scene, scan.meta, ground_z)
    return Frame(out_reflec, out_range, boxes, who, ignore, people_arr, scan.meta)


def composite_frames(backgrounds: list[Background], count: int, seed: int, max_people: int = 8,
                     empty_share: float = 0.15) -> list[Frame]:
    """``count`` composited frames: backgrounds in turn, 0..``max_people`` people each (an
    ``empty_share`` of frames keep none: the scan as is, every detection a false positive)."""
    frames = []
    for i in range(count):
        rng = np.random.default_rng(seed * 100_000 + i)
        bg = backgrounds[i % len(backgrounds)]
        n = 0 if rng.random() < empty_share else int(rng.integers(1, max_people + 1))
        frames.append(composite(bg, place_people(bg, rng, n), rng))
    return frames
