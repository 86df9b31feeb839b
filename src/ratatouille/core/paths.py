"""Path polylines: arc-length parametrisation, projection and node sampling.

A taught Teach & Repeat path is a polyline of world-frame (x, y) vertices. The
policy sees it as poses sampled at a fixed spacing around the robot's closest
point on the path (docs/background.md, section 2). This module is the one place where that
geometry lives; the simulator, the ROS state node and the bag extractor all use
it through :func:`ratatouille.core.state.build_state`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class PathPolyline:
    """A world-frame path as a polyline.

    Parameters
    ----------
    points : array_like, shape (M, 2)
        Vertices in metres, in driving order. At least two distinct points.
    closed : bool
        If True the path wraps around: the segment from the last vertex back to
        the first is part of it, and sampling past either end wraps.
    """

    points: np.ndarray
    closed: bool = False
    _cum: np.ndarray = field(init=False, repr=False)
    _seg: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        pts = np.asarray(self.points, dtype=np.float64)
        if pts.ndim != 2 or pts.shape[1] != 2 or pts.shape[0] < 2:
            raise ValueError(f"path points must have shape (M>=2, 2), got {pts.shape}")
        if not np.all(np.isfinite(pts)):
            raise ValueError("path points contain NaN or inf")
        if self.closed and np.linalg.norm(pts[0] - pts[-1]) > 1e-9:
            pts = np.vstack([pts, pts[:1]])
        seg = np.diff(pts, axis=0)
        seg_len = np.linalg.norm(seg, axis=1)
        keep = seg_len > 1e-9  # drop repeated vertices so every segment has a direction
        if not np.any(keep):
            raise ValueError("path has zero length")
        pts = np.vstack([pts[:1], pts[1:][keep]])
        self.points = pts
        self._seg = np.diff(pts, axis=0)
        self._cum = np.concatenate([[0.0], np.cumsum(np.linalg.norm(self._seg, axis=1))])
        # What project() and pose_at() would otherwise recompute from the vertices at every call
        # (the state node calls both every tick): the same expressions, evaluated once.
        self._seg_len2 = np.einsum("ij,ij->i", self._seg, self._seg)
        self._seg_len = np.sqrt(self._seg_len2)
        self._heading = np.arctan2(self._seg[:, 1], self._seg[:, 0])

    @property
    def length(self) -> float:
        """Total arc length in metres."""
        return float(self._cum[-1])

    def _wrap(self, s: np.ndarray) -> np.ndarray:
        if self.closed:
            return np.mod(s, self.length)
        return np.clip(s, 0.0, self.length)

    def pose_at(self, s: np.ndarray) -> np.ndarray:
        """World (x, y, heading) at arc lengths ``s`` (wrapped or clamped).

        Returns
        -------
        numpy.ndarray, shape (len(s), 3)
        """
        s = self._wrap(np.atleast_1d(np.asarray(s, dtype=np.float64)))
        i = np.clip(np.searchsorted(self._cum, s, side="right") - 1, 0, len(self._seg) - 1)
        seg = self._seg[i]
        seg_len = self._cum[i + 1] - self._cum[i]
        t = ((s - self._cum[i]) / seg_len)[:, None]
        xy = self.points[i] + t * seg
        return np.column_stack([xy, self._heading[i]])      # arctan2 of each segment, element-wise

    def project(self, xy: np.ndarray, s_hint: float | None = None, window: float = 2.0) -> float:
        """Arc length of the point on the path closest to ``xy``.

        Parameters
        ----------
        xy : array_like, shape (2,)
        s_hint : float, optional
            Previous arc length. When given, only segments within ``window``
            metres of it are searched, so progress cannot jump across a path that
            passes near itself (the start and end of a circle, for instance).
        window : float
            Search half-width in metres around ``s_hint``.
        """
        p = np.asarray(xy, dtype=np.float64)
        a = self.points[:-1]
        seg_len2 = self._seg_len2
        t = np.clip(np.einsum("ij,ij->i", p - a, self._seg) / seg_len2, 0.0, 1.0)
        d2 = np.sum((a + t[:, None] * self._seg - p) ** 2, axis=1)
        s_all = self._cum[:-1] + t * self._seg_len
        if s_hint is not None:
            gap = np.abs(s_all - s_hint)
            if self.closed:
                gap = np.minimum(gap, self.length - gap)
            # Segments overlapping the window count; their nearest point may lie just outside it.
            near = (gap <= window) | (
                (self._cum[:-1] <= s_hint + window) & (self._cum[1:] >= s_hint - window)
            )
            if np.any(near):
                d2 = np.where(near, d2, np.inf)
        return float(s_all[int(np.argmin(d2))])

    def resampled(self, spacing: float) -> "PathPolyline":
        """The same path with vertices every ``spacing`` metres (last vertex kept)."""
        n = max(int(np.floor(self.length / spacing + 1e-9)), 1)
        s = np.arange(n + 1) * spacing
        s = s[s < self.length - 1e-9] if self.closed else s[s <= self.length + 1e-9]
        pts = self.pose_at(s)[:, :2]
        if not self.closed and np.linalg.norm(pts[-1] - self.points[-1]) > 1e-9:
            pts = np.vstack([pts, self.points[-1:]])
        return PathPolyline(pts, closed=self.closed)


def straight_path(length: float = 8.0, spacing: float = 0.2) -> PathPolyline:
    """A straight path along +x starting at the origin."""
    n = int(round(length / spacing))
    x = np.linspace(0.0, length, n + 1)
    return PathPolyline(np.column_stack([x, np.zeros_like(x)]))


def circle_path(diameter: float = 8.0, clockwise: bool = False, spacing: float = 0.2) -> PathPolyline:
    """One lap of a circle starting at the origin heading along +x.

    The lap is an open polyline whose last node coincides with the first, so an
    episode ends after exactly one lap (the goal is the last node).
    """
    r = diameter / 2.0
    n = int(round(np.pi * diameter / spacing))
    phi = np.linspace(0.0, 2.0 * np.pi, n + 1)
    sign = -1.0 if clockwise else 1.0
    # Centre at (0, sign*r); start at the origin heading +x.
    x = r * np.sin(phi)
    y = sign * r * (1.0 - np.cos(phi))
    return PathPolyline(np.column_stack([x, y]))
