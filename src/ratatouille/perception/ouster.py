"""Ouster geometry: ``/ouster/metadata`` JSON, destaggered pixel -> 3-D point, box -> person position.

The projection follows Ouster's documented sensor model (software user manual, "Lidar Range to
XYZ"; the SDK's ``make_xyz_lut``), written here from the formulas:

* measurement column ``m`` (staggered) of row ``u``: encoder angle ``theta_e = 2 pi (1 - m / W)``,
  beam azimuth ``theta_a = -2 pi azimuth_deg[u] / 360``, altitude ``phi = 2 pi altitude_deg[u] / 360``;
* with ``n`` the beam-origin radius (``beam_to_lidar_transform``: ``hypot(T[0,3], T[2,3])`` mm, or
  ``lidar_origin_to_beam_origin_mm``), a range ``r`` is the lidar-frame point
  ``(r - n) [cos(theta_e + theta_a) cos phi, sin(theta_e + theta_a) cos phi, sin phi]
  + n [cos theta_e, sin theta_e, 0] + [0, 0, T[2,3]]``;
* the sensor frame (``os_sensor``) is ``lidar_to_sensor_transform`` times that (default the
  standard Ouster mount: 180 degrees about z, 36.18 mm up);
* destaggered images (what ouster-ros publishes) are rolled per row:
  ``destaggered[u, v] = staggered[u, (v - pixel_shift_by_row[u]) mod W]``, so destaggered
  column ``v`` of row ``u`` is measurement ``m = (v - shift[u]) mod W``.

The range image is in 4 mm units (0 = no return), as ouster-ros publishes it.

Metadata layouts (:meth:`OusterMetadata.from_json`, our own parser, so the detector needs no
ouster-sdk): the current one (sections ``beam_intrinsics``, ``lidar_intrinsics``,
``config_params``, ``lidar_data_format``), the flat one ouster-ros publishes, and the legacy
firmware 2.x one: flat keys, ``pixel_shift_by_row`` (and ``columns_per_frame``) under
``data_format``, and before firmware 2.5 no ``beam_to_lidar_transform`` but the beam-origin
radius ``lidar_origin_to_beam_origin_mm``, which stands for the transform ``[[1, 0, 0, n],
[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]`` (n mm along x, as ouster-sdk converts it). Either way
the pixels get the same geometry.

Frames: every position computed here is in the sensor frame (``os_sensor``), which
``lidar_to_sensor_transform`` relates to the lidar frame (``os_lidar``, the frame ouster-ros
stamps its images with); :meth:`OusterMetadata.sensor_to_lidar` converts.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

#: ouster-ros range image unit (metres per count).
RANGE_UNIT_M = 0.004
#: Ouster's standard lidar -> sensor mount (rotation pi about z, lidar origin 36.18 mm above).
DEFAULT_LIDAR_TO_SENSOR = np.array([[-1, 0, 0, 0], [0, -1, 0, 0], [0, 0, 1, 36.18], [0, 0, 0, 1]], dtype=np.float64)
#: Required metadata fields (docs/background.md, section 7); each is checked by name.
REQUIRED_FIELDS = ("beam_altitude_angles", "beam_azimuth_angles", "pixel_shift_by_row",
                   "beam_to_lidar_transform", "lidar_mode")
#: Legacy firmware (before 2.5): the beam-origin radius instead of ``beam_to_lidar_transform``.
LEGACY_BEAM_ORIGIN = "lidar_origin_to_beam_origin_mm"
#: Sane bounds, checked before anything is allocated for an image size: Ouster's columns per
#: frame and frame rates (``lidar_mode`` COLUMNSxRATE), and its beam counts (rows). Metadata
#: outside them ("0x10", "-1024x10", "1048576x10", 1000 beams) is refused with a MetadataError.
LIDAR_COLUMNS = (512, 1024, 2048)
LIDAR_RATES = (10, 20)
BEAM_COUNTS = (16, 32, 64, 128)


class MetadataError(ValueError):
    """Metadata that cannot describe the images: names the field and the problem."""


def parse_lidar_mode(mode: str) -> tuple[int, int]:
    """``"1024x10"`` -> (1024, 10); MetadataError unless the columns are in :data:`LIDAR_COLUMNS`
    and the rate in :data:`LIDAR_RATES`."""
    parts = str(mode).split("x")
    try:
        if len(parts) != 2:
            raise ValueError
        width, rate = int(parts[0]), int(parts[1])
    except ValueError:
        raise MetadataError(f"lidar_mode {mode!r} is not COLUMNSxRATE (e.g. '1024x10')") from None
    if width not in LIDAR_COLUMNS:
        raise MetadataError(f"lidar_mode {mode!r}: {width} columns, an Ouster sensor has "
                            f"{', '.join(map(str, LIDAR_COLUMNS))}")
    if rate not in LIDAR_RATES:
        raise MetadataError(f"lidar_mode {mode!r}: {rate} Hz, an Ouster sensor runs at "
                            f"{' or '.join(map(str, LIDAR_RATES))} Hz")
    return width, rate


def _find(d: dict, name: str):
    """A field at the top level or in one of the nested sections newer firmware uses."""
    if name in d:
        return d[name]
    for section in ("beam_intrinsics", "lidar_intrinsics", "config_params", "lidar_data_format",
                    "data_format"):         # data_format: legacy firmware 2.x
        sub = d.get(section)
        if isinstance(sub, dict) and name in sub:
            return sub[name]
    return None


@dataclass
class OusterMetadata:
    """The part of the sensor metadata the projection needs.

    Parameters
    ----------
    altitude_deg, azimuth_deg : ndarray (H,)
        Beam altitude and azimuth offset angles in degrees, row order (row 0 = top beam).
    pixel_shift_by_row : ndarray (H,) int
    width : int
        Columns per frame (from ``lidar_mode``, e.g. "1024x10").
    beam_to_lidar : ndarray (4, 4)
        Millimetres.
    lidar_to_sensor : ndarray (4, 4)
        Millimetres.
    """

    altitude_deg: np.ndarray
    azimuth_deg: np.ndarray
    pixel_shift_by_row: np.ndarray
    width: int
    beam_to_lidar: np.ndarray
    lidar_to_sensor: np.ndarray = field(default_factory=lambda: DEFAULT_LIDAR_TO_SENSOR.copy())
    lidar_mode: str = ""
    prod_line: str = ""

    @property
    def height(self) -> int:
        return len(self.altitude_deg)

    def sensor_to_lidar(self, points) -> np.ndarray:
        """Sensor-frame (``os_sensor``) points (..., 3) in metres, in the lidar frame (``os_lidar``)."""
        p = np.asarray(points, dtype=np.float64)
        rot, trans = self.lidar_to_sensor[:3, :3], self.lidar_to_sensor[:3, 3] / 1000.0
        return (p - trans) @ rot          # the inverse of x_sensor = R x_lidar + t (R orthonormal)

    @property
    def beam_origin_mm(self) -> float:
        """n: the distance from the lidar origin to a beam's origin (mm)."""
        return float(np.hypot(self.beam_to_lidar[0, 3], self.beam_to_lidar[2, 3]))

    @classmethod
    def from_json(cls, text: str) -> "OusterMetadata":
        """Parse the ``/ouster/metadata`` string (raises :class:`MetadataError` naming the field)."""
        try:
            d = json.loads(text)
        except (TypeError, ValueError) as exc:
            raise MetadataError(f"metadata is not JSON: {exc}") from None
        if not isinstance(d, dict):
            raise MetadataError("metadata JSON is not an object")
        legacy_origin = _find(d, "beam_to_lidar_transform") is None and _find(d, LEGACY_BEAM_ORIGIN) is not None
        missing = [k for k in REQUIRED_FIELDS if _find(d, k) is None
                   and not (k == "beam_to_lidar_transform" and legacy_origin)]
        if missing:
            raise MetadataError(f"metadata lacks {', '.join(missing)}")
        mode = str(_find(d, "lidar_mode"))
        width, _rate = parse_lidar_mode(mode)

        def array(name, shape=None, dtype=np.float64):
            try:
                a = np.asarray(_find(d, name), dtype=dtype)
            except (TypeError, ValueError, OverflowError):
                raise MetadataError(f"{name} is not numeric (or out of range)") from None
            if shape is not None:
                try:
                    a = a.reshape(shape)
                except ValueError:
                    raise MetadataError(f"{name} has {a.size} numbers, expected {int(np.prod(shape))}") from None
            if not np.all(np.isfinite(a)):
                raise MetadataError(f"{name} has non-finite values")
            return a

        alt = array("beam_altitude_angles").ravel()
        az = array("beam_azimuth_angles").ravel()
        shift = array("pixel_shift_by_row", dtype=np.int64).ravel()
        if not (len(alt) == len(az) == len(shift)) or len(alt) == 0:
            raise MetadataError(f"beam_altitude_angles ({len(alt)}), beam_azimuth_angles ({len(az)}) and "
                                f"pixel_shift_by_row ({len(shift)}) must have one entry per beam")
        if len(alt) not in BEAM_COUNTS:
            raise MetadataError(f"{len(alt)} beams (rows): an Ouster sensor has "
                                f"{', '.join(map(str, BEAM_COUNTS))}")
        if np.any(np.abs(shift) >= width):
            raise MetadataError(f"pixel_shift_by_row has shifts of {int(np.abs(shift).max())} columns, "
                                f"not within the {width} columns of lidar_mode {mode!r}")
        if legacy_origin:
            n = array(LEGACY_BEAM_ORIGIN).ravel()
            if n.size != 1:
                raise MetadataError(f"{LEGACY_BEAM_ORIGIN} has {n.size} numbers, expected 1")
            b2l = np.eye(4)
            b2l[0, 3] = float(n[0])
        else:
            b2l = array("beam_to_lidar_transform", (4, 4))
        columns = _find(d, "columns_per_frame")
        if columns is not None and columns != width:
            raise MetadataError(f"columns_per_frame {columns!r} disagrees with lidar_mode {mode!r}")
        l2s = (array("lidar_to_sensor_transform", (4, 4)) if _find(d, "lidar_to_sensor_transform") is not None
               else DEFAULT_LIDAR_TO_SENSOR.copy())
        prod = _find(d, "prod_line")
        if prod is None and isinstance(d.get("sensor_info"), dict):
            prod = d["sensor_info"].get("prod_line")
        return cls(alt, az, shift, width, b2l, l2s, mode, str(prod or ""))

    def to_json(self) -> str:
        """The metadata as ouster-ros publishes it (flat keys; transforms row-major, 16 numbers)."""
        return json.dumps({
            "lidar_mode": self.lidar_mode or f"{self.width}x10",
            "beam_altitude_angles": [float(a) for a in self.altitude_deg],
            "beam_azimuth_angles": [float(a) for a in self.azimuth_deg],
            "pixel_shift_by_row": [int(s) for s in self.pixel_shift_by_row],
            "beam_to_lidar_transform": [float(a) for a in self.beam_to_lidar.ravel()],
            "lidar_to_sensor_transform": [float(a) for a in self.lidar_to_sensor.ravel()],
            "prod_line": self.prod_line or "OS-0-128",
        })


