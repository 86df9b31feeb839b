"""Drivers: who chooses the robot's commands in an episode.

Every driver answers :meth:`Driver.act_batch` for a list of running worlds
with one :class:`Decision` per world, so a learned policy can batch all of a
worker's episodes into one network call while the MPC and the expert simply
loop. ``source`` follows the dataset convention (0 = MPC, 1 = expert).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ratatouille.core.chunk_execution import ChunkExecutionConfig, ChunkExecutor
from ratatouille.core.shield import SafetyShield, ShieldConfig
from ratatouille.core.sources import SOURCE_EXPERT, SOURCE_MPC
from ratatouille.core.state import StateConfig, collate_states
from .expert import ExpertConfig, SamplingExpert
from .mpc import PathTrackingMPC
from .world import World

DRIVERS = ("mpc", "expert", "mix")


@dataclass
class Decision:
    """One step's choice: the command, the predicted chunk (for pictures) and its source."""

    action: np.ndarray
    chunk: np.ndarray | None
    source: int


class Driver:
    """Base class: per-episode controllers kept by world identity."""

    name = "driver"

    def __init__(self):
        self._ctl: dict[int, object] = {}

    def start(self, world: World) -> None:
        """Prepare for a new episode in ``world``."""
        self._ctl[id(world)] = self._make(world)

    def finish(self, world: World) -> None:
        self._ctl.pop(id(world), None)

    def episode_info(self, world: World) -> dict:
        """What the driver reports about the episode in ``world`` (call before :meth:`finish`)."""
        return {}

    def _make(self, world: World):  # pragma: no cover - overridden
        return None

    def act_batch(self, worlds: list[World]) -> list[Decision]:
        return [self._act(w, self._ctl[id(w)]) for w in worlds]

    def _act(self, world: World, ctl) -> Decision:  # pragma: no cover - overridden
        raise NotImplementedError


class MPCDriver(Driver):
    """The human-blind path tracker (Teach & Repeat stand-in)."""

    name = "mpc"

    def _make(self, world):
        return PathTrackingMPC(world.cfg)

    def _act(self, world, ctl):
        plan = ctl.plan(world)
        return Decision(plan[0], plan, SOURCE_MPC)


class ExpertDriver(Driver):
    """The privileged sampling-MPC expert."""

    name = "expert"

    def __init__(self, config: ExpertConfig = ExpertConfig()):
        super().__init__()
        self.config = config

    def _make(self, world):
        return SamplingExpert(world, self.config, seed=world.seed)

    def _act(self, world, ctl):
        plan = ctl.plan(world)
        return Decision(plan[0], plan, SOURCE_EXPERT)


@dataclass(frozen=True)
class MixConfig:
    """When the expert takes the joystick from the MPC, and when it hands it back.

    The judgement is about humans only, as for the person with the joystick:
    the expert scores the MPC's plan with its own model, and takes over when the
    humans' share of that score (coming close, colliding, disturbing people)
    costs more than ``take_cost``; it hands back once that cost stays below
    ``release_cost`` for ``release_steps`` steps (people hold on a little after
    the danger has passed).
    """

    take_cost: float = 1.5
    release_cost: float = 0.5
    release_steps: int = 4

    def __post_init__(self) -> None:
        if not (self.take_cost >= self.release_cost >= 0.0):
            raise ValueError(f"the mix needs take_cost >= release_cost >= 0, got {self.take_cost} and "
                             f"{self.release_cost}")
        if self.release_steps < 1:
            raise ValueError(f"release_steps must be >= 1, got {self.release_steps}")

    def __str__(self) -> str:
        return f"mix(take {self.take_cost:g}, release {self.release_cost:g} for {self.release_steps} steps)"


class _MixState:
    def __init__(self, world: World, expert_cfg: ExpertConfig):
        self.expert = SamplingExpert(world, expert_cfg, seed=world.seed)
        self.expert_on = False
        self.calm = 0


