"""Synthetic Ouster frames: destaggered mono16 reflectivity and range images of a scene, as an
OS0-128 would see it, with exact person boxes as labels.

A scene lives in the sensor frame (``os_sensor``, z up, ground at ``-sensor_height``) and holds
vertical cylinders (people are built of them: legs, torso, arms, head; clutter: poles, bins,
pillars, planters), vertical wall segments and the ground plane. Every pixel's ray comes from
:class:`~.ouster.Projection` (the same geometry the detector inverts), so a rendered range
projects back to the surface it hit. Rendering is vectorised numpy; a cylinder is only tested
against the columns its azimuth span covers.

Sensor effects: range noise (Gaussian, ``range_noise_m``), quantisation to the 4 mm range unit,
missing returns (random dropout; dark surfaces lose returns sooner: maximum range grows with the
square root of the albedo; nothing below the minimum range; sky), multiplicative speckle on the
reflectivity, then ouster-ros style auto-exposure of the reflectivity to 0..65535.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ratatouille.core.geometry import world_to_robot

from .ouster import RANGE_UNIT_M, OusterMetadata, Projection

#: Cylinder columns: x, y, radius, z0, z1, albedo, owner (person index, or -1 for clutter).
CYL_FIELDS = 7
#: Box columns (boxes upright, turned about z): x, y, half length, half width, z0, z1, yaw,
#: albedo, owner, porosity (the share of rays that pass through: foliage, a bicycle's frame).
BOX_FIELDS = 10
#: Wall glass columns (one row per wall): sill and head height above the ground (m), the share of
#: each texture period that is window; rays through glass pass with probability ``GLASS_PASS``.
GLASS_FIELDS = 3
GLASS_PASS = 0.85


@dataclass(frozen=True)
class SensorModel:
    """Noise and limits of the rendered sensor.

    Parameters
    ----------
    sensor_height : float
        Height of the sensor frame above the ground (m): the Jackal's mast.
    range_noise_m : float
        Standard deviation of the range noise (m).
    dropout : float
        Probability that any return is missing.
    max_range_at_10pct : float
        Maximum range of a 10 % albedo target (m); scales with sqrt(albedo).
    min_range : float
    speckle : float
        Relative standard deviation of the reflectivity noise.
    """

    sensor_height: float = 0.55
    range_noise_m: float = 0.015
    dropout: float = 0.01
    max_range_at_10pct: float = 22.0
    min_range: float = 0.3
    speckle: float = 0.08
    exposure: str = "percentile99"
    near_blind: float = 0.0
    reflectivity_power: float = 1.0


#: Reflectivity models (``SensorModel.exposure``). ``percentile99``: the albedo, the 99th percentile
#: of the frame's returns mapped to 65535 (the first renderer's). ``ouster``: what ouster-ros
#: publishes, as measured on real scans (docs/perception.md): the sensor's calibrated reflectivity
#: (``100 x albedo`` for a diffuse target, retro-reflectors 100-255), quantised to 8 bits, times one
#: gain per frame, clipped to 65535; the gain saturates the brightest 6.5-8.5 % of the returns in
#: three frames out of four (a settled auto-exposure), else it sits 1.5-6x lower (one still
#: settling, as in two of the seven real scans).
EXPOSURES = ("percentile99", "ouster")


def ouster_exposure(raw: np.ndarray, valid: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """8-bit calibrated reflectivity -> the 16-bit image, one gain per frame (see :data:`EXPOSURES`)."""
    vals = raw[valid]
    if vals.size == 0:
        return np.zeros(raw.shape, np.uint16)
    if rng.random() < 0.75:
        top = np.percentile(vals, 100 - rng.uniform(6.5, 8.5))
    else:
        top = np.percentile(vals, 99.5) * rng.uniform(1.5, 6.0)
    gain = 65535.0 / max(float(top), 1.0)
    return np.clip(np.round(raw.astype(np.float64) * gain), 0, 65535).astype(np.uint16)


def _pixel_hash(shape, key: float) -> np.ndarray:
    """A fixed pseudo-random value in [0, 1) per pixel and ``key`` (which rays pass through a
    porous object: the same ones every frame, so nothing flickers)."""
    u, v = np.meshgrid(np.arange(shape[0], dtype=np.float64), np.arange(shape[1], dtype=np.float64), indexing="ij")
    x = np.sin(u * 12.9898 + v * 78.233 + key * 37.719) * 43758.5453
    return x - np.floor(x)


@dataclass
class Scene:
    """Geometry in the sensor frame.

    Attributes
    ----------
    cylinders : ndarray (M, 7)
        See :data:`CYL_FIELDS`.
    walls : ndarray (K, 7)
        x0, y0, x1, y1, height, albedo, texture period (m).
    people : ndarray (P, 2)
        Body axis (x, y) of each person, index = the cylinders' owner.
    ground_albedo : float
    boxes : ndarray (B, 10), optional
        See :data:`BOX_FIELDS` (cars, furniture, signs, canopies, bicycles).
    wall_glass : ndarray (K, 3), optional
        See :data:`GLASS_FIELDS`; windows in the walls (a zero share: none).
    cyl_porosity : ndarray (M,), optional
        Share of rays passing through each cylinder (tree crowns); default none.
    """

    cylinders: np.ndarray
    walls: np.ndarray
    people: np.ndarray
    ground_albedo: float = 0.18
    boxes: np.ndarray | None = None
    wall_glass: np.ndarray | None = None
    cyl_porosity: np.ndarray | None = None


@dataclass
class Frame:
    """One rendered frame.

    Attributes
    ----------
    reflec, range : ndarray (H, W) uint16
        The ``/ouster/reflec_image`` and ``/ouster/range_image`` payloads (range in 4 mm units).
    boxes : ndarray (N, 4) float32
        u_min, v_min, u_max, v_max of every visible person (pixel edges; a person across the image
        seam gets a box on each side).
    box_person : ndarray (N,) int
        Person index of each box.
    box_ignore : ndarray (N,) bool
        Too few visible pixels to count as a label (evaluation neither rewards nor penalises).
    people : ndarray (P, 2)
        Person axes in the sensor frame (the ground truth for positions).
    meta : OusterMetadata, optional
        The sensor that took it (frames of one set may come from several).
    """

    reflec: np.ndarray
    range: np.ndarray
    boxes: np.ndarray
    box_person: np.ndarray
    box_ignore: np.ndarray
    people: np.ndarray
    meta: OusterMetadata | None = None

    def box_range(self) -> np.ndarray:
        """Horizontal distance of each box's person from the sensor (m)."""
        if len(self.box_person) == 0:
            return np.zeros(0)
        return np.hypot(self.people[self.box_person, 0], self.people[self.box_person, 1])


