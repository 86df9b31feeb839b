"""The privileged expert: a sampling MPC (cross-entropy method) on the DR-MPC reward.

The expert sees the true human states. Each step it

1. forecasts the humans twice: with ORCA reacting to the expert's nominal plan
   (:meth:`World.predict_humans`) and at constant velocity; a plan is scored
   against the worse of the two, with an uncertainty margin that grows with
   look-ahead time;
2. scores sampled (v, omega) sequences (piecewise-linear in ``knots`` control
   points, so they are smooth) by the reward terms they would collect over the
   horizon -- path progress and deviation, collisions and being too close,
   disturbing humans, leaving the corridor -- with episode-ending events
   cutting off later reward;
3. refits the sampling distribution to the elites (CEM) for ``iters`` rounds;
   the best sequence found is executed receding-horizon and warm-starts the
   next step.

Waiting is done by creeping at ``v_min`` (2 cm/s), never by a full stop,
because DR-MPC's stuck rule ends an episode after 1.5 s without motion.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .mpc import PathTrackingMPC
from .rollout import LocalPath, rollout
from ratatouille.core.geometry import wrap_angle

from .world import World


@dataclass(frozen=True)
class ExpertConfig:
    """Planner parameters (the reward weights come from the scenario's RewardConfig)."""

    horizon: int = 16          # steps (4 s): 3 s froze or cornered the robot more often in dense crossings
    knots: int = 5             # control points per sequence
    samples: int = 128
    elites: int = 12
    iters: int = 3
    std: tuple = (0.35, 0.6)   # initial (v, omega) sampling std at the knots
    v_min: float = 0.02
    gamma: float = 0.96
    margin0: float = 0.04      # m, clearance margin at the first step
    margin_rate: float = 0.06  # m per second of look-ahead, dynamic humans only
    comfort: float = 0.35      # m, clearance below which a soft cost starts
    comfort_weight: float = 6.0
    disturb_weight: float = 1.2
    fail_extra: float = 40.0   # beyond the reward's own penalty: a failure loses the rest of the episode
    goal_bonus: float = 10.0   # reaching the goal ends the episode with nothing lost
    corridor_soft: float = 1.0  # m, deviation where a soft corridor cost starts
    smooth_weight: float = 0.3
    # Label noise (docs/simulator.md "The expert's label noise"): the sampler is seeded by
    # (episode seed, step), so a label does not depend on how many draws earlier steps made, and
    # the final elites' mean competes with the best single sample (averaging out sampling luck).
    step_seeded: bool = True
    elite_mean: bool = True
    elite_mean_tolerance: float = 1.0   # predicted reward the mean may give up (< one step of progress)

    def __post_init__(self) -> None:
        tol = self.elite_mean_tolerance
        if not (isinstance(tol, (int, float)) and np.isfinite(tol) and tol >= 0):
            raise ValueError(f"elite_mean_tolerance must be a finite number >= 0, got {tol!r}")


class SamplingExpert:
    """CEM planner maximising the DR-MPC reward with privileged human states.

    Parameters
    ----------
    world : World
        The episode it drives (for limits and reward weights).
    config : ExpertConfig
    seed : int
        Seeds the sampler (episodes stay deterministic).
    """

    def __init__(self, world: World, config: ExpertConfig = ExpertConfig(), seed: int = 0):
        self.cfg = config
        self.sim = world.cfg
        self.rw = world.reward_cfg
        self.seed = int(seed)
        self.rng = np.random.default_rng(seed)
        self.tracker = PathTrackingMPC(world.cfg, horizon=config.horizon)  # also the mix driver's MPC
        h, k = config.horizon, config.knots
        # Linear interpolation matrix from knots to steps.
        x = np.linspace(0, k - 1, h)
        self.interp = np.maximum(0.0, 1.0 - np.abs(x[:, None] - np.arange(k)[None, :]))
        self.lo = np.array([config.v_min, -self.sim.omega_max])
        self.hi = np.array([self.sim.v_max, self.sim.omega_max])
        self.best_knots: np.ndarray | None = None
        self.last_plan: np.ndarray | None = None
        self.last_value = 0.0
        self.track_plan: np.ndarray | None = None  # the tracker's plan and its score, for the mix driver
        self.track_value = 0.0
        self.track_human_cost = 0.0

    def reseed(self, seed: int) -> None:
        """Use another sampler seed from now on (the label-noise measurement replans with several)."""
        self.seed = int(seed)
        self.rng = np.random.default_rng(seed)

    def _to_steps(self, knots: np.ndarray) -> np.ndarray:
        return np.clip(np.einsum("hk,bkc->bhc", self.interp, knots), self.lo, self.hi)

    def _candidates(self, world: World, track: np.ndarray) -> np.ndarray:
        """Deterministic sequences worth trying every step: track, creep, fixed arcs."""
        k = self.cfg.knots
        idx = np.linspace(0, len(track) - 1, k).round().astype(int)
        out = [track[idx]]
        for v in (self.cfg.v_min, 0.3, 0.6, 1.0):
            for w in (-1.0, -0.5, 0.0, 0.5, 1.0):
                out.append(np.tile([v, w], (k, 1)))
        for w in (-0.8, 0.8):  # swerve then come back
            seq = np.tile([0.7, w], (k, 1))
            seq[k // 2:, 1] = -w
            out.append(seq)
        if self.best_knots is not None:
            prev = np.concatenate([self.best_knots[1:], self.best_knots[-1:]])
            out += [prev, prev * [0.5, 1.0]]
        return np.array(out, dtype=np.float64)

    def evaluate(self, world: World, seq: np.ndarray, preds: list[np.ndarray], split: bool = False):
        """Predicted discounted reward of each sequence (B, H, 2) from the world's state.

        With ``split`` also returns the part of it due to humans (collisions,
        closeness, comfort and disturbance; <= 0), which the mix driver judges by.
        """
        c, rw, sim = self.cfg, self.rw, self.sim
        b, h, _ = seq.shape
        dt = sim.dt
        poses = rollout(world.pose, seq, dt)
        lp = LocalPath(world.path, world.s, 1.0, h * dt * sim.v_max + 1.5)
        # Progress and deviation as the World measures them (its projection window, 2 m): an
        # acute corner must not look cut when the World would count the robot off the path.
        s, dev, thd = lp.errors_continuous(poses[..., :2], poses[..., 2], world.s)
        prev_s = np.concatenate([np.full((b, 1), world.s), s[:, :-1]], axis=1)
        r = rw.path_scale * (rw.progress_per_node * (s - prev_s) / rw.node_spacing
                             - rw.deviation_scale * (dev + rw.deviation_heading * np.abs(thd)))
        r = r - 10.0 * np.clip(dev - c.corridor_soft, 0.0, None) ** 2  # stay well inside the corridor
        ended = dev > sim.max_deviation
        r = r + np.where(ended, rw.path_scale * rw.corridor - c.fail_extra, 0.0)

        hum = np.zeros_like(r)
        if world.pos.shape[0]:
            radii = sim.robot_radius + sim.human_radius
            t = dt * np.arange(1, h + 1)
            margin = c.margin0 + c.margin_rate * t[:, None] * world.dynamic[None, :]  # (H, N)
            clear = np.full((b, h, world.pos.shape[0]), np.inf)
            for p in preds:  # (H, N, 2): worst case over forecasts
                d = np.linalg.norm(poses[:, :, None, :2] - p[None], axis=-1) - radii
                clear = np.minimum(clear, d)
            eff = clear - margin
            hit = np.any(eff <= 0.0, axis=-1)
            close = np.min(eff, axis=-1) < rw.too_close_clearance
            hum = np.where(hit, rw.collision - c.fail_extra, np.where(close, rw.too_close, 0.0))
            hum = hum - c.comfort_weight * np.sum(np.clip(c.comfort - eff, 0.0, None) ** 2, axis=-1)
            dyn = clear[..., world.dynamic]
            hum = hum - c.disturb_weight * np.sum(np.clip(1.0 - dyn / rw.disturb_radius, 0.0, 1.0), axis=-1)
            r = r + hum
            ended = ended | hit

        # Goal: the episode ends there, so nothing after it counts (and nothing is lost).
        end = world.end_pose
        at_goal = ((s > world.length - 1.0)
                   & (np.linalg.norm(poses[..., :2] - end[:2], axis=-1) < sim.goal_radius)
                   & (np.abs(wrap_angle(poses[..., 2] - end[2])) < sim.goal_angle))
        # Passing the end without meeting the goal test.
        tang = np.array([np.cos(end[2]), np.sin(end[2])])
        past = (s > world.length - 1.0) & (((poses[..., :2] - end[:2]) @ tang) > sim.goal_radius) & ~at_goal
        r = r + np.where(past, rw.path_scale * rw.end - c.fail_extra, 0.0)
        r = r + np.where(at_goal, c.goal_bonus, 0.0)
        ended = ended | past | at_goal
        # Reward up to and including the first ending step.
        alive = np.concatenate([np.ones((b, 1), bool), ~np.cumsum(ended, axis=1)[:, :-1].astype(bool)], axis=1)
        r = r - c.smooth_weight * np.abs(np.diff(np.concatenate(
            [np.full((b, 1), world.cmd_hist[-1][1] if world.cmd_hist else 0.0), seq[..., 1]], axis=1), axis=1))
        disc = c.gamma ** np.arange(h)
        total = np.sum(r * alive * disc, axis=1)
        if split:
            return total, np.sum(hum * alive * disc, axis=1)
        return total

    def plan(self, world: World) -> np.ndarray:
        """The best (H, 2) sequence found this step."""
        c = self.cfg
        track = self.tracker.plan(world)
        nominal = self.last_plan if self.last_plan is not None else track
        nominal = np.concatenate([nominal[1:], nominal[-1:]])
        preds = [np.repeat(world.pos[None], c.horizon, axis=0)]
        if world.n_dyn:
            robot_xy = rollout(world.pose, nominal[None], self.sim.dt)[0, :, :2]
            steps = np.arange(1, c.horizon + 1)[:, None, None] * self.sim.dt
            cv = world.pos[None] + steps * world.vel[None]
            preds = [world.predict_humans(c.horizon, robot_xy), cv]
        cand = self._candidates(world, track)
        mean = cand[-2] if self.best_knots is not None else cand[0]
        std = np.tile(c.std, (c.knots, 1))
        best_val, best = -np.inf, cand[0]
        tv, th = self.evaluate(world, track[None], preds, split=True)
        self.track_plan, self.track_value, self.track_human_cost = track, float(tv[0]), float(-th[0])
        pool = cand
        if c.step_seeded:
            self.rng = np.random.default_rng([self.seed, world.steps])
        for _ in range(c.iters):
            noise = self.rng.standard_normal((c.samples, c.knots, 2)) * std
            pool = np.concatenate([pool, mean + noise])
            pool = np.clip(pool, self.lo, self.hi)
            vals = self.evaluate(world, self._to_steps(pool), preds)
            order = np.argsort(-vals)
            if vals[order[0]] > best_val:
                best_val, best = vals[order[0]], pool[order[0]].copy()
            elite = pool[order[: c.elites]]
            mean, std = elite.mean(axis=0), elite.std(axis=0) + 0.03
            pool = pool[order[: c.elites]]  # elites compete again next round
        if c.elite_mean:
            avg = np.clip(pool.mean(axis=0, keepdims=True), self.lo, self.hi)
            val = self.evaluate(world, self._to_steps(avg), preds)[0]
            if val >= best_val - c.elite_mean_tolerance:
                best_val, best = val, avg[0]
        self.best_knots = best
        self.last_plan = self._to_steps(best[None])[0]
        self.last_value = float(best_val)
        if self.track_value >= self.last_value:  # the exact tracker plan beats the sampled ones
            self.last_plan, self.last_value = track.copy(), self.track_value
        return self.last_plan

    def act(self, world: World) -> np.ndarray:
        """The first command of the best plan."""
        return self.plan(world)[0]
