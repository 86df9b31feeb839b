"""Vectorised rollouts and path errors shared by the MPC tracker and the expert."""

from __future__ import annotations

import numpy as np

from ..paths import PathPolyline
from .world import unicycle_step, wrap_angle


def rollout(pose: np.ndarray, actions: np.ndarray, dt: float) -> np.ndarray:
    """Poses after each action of every sequence.

    Parameters
    ----------
    pose : numpy.ndarray, shape (3,)
        Start pose (x, y, theta).
    actions : numpy.ndarray, shape (K, H, 2)
        K sequences of H (v, omega) commands (already within the limits).
    dt : float

    Returns
    -------
    numpy.ndarray, shape (K, H, 3)
    """
    k, h, _ = actions.shape
    out = np.empty((k, h, 3))
    cur = np.broadcast_to(np.asarray(pose, dtype=np.float64), (k, 3))
    for i in range(h):
        cur = unicycle_step(cur, actions[:, i, 0], actions[:, i, 1], dt)
        out[:, i] = cur
    return out


class LocalPath:
    """The stretch of a path between ``s - behind`` and ``s + ahead``, for batched projections.

    Only this stretch is searched, which keeps progress local on paths that
    pass near themselves (a circle's start and end).
    """

    def __init__(self, path: PathPolyline, s: float, behind: float, ahead: float, spacing: float = 0.2):
        lo = max(0.0, s - behind)
        hi = min(path.length, s + ahead)
        n = max(int(np.ceil((hi - lo) / spacing)), 1)
        self.s_nodes = np.linspace(lo, hi, n + 1)
        poses = path.pose_at(self.s_nodes)
        self.a = poses[:-1, :2]
        self.seg = poses[1:, :2] - poses[:-1, :2]
        self.seg_len = np.maximum(np.linalg.norm(self.seg, axis=1), 1e-9)
        self.heading = np.arctan2(self.seg[:, 1], self.seg[:, 0])
        self.length = path.length

    def errors(self, xy: np.ndarray, th: np.ndarray | None = None):
        """Arc length, distance to the path and heading error of points ``xy`` (..., 2).

        Returns
        -------
        s, xy_dev, th_dev : numpy.ndarray, each of shape ``xy.shape[:-1]``
            ``th_dev`` is zeros when ``th`` is None.
        """
        p = xy[..., None, :]  # (..., 1, 2)
        t = np.clip(np.sum((p - self.a) * self.seg, axis=-1) / self.seg_len ** 2, 0.0, 1.0)
        foot = self.a + t[..., None] * self.seg
        d2 = np.sum((foot - p) ** 2, axis=-1)
        j = np.argmin(d2, axis=-1)
        s = self.s_nodes[j] + np.take_along_axis(t, j[..., None], -1)[..., 0] * self.seg_len[j]
        dev = np.sqrt(np.take_along_axis(d2, j[..., None], -1)[..., 0])
        th_dev = wrap_angle(th - self.heading[j]) if th is not None else np.zeros_like(dev)
        return s, dev, th_dev