# ----------------------------------------------------------------------------- scene building
def person_cylinders(x: float, y: float, heading: float, index: int, rng: np.random.Generator,
                     ground_z: float, phase: float = 0.0, moving: bool = True, body=None) -> np.ndarray:
    """Cylinders of one person standing at (x, y): two legs, a torso of two lobes, two arms, a head.

    ``body`` (height, shirt, trousers, head albedo, width scale) fixes the look; otherwise drawn
    from ``rng``. Walking people swing their legs along ``heading`` with ``phase``.
    """
    if body is None:
        body = person_look(rng)
    height, shirt, trousers, head, scale = body
    c, s = math.cos(heading), math.sin(heading)
    fwd, left = np.array([c, s]), np.array([-s, c])
    stride = 0.18 * math.sin(phase) if moving else 0.0
    g = ground_z
    parts = []

    def add(offset, radius, z0, z1, albedo):
        p = np.array([x, y]) + offset
        parts.append([p[0], p[1], radius, g + z0, g + z1, albedo, index])

    leg_top = 0.47 * height
    add(left * 0.09 * scale + fwd * stride, 0.075 * scale, 0.0, leg_top, trousers)
    add(-left * 0.09 * scale - fwd * stride, 0.075 * scale, 0.0, leg_top, trousers)
    add(left * 0.09 * scale, 0.13 * scale, leg_top, 0.82 * height, shirt)
    add(-left * 0.09 * scale, 0.13 * scale, leg_top, 0.82 * height, shirt)
    arm = 0.5 * stride
    add(left * 0.26 * scale - fwd * arm, 0.05 * scale, 0.45 * height, 0.8 * height, shirt)
    add(-left * 0.26 * scale + fwd * arm, 0.05 * scale, 0.45 * height, 0.8 * height, shirt)
    add(np.zeros(2), 0.095 * scale, 0.85 * height, height, head)
    return np.asarray(parts, dtype=np.float64)