#: Beam geometry of the synthetic sensors, read off real units' metadata (rounded to 0.1 degree):
#: the altitude span (top, bottom beam, degrees), the four staggered beam azimuth offsets (degrees,
#: repeating down the rows) at the horizon and at the top and bottom of the span (in between they
#: follow the square of the altitude, as on the real OS0-128, whose wide-angle optics spread the
#: offsets from +-8.4 / +-2.8 degrees at the horizon to about +-10.8 / +-3.6 at +-45 degrees; the
#: OS1-128's hardly vary), and the beam-origin radius (mm). OS0-128 altitudes are kept evenly over
#: +-45 degrees (real units: +45.2 / -46.1).
SENSOR_BEAMS = {
    "OS-0-128": {"altitude": (45.0, -45.0), "azimuth_horizon": (8.4, 2.8, -2.8, -8.4),
                 "azimuth_edge": (10.8, 3.6, -3.6, -10.8), "beam_origin_mm": 27.67},
    "OS-1-128": {"altitude": (21.2, -21.4), "azimuth_horizon": (4.2, 1.4, -1.4, -4.2),
                 "azimuth_edge": (4.2, 1.4, -1.4, -4.2), "beam_origin_mm": 16.72},
}


def synthetic_ouster(prod_line: str = "OS-0-128", width: int = 1024, beams: int = 128) -> OusterMetadata:
    """Plausible intrinsics of ``prod_line`` (:data:`SENSOR_BEAMS`) in ``width`` columns: altitudes
    evenly over the sensor's span, the four staggered azimuth columns, and the pixel shifts that
    compensate them (as real firmware 3.x sets them: ``round(azimuth / 360 * width)``)."""
    if prod_line not in SENSOR_BEAMS:
        raise ValueError(f"no synthetic beam geometry for {prod_line!r}; known: {', '.join(SENSOR_BEAMS)}")
    parse_lidar_mode(f"{width}x10")
    spec = SENSOR_BEAMS[prod_line]
    alt = np.linspace(spec["altitude"][0], spec["altitude"][1], beams)
    col = np.arange(beams) % 4
    mid, edge = np.asarray(spec["azimuth_horizon"])[col], np.asarray(spec["azimuth_edge"])[col]
    az = np.round(mid + (edge - mid) * (alt / np.abs(alt).max()) ** 2, 2)
    # A shift that compensates each beam's azimuth offset makes destaggered columns one azimuth.
    shift = np.round(az / 360.0 * width).astype(np.int64)
    b2l = np.eye(4)
    b2l[0, 3] = spec["beam_origin_mm"]
    return OusterMetadata(alt, az, shift, width, b2l, DEFAULT_LIDAR_TO_SENSOR.copy(), f"{width}x10", prod_line)