class MixDriver(Driver):
    """The data-collection mix: MPC drives until the expert judges a takeover is needed."""

    name = "mix"

    def __init__(self, expert_config: ExpertConfig = ExpertConfig(), mix: MixConfig = MixConfig()):
        super().__init__()
        self.expert_config, self.mix = expert_config, mix

    def _make(self, world):
        return _MixState(world, self.expert_config)

    def _act(self, world, st: _MixState):
        plan = st.expert.plan(world)
        cost = st.expert.track_human_cost
        if not st.expert_on and cost > self.mix.take_cost:
            st.expert_on, st.calm = True, 0
        elif st.expert_on:
            st.calm = st.calm + 1 if cost < self.mix.release_cost else 0
            if st.calm >= self.mix.release_steps:
                st.expert_on = False
        if st.expert_on:
            return Decision(plan[0], plan, SOURCE_EXPERT)
        track = st.expert.track_plan
        return Decision(track[0], track, SOURCE_MPC)


class PolicyDriver(Driver):
    """A learned policy, batched over all running worlds, executed as the robot's policy node does.

    Every step all running episodes' states go through one forward pass. Without a shield each
    world takes the most probable candidate's chunk (``predict_action_chunk``: the argmax of the
    logits, the node's selection); with one (``shield``, a
    :class:`~ratatouille.core.shield.ShieldConfig`) the shield picks among every candidate, as the
    node does, and what it did is counted per episode (:meth:`episode_info`). Each world's chunk
    then goes through its own :class:`~ratatouille.core.chunk_execution.ChunkExecutor` (made
    afresh when the episode starts) and the command is clipped to the checkpoint's ``v_max`` /
    ``omega_max``, as in ``ratatouille_nodes/policy.py``. A chunk with NaN/inf stops the robot
    and resets the executor, as the node does; the simulator counts it in ``invalid_actions``.
    Receding horizon (the default) executes ``chunk[0]``.

    Parameters
    ----------
    policy : str, pathlib.Path or policy object
        A checkpoint path (loaded with :func:`ratatouille.policy.load_policy`) or
        an object with ``predict_action_chunk(StateBatch)`` and (optionally) ``config``; with a
        shield, calling it must return the head's candidates (``logits``, ``chunks``), else its
        one decoded chunk is the only candidate.
    execution : ChunkExecutionConfig, optional
        Receding horizon (default) or temporal ensembling; its ``dt`` is replaced by the
        policy's state period.
    shield : ShieldConfig, optional
        Run the safety shield (``ratatouille eval --shield``); None: the policy alone.
    """

    name = "policy"

    def __init__(self, policy, execution: ChunkExecutionConfig | None = None, shield: ShieldConfig | None = None):
        super().__init__()
        if isinstance(policy, (str, Path)):
            from ..policy import load_policy  # deferred: only learned-policy runs need torch models
            policy = load_policy(policy)
        self.policy = policy
        cfg = getattr(policy, "config", None)
        self.state_config = getattr(cfg, "state", None) or StateConfig()
        execution = execution or ChunkExecutionConfig()
        self.execution = replace(execution, dt=self.state_config.dt)
        self.v_max, self.omega_max = getattr(cfg, "v_max", None), getattr(cfg, "omega_max", None)
        self.shield = SafetyShield(shield, self.state_config.dt) if shield is not None else None
        self._shield_counts: dict[int, dict] = {}

    def _make(self, world):
        self._shield_counts[id(world)] = {}
        return ChunkExecutor(self.execution)

    def episode_info(self, world) -> dict:
        return {"shield": dict(self._shield_counts.pop(id(world), {}))} if self.shield is not None else {}

    def _command(self, executor: ChunkExecutor, chunk: np.ndarray) -> np.ndarray:
        if not np.all(np.isfinite(chunk)):
            executor.reset()            # the node: zero command, forget the plan
            return np.full(2, np.nan)   # World.step stops the robot and counts it
        a = executor.step(chunk)
        if self.v_max is not None:
            a[0] = np.clip(a[0], 0.0, self.v_max)
        if self.omega_max is not None:
            a[1] = np.clip(a[1], -self.omega_max, self.omega_max)
        return a

    def _candidates(self, batch, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Every candidate's probability (B, K) and chunk (B, K, H, 2), float64."""
        import torch

        with torch.no_grad():
            out = self.policy(batch) if callable(self.policy) else None
        if hasattr(out, "logits") and hasattr(out, "chunks"):
            logits = out.logits.detach().cpu().double()
            return (torch.softmax(logits, dim=-1).numpy(),
                    out.chunks.detach().cpu().numpy().astype(np.float64).reshape(n, logits.shape[1], -1, 2))
        chunks = self._decoded(batch, n)
        return np.ones((n, 1)), chunks[:, None]

    def _decoded(self, batch, n: int) -> np.ndarray:
        import torch

        with torch.no_grad():
            chunks = self.policy.predict_action_chunk(batch)
        return np.asarray(chunks.detach().cpu().numpy() if hasattr(chunks, "detach") else chunks,
                          dtype=np.float64).reshape(n, -1, 2)

    def act_batch(self, worlds):
        states = [w.state(self.state_config) for w in worlds]
        batch = collate_states(states)
        if self.shield is None:
            chunks = self._decoded(batch, len(worlds))
        else:
            probs, modes = self._candidates(batch, len(worlds))
            chunks = []
            for w, s, p, m in zip(worlds, states, probs, modes):
                d = self.shield.decide(p, m, s)
                counts = self._shield_counts.setdefault(id(w), {})
                counts[d.action] = counts.get(d.action, 0) + 1
                chunks.append(d.chunk if np.all(np.isfinite(m)) else m[int(np.argmax(p))])
        out = []
        for w, c in zip(worlds, chunks):
            ex = self._ctl.get(id(w))
            if ex is None:  # act_batch without start(): a fresh executor
                ex = self._ctl[id(w)] = self._make(w)
            out.append(Decision(self._command(ex, c), c, SOURCE_EXPERT))
        return out


@dataclass(frozen=True)
class PolicySpec:
    """A picklable driver spec for a policy with a chunk-execution mode (for worker processes).

    ``policy`` is a checkpoint path (or a picklable policy object), ``execution`` the
    :class:`~ratatouille.core.chunk_execution.ChunkExecutionConfig` to run it with, ``shield``
    the :class:`~ratatouille.core.shield.ShieldConfig` of the safety shield (None: no shield).
    """

    policy: object
    execution: ChunkExecutionConfig = ChunkExecutionConfig()
    shield: ShieldConfig | None = None

    def __str__(self) -> str:
        return str(self.policy)


def make_driver(spec) -> Driver:
    """A driver from a picklable spec: "mpc", "expert", "mix", a :class:`MixConfig` (the mix with
    those thresholds), a checkpoint path, a :class:`PolicySpec`, or a policy object (policies run receding horizon unless a PolicySpec
    says otherwise)."""
    if isinstance(spec, Driver):
        return spec
    if isinstance(spec, PolicySpec):
        if isinstance(spec.policy, (str, Path)) and not Path(spec.policy).exists():
            raise ValueError(f"checkpoint {spec.policy} not found")
        return PolicyDriver(spec.policy, spec.execution, spec.shield)
    if spec == "mpc":
        return MPCDriver()
    if spec == "expert":
        return ExpertDriver()
    if spec == "mix":
        return MixDriver()
    if isinstance(spec, MixConfig):
        return MixDriver(mix=spec)
    if isinstance(spec, (str, Path)):
        if not Path(spec).exists():
            raise ValueError(f"driver {spec!r} is neither one of {DRIVERS} nor an existing checkpoint")
        return PolicyDriver(spec)
    return PolicyDriver(spec)