def person_look(rng: np.random.Generator) -> tuple:
    """(height m, shirt albedo, trousers albedo, head albedo, width scale) of a random person."""
    return (float(np.clip(rng.normal(1.72, 0.09), 1.45, 1.98)), float(rng.uniform(0.04, 0.75)),
            float(rng.uniform(0.04, 0.55)), float(rng.uniform(0.08, 0.45)), float(rng.uniform(0.85, 1.15)))


def clutter_cylinders(rng: np.random.Generator, n: int, ground_z: float, r_min: float, r_max: float,
                      keep_out: np.ndarray | None = None, keep_out_radius: float = 0.8) -> np.ndarray:
    """``n`` non-person objects at distance r_min..r_max: poles, bins, pillars, planters, bollards."""
    kinds = np.array([  # radius lo, hi, height lo, hi
        [0.04, 0.10, 1.5, 4.0],    # poles, sign posts
        [0.20, 0.30, 0.7, 1.1],    # bins
        [0.25, 0.50, 2.5, 4.0],    # pillars
        [0.35, 0.70, 0.4, 1.2],    # planters
        [0.08, 0.14, 0.6, 1.0],    # bollards
        [0.15, 0.30, 1.4, 1.9],    # person-sized columns (hard negatives)
    ])
    out = []
    for _ in range(n * 4):
        if len(out) >= n:
            break
        k = kinds[rng.integers(len(kinds))]
        d, a = rng.uniform(r_min, r_max), rng.uniform(-np.pi, np.pi)
        p = np.array([d * math.cos(a), d * math.sin(a)])
        if keep_out is not None and len(keep_out) and np.min(np.linalg.norm(keep_out - p, axis=1)) < keep_out_radius:
            continue
        out.append([p[0], p[1], rng.uniform(k[0], k[1]), ground_z, ground_z + rng.uniform(k[2], k[3]),
                    rng.uniform(0.05, 0.9), -1])
    return np.asarray(out, dtype=np.float64).reshape(-1, CYL_FIELDS)


def room_walls(rng: np.random.Generator, centre, half_x: float, half_y: float, yaw: float = 0.0,
               open_prob: float = 0.25) -> np.ndarray:
    """The walls of a rectangular room (each wall missing with ``open_prob``: open halls)."""
    c, s = math.cos(yaw), math.sin(yaw)
    corners = np.array([[-half_x, -half_y], [half_x, -half_y], [half_x, half_y], [-half_x, half_y]])
    corners = corners @ np.array([[c, s], [-s, c]]) + np.asarray(centre, dtype=np.float64)
    walls = []
    for i in range(4):
        if rng.random() < open_prob:
            continue
        p0, p1 = corners[i], corners[(i + 1) % 4]
        walls.append([p0[0], p0[1], p1[0], p1[1], rng.uniform(2.5, 5.0), rng.uniform(0.1, 0.8),
                      rng.uniform(0.5, 4.0)])
    return np.asarray(walls, dtype=np.float64).reshape(-1, 7)


