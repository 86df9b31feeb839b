"""Drivers: who chooses the robot's commands in an episode.

Every driver answers :meth:`Driver.act_batch` for a list of running worlds
with one :class:`Decision` per world, so a learned policy can batch all of a
worker's episodes into one network call while the MPC and the expert simply
loop. ``source`` follows the dataset convention (0 = MPC, 1 = expert).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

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
    """A learned policy, batched over all running worlds; executes the chunk's first action.

    Parameters
    ----------
    policy : str, pathlib.Path or policy object
        A checkpoint path (loaded with :func:`ratatouille.policy.load_policy`) or
        an object with ``predict_action_chunk(StateBatch)`` and ``config``.
    """

    name = "policy"

    def __init__(self, policy):
        super().__init__()
        if isinstance(policy, (str, Path)):
            from ..policy import load_policy  # deferred: only learned-policy runs need torch models
            policy = load_policy(policy)
        self.policy = policy
        cfg = getattr(policy, "config", None)
        self.state_config = getattr(cfg, "state", None) or StateConfig()

    def act_batch(self, worlds):
        import torch

        states = [w.state(self.state_config) for w in worlds]
        with torch.no_grad():
            chunks = self.policy.predict_action_chunk(collate_states(states))
        chunks = np.asarray(chunks.detach().cpu().numpy() if hasattr(chunks, "detach") else chunks,
                            dtype=np.float64).reshape(len(worlds), -1, 2)
        # NaN/inf actions are passed on: World.step turns them into a stop and counts them.
        return [Decision(c[0], c, SOURCE_EXPERT) for c in chunks]


def make_driver(spec) -> Driver:
    """A driver from a picklable spec: "mpc", "expert", "mix", a checkpoint path, or a policy object."""
    if isinstance(spec, Driver):
        return spec
    if spec == "mpc":
        return MPCDriver()
    if spec == "expert":
        return ExpertDriver()
    if spec == "mix":
        return MixDriver()
    if isinstance(spec, (str, Path)):
        if not Path(spec).exists():
            raise ValueError(f"driver {spec!r} is neither one of {DRIVERS} nor an existing checkpoint")
        return PolicyDriver(spec)
    return PolicyDriver(spec)
