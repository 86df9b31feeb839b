"""Vectorised rollouts and path errors shared by the MPC tracker and the expert."""

from __future__ import annotations

import numpy as np

from ratatouille.core.paths import PathPolyline
from ratatouille.core.geometry import wrap_angle


def rollout(pose: np.ndarray, actions: np.ndarray, dt: float) -> np.ndarray:
    """Poses after each action of every sequence (exact arcs, as :func:`unicycle_step`).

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
    v, w = actions[..., 0], actions[..., 1]
    # Headings are a cumulative sum; positions then follow in closed form per step,
    # which avoids a Python loop over the horizon.
    th0 = float(pose[2])
    th1 = th0 + np.cumsum(w, axis=1) * dt
    th_prev = np.concatenate([np.full((len(w), 1), th0), th1[:, :-1]], axis=1)
    small = np.abs(w) < 1e-6
    ws = np.where(small, 1.0, w)
    mid = th_prev + 0.5 * w * dt
    dx = np.where(small, v * dt * np.cos(mid), v / ws * (np.sin(th1) - np.sin(th_prev)))
    dy = np.where(small, v * dt * np.sin(mid), -v / ws * (np.cos(th1) - np.cos(th_prev)))
    out = np.empty(actions.shape[:2] + (3,))
    out[..., 0] = pose[0] + np.cumsum(dx, axis=1)
    out[..., 1] = pose[1] + np.cumsum(dy, axis=1)
    out[..., 2] = wrap_angle(th1)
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

        The nearest node is found first; the point is then projected onto the
        segments either side of it (exact for paths whose nodes are closer
        than their curvature radius, as all 0.2 m node paths here).

        Returns
        -------
        s, xy_dev, th_dev : numpy.ndarray, each of shape ``xy.shape[:-1]``
            ``th_dev`` is zeros when ``th`` is None.
        """
        shape = xy.shape[:-1]
        px, py = xy[..., 0].reshape(-1), xy[..., 1].reshape(-1)
        nx = np.append(self.a[:, 0], self.a[-1, 0] + self.seg[-1, 0])
        ny = np.append(self.a[:, 1], self.a[-1, 1] + self.seg[-1, 1])
        d2 = (px[:, None] - nx) ** 2 + (py[:, None] - ny) ** 2
        j = np.argmin(d2, axis=1)
        best_d2 = np.full(px.shape, np.inf)
        best_s = np.zeros(px.shape)
        best_j = np.zeros(px.shape, dtype=np.int64)
        m = len(self.seg)
        for cand in (np.clip(j - 1, 0, m - 1), np.clip(j, 0, m - 1)):
            ax, ay = self.a[cand, 0], self.a[cand, 1]
            sx, sy, ln = self.seg[cand, 0], self.seg[cand, 1], self.seg_len[cand]
            t = np.clip(((px - ax) * sx + (py - ay) * sy) / ln ** 2, 0.0, 1.0)
            dd = (ax + t * sx - px) ** 2 + (ay + t * sy - py) ** 2
            better = dd < best_d2
            best_d2 = np.where(better, dd, best_d2)
            best_s = np.where(better, self.s_nodes[cand] + t * ln, best_s)
            best_j = np.where(better, cand, best_j)
        dev = np.sqrt(best_d2).reshape(shape)
        s = best_s.reshape(shape)
        th_dev = (wrap_angle(th - self.heading[best_j].reshape(shape)) if th is not None
                  else np.zeros_like(dev))
        return s, dev, th_dev

    def errors_continuous(self, xy: np.ndarray, th: np.ndarray, s0: float, window: float = 2.0):
        """:meth:`errors` of rollouts (B, H, 2) with progress that moves as the World's does.

        The World projects the robot only onto the segments within ``window`` m of its last
        arc length (:meth:`PathPolyline.project` with ``s_hint``), so on a path that folds
        back on itself (an acute corner) a rollout cutting across the fold stays on the first
        leg, far from the path, while :meth:`errors` would put it on the second one. Each
        step here is projected within ``window`` of the step before (``s0`` before the
        first). Sequences whose :meth:`errors` never jumps by more than ``window`` from one
        step to the next come back exactly as :meth:`errors` gives them.
        """
        s, dev, thd = self.errors(xy, th)
        b, h = s.shape
        prev = np.concatenate([np.full((b, 1), float(s0)), s[:, :-1]], axis=1)
        jump = np.abs(s - prev) > window
        rows = np.nonzero(jump.any(axis=1))[0]
        if not len(rows):
            return s, dev, thd
        first = np.argmax(jump[rows], axis=1)
        s, dev, thd = s.copy(), dev.copy(), thd.copy()
        sp = np.where(first > 0, s[rows, np.maximum(first - 1, 0)], float(s0))
        lo, hi = self.s_nodes[:-1], self.s_nodes[1:]
        for k in range(int(first.min()), h):
            act = first <= k
            if not act.any():
                continue
            r = rows[act]
            p = xy[r, k]
            dx, dy = p[:, None, 0] - self.a[:, 0], p[:, None, 1] - self.a[:, 1]
            t = np.clip((dx * self.seg[:, 0] + dy * self.seg[:, 1]) / self.seg_len ** 2, 0.0, 1.0)
            ex = self.a[:, 0] + t * self.seg[:, 0] - p[:, None, 0]
            ey = self.a[:, 1] + t * self.seg[:, 1] - p[:, None, 1]
            d2 = ex ** 2 + ey ** 2
            near = (lo[None] <= sp[act, None] + window) & (hi[None] >= sp[act, None] - window)
            d2 = np.where(near, d2, np.inf)
            j = np.argmin(d2, axis=1)
            s[r, k] = lo[j] + t[np.arange(len(r)), j] * self.seg_len[j]
            dev[r, k] = np.sqrt(d2[np.arange(len(r)), j])
            thd[r, k] = wrap_angle(th[r, k] - self.heading[j])
            sp[act] = s[r, k]
        return s, dev, thd
