"""A safety shield on the predicted chunk: the most probable mode that keeps its distance.

The hybrid head predicts one continuous chunk per path mode (3^H of them) with a probability
each; without the shield the robot executes the most probable one whatever it drives into. The
shield rolls every mode out before the robot moves and picks the safest likely one.

Decision rule (deterministic; :meth:`SafetyShield.decide`):

1. **Forecast.** Each tracked human moves at constant velocity, estimated from the last two
   points of its history in the state (one state period apart); a human slower than
   ``standing_speed`` is standing and stays where it is.
2. **Roll out.** Each mode's chunk drives the robot's unicycle model from the origin of the
   state's frame, one control period per action, checked at ``substeps`` points per period.
   Its clearance is the smallest surface-to-surface distance to any human over the chunk.
3. **Safe** means a clearance of at least ``margin``; when a human is already closer than
   ``margin`` now, a mode that never comes closer than that present clearance counts as safe
   too (moving away must stay possible).
4. **Choose** the most probable safe mode (ties: the lower index). It is the unshielded choice
   whenever that one is safe, so with no humans the shield never changes anything.
5. **No safe mode:** the mode of best clearance, slowed down: v and omega scaled together by
   each factor of ``scales`` in turn (the same path, slower) until one is safe.
6. **Still unsafe:** a stop (a chunk of zeros).

Continuous and discrete heads have one chunk per state: steps 5 and 6 apply. Inputs with NaN
or inf (modes, probabilities, humans), or no mode at all, give a stop with the reason.

The margin is a clearance between surfaces, like the reward's "too close" distance
(:data:`ratatouille.core.bodies.TOO_CLOSE_CLEARANCE`), its default.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .bodies import HUMAN_RADIUS, ROBOT_RADIUS, TOO_CLOSE_CLEARANCE
from .geometry import unicycle_step
from .state import CONTROL_PERIOD, PolicyState

#: What the shield did, in :attr:`ShieldDecision.action`.
ACTIONS = ("kept", "switched", "scaled", "stopped")


@dataclass(frozen=True)
class ShieldConfig:
    """Settings of :class:`SafetyShield` (lengths in metres, speeds in m/s)."""

    enabled: bool = True
    margin: float = TOO_CLOSE_CLEARANCE
    robot_radius: float = ROBOT_RADIUS
    human_radius: float = HUMAN_RADIUS
    standing_speed: float = 0.1
    scales: tuple = (0.75, 0.5, 0.25)
    substeps: int = 2

    def __post_init__(self) -> None:
        for name in ("margin", "robot_radius", "human_radius", "standing_speed"):
            value = getattr(self, name)
            if not (np.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be a finite number >= 0, got {value}")
        if not all(0 < s < 1 for s in self.scales) or list(self.scales) != sorted(self.scales, reverse=True):
            raise ValueError(f"scales must be decreasing factors in (0, 1), got {list(self.scales)}")
        if self.substeps < 1:
            raise ValueError(f"substeps must be >= 1, got {self.substeps}")


@dataclass(frozen=True)
class ShieldDecision:
    """The chunk to execute and what the shield did to get it.

    ``mode`` is the chosen candidate's index (-1 for a stop), ``rank`` its place in the order
    of probability (0 = the most probable), ``clearance`` the predicted clearance of the
    executed chunk (inf with no humans), ``intervened`` whether the chunk differs from the
    unshielded choice.
    """

    chunk: np.ndarray
    mode: int
    rank: int
    probability: float
    clearance: float
    scale: float
    action: str
    reason: str = ""

    @property
    def intervened(self) -> bool:
        return self.action != "kept"


def human_forecast(state: PolicyState, dt: float = CONTROL_PERIOD,
                   standing_speed: float = 0.1) -> tuple[np.ndarray, np.ndarray]:
    """Each human's current position (N, 2) and constant velocity (N, 2) in the state's frame.

    Velocity from the last two history points, ``dt`` apart; zero for a human with one point
    or slower than ``standing_speed`` (standing). Padding humans (``human_len == 0``) are dropped.
    """
    lens = np.asarray(state.human_len, dtype=np.int64)
    keep = lens > 0
    humans = np.asarray(state.humans, dtype=np.float64)[keep]
    lens = lens[keep]
    n = len(lens)
    idx = np.arange(n)
    pos = humans[idx, lens - 1] if n else np.zeros((0, 2))
    prev = humans[idx, np.maximum(lens - 2, 0)] if n else np.zeros((0, 2))
    vel = np.where((lens >= 2)[:, None], (pos - prev) / dt, 0.0)
    speed = np.linalg.norm(vel, axis=1) if n else np.zeros(0)
    vel[speed < standing_speed] = 0.0
    return pos, vel


class SafetyShield:
    """Picks, among the predicted modes, the most probable one that keeps ``margin`` (see module).

    Parameters
    ----------
    config : ShieldConfig
    dt : float
        The control period: one action of a chunk lasts ``dt``.
    """

    def __init__(self, config: ShieldConfig = ShieldConfig(), dt: float = CONTROL_PERIOD):
        if not dt > 0:
            raise ValueError(f"dt must be > 0, got {dt}")
        self.config, self.dt = config, float(dt)

    # ------------------------------------------------------------------ geometry
    def rollout(self, chunks: np.ndarray) -> np.ndarray:
        """Robot positions (M, H * substeps, 2) of each chunk (M, H, 2), from the origin heading +x."""
        m, h, _ = chunks.shape
        k = self.config.substeps
        v, w = chunks[..., 0], chunks[..., 1]                               # (M, H)
        # Heading at the start of each action, then each action's displacement from there: the
        # exact arcs of unicycle_step, for all actions at once instead of one call per action.
        heading = np.concatenate([np.zeros((m, 1)), np.cumsum(w * self.dt, axis=1)[:, :-1]], axis=1)
        at_start = np.zeros((m, h, 3))
        at_start[..., 2] = heading
        tau = np.arange(1, k + 1) / k * self.dt                             # (k,) times within an action
        sub = unicycle_step(at_start[:, :, None, :], v[..., None], w[..., None], tau)   # broadcasts to (M, H, k)
        # The last substep ends the action: tau[-1] is dt exactly (k / k * dt), so these are the
        # numbers unicycle_step(at_start, v, w, dt) gives, without a second call.
        step = sub[:, :, -1, :2]                                             # (M, H, 2)
        start = np.cumsum(step, axis=1) - step                               # positions at each action's start
        return (start[:, :, None, :] + sub[..., :2]).reshape(m, h * k, 2)

    def clearances(self, chunks: np.ndarray, pos: np.ndarray, vel: np.ndarray) -> np.ndarray:
        """Smallest surface clearance of each chunk (M,) to the forecast humans (inf with none)."""
        if len(pos) == 0:
            return np.full(len(chunks), np.inf)
        robot = self.rollout(chunks)                                      # (M, S, 2)
        s = robot.shape[1]
        t = (np.arange(1, s + 1) * self.dt / self.config.substeps)[:, None, None]
        humans = pos[None] + t * vel[None]                                # (S, N, 2)
        # |r - h|^2 = |r|^2 + |h|^2 - 2 r.h: one product instead of an (M, S, N, 2) difference.
        cross = np.einsum("msd,snd->msn", robot, humans)
        d2 = (robot * robot).sum(-1)[:, :, None] + (humans * humans).sum(-1)[None] - 2.0 * cross
        return np.sqrt(np.maximum(d2.reshape(len(robot), -1).min(axis=1), 0.0)) \
            - self.config.robot_radius - self.config.human_radius

    # ------------------------------------------------------------------ the rule
    def decide(self, probabilities, chunks, state: PolicyState) -> ShieldDecision:
        """The chunk to execute for ``state`` given every mode's probability (M,) and chunk (M, H, 2)."""
        probs = np.asarray(probabilities, dtype=np.float64).reshape(-1)
        chunks = np.asarray(chunks, dtype=np.float64)
        if chunks.ndim == 2:
            chunks = chunks[None]
        stop = np.zeros((chunks.shape[1] if chunks.ndim == 3 and chunks.shape[1] else 1, 2))
        if chunks.ndim != 3 or chunks.shape[-1] != 2 or len(chunks) == 0 or len(probs) != len(chunks):
            return ShieldDecision(stop, -1, -1, 0.0, float("nan"), 0.0, "stopped",
                                  f"no usable modes (chunks {chunks.shape}, probabilities {probs.shape})")
        if not (np.all(np.isfinite(chunks)) and np.all(np.isfinite(probs))):
            return ShieldDecision(stop, -1, -1, 0.0, float("nan"), 0.0, "stopped", "modes contain NaN or inf")
        order = np.argsort(-probs, kind="stable")            # most probable first, ties by index
        best = int(order[0])
        if not self.config.enabled:
            return ShieldDecision(chunks[best], best, 0, float(probs[best]), float("nan"), 1.0, "kept", "disabled")
        try:
            pos, vel = human_forecast(state, self.dt, self.config.standing_speed)
        except (IndexError, ValueError) as exc:
            return ShieldDecision(stop, -1, -1, 0.0, float("nan"), 0.0, "stopped", f"unusable humans: {exc}")
        if not (np.all(np.isfinite(pos)) and np.all(np.isfinite(vel))):
            return ShieldDecision(stop, -1, -1, 0.0, float("nan"), 0.0, "stopped", "humans contain NaN or inf")
        now = (np.linalg.norm(pos, axis=1).min() - self.config.robot_radius - self.config.human_radius
               if len(pos) else np.inf)
        need = min(self.config.margin, now)                  # already closer: do not come closer
        clear = self.clearances(chunks, pos, vel)
        for rank, m in enumerate(order):
            if clear[m] >= need:
                return ShieldDecision(chunks[m], int(m), rank, float(probs[m]), float(clear[m]), 1.0,
                                      "kept" if rank == 0 else "switched")
        m = int(np.argmax(clear))                            # ties: the lower index
        rank = int(np.flatnonzero(order == m)[0])
        # The slowed versions of that mode and the stop, rolled out together (one batched call).
        scales = np.asarray(self.config.scales, dtype=np.float64)
        fallbacks = np.concatenate([scales, [0.0]])[:, None, None] * chunks[m][None]
        c = self.clearances(fallbacks, pos, vel)
        for k, scale in enumerate(scales):
            if c[k] >= need:
                return ShieldDecision(fallbacks[k], m, rank, float(probs[m]), float(c[k]), float(scale), "scaled",
                                      f"no mode keeps {self.config.margin:.2f} m")
        return ShieldDecision(fallbacks[-1], -1, -1, 0.0, float(c[-1]), 0.0, "stopped",
                              f"no mode keeps {self.config.margin:.2f} m, even slowed to {scales.min():.2f}")