# ----------------------------------------------------------------------------- rendering
class Renderer:
    """Renders :class:`Scene` s for one sensor (metadata) and :class:`SensorModel`.

    Parameters
    ----------
    meta : OusterMetadata
    model : SensorModel
    """

    def __init__(self, meta: OusterMetadata, model: SensorModel = SensorModel()):
        self.meta = meta
        self.model = model
        self.proj = Projection(meta)
        self.o = self.proj.origin.astype(np.float32)
        self.d = self.proj.direction.astype(np.float32)
        self.n = np.float32(self.proj.beam_origin_m)
        az = self.proj.column_azimuth
        self.col_az = az
        # Columns are sorted by decreasing azimuth around the circle; the worst per-row azimuth
        # error of the destaggered columns bounds how wide a cylinder's column band must be.
        row_az = np.arctan2(self.d[..., 1], self.d[..., 0])
        self._ground = None
        self.az_slack = float(np.max(np.abs(np.angle(np.exp(1j * (row_az - az[None, :])))))) + 2 * np.pi / meta.width

    @property
    def ground_z(self) -> float:
        return -self.model.sensor_height

    def _columns_of(self, x: float, y: float, radius: float) -> np.ndarray:
        w = self.meta.width
        dist = math.hypot(x, y)
        if dist <= radius + 0.05:
            return np.arange(w)
        centre = math.atan2(y, x)
        half = math.asin(min(1.0, radius / dist)) + self.az_slack
        # column of azimuth a: the image goes from behind (col 0) through left, front, right.
        width_cols = int(math.ceil(half / (2 * np.pi) * w)) + 1
        c0 = int(round((np.pi - centre) / (2 * np.pi) * w))
        return np.mod(np.arange(c0 - width_cols, c0 + width_cols + 1), w)

    def render(self, scene: Scene, rng: np.random.Generator) -> Frame:
        """Ray-cast ``scene``; ``rng`` draws the sensor noise."""
        t_best, albedo, owner = self.trace(scene)
        return self._sense(t_best, albedo, owner, scene, rng)

    def trace(self, scene: Scene, ground: bool = True):
        """Noise-free hits of every pixel: (distance along the ray from the beam origin (inf: none),
        albedo, owner (person index, -1 for anything else)), each (H, W). ``ground=False`` leaves
        the ground plane out (compositing into real scans, which have their own)."""
        h, w = self.meta.height, self.meta.width
        o, d = self.o, self.d
        owner = np.full((h, w), -1, dtype=np.int32)
        gz = np.float32(self.ground_z)
        if not ground:
            t_best = np.full((h, w), np.inf, dtype=np.float32)
            albedo = np.zeros((h, w), dtype=np.float32)
            return self._objects(scene, t_best, albedo, owner)

        # ground plane: fixed relative to the sensor, so its hits are computed once
        if self._ground is None:
            with np.errstate(divide="ignore", invalid="ignore"):
                t = (gz - o[..., 2]) / d[..., 2]
            hit = (d[..., 2] < -1e-6) & (t > 0)
            px, py = o[..., 0] + t * d[..., 0], o[..., 1] + t * d[..., 1]
            self._ground = (np.where(hit, t, np.inf).astype(np.float32),
                            np.where(hit, 1.0 + 0.25 * np.sin(1.7 * px) * np.sin(1.3 * py), 0.0).astype(np.float32))
        t_best = self._ground[0].copy()
        albedo = np.float32(scene.ground_albedo) * self._ground[1]
        return self._objects(scene, t_best, albedo, owner)

    def _objects(self, scene: Scene, t_best, albedo, owner):
        o, d = self.o, self.d
        gz = np.float32(self.ground_z)
        # walls: vertical segments
        glass = scene.wall_glass
        for k, (x0, y0, x1, y1, height, alb, period) in enumerate(scene.walls):
            ex, ey = np.float32(x1 - x0), np.float32(y1 - y0)
            den = d[..., 0] * ey - d[..., 1] * ex
            with np.errstate(divide="ignore", invalid="ignore"):
                t = ((x0 - o[..., 0]) * ey - (y0 - o[..., 1]) * ex) / den
                sseg = ((x0 - o[..., 0]) * d[..., 1] - (y0 - o[..., 1]) * d[..., 0]) / den
            z = o[..., 2] + t * d[..., 2]
            hit = (np.abs(den) > 1e-9) & (t > 0) & (sseg >= 0) & (sseg <= 1) & (z >= gz) & (z <= gz + height) \
                & (t < t_best)
            seg_len = math.hypot(ex, ey)
            phase = np.where(hit, sseg, 0.0) * seg_len / period     # rays parallel to the wall: no hit
            tex = alb * (1.0 + 0.3 * np.sign(np.sin(2 * np.pi * phase)))
            if glass is not None and glass[k, 2] > 0:
                sill, head, share = glass[k]
                pane = (z >= gz + sill) & (z <= gz + head) & ((phase - np.floor(phase)) < share)
                # most rays pass through the glass (whatever is behind shows); the rest return weakly
                hit &= ~(pane & (_pixel_hash(hit.shape, k + 0.5) < GLASS_PASS))
                tex = np.where(pane, 0.03, tex)
            t_best = np.where(hit, t, t_best)
            albedo = np.where(hit, tex, albedo)
            owner = np.where(hit, -1, owner)

        # upright boxes turned about z, each against its column band
        if scene.boxes is not None:
            for k, (cx, cy, hl, hw, z0, z1, yaw, alb, who, porosity) in enumerate(scene.boxes):
                cols = self._columns_of(cx, cy, math.hypot(hl, hw))
                ob, db = o[:, cols], d[:, cols]
                c, s_ = math.cos(yaw), math.sin(yaw)
                # ray in the box frame
                px, py = (ob[..., 0] - cx) * c + (ob[..., 1] - cy) * s_, -(ob[..., 0] - cx) * s_ + (ob[..., 1] - cy) * c
                qx, qy = db[..., 0] * c + db[..., 1] * s_, -db[..., 0] * s_ + db[..., 1] * c
                pz, qz = ob[..., 2] - (z0 + z1) / 2, db[..., 2]
                hz = (z1 - z0) / 2
                with np.errstate(divide="ignore", invalid="ignore"):
                    t_near = np.full(px.shape, -np.inf, np.float32)
                    t_far = np.full(px.shape, np.inf, np.float32)
                    for p_, q_, half in ((px, qx, hl), (py, qy, hw), (pz, qz, hz)):
                        ta, tb_ = (-half - p_) / q_, (half - p_) / q_
                        lo, hi = np.minimum(ta, tb_), np.maximum(ta, tb_)
                        lo = np.where(np.abs(q_) < 1e-9, np.where(np.abs(p_) <= half, -np.inf, np.inf), lo)
                        hi = np.where(np.abs(q_) < 1e-9, np.where(np.abs(p_) <= half, np.inf, -np.inf), hi)
                        t_near, t_far = np.maximum(t_near, lo), np.minimum(t_far, hi)
                tb = t_best[:, cols]
                hit = (t_near <= t_far) & (t_near > 0) & (t_near < tb)
                if porosity > 0:
                    hit &= _pixel_hash(hit.shape, 100.0 + k) >= porosity
                if not hit.any():
                    continue
                t_best[:, cols] = np.where(hit, t_near, tb)
                albedo[:, cols] = np.where(hit, alb, albedo[:, cols])
                owner[:, cols] = np.where(hit, int(who), owner[:, cols])

        # vertical cylinders, each against its column band only
        porous = scene.cyl_porosity
        for k, (cx, cy, rad, z0, z1, alb, who) in enumerate(scene.cylinders):
            cols = self._columns_of(cx, cy, rad)
            ob, db = o[:, cols], d[:, cols]
            fx, fy = ob[..., 0] - cx, ob[..., 1] - cy
            a = db[..., 0] ** 2 + db[..., 1] ** 2
            b = fx * db[..., 0] + fy * db[..., 1]
            c = fx * fx + fy * fy - rad * rad
            disc = b * b - a * c
            ok = (disc >= 0) & (a > 1e-9)
            with np.errstate(invalid="ignore", divide="ignore"):
                t = (-b - np.sqrt(np.maximum(disc, 0))) / a
            z = ob[..., 2] + t * db[..., 2]
            tb = t_best[:, cols]
            hit = ok & (t > 0) & (z >= z0) & (z <= z1) & (t < tb)
            if porous is not None and porous[k] > 0:
                hit &= _pixel_hash(hit.shape, 200.0 + k) >= porous[k]
            if not hit.any():
                continue
            t_best[:, cols] = np.where(hit, t, tb)
            albedo[:, cols] = np.where(hit, alb, albedo[:, cols])
            owner[:, cols] = np.where(hit, int(who), owner[:, cols])
        return t_best, albedo, owner

    def _sense(self, t_best, albedo, owner, scene: Scene, rng) -> Frame:
        m = self.model
        h, w = t_best.shape
        rng_m = t_best + self.n                        # measured range (from the lidar origin)
        max_range = m.max_range_at_10pct * np.sqrt(np.clip(albedo, 1e-3, None) / 0.1)
        valid = np.isfinite(t_best) & (rng_m >= m.min_range) & (rng_m <= max_range)
        valid &= rng.random((h, w)) >= m.dropout
        noisy = rng_m + rng.normal(0.0, m.range_noise_m, (h, w)).astype(np.float32)
        range_counts = np.where(valid, np.clip(np.round(noisy / RANGE_UNIT_M), 1, 65535), 0).astype(np.uint16)
        refl = albedo * (1.0 + m.speckle * rng.standard_normal((h, w)).astype(np.float32))
        refl = np.where(valid, np.clip(refl, 0.0, None), 0.0)
        if m.exposure == "ouster":
            raw = np.clip(np.round(100.0 * refl ** m.reflectivity_power), 0, 255)
            raw = np.where(valid, np.maximum(raw, 1), 0)
            if m.near_blind > 0 and rng.random() < m.near_blind:
                # returns too near to range (the robot's own body, a hand on the sensor) still
                # report a bright reflectivity with range 0, as in two of the real scans
                blind = np.isfinite(t_best) & (rng_m < m.min_range + rng.uniform(0.0, 1.0))
                blind |= rng.random((h, w)) < rng.uniform(0.0, 0.05)
                raw = np.where(blind & ~valid, rng.integers(100, 256, (h, w)), raw)
            reflec = ouster_exposure(raw, valid, rng)
        elif m.exposure == "percentile99":
            # auto-exposure: the 99th percentile of the returns maps to the top of the 16-bit scale
            top = np.percentile(refl[valid], 99) if valid.any() else 1.0
            reflec = np.clip(refl / max(top, 1e-6) * 65535.0, 0, 65535).astype(np.uint16)
        else:
            raise ValueError(f"unknown exposure {m.exposure!r}; choose from {EXPOSURES}")
        owner = np.where(valid, owner, -1)
        boxes, who, ignore = person_boxes(owner, scene, self.meta, self.ground_z)
        return Frame(reflec, range_counts, boxes, who, ignore, np.asarray(scene.people, dtype=np.float64).reshape(-1, 2),
                     self.meta)