def synthetic_os0_128(width: int = 1024, beams: int = 128) -> OusterMetadata:
    """The synthetic OS0-128 (:func:`synthetic_ouster`): +-45 degrees, beam azimuth offsets as on
    real units (+-10.8 / +-3.6 degrees at the edges of the span, +-8.4 / +-2.8 at the horizon)."""
    return synthetic_ouster("OS-0-128", width, beams)


class Projection:
    """Per-pixel rays of a destaggered image: origin (H, W, 3) and direction (H, W, 3), sensor frame, metres.

    A range ``r`` (metres) at pixel (u, v) is the point ``origin + (r - n) * direction``; in
    :meth:`points` that is applied to whole images.
    """

    def __init__(self, meta: OusterMetadata):
        self.meta = meta
        h, w = meta.height, meta.width
        cols = np.arange(w)[None, :]
        m = np.mod(cols - meta.pixel_shift_by_row[:, None], w)              # measurement id per pixel
        theta_e = 2.0 * np.pi * (1.0 - m / w)
        theta = theta_e - np.deg2rad(meta.azimuth_deg)[:, None]
        phi = np.deg2rad(meta.altitude_deg)[:, None] * np.ones((1, w))
        d_lidar = np.stack([np.cos(theta) * np.cos(phi), np.sin(theta) * np.cos(phi), np.sin(phi)], axis=-1)
        n = meta.beam_origin_mm / 1000.0
        o_lidar = np.stack([n * np.cos(theta_e), n * np.sin(theta_e),
                            np.full_like(theta_e, meta.beam_to_lidar[2, 3] / 1000.0)], axis=-1)
        rot, trans = meta.lidar_to_sensor[:3, :3], meta.lidar_to_sensor[:3, 3] / 1000.0
        self.direction = d_lidar @ rot.T
        self.origin = o_lidar @ rot.T + trans
        self.beam_origin_m = n
        # Sensor-frame azimuth of each destaggered column at the horizon (for box -> bearing).
        self.column_azimuth = np.arctan2(self.direction[h // 2, :, 1], self.direction[h // 2, :, 0])

    def points(self, range_m: np.ndarray) -> np.ndarray:
        """(H, W) ranges in metres (<= 0 or NaN = none) -> (H, W, 3) points, NaN where no return."""
        r = np.asarray(range_m, dtype=np.float64)
        pts = self.origin + (r - self.beam_origin_m)[..., None] * self.direction
        pts[~(r > 0)] = np.nan
        return pts

    def point(self, row: int, col: int, range_m: float) -> np.ndarray:
        """One pixel's 3-D point (sensor frame, metres)."""
        return self.origin[row, col] + (range_m - self.beam_origin_m) * self.direction[row, col]


@dataclass(frozen=True)
class PositionRule:
    """How a person's box becomes one 3-D position.

    Parameters
    ----------
    core_width, core_top, core_bottom : float
        The box core: the middle ``core_width`` of the columns, rows from ``core_top`` to
        ``core_bottom`` of the height (skips the head's edges and the feet, where background and
        ground leak in).
    depth_window : float
        Pixels farther than the nearest solid part of the core (its ``front_quantile`` range)
        plus this many metres are background seen beside or through the person.
    front_quantile : float
    min_pixels : int
        Fewer valid core pixels than this: no position (NaN).
    surface_to_centre : float
        Metres added along the horizontal bearing: the LiDAR sees the body's surface, the tracker
        wants its axis (about a torso half-depth).
    """

    core_width: float = 0.5
    core_top: float = 0.15
    core_bottom: float = 0.75
    depth_window: float = 0.6
    front_quantile: float = 0.2
    min_pixels: int = 3
    surface_to_centre: float = 0.12


def box_position(box, range_m: np.ndarray, projection: Projection, rule: PositionRule = PositionRule()) -> np.ndarray:
    """A person's 3-D position (sensor frame) from its box and the range image.

    Median of the 3-D points of the valid core pixels within ``depth_window`` of the core's
    front, pushed ``surface_to_centre`` outwards along the horizontal bearing. NaN (3,) when
    the core holds fewer than ``min_pixels`` valid returns.

    Parameters
    ----------
    box : sequence of 4 float
        u_min, v_min, u_max, v_max (columns, rows) in destaggered pixels.
    range_m : ndarray (H, W)
        Ranges in metres (0 = no return).
    """
    h, w = range_m.shape
    u0, v0, u1, v1 = (float(b) for b in box)
    bw, bh = u1 - u0, v1 - v0
    cu0 = int(np.floor(u0 + bw * (1 - rule.core_width) / 2))
    cu1 = int(np.ceil(u1 - bw * (1 - rule.core_width) / 2))
    cv0 = int(np.floor(v0 + bh * rule.core_top))
    cv1 = int(np.ceil(v0 + bh * rule.core_bottom))
    cu1, cv1 = max(cu1, cu0 + 1), max(cv1, cv0 + 1)
    rows = np.clip(np.arange(cv0, cv1), 0, h - 1)
    cols = np.mod(np.arange(cu0, cu1), w)                   # boxes may cross the image seam
    r = range_m[np.ix_(rows, cols)]
    valid = r > 0
    if valid.sum() < rule.min_pixels:
        return np.full(3, np.nan)
    front = np.quantile(r[valid], rule.front_quantile)
    keep = valid & (r <= front + rule.depth_window)
    rr, cc = np.nonzero(keep)
    o = projection.origin[rows[rr], cols[cc]]
    d = projection.direction[rows[rr], cols[cc]]
    pts = o + (r[rr, cc] - projection.beam_origin_m)[:, None] * d
    p = np.median(pts, axis=0)
    horiz = np.hypot(p[0], p[1])
    if horiz > 1e-6:
        p[:2] *= (horiz + rule.surface_to_centre) / horiz
    return p


def range_image_to_metres(image: np.ndarray) -> np.ndarray:
    """ouster-ros range image (uint16, 4 mm units) -> metres (0 stays 0 = no return)."""
    return np.asarray(image, dtype=np.float32) * RANGE_UNIT_M
