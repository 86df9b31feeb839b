"""One simulated episode: a unicycle robot following a path among ORCA humans.

Humans are holonomic ORCA agents driven by pyrvo (RVO2) with the DR-MPC
parameters of docs/background.md, section 3. The robot is a pyrvo agent too, so humans see
it with its real velocity, but its position is overwritten every step by the
unicycle model: it does not cooperate, humans assume it does (as in DR-MPC).
Static humans are polygon obstacles for ORCA, so dynamic humans avoid them
fully and they never move.

Dynamic humans are the crossing circle's (``regular`` + ``aggressive``, random
from the seed) followed by the scenario's ``walkers``, which walk a fixed route
(start, via points, goal) and back again, forever; static humans come last.

Everything random comes from one ``numpy.random.Generator`` seeded by the
episode seed; pyrvo itself is deterministic, so a seed fixes the episode.
Walkers and the start offset draw no random numbers, so a scenario without
them runs exactly as it did before they existed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
import pyrvo

from ratatouille.core.geometry import unicycle_step, wrap_angle
from ratatouille.core.paths import PathPolyline
from ratatouille.core.state import PolicyState, StateConfig, build_state
from .config import SimConfig
from .reward import RewardConfig, StepInfo, step_reward

if TYPE_CHECKING:  # pragma: no cover
    from .scenarios import Scenario

OUTCOMES = ("running", "goal", "collision", "corridor", "end", "stuck", "timeout")
#: A walker heads for its next route point once within this distance of a via point (m); its
#: route's two ends use ``SimConfig.goal_switch_dist`` as the crossing humans' goals do.
WAYPOINT_REACH = 0.5


def segment_min_distance(a0: np.ndarray, a1: np.ndarray, b0: np.ndarray, b1: np.ndarray) -> np.ndarray:
    """Minimum distance between points moving linearly a0->a1 and b0->b1 over one step (..., 2)."""
    d0 = a0 - b0
    dd = (a1 - b1) - d0
    den = np.sum(dd * dd, axis=-1)
    t = np.clip(-np.sum(d0 * dd, axis=-1) / np.where(den > 1e-12, den, 1.0), 0.0, 1.0)
    return np.linalg.norm(d0 + t[..., None] * dd, axis=-1)


@dataclass
class StepResult:
    """What :meth:`World.step` returns."""

    reward: float
    terms: dict
    done: bool
    outcome: str
    invalid_action: bool = False


@dataclass
class EpisodeLog:
    """Per-step history kept for metrics and pictures."""

    poses: list = field(default_factory=list)       # (3,) per step, including the start
    humans: list = field(default_factory=list)      # (N, 2) per step, including the start
    actions: list = field(default_factory=list)     # (2,) executed
    chunks: list = field(default_factory=list)      # (H, 2) predicted chunk or None
    sources: list = field(default_factory=list)     # 0 = MPC, 1 = expert / policy
    rewards: list = field(default_factory=list)
    terms: dict = field(default_factory=dict)       # term -> summed value
    deviations: list = field(default_factory=list)
    clearances: list = field(default_factory=list)
    states: list = field(default_factory=list)      # PolicyState per step (collect only)


class World:
    """A single episode of ``scenario`` with ``seed``.

    Parameters
    ----------
    scenario : Scenario
        Path and human configuration (see :mod:`.scenarios`).
    seed : int
        Episode seed; the same seed gives the same episode.
    """

    def __init__(self, scenario: "Scenario", seed: int):
        self.scenario = scenario
        self.seed = int(seed)
        self.cfg: SimConfig = scenario.sim
        self.reward_cfg: RewardConfig = scenario.reward
        self.rng = np.random.default_rng(self.seed)
        self.path: PathPolyline = scenario.make_path()
        self.length = self.path.length
        self.time_limit = self.cfg.time_limit(self.length)
        self.t = 0.0
        self.steps = 0
        self.outcome = "running"
        start = scenario.start_pose(self.path)  # the path's first pose, moved by start_offset
        self.pose = start.copy()
        self.s = 0.0
        self.v_last = np.zeros(2)  # world-frame velocity over the last step
        self.end_pose = self.path.pose_at(self.length)[0]
        self._place_humans(scenario)
        self._build_orca()
        self.pose_hist = [self.pose.copy()]
        self.human_hist = [self.pos.copy()]
        self.cmd_hist: list[np.ndarray] = []
        self.log = EpisodeLog(poses=[self.pose.copy()], humans=[self.pos.copy()])
        self.distance = 0.0

    # ----------------------------------------------------------------- set-up
    def _place_humans(self, sc: "Scenario") -> None:
        cfg, rng = self.cfg, self.rng
        static = self._static_positions(sc)
        n_dyn = sc.regular + sc.aggressive
        centre = np.asarray(sc.crowd_center if sc.crowd_center is not None
                            else self.path.resampled(0.2).points.mean(axis=0), dtype=np.float64)
        radius = sc.crowd_radius if sc.crowd_radius is not None else cfg.crowd_radius
        starts, goals = [], []
        walkers = sc.walkers or []
        taken = [self.pose[:2]] + list(static) + [np.asarray(w["start"], dtype=np.float64) for w in walkers]
        for _ in range(n_dyn):
            for attempt in range(500):
                phi = rng.uniform(0.0, 2.0 * np.pi)
                u = np.array([np.cos(phi), np.sin(phi)])
                p = centre + radius * u + rng.normal(0.0, cfg.crowd_noise, 2)
                # Antipodal goals plus noise: exact symmetry makes ORCA deadlock.
                g = centre - radius * u + rng.normal(0.0, cfg.goal_noise, 2)
                gap = 1.5 if attempt < 400 else 0.7
                if all(np.linalg.norm(p - q) > gap for q in taken):
                    break
            taken.append(p)
            starts.append(p)
            goals.append(g)
        self.centre, self.radius = centre, radius
        # Walkers: routes start -> via... -> goal, walked back and forth (no random numbers).
        self.n_crowd = n_dyn
        self.routes = [np.array([w["start"], *w.get("via", []), w["goal"]], dtype=np.float64) for w in walkers]
        self.route_target = [1] * len(walkers)   # index of the route point each walker heads for
        self.route_step = [1] * len(walkers)     # +1 towards the goal, -1 back towards the start
        starts += [r[0] for r in self.routes]
        goals += [r[1] for r in self.routes]
        n_dyn += len(walkers)
        self.pref_speed = (None if not walkers else np.array(
            [cfg.human_pref_speed] * self.n_crowd
            + [cfg.human_pref_speed if w.get("speed") is None else float(w["speed"]) for w in walkers])[:, None])
        n_static = len(static)
        self.n_dyn, self.n_static = n_dyn, n_static
        self.pos = np.array(starts + list(static), dtype=np.float64).reshape(-1, 2)
        self.vel = np.zeros_like(self.pos)
        self.goals = np.array(goals, dtype=np.float64).reshape(-1, 2)
        # Which dynamic humans are aggressive: the last `aggressive` of the crowd, and the walkers marked so.
        self.aggressive = np.array([i >= sc.regular for i in range(self.n_crowd)]
                                   + [bool(w.get("aggressive", False)) for w in walkers] + [False] * n_static,
                                   dtype=bool)
        self.dynamic = np.array([True] * n_dyn + [False] * n_static, dtype=bool)

    def _static_positions(self, sc: "Scenario") -> list[np.ndarray]:
        cfg, rng = self.cfg, self.rng
        if sc.static_positions is not None:
            return [np.asarray(p, dtype=np.float64) for p in sc.static_positions]
        lo, hi = cfg.static_margin_start, self.length - cfg.static_margin_end
        if sc.static and hi - lo < cfg.static_min_gap * (sc.static - 1):
            raise ValueError(f"scenario {sc.name}: path too short for {sc.static} static humans")
        for _ in range(10000):
            s = np.sort(rng.uniform(lo, hi, sc.static))
            if sc.static < 2 or np.min(np.diff(s)) >= cfg.static_min_gap:
                break
        poses = self.path.pose_at(s) if sc.static else np.zeros((0, 3))
        normal = np.column_stack([-np.sin(poses[:, 2]), np.cos(poses[:, 2])])
        off = rng.normal(0.0, cfg.static_lateral_noise, len(poses))[:, None]
        return list(poses[:, :2] + off * normal)

    def _orca_radius(self, aggressive: bool) -> float:
        c = self.cfg
        return c.human_radius + c.orca_extra + (c.aggressive_safety_space if aggressive else c.safety_space)

    def _new_sim(self, pos: np.ndarray, vel: np.ndarray, robot_xy, robot_vel) -> tuple:
        """A pyrvo simulator holding the dynamic humans, the robot agent and static obstacles."""
        c = self.cfg
        sim = pyrvo.RVOSimulator(c.dt, c.neighbor_dist, c.max_neighbors, c.time_horizon,
                                 c.time_horizon_obst, self._orca_radius(False), c.human_max_speed)
        for i in range(self.n_dyn):
            sim.add_agent(tuple(pos[i]), c.neighbor_dist, c.max_neighbors, c.time_horizon,
                          c.time_horizon_obst, self._orca_radius(bool(self.aggressive[i])),
                          c.human_max_speed, tuple(vel[i]))
        robot = sim.add_agent(tuple(robot_xy), c.neighbor_dist, c.max_neighbors, c.time_horizon,
                              c.time_horizon_obst, c.robot_radius + c.orca_extra, c.v_max, tuple(robot_vel))
        # Static humans: octagons whose inscribed circle is the body (counter-clockwise vertices).
        ang = np.arange(8) * (2 * np.pi / 8) + np.pi / 8
        rc = c.human_radius / np.cos(np.pi / 8)
        for p in pos[self.n_dyn:]:
            sim.add_obstacle([tuple(p + rc * np.array([np.cos(a), np.sin(a)])) for a in ang])
        if self.n_static:
            sim.process_obstacles()
        return sim, robot

    def _build_orca(self) -> None:
        self.sim, self.robot_agent = self._new_sim(self.pos, self.vel, self.pose[:2], (0.0, 0.0))

    def _pref_velocities(self, pos: np.ndarray, goals: np.ndarray) -> np.ndarray:
        d = goals - pos[: self.n_dyn]
        n = np.linalg.norm(d, axis=1, keepdims=True)
        speed = self.cfg.human_pref_speed if self.pref_speed is None else self.pref_speed
        return d / np.maximum(n, 1e-9) * np.minimum(speed, n / self.cfg.dt)

    def _switch_goals(self) -> None:
        """New goal across the crowd circle for each crossing human that reached its goal;
        the next route point for each walker that reached its target (turning at either end)."""
        for i in range(self.n_crowd):
            if np.linalg.norm(self.pos[i] - self.goals[i]) < self.cfg.goal_switch_dist:
                here = np.arctan2(*(self.pos[i] - self.centre)[::-1])
                phi = here + np.pi + self.rng.uniform(-np.pi / 3, np.pi / 3)
                self.goals[i] = (self.centre + self.radius * np.array([np.cos(phi), np.sin(phi)])
                                 + self.rng.normal(0.0, self.cfg.goal_noise, 2))
        for j, route in enumerate(self.routes):
            i, k = self.n_crowd + j, self.route_target[j]
            reach = self.cfg.goal_switch_dist if k in (0, len(route) - 1) else WAYPOINT_REACH
            if np.linalg.norm(self.pos[i] - route[k]) < reach:
                if k + self.route_step[j] not in range(len(route)):
                    self.route_step[j] = -self.route_step[j]
                self.route_target[j] = k + self.route_step[j]
                self.goals[i] = route[self.route_target[j]]

    # ------------------------------------------------------------------ query
    @property
    def done(self) -> bool:
        return self.outcome != "running"

    @property
    def human_radius(self) -> float:
        return self.cfg.human_radius

    def state(self, config: StateConfig = StateConfig()) -> PolicyState:
        """The policy state now, built by :func:`ratatouille.core.state.build_state`.

        The histories are sampled every ``config.dt``, which must be a whole number of
        simulator steps (equal to it by default: both take
        :data:`ratatouille.core.state.CONTROL_PERIOD`).

        Raises
        ------
        ValueError
            If ``config.dt`` is not a positive multiple of the simulator's ``dt``.
        """
        stride = config.dt / self.cfg.dt
        if round(stride) < 1 or abs(stride - round(stride)) > 1e-9:
            raise ValueError(f"state period {config.dt} s is not a multiple of the simulator step {self.cfg.dt} s")
        stride, t = int(round(stride)), config.history_steps

        def sampled(seq: list) -> list:
            # The newest entry and every stride-th one before it, oldest first.
            return seq[-t:] if stride == 1 else seq[::-1][::stride][:t][::-1]

        hist = np.array(sampled(self.human_hist))  # (L, N, 2)
        tracks = [hist[:, i] for i in range(hist.shape[1])]
        cmds = np.array(sampled(self.cmd_hist)).reshape(-1, 2)
        state, _ = build_state(np.array(sampled(self.pose_hist)), tracks, self.path, cmds, config, s_hint=self.s)
        return state

    def predict_humans(self, steps: int, robot_xy: np.ndarray | None = None) -> np.ndarray:
        """ORCA forecast of every human's position for ``steps`` steps, (steps, N, 2).

        The forecast runs a fresh pyrvo simulator from the current positions and
        velocities; ``robot_xy`` (steps, 2), the robot's planned positions, lets
        humans react to that plan (otherwise the robot keeps its velocity).
        """
        out = np.repeat(self.pos[None], steps, axis=0)
        if self.n_dyn == 0:
            return out
        sim, robot = self._new_sim(self.pos, self.vel, self.pose[:2], tuple(self.v_last))
        goals = self.goals.copy()
        pos = self.pos.copy()
        rxy = self.pose[:2].copy()
        for k in range(steps):
            pref = self._pref_velocities(pos, goals)
            for i in range(self.n_dyn):
                sim.set_agent_pref_velocity(i, tuple(pref[i]))
            nxt = robot_xy[k] if robot_xy is not None else rxy + self.v_last * self.cfg.dt
            rv = (nxt - rxy) / self.cfg.dt
            sim.set_agent_position(robot, tuple(rxy))
            sim.set_agent_velocity(robot, tuple(rv))
            sim.set_agent_pref_velocity(robot, tuple(rv))
            sim.do_step()
            for i in range(self.n_dyn):
                pos[i] = sim.get_agent_position(i).to_tuple()
            rxy = np.asarray(nxt, dtype=np.float64)
            out[k, : self.n_dyn] = pos[: self.n_dyn]
        return out

    # ------------------------------------------------------------------- step
    def step(self, action) -> StepResult:
        """Execute ``action`` = (v, omega) for one step of ``dt``.

        A NaN/inf action is replaced by a stop (0, 0) and reported through
        ``StepResult.invalid_action``; finite actions are clipped to the limits.
        """
        if self.done:
            raise RuntimeError("episode is over; create a new World")
        c = self.cfg
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        invalid = a.shape != (2,) or not np.all(np.isfinite(a))
        if invalid:
            a = np.zeros(2)
        v = float(np.clip(a[0], 0.0, c.v_max))
        w = float(np.clip(a[1], -c.omega_max, c.omega_max))

        old_pose, old_pos = self.pose.copy(), self.pos.copy()
        vel_before = self.vel[: self.n_dyn].copy()
        self._switch_goals()
        pref = self._pref_velocities(self.pos, self.goals)
        for i in range(self.n_dyn):
            self.sim.set_agent_pref_velocity(i, tuple(pref[i]))
        self.sim.set_agent_position(self.robot_agent, tuple(self.pose[:2]))
        self.sim.set_agent_velocity(self.robot_agent, tuple(self.v_last))
        self.sim.set_agent_pref_velocity(self.robot_agent, tuple(self.v_last))
        if self.n_dyn:
            self.sim.do_step()
        for i in range(self.n_dyn):
            self.pos[i] = self.sim.get_agent_position(i).to_tuple()
            self.vel[i] = self.sim.get_agent_velocity(i).to_tuple()

        self.pose = unicycle_step(self.pose, v, w, c.dt)
        self.v_last = (self.pose[:2] - old_pose[:2]) / c.dt
        self.distance += float(np.linalg.norm(self.pose[:2] - old_pose[:2]))
        self.t += c.dt
        self.steps += 1
        self.cmd_hist.append(np.array([v, w]))
        self.pose_hist.append(self.pose.copy())
        self.human_hist.append(self.pos.copy())

        info, outcome = self._evaluate(old_pose, old_pos, vel_before, v, w)
        terms = step_reward(info, self.reward_cfg)
        reward = float(sum(terms.values()))
        self.outcome = outcome
        self._log(a if not invalid else np.zeros(2), v, w, reward, terms, info)
        return StepResult(reward, terms, outcome != "running", outcome, invalid)

    def _evaluate(self, old_pose, old_pos, vel_before, v, w) -> tuple[StepInfo, str]:
        c = self.cfg
        radii = c.robot_radius + c.human_radius
        if len(self.pos):
            dmin = segment_min_distance(old_pose[None, :2], self.pose[None, :2], old_pos, self.pos)
            clearance = dmin - radii
        else:
            clearance = np.zeros(0)
        s_old = self.s
        self.s = self.path.project(self.pose[:2], s_hint=self.s)
        ref = self.path.pose_at(self.s)[0]
        xy_dev = float(np.linalg.norm(self.pose[:2] - ref[:2]))
        th_dev = float(wrap_angle(self.pose[2] - ref[2]))
        speed_b = np.linalg.norm(vel_before, axis=1)
        speed_a = np.linalg.norm(self.vel[: self.n_dyn], axis=1)
        moving = (speed_b > 1e-3) & (speed_a > 1e-3)
        ang_b = np.arctan2(vel_before[:, 1], vel_before[:, 0])
        ang_a = np.arctan2(self.vel[: self.n_dyn, 1], self.vel[: self.n_dyn, 0])
        heading_change = np.where(moving, np.abs(wrap_angle(ang_a - ang_b)), 0.0)
        end_t = np.array([np.cos(self.end_pose[2]), np.sin(self.end_pose[2])])
        near_end = self.s > self.length - 1.0
        passed_end = bool(near_end and np.dot(self.pose[:2] - self.end_pose[:2], end_t) > c.goal_radius)
        recent = [cmd[0] for cmd in self.cmd_hist[-c.stuck_steps:]]
        stuck = len(recent) >= c.stuck_steps and float(np.sum(np.abs(recent))) < c.stuck_threshold
        collided = bool(len(clearance) and np.min(clearance) <= 0.0)
        info = StepInfo(
            min_clearance=float(np.min(clearance)) if len(clearance) else np.inf,
            collided=collided,
            dyn_clearance=np.linalg.norm(self.pos[: self.n_dyn] - self.pose[:2], axis=1) - radii,
            dyn_speed_before=speed_b, dyn_speed_after=speed_a, dyn_heading_change=heading_change,
            ds=self.s - s_old, xy_dev=xy_dev, th_dev=th_dev,
            left_corridor=xy_dev > c.max_deviation, passed_end=passed_end, stuck=stuck)
        if collided:
            return info, "collision"
        if near_end and self._goal_reached(old_pose, v, w):
            return info, "goal"
        if info.left_corridor:
            return info, "corridor"
        if passed_end:
            return info, "end"
        if stuck:
            return info, "stuck"
        if self.t >= self.time_limit - 1e-9:
            return info, "timeout"
        return info, "running"

    def _goal_reached(self, old_pose, v, w) -> bool:
        """Goal test on four poses along the step's arc (a fast robot could skip the 0.3 m disc)."""
        c = self.cfg
        f = np.linspace(0.25, 1.0, 4)
        poses = unicycle_step(np.repeat(old_pose[None], 4, axis=0), v, w, c.dt * f)
        d = np.linalg.norm(poses[:, :2] - self.end_pose[:2], axis=1)
        dth = np.abs(wrap_angle(poses[:, 2] - self.end_pose[2]))
        return bool(np.any((d < c.goal_radius) & (dth < c.goal_angle)))

    def _log(self, raw, v, w, reward, terms, info: StepInfo) -> None:
        lg = self.log
        lg.poses.append(self.pose.copy())
        lg.humans.append(self.pos.copy())
        lg.actions.append(np.array([v, w]))
        lg.rewards.append(reward)
        for k, val in terms.items():
            lg.terms[k] = lg.terms.get(k, 0.0) + val
        lg.deviations.append(info.xy_dev)
        lg.clearances.append(info.min_clearance)