def person_boxes(owner: np.ndarray, scene: Scene, meta: OusterMetadata, ground_z: float,
                 min_pixels: int = 12, min_rows: int = 4, min_visible: float = 0.5):
    """Boxes (pixel edges) of each person's visible returns, split only at the image seam.

    A box is marked *ignore* when it has fewer than ``min_pixels`` returns or ``min_rows`` rows,
    or when occlusion (or the seam) leaves less than ``min_visible`` of the width or of the
    (field-of-view clipped) height the person would have unoccluded: such fragments are neither
    a person to find nor a false alarm.
    """
    h, w = owner.shape
    alt = np.asarray(meta.altitude_deg)
    top_deg, bottom_deg = float(alt.max()), float(alt.min())
    rows_per_deg = (h - 1) / (top_deg - bottom_deg)
    boxes, who, ignore = [], [], []
    cyl = scene.cylinders
    for p in range(len(scene.people)):
        rows, cols = np.nonzero(owner == p)
        if len(rows) == 0:
            continue
        mine = cyl[cyl[:, 6] == p]
        dist = max(float(np.hypot(*scene.people[p])), 0.05)
        height = float(mine[:, 4].max() - ground_z) if len(mine) else 1.7
        exp_cols = 2 * math.asin(min(1.0, 0.28 / dist)) / (2 * np.pi) * w
        el_top = min(math.degrees(math.atan2(height + ground_z, dist)), top_deg)
        el_bot = max(math.degrees(math.atan2(ground_z, dist)), bottom_deg)
        exp_rows = max(el_top - el_bot, 0.0) * rows_per_deg
        ucols = np.unique(cols)
        seam = ucols[0] == 0 and ucols[-1] == w - 1 and len(ucols) < w
        if seam:                                    # one run on each side of the image edge
            gap = int(np.argmax(np.diff(ucols))) + 1
            runs = [ucols[:gap], ucols[gap:]]
        else:
            runs = [ucols]
        for run in runs:
            sel = (cols >= run[0]) & (cols <= run[-1])
            r = rows[sel]
            n_rows = r.max() - r.min() + 1
            n_cols = run[-1] - run[0] + 1
            boxes.append([run[0], r.min(), run[-1] + 1, r.max() + 1])
            who.append(p)
            ignore.append(sel.sum() < min_pixels or n_rows < min_rows or n_cols < min_visible * exp_cols
                          or n_rows < min_visible * exp_rows)
    return (np.asarray(boxes, dtype=np.float32).reshape(-1, 4), np.asarray(who, dtype=np.int64),
            np.asarray(ignore, dtype=bool))


