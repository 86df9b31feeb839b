"""Episode results and the evaluation metrics (SR, CPM, NT, reward, normalised reward).

* SR: successful episodes (goal reached) over all episodes.
* CPM: collisions over metres driven, both summed over *all* episodes (an
  episode ends at its first collision, so it has at most one).
* NT: mean time to the goal over successful episodes (None without any).
* reward: mean episode return (sum of the DR-MPC step rewards).
* normalized_reward: mean return over mean return of the expert on the same
  episodes (None without a reference, or if the expert's mean is not positive).
* min_clearance / mean_min_clearance: the smallest robot-human clearance seen,
  overall and averaged per episode; mean_deviation: mean distance to the path.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import asdict, dataclass, field

import numpy as np


@dataclass
class EpisodeResult:
    """The outcome of one episode (see :func:`result_from_world`)."""

    scenario: str
    group: str
    seed: int
    outcome: str
    steps: int
    time: float
    distance: float
    reward: float
    terms: dict = field(default_factory=dict)
    min_clearance: float = float("inf")
    mean_deviation: float = 0.0
    max_deviation: float = 0.0
    expert_share: float = 0.0
    invalid_actions: int = 0

    @property
    def success(self) -> bool:
        return self.outcome == "goal"

    @property
    def key(self) -> str:
        return f"{self.scenario}|{self.seed}"

    def to_dict(self) -> dict:
        d = asdict(self)
        d["min_clearance"] = None if not np.isfinite(self.min_clearance) else self.min_clearance
        return d


def result_from_world(world, invalid_actions: int = 0) -> EpisodeResult:
    """Summarise a finished :class:`~ratatouille.sim.world.World`."""
    lg = world.log
    clear = [c for c in lg.clearances if np.isfinite(c)]
    dev = lg.deviations or [0.0]
    return EpisodeResult(
        scenario=world.scenario.name, group=world.scenario.group, seed=world.seed,
        outcome=world.outcome, steps=world.steps, time=world.t, distance=world.distance,
        reward=float(np.sum(lg.rewards)), terms=dict(lg.terms),
        min_clearance=float(min(clear)) if clear else float("inf"),
        mean_deviation=float(np.mean(dev)), max_deviation=float(np.max(dev)),
        expert_share=float(np.mean(lg.sources)) if lg.sources else 0.0,
        invalid_actions=int(invalid_actions))


def summarize(results: list[EpisodeResult], reference: dict | None = None) -> dict:
    """Aggregate metrics over ``results``.

    Parameters
    ----------
    results : list of EpisodeResult
    reference : dict, optional
        ``EpisodeResult.key`` -> the expert's return on that episode, for the
        normalised reward (episodes missing from it are left out of the ratio).
    """
    if not results:
        raise ValueError("no episode results to summarise")
    n = len(results)
    succ = [r for r in results if r.success]
    collisions = sum(r.outcome == "collision" for r in results)
    dist = float(sum(r.distance for r in results))
    clear = [r.min_clearance for r in results if np.isfinite(r.min_clearance)]
    norm = None
    if reference:
        paired = [(r.reward, reference[r.key]) for r in results if r.key in reference]
        if paired:
            own, ref = np.mean([p[0] for p in paired]), np.mean([p[1] for p in paired])
            norm = float(own / ref) if ref > 0 else None
    return {
        "episodes": n,
        "success_rate": len(succ) / n,
        "collisions": int(collisions),
        "collisions_per_meter": collisions / dist if dist > 0 else (0.0 if collisions == 0 else None),
        "navigation_time": float(np.mean([r.time for r in succ])) if succ else None,
        "reward": float(np.mean([r.reward for r in results])),
        "normalized_reward": norm,
        "min_clearance": float(min(clear)) if clear else None,
        "mean_min_clearance": float(np.mean(clear)) if clear else None,
        "mean_deviation": float(np.mean([r.mean_deviation for r in results])),
        "distance": dist,
        "expert_share": float(np.mean([r.expert_share for r in results])),
        "outcomes": dict(Counter(r.outcome for r in results)),
    }


def summarize_by(results: list[EpisodeResult], attr: str, reference: dict | None = None) -> dict:
    """:func:`summarize` per value of ``attr`` ("scenario" or "group"), in first-seen order."""
    groups: dict[str, list] = {}
    for r in results:
        groups.setdefault(getattr(r, attr), []).append(r)
    return {k: summarize(v, reference) for k, v in groups.items()}


# ---------------------------------------------------------------- tables
_COLS = ("episodes", "success_rate", "collisions_per_meter", "navigation_time", "reward", "normalized_reward",
         "mean_min_clearance", "mean_deviation")
_HEAD = ("n", "SR", "CPM", "NT", "reward", "norm", "clear", "dev")


def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, int):
        return str(v)
    return f"{v:.4f}" if abs(v) < 0.1 and v != 0 else f"{v:.3f}" if abs(v) < 10 else f"{v:.1f}"


def format_table(rows: dict, title: str) -> str:
    """A fixed-width table of summaries (name -> summarize() dict)."""
    width = max([len(title)] + [len(k) for k in rows]) + 2
    lines = [title.ljust(width) + "".join(h.rjust(9) for h in _HEAD)]
    for name, m in rows.items():
        lines.append(name.ljust(width) + "".join(_fmt(m[c]).rjust(9) for c in _COLS))
    return "\n".join(lines)
