"""Turning predicted action chunks into the command of each step (ROS-free).

Two modes, one class (:class:`ChunkExecutor`), chosen by ``ChunkExecutionConfig.mode``:

``"receding"`` (default)
    Receding horizon: execute the first action of the newest chunk and re-plan at the next step.
``"ensemble"``
    ACT-style temporal ensembling (Zhao et al., 2023): every chunk predicted in the last H steps
    covers the current step; their actions for it are averaged with weights ``exp(-m * i)``,
    ``i = 0`` for the oldest prediction (as in ACT: a larger ``m`` leans on older plans and
    smooths more; ``m = 0`` is the plain mean).

Steps are counted by calls to :meth:`ChunkExecutor.step`; one call per state period. When the
caller passes a time stamp and it is more than 1.5 periods after the previous call (or goes
backwards), the old predictions no longer line up with the steps and are discarded first.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from .state import CONTROL_PERIOD

MODES = ("receding", "ensemble")


@dataclass(frozen=True)
class ChunkExecutionConfig:
    """Settings of :class:`ChunkExecutor`.

    Parameters
    ----------
    mode : {"receding", "ensemble"}
    ensemble_m : float
        Temporal ensembling weight exponent ``m`` (>= 0); weight of the i-th oldest
        prediction is ``exp(-m * i)``.
    dt : float
        Step period in seconds (the state period), used only to detect gaps.
    """

    mode: str = "receding"
    ensemble_m: float = 0.1
    dt: float = CONTROL_PERIOD

    def __post_init__(self) -> None:
        if self.mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {self.mode!r}")
        if self.ensemble_m < 0 or not np.isfinite(self.ensemble_m):
            raise ValueError("ensemble_m must be a finite number >= 0")
        if self.dt <= 0:
            raise ValueError("dt must be positive")


class ChunkExecutor:
    """Chooses the action to execute now from the stream of predicted chunks.

    Parameters
    ----------
    config : ChunkExecutionConfig

    Examples
    --------
    >>> ex = ChunkExecutor(ChunkExecutionConfig(mode="ensemble", ensemble_m=0.0))
    >>> ex.step(np.array([[1.0, 0.0], [0.0, 0.0]]))
    array([1., 0.])
    >>> ex.step(np.array([[0.5, 0.2], [0.0, 0.0]]))   # mean of 0.0 (old chunk) and 0.5
    array([0.25, 0.1 ])
    """

    def __init__(self, config: ChunkExecutionConfig = ChunkExecutionConfig()):
        self.config = config
        self._chunks: deque = deque()   # (step index it was predicted at, chunk (H, 2))
        self._k = 0
        self._last_stamp: float | None = None

    def reset(self) -> None:
        """Forget past predictions (after a gap, a stop or a new episode)."""
        self._chunks.clear()
        self._k = 0
        self._last_stamp = None

    def step(self, chunk: np.ndarray, stamp: float | None = None) -> np.ndarray:
        """Add the chunk predicted now and return the action (v, omega) to execute now.

        Parameters
        ----------
        chunk : array_like, shape (H, 2)
            Predicted (v, omega) for this step and the next H - 1.
        stamp : float, optional
            Time of this step (seconds); a gap over 1.5 ``dt`` or a backwards step resets.

        Raises
        ------
        ValueError
            If the chunk is not (H >= 1, 2) or contains NaN/inf (nothing is recorded then).
        """
        chunk = np.asarray(chunk, dtype=np.float64)
        if chunk.ndim != 2 or chunk.shape[1] != 2 or len(chunk) == 0:
            raise ValueError(f"action chunk must have shape (H, 2), got {chunk.shape}")
        if not np.all(np.isfinite(chunk)):
            raise ValueError("action chunk contains NaN or inf")
        if stamp is not None:
            if self._last_stamp is not None:
                gap = stamp - self._last_stamp
                if gap < 0 or gap > 1.5 * self.config.dt:
                    self.reset()
            self._last_stamp = stamp
        if self.config.mode == "receding":
            self._k += 1
            return chunk[0].copy()

        k = self._k
        self._chunks.append((k, chunk))
        # Keep only the predictions that still cover this step.
        self._chunks = deque((k0, c) for k0, c in self._chunks if k - k0 < len(c))
        actions = np.array([c[k - k0] for k0, c in self._chunks])   # oldest first
        w = np.exp(-self.config.ensemble_m * np.arange(len(actions)))
        self._k += 1
        return (w[:, None] * actions).sum(0) / w.sum()