# ----------------------------------------------------------------------------- scenes
def random_scene(rng: np.random.Generator, ground_z: float, max_people: int = 12) -> Scene:
    """A random training scene: people at 0.7..20 m, clutter, a room or an open hall."""
    n_people = int(rng.integers(0, max_people + 1))
    cyl, people = [], []
    for i in range(n_people):
        for _ in range(20):
            d = 0.7 + 19.3 * rng.random() ** 1.5         # more people near, where they matter most
            a = rng.uniform(-np.pi, np.pi)
            p = np.array([d * math.cos(a), d * math.sin(a)])
            if all(np.linalg.norm(p - q) > 0.55 for q in people):
                break
        people.append(p)
        moving = rng.random() < 0.7
        cyl.append(person_cylinders(p[0], p[1], rng.uniform(-np.pi, np.pi), i, rng, ground_z,
                                    phase=rng.uniform(0, 2 * np.pi), moving=moving))
    people_arr = np.asarray(people, dtype=np.float64).reshape(-1, 2)
    cyl.append(clutter_cylinders(rng, int(rng.integers(0, 14)), ground_z, 1.0, 18.0, people_arr))
    half_x, half_y = rng.uniform(4, 25), rng.uniform(3, 20)
    walls = room_walls(rng, rng.uniform(-2, 2, 2), half_x, half_y, rng.uniform(-np.pi, np.pi))
    cylinders = np.concatenate([c for c in cyl if len(c)], axis=0) if any(len(c) for c in cyl) \
        else np.zeros((0, CYL_FIELDS))
    return Scene(cylinders, walls, people_arr, ground_albedo=float(rng.uniform(0.08, 0.35)))


