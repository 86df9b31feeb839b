"""Simulated demonstrations: run the expert or the MPC/expert mix and write a dataset.

Only collision-free episodes are kept (as in the paper); ``success_only``
keeps only those that reached the goal. Seeds are fresh: each scenario's
``repeats`` episode seeds are drawn from ``numpy.random.SeedSequence([seed,
scenario index])`` and any seed the scenario file itself lists (the evaluation
episodes) is skipped, so demonstrations never replay an evaluation episode.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ratatouille.core.sources import SOURCE_EXPERT
from ratatouille.learn.dataset import DatasetWriter
from ratatouille.core.state import StateConfig
from .evaluate import run_parallel
from .scenarios import Scenario


def fresh_seeds(scenarios: list[Scenario], repeats: int, seed: int) -> list[Scenario]:
    """Copies of ``scenarios`` with ``repeats`` new seeds each (never one of their listed seeds)."""
    out = []
    for k, sc in enumerate(scenarios):
        avoid = set(sc.seeds)
        cand = np.random.SeedSequence([seed, k]).generate_state(repeats + len(avoid), dtype=np.uint32)
        seeds = [int(s) for s in cand if int(s) not in avoid][:repeats]
        out.append(sc.with_seeds(seeds))
    return out


def collect(driver: str, scenarios: list[Scenario], out: str | Path, repeats: int = 1, seed: int = 0,
            no_cw: bool = False, workers: int = 1, state_config: StateConfig = StateConfig(),
            max_horizon: int = 5, success_only: bool = False, progress_bar: bool = False) -> dict:
    """Collect demonstrations into ``out`` (the core library's ``.npz`` dataset format).

    Parameters
    ----------
    driver : {"expert", "mix"}
    scenarios : list of Scenario
        Scenario types; their seeds are replaced by fresh ones (see module doc).
    repeats : int
        Episodes per scenario.
    no_cw : bool
        Drop clockwise circle paths (the paper's flip-augmentation analysis).

    Returns
    -------
    dict
        Counts: episodes run and kept, samples, the share of expert actions,
        outcomes, and the output path.
    """
    if driver not in ("expert", "mix"):
        raise ValueError(f"collect needs driver 'expert' or 'mix', got {driver!r}")
    if repeats < 1:
        raise ValueError("repeats must be >= 1")
    chosen = [sc for sc in scenarios if not (no_cw and sc.clockwise)]
    if not chosen:
        raise ValueError("no scenarios left to collect from (all clockwise with --no-cw?)")
    chosen = fresh_seeds(chosen, repeats, seed)
    items = [(sc, s) for sc in chosen for s in sc.seeds]
    results, logs = run_parallel(driver, items, workers, progress_bar=progress_bar, desc=f"collect {driver}",
                                 record_states=state_config)
    writer = DatasetWriter(state_config, max_horizon=max_horizon)
    kept, outcomes, expert_steps = 0, {}, 0
    for i, r in enumerate(results):
        outcomes[r.outcome] = outcomes.get(r.outcome, 0) + 1
        if r.outcome == "collision" or (success_only and not r.success):
            continue
        lg = logs[i]
        n = len(lg["states"])
        times = np.arange(n) * chosen[0].sim.dt
        writer.add_episode(lg["states"], lg["actions"], lg["sources"], times, episode_id=i)
        kept += 1
        expert_steps += int(np.sum(lg["sources"] == SOURCE_EXPERT))
    if len(writer) == 0:
        raise ValueError("no collision-free episodes to write")
    path = writer.save(out)
    return {"out": str(path), "episodes": len(items), "kept": kept, "samples": len(writer),
            "expert_share": expert_steps / len(writer), "outcomes": outcomes,
            "scenarios": len(chosen), "no_cw": no_cw}
