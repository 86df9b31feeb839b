"""The bird's-eye view (BEV) of the LiDAR: the human-avoidance input of the SCAND baseline.

SCAND-style behaviour cloning (docs/scand.md) replaces the tracked-people state with an
occupancy image of the LiDAR returns around the robot. One builder,
:func:`bev_from_points`, makes it from points in the robot frame. Two sources feed it:

* **On the robot**, the Ouster range image through the project's pixel -> 3-D geometry
  (:mod:`ratatouille.perception.ouster`), moved into the robot frame by the sensor's mounting.
* **In the simulator and the dataset**, :func:`hit_points_of_discs` casts the sensor's rays
  in 2-D against each person's disc, with occlusion: a ray stops at the first body it meets.
  This gives the returns a scan of the same scene would give at the height band the image
  keeps. The simulator has no walls, so its BEV holds people only.
  ``test/test_bev.py`` checks it against the image built from synthetic OS0-128 scans of the
  same scene.

The image (``channels`` x ``rows`` x ``columns``, float32 in {0, 1}) covers ``forward`` m ahead
of the robot to ``behind`` m behind it, and ``half_width`` m to each side. Row 0 is the far
front edge and column 0 the left edge, so a mirrored world (y -> -y) is the image mirrored
left-right (``image[..., ::-1]``): the grid is symmetric about the robot's x axis by
construction, which the flip augmentation relies on.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np


@dataclass(frozen=True)
class BevConfig:
    """The BEV's extent, resolution and the returns it keeps.

    Parameters
    ----------
    forward, behind, half_width : float
        Extent (m) ahead of, behind and to each side of the robot.
    resolution : float
        Cell size (m); every extent must be a whole number of cells.
    z_min, z_max : float
        Height band above the ground (m) whose returns count: above the ground returns, below the
        ceiling; a person's legs and torso lie in it.
    rays : int
        Rays of the 2-D cast (the sensor's columns: 1024 for an OS0-128 in 1024x10).
    body_radius : float
        The disc a person's body presents to the rays in the 2-D cast (m): 0.25, the half-width
        of a rendered body at its arms (:func:`ratatouille.perception.render.person_cylinders`),
        which test/test_bev.py measured to agree best with the scan-based image; the
        simulator's collision disc (0.3 m) is wider than what a LiDAR sees.
    """

    forward: float = 8.0
    behind: float = 4.0
    half_width: float = 6.0
    resolution: float = 0.25
    z_min: float = 0.2
    z_max: float = 1.9
    rays: int = 1024
    body_radius: float = 0.25

    def __post_init__(self) -> None:
        for name in ("forward", "behind", "half_width", "resolution", "body_radius"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be > 0, got {value}")
        for name in ("forward", "behind", "half_width"):
            cells = getattr(self, name) / self.resolution
            if abs(cells - round(cells)) > 1e-9:
                raise ValueError(f"{name} {getattr(self, name)} m is not a whole number of "
                                 f"{self.resolution} m cells")
        if not self.z_min < self.z_max:
            raise ValueError(f"z_min must be below z_max, got {self.z_min} >= {self.z_max}")
        if self.rays < 8:
            raise ValueError(f"rays must be >= 8, got {self.rays}")

    @property
    def rows(self) -> int:
        return int(round((self.forward + self.behind) / self.resolution))

    @property
    def columns(self) -> int:
        return int(round(2 * self.half_width / self.resolution))

    @property
    def shape(self) -> tuple[int, int, int]:
        return (1, self.rows, self.columns)

    @property
    def max_range(self) -> float:
        """The farthest point of the image from the robot (m): rays need go no farther."""
        return math.hypot(max(self.forward, self.behind), self.half_width)

    def to_dict(self) -> dict:
        return asdict(self)


def bev_from_points(points: np.ndarray, config: BevConfig = BevConfig()) -> np.ndarray:
    """The occupancy image (1, rows, columns) of ``points`` (N, 3): robot frame (x forward,
    y left), z the height above the ground; points outside the image or the height band are
    ignored, NaN rows too."""
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    image = np.zeros(config.shape, dtype=np.float32)
    keep = np.all(np.isfinite(points), axis=1) & (points[:, 2] >= config.z_min) & (points[:, 2] <= config.z_max)
    x, y = points[keep, 0], points[keep, 1]
    row = np.floor((config.forward - x) / config.resolution).astype(np.int64)
    col = np.floor((config.half_width - y) / config.resolution).astype(np.int64)
    inside = (row >= 0) & (row < config.rows) & (col >= 0) & (col < config.columns)
    image[0, row[inside], col[inside]] = 1.0
    return image


def hit_points_of_discs(centres: np.ndarray, config: BevConfig = BevConfig(),
                        origin=(0.0, 0.0)) -> np.ndarray:
    """Where the sensor's rays, cast in 2-D from ``origin``, first hit a disc: (M, 2).

    ``centres`` (N, 2) are the people (robot frame); each is a disc of ``config.body_radius``.
    A ray stops at the nearest disc it crosses (occlusion) and only hits within
    ``config.max_range`` count. NaN centres are ignored.
    """
    centres = np.asarray(centres, dtype=np.float64).reshape(-1, 2)
    centres = centres[np.all(np.isfinite(centres), axis=1)] - np.asarray(origin, dtype=np.float64)
    if len(centres) == 0:
        return np.zeros((0, 2))
    angles = 2 * np.pi * np.arange(config.rays) / config.rays
    d = np.stack([np.cos(angles), np.sin(angles)], axis=1)                 # (R, 2) unit rays
    along = d @ centres.T                                                   # (R, N) projection
    off2 = np.sum(centres**2, axis=1)[None, :] - along**2                   # squared miss distance
    r2 = config.body_radius**2
    half = np.sqrt(np.clip(r2 - off2, 0.0, None))
    t = np.where((off2 <= r2) & (along - half > 0), along - half, np.inf)   # entry distance
    nearest = t.min(axis=1)
    hit = nearest <= config.max_range
    return d[hit] * nearest[hit, None] + np.asarray(origin, dtype=np.float64)


def bev_from_discs(centres: np.ndarray, config: BevConfig = BevConfig(), origin=(0.0, 0.0)) -> np.ndarray:
    """The BEV of people at ``centres`` (N, 2, robot frame), seen by a 2-D cast from ``origin``.

    Each hit is a column of returns through the height band, so it is placed mid-band.
    """
    hits = hit_points_of_discs(centres, config, origin)
    z = np.full((len(hits), 1), 0.5 * (config.z_min + config.z_max))
    return bev_from_points(np.hstack([hits, z]), config)


def newest_positions(humans: np.ndarray, human_len: np.ndarray) -> np.ndarray:
    """Each real human's current position (M, 2) from a state's ``humans`` (N, T, 2) and
    ``human_len`` (N,) (the last valid row of each history)."""
    humans, human_len = np.asarray(humans), np.asarray(human_len)
    real = human_len > 0
    return humans[real, human_len[real] - 1].reshape(-1, 2)
