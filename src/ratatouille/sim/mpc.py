"""The path-tracking MPC that ignores humans: the stand-in for Teach & Repeat's MPC.

Each step solves a small nonlinear least-squares problem over the next
``horizon`` (v, omega) commands: the unicycle should sit on reference poses that
advance along the path at ``v_ref`` from the robot's closest point, with smooth
turning. It is solved by a few projected Gauss-Newton iterations with a
finite-difference Jacobian (one batched rollout per iteration), warm-started
from the previous solution. Deterministic.
"""

from __future__ import annotations

import numpy as np

from .rollout import rollout
from ratatouille.core.geometry import wrap_angle

from .config import SimConfig
from .world import World


class PathTrackingMPC:
    """Gauss-Newton MPC path tracker.

    Parameters
    ----------
    cfg : SimConfig
        Robot limits and dt.
    horizon : int
        Planned steps (16 = 4 s, the expert's horizon, so the mix compares like with like).
    v_ref : float
        Cruise speed along the path, m/s.
    weights : tuple of float
        (position, heading, speed, omega change) residual weights.
    iters : int
        Gauss-Newton iterations per control step.
    """

    def __init__(self, cfg: SimConfig, horizon: int = 16, v_ref: float = 1.0,
                 weights=(1.0, 0.6, 0.25, 0.4), iters: int = 3):
        self.cfg, self.h, self.v_ref, self.w, self.iters = cfg, horizon, v_ref, weights, iters
        self.lo = np.tile([0.0, -cfg.omega_max], horizon)
        self.hi = np.tile([cfg.v_max, cfg.omega_max], horizon)
        self.reset()

    def reset(self) -> None:
        self.u = None

    def _residuals(self, u: np.ndarray, pose, refs, w_prev) -> np.ndarray:
        wp, wt, wv, wd = self.w
        seq = u.reshape(len(u), self.h, 2)
        poses = rollout(pose, seq, self.cfg.dt)
        dpos = (poses[..., :2] - refs[:, :2]) * wp
        dth = wrap_angle(poses[..., 2] - refs[:, 2]) * wt
        dv = (seq[..., 0] - self.v_ref) * wv
        omega = np.concatenate([np.full((len(u), 1), w_prev), seq[..., 1]], axis=1)
        dw = np.diff(omega, axis=1) * wd
        return np.concatenate([dpos.reshape(len(u), -1), dth, dv, dw], axis=1)

    def plan(self, world: World) -> np.ndarray:
        """The optimised (horizon, 2) command sequence from the world's current state."""
        dt = self.cfg.dt
        s_ref = world.s + self.v_ref * dt * np.arange(1, self.h + 1)
        refs = world.path.pose_at(s_ref)
        w_prev = world.cmd_hist[-1][1] if world.cmd_hist else 0.0
        if self.u is None:
            u = np.tile([self.v_ref, 0.0], self.h).astype(np.float64)
        else:  # shift the last solution by one step
            u = np.concatenate([self.u[2:], self.u[-2:]])
        eps = 1e-4
        n = len(u)
        for _ in range(self.iters):
            batch = np.vstack([u, u + eps * np.eye(n)])
            r = self._residuals(batch, world.pose, refs, w_prev)
            jac = (r[1:] - r[0]).T / eps  # (m, n)
            step = np.linalg.solve(jac.T @ jac + 1e-3 * np.eye(n), -jac.T @ r[0])
            u = np.clip(u + step, self.lo, self.hi)
        self.u = u
        return u.reshape(self.h, 2)

    def act(self, world: World) -> np.ndarray:
        """The first command of the plan."""
        return self.plan(world)[0]
