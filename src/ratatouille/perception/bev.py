"""The robot's bird's-eye view: an Ouster range image -> the BEV a SCAND policy reads.

The range image goes through the same pixel -> 3-D geometry as the detector's positions
(:class:`~ratatouille.perception.ouster.Projection`, points in ``os_sensor``), then through the
sensor's mount into ``base_link`` (the tracker's ``sensor_xyz`` / ``sensor_rpy`` convention),
then into :func:`ratatouille.core.bev.bev_from_points`, the one BEV builder.
"""

from __future__ import annotations

import numpy as np

from ratatouille.core.bev import BevConfig, bev_from_points
from ratatouille.core.geometry import rotation_rpy

from .ouster import Projection, range_image_to_metres


def scan_points(range_counts: np.ndarray, projection: Projection, sensor_xyz=(0.0, 0.0, 0.0),
                sensor_rpy=(0.0, 0.0, 0.0), ground_z: float = 0.0) -> np.ndarray:
    """The returns of one range image (uint16, 4 mm units) as (N, 3) points: ``base_link`` x, y
    and the height above the ground (``ground_z``: the ground's z in ``base_link``)."""
    pts = projection.points(range_image_to_metres(range_counts)).reshape(-1, 3)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    base = pts @ rotation_rpy(*sensor_rpy).T + np.asarray(sensor_xyz, dtype=np.float64)
    base[:, 2] -= ground_z
    return base


def bev_from_scan(range_counts: np.ndarray, projection: Projection, config: BevConfig = BevConfig(),
                  sensor_xyz=(0.0, 0.0, 0.0), sensor_rpy=(0.0, 0.0, 0.0), ground_z: float = 0.0) -> np.ndarray:
    """The BEV (1, rows, columns) of one range image (see :func:`scan_points`)."""
    return bev_from_points(scan_points(range_counts, projection, sensor_xyz, sensor_rpy, ground_z), config)