class WorldScene:
    """Scenes of a simulator :class:`~ratatouille.sim.world.World` episode, seen from its robot.

    Each human keeps one look (height, clothing) for the episode; the environment (a room around
    the scenario, clutter along its walls) is fixed by ``env_seed``, so a moving robot sees a
    consistent world.

    Parameters
    ----------
    n_humans : int
    env_seed : int
    area_centre, area_half : array_like
        The region people move in (world frame); walls stand ``margin`` beyond it.
    ground_z : float
    """

    def __init__(self, n_humans: int, env_seed: int, area_centre, area_half, ground_z: float,
                 margin: float = 4.0, clutter: int = 10):
        rng = np.random.default_rng(env_seed)
        self.looks = [person_look(rng) for _ in range(n_humans)]
        self.phase0 = rng.uniform(0, 2 * np.pi, n_humans)
        centre = np.asarray(area_centre, dtype=np.float64)
        hx, hy = np.asarray(area_half, dtype=np.float64) + margin
        self.walls_world = room_walls(rng, centre, hx, hy, 0.0, open_prob=0.25)
        # clutter in a band just inside the walls, clear of where people walk
        cyl = []
        for _ in range(clutter * 10):
            if len(cyl) >= clutter:
                break
            side = rng.integers(4)
            u = rng.uniform(-1, 1)
            inset = rng.uniform(0.6, margin - 0.8)
            p = centre + (np.array([u * hx, (hy - inset) * (1 if side == 0 else -1)]) if side < 2
                          else np.array([(hx - inset) * (1 if side == 2 else -1), u * hy]))
            c = clutter_cylinders(rng, 1, ground_z, 1.0, 2.0)
            if len(c):
                c[0, :2] = p
                cyl.append(c[0])
        self.clutter_world = np.asarray(cyl, dtype=np.float64).reshape(-1, CYL_FIELDS)
        self.ground_albedo = float(rng.uniform(0.1, 0.3))
        self.ground_z = ground_z

    def scene(self, sensor_pose, human_pos, human_vel, t: float) -> Scene:
        """The scene in the frame of a sensor at world pose ``sensor_pose`` (x, y, yaw)."""
        sensor_pose = np.asarray([float(v) for v in sensor_pose])
        yaw = sensor_pose[2]

        def to_sensor(p):
            return world_to_robot(np.asarray(p, dtype=np.float64).reshape(-1, 2), sensor_pose)

        people = to_sensor(human_pos)
        cyl = []
        for i, (p, v) in enumerate(zip(people, np.asarray(human_vel).reshape(-1, 2))):
            speed = float(np.hypot(*v))
            heading = math.atan2(v[1], v[0]) - yaw if speed > 0.05 else -yaw
            phase = self.phase0[i] + 2 * np.pi * 0.9 * t * min(speed, 1.5)
            cyl.append(person_cylinders(p[0], p[1], heading, i, None, self.ground_z, phase,
                                        moving=speed > 0.05, body=self.looks[i]))
        clutter = self.clutter_world.copy()
        if len(clutter):
            clutter[:, :2] = to_sensor(clutter[:, :2])
        walls = self.walls_world.copy()
        if len(walls):
            walls[:, 0:2] = to_sensor(walls[:, 0:2])
            walls[:, 2:4] = to_sensor(walls[:, 2:4])
        cylinders = np.concatenate(cyl + [clutter], axis=0) if cyl else clutter
        return Scene(cylinders, walls, people, self.ground_albedo)


def world_scene_for(world, env_seed: int, ground_z: float) -> WorldScene:
    """A :class:`WorldScene` sized to a World's path and crowd."""
    pts = np.concatenate([world.path.points, world.pos.reshape(-1, 2)], axis=0)
    lo, hi = pts.min(axis=0) - 5.5, pts.max(axis=0) + 5.5
    return WorldScene(len(world.pos), env_seed, (lo + hi) / 2, (hi - lo) / 2, ground_z)
