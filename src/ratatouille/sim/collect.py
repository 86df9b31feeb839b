"""Simulated demonstrations: run the expert or the MPC/expert mix and write a dataset.

Only collision-free episodes are kept (as in the paper); ``success_only``
keeps only those that reached the goal. Seeds are fresh: each scenario's
``repeats`` episode seeds are drawn from ``numpy.random.SeedSequence([seed,
scenario index])`` and any seed the scenario file itself lists (the evaluation
episodes) is skipped, so demonstrations never replay an evaluation episode.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import fields, replace
from pathlib import Path

import numpy as np

from ratatouille.core.sources import SOURCE_EXPERT
from ratatouille.learn.dataset import DatasetWriter, merge_datasets
from ratatouille.core.state import StateConfig
from .config import SimConfig
from .drivers import ExpertDriver, MixConfig, MixDriver
from .expert import ExpertConfig
from .evaluate import _episode_key, run_parallel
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


def collection_items(scenarios: list[Scenario], repeats: int, seed: int, no_cw: bool = False, fresh: bool = True,
                     extra: list[Scenario] = ()) -> tuple[list[tuple[Scenario, int]], int]:
    """The (scenario, seed) episodes :func:`collect` runs, in its order, and how many scenarios."""
    typed = [sc for sc in scenarios if not (no_cw and sc.clockwise)]
    listed = [sc for sc in extra if not (no_cw and sc.clockwise)]
    if not typed and not listed:
        raise ValueError("no scenarios left to collect from (all clockwise with --no-cw?)")
    typed = fresh_seeds(typed, repeats, seed) if fresh else typed
    return [(sc, s) for sc in typed + listed for s in sc.seeds], len(typed) + len(listed)


def collect(driver: str | MixConfig | ExpertConfig, scenarios: list[Scenario], out: str | Path, repeats: int = 1, seed: int = 0,
            no_cw: bool = False, workers: int = 1, state_config: StateConfig = StateConfig(),
            max_horizon: int = 5, success_only: bool = False, progress_bar: bool = False,
            fresh: bool = True, extra: list[Scenario] = (), shard_dir: str | Path | None = None,
            shard_episodes: int = 100, expert: ExpertConfig | None = None) -> dict:
    """Collect demonstrations into ``out`` (the core library's ``.npz`` dataset format).

    Parameters
    ----------
    driver : {"expert", "mix"}, MixConfig or ExpertConfig
        A :class:`~ratatouille.sim.drivers.MixConfig` runs the mix with its thresholds ("mix":
        the defaults); an :class:`~ratatouille.sim.expert.ExpertConfig` runs the expert with
        those planner parameters ("expert": the frozen expert's). The normalised reward is
        always measured against the frozen expert, whichever expert collected the data.
    expert : ExpertConfig, optional
        The planner parameters of the expert that drives: alone (``"expert"``) or inside the mix,
        where it also judges when to take over. Default: the frozen expert's (or, for the
        expert alone, the ``driver``'s own ExpertConfig).
    scenarios : list of Scenario
        Scenario types; their seeds are replaced by ``repeats`` fresh ones (see module doc)
        unless ``fresh`` is False, when each listed seed is one episode.
    repeats : int
        Episodes per scenario (with ``fresh``).
    no_cw : bool
        Drop clockwise circle paths (the paper's flip-augmentation analysis).
    extra : list of Scenario
        Scenarios run at their own listed seeds, after ``scenarios`` (the generator's
        training scenes, whose seeds are already training seeds).
    shard_dir : path, optional
        Resumable collection: episodes are run ``shard_episodes`` at a time and each shard
        is written there as it finishes; a rerun skips the shards already on disk (a shard
        file is written atomically, so a killed run loses at most the shard in flight).
        ``out`` is then the merge of every shard.

    Returns
    -------
    dict
        Counts: episodes run and kept, samples, the share of expert actions,
        outcomes, and the output path.
    """
    driver = collection_driver(driver, expert)
    if repeats < 1 or shard_episodes < 1:
        raise ValueError("repeats and shard_episodes must be >= 1")
    items, n_scenarios = collection_items(scenarios, repeats, seed, no_cw, fresh, extra)
    if shard_dir is None:
        writer, stats = _run_items(driver, items, range(len(items)), workers, state_config, max_horizon,
                                   success_only, progress_bar)
        if len(writer) == 0:
            raise ValueError("no collision-free episodes to write")
        stats["out"] = str(writer.save(out))
    else:
        stats = _collect_shards(driver, items, Path(shard_dir), Path(out), shard_episodes, workers,
                                state_config, max_horizon, success_only, progress_bar)
    stats.update(scenarios=n_scenarios, no_cw=no_cw)
    return stats


def collection_driver(driver: str | MixConfig | ExpertConfig, expert: ExpertConfig | None = None):
    """The driver :func:`collect` runs: a picklable spec or driver instance for the workers.

    ``"mix"`` and a :class:`MixConfig` with the frozen expert stay specs (their shards' record
    is unchanged); any other expert goes inside a :class:`ExpertDriver` or :class:`MixDriver`.
    """
    if not isinstance(driver, (MixConfig, ExpertConfig)) and driver not in ("expert", "mix"):
        raise ValueError(f"collect needs driver 'expert', 'mix', a MixConfig or an ExpertConfig, got {driver!r}")
    if isinstance(driver, ExpertConfig):
        driver = checked_expert(driver)
        if expert is not None and checked_expert(expert) != driver:
            raise ValueError(f"two experts given: driver {driver} and expert {expert}")
        expert, driver = driver, "expert"
    if expert is not None:
        expert = checked_expert(expert)
    if driver == "expert":
        return ExpertDriver(expert) if expert is not None else driver
    if expert is None or not expert_changes(expert):
        return driver
    return MixDriver(expert, MixConfig() if driver == "mix" else driver)


def expert_from_spec(mapping: dict) -> ExpertConfig:
    """The checked :class:`ExpertConfig` of a study dataset's ``expert:`` mapping (an unknown key
    is a ValueError naming the fields, not Python's TypeError)."""
    if not isinstance(mapping, dict):
        raise ValueError(f"'expert:' must be a mapping of ExpertConfig fields, got {mapping!r}")
    names = {f.name for f in fields(ExpertConfig)}
    unknown = sorted(set(mapping) - names)
    if unknown:
        raise ValueError(f"'expert:' keys {unknown} are not ExpertConfig's fields ({', '.join(sorted(names))})")
    return checked_expert(ExpertConfig(**mapping))


def mix_from_spec(mapping: dict) -> MixConfig:
    """The :class:`MixConfig` of a study dataset's ``mix:`` mapping, or a ValueError naming what is
    wrong (an unknown key, a value that is not a finite number, thresholds MixConfig refuses)."""
    if not isinstance(mapping, dict):
        raise ValueError(f"'mix:' must be a mapping of MixConfig fields, got {mapping!r}")
    names = {f.name for f in fields(MixConfig)}
    unknown = sorted(set(mapping) - names)
    if unknown:
        raise ValueError(f"'mix:' keys {unknown} are not MixConfig's fields ({', '.join(sorted(names))})")
    bad = [f"{k}={v!r}" for k, v in mapping.items()
           if isinstance(v, bool) or not isinstance(v, (int, float)) or not np.isfinite(v)
           or (k == "release_steps" and not isinstance(v, int))]
    if bad:
        raise ValueError(f"'mix:' takes finite numbers (release_steps a whole number), got {', '.join(bad)}")
    return MixConfig(**mapping)


def checked_expert(config: ExpertConfig) -> ExpertConfig:
    """``config`` with its sampling std as a tuple (a YAML list), or a ValueError naming the field.

    Demonstrations come from these numbers, so a NaN, a negative weight or a count below one is
    refused before any episode runs (the frozen expert's own fields pass).
    """
    rules = {"bool": "true or false", "count": "a whole number >= 1", "number": "a finite number >= 0",
             "std": "two finite numbers > 0"}

    def kind(f):
        return "bool" if isinstance(f.default, bool) else "count" if isinstance(f.default, int) else \
            "number" if isinstance(f.default, float) else "std"

    bad = []
    for f in fields(ExpertConfig):
        v, k = getattr(config, f.name), kind(f)
        if k == "bool":
            ok = isinstance(v, bool)
        elif k == "count":
            ok = isinstance(v, int) and not isinstance(v, bool) and v >= 1
        elif k == "number":
            ok = isinstance(v, (int, float)) and not isinstance(v, bool) and bool(np.isfinite(v)) and v >= 0
        else:   # the (v, omega) std
            ok = (isinstance(v, (tuple, list)) and len(v) == len(f.default)
                  and all(isinstance(x, (int, float)) and not isinstance(x, bool) and np.isfinite(x) and x > 0
                          for x in v))
        if not ok:
            bad.append(f"{f.name}={v!r} ({'a finite number of metres >= 0' if f.name == 'margin0' else rules[k]})")
    if not bad:
        # Values each fine alone that still break the planner without an error: a floor above the
        # top speed (np.clip then drives flat out), a discount above 1, more elites than samples,
        # more knots than steps.
        v_max = SimConfig().v_max
        bad += [f"{what} ({why})" for ok, what, why in (
            (config.v_min < v_max, f"v_min={config.v_min!r}", f"below the robot's top speed {v_max:g} m/s"),
            (0 < config.gamma <= 1, f"gamma={config.gamma!r}", "a discount in (0, 1]"),
            (config.elites <= config.samples, f"elites={config.elites!r}", f"at most samples={config.samples}"),
            (config.knots <= config.horizon, f"knots={config.knots!r}", f"at most horizon={config.horizon}"))
            if not ok]
    if bad:
        raise ValueError(f"the expert's fields are out of range: {'; '.join(bad)}")
    return replace(config, std=tuple(config.std))


def expert_changes(config: ExpertConfig) -> dict:
    """The fields of ``config`` that differ from the frozen expert's (``ExpertConfig()``)."""
    frozen = ExpertConfig()
    return {f.name: getattr(config, f.name) for f in fields(ExpertConfig)
            if getattr(config, f.name) != getattr(frozen, f.name)}


def expert_change_text(config: ExpertConfig) -> dict[str, str]:
    """:func:`expert_changes` as short text for people (floats ``:g``), for labels and cards."""
    return {k: f"{v:g}" if isinstance(v, float) else f"{v}" for k, v in expert_changes(config).items()}


def _label(driver) -> str:
    """What collected a shard, stable across runs: "expert", "expert(margin0=0.16)", the mix's config
    (and its expert's changes)."""
    def changes(config):
        changed = expert_change_text(config)
        return f"({', '.join(f'{k}={t}' for k, t in changed.items())})" if changed else ""
    if isinstance(driver, ExpertDriver):
        return "expert" + changes(driver.config)
    if isinstance(driver, MixDriver):
        return f"{driver.mix} with expert{changes(driver.expert_config)}"
    return str(driver)


def _exact(value):
    """``value`` as JSON keeps it exactly: numbers as floats (YAML's ``1`` and ``1.0`` agree, and
    0.1600001 stays apart from 0.16, which the label's ``:g`` rounds together), tuples as lists."""
    if isinstance(value, bool) or isinstance(value, str):
        return value
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, (tuple, list)):
        return [_exact(v) for v in value]
    return str(value)


def _collector_spec(driver) -> dict:
    """What collected a shard, field by field and exactly (the label is for people; a resume
    compares this)."""
    if isinstance(driver, (ExpertDriver, MixDriver)):
        config = driver.config if isinstance(driver, ExpertDriver) else driver.expert_config
        expert = {k: _exact(v) for k, v in expert_changes(config).items()}
    else:
        expert = {}
    mix = driver.mix if isinstance(driver, MixDriver) else \
        MixConfig() if driver == "mix" else driver if isinstance(driver, MixConfig) else None
    return {"mix": None if mix is None else {f.name: _exact(getattr(mix, f.name)) for f in fields(MixConfig)},
            "expert_changes": expert}


def _items_digest(items) -> str:
    """One hash of the episodes' own keys (the expert-reference cache's: spec, seed, sim version)."""
    return hashlib.sha1("".join(_episode_key(sc, seed) for sc, seed in items).encode()).hexdigest()


def _run_items(driver, items, ids, workers, state_config, max_horizon, success_only, progress_bar):
    """Run ``items`` and add their kept episodes (ids from ``ids``) to a new writer."""
    results, logs = run_parallel(driver, items, workers, progress_bar=progress_bar, desc=f"collect {_label(driver)}",
                                 record_states=state_config)
    writer = DatasetWriter(state_config, max_horizon=max_horizon)
    kept, outcomes, expert_steps = 0, {}, 0
    for i, (r, episode_id) in enumerate(zip(results, ids)):
        outcomes[r.outcome] = outcomes.get(r.outcome, 0) + 1
        if r.outcome == "collision" or (success_only and not r.success):
            continue
        lg = logs[i]
        n = len(lg["states"])
        times = np.arange(n) * items[i][0].sim.dt
        writer.add_episode(lg["states"], lg["actions"], lg["sources"], times, episode_id=int(episode_id))
        kept += 1
        expert_steps += int(np.sum(lg["sources"] == SOURCE_EXPERT))
    return writer, {"episodes": len(items), "kept": kept, "samples": len(writer),
                    "expert_steps": expert_steps, "outcomes": outcomes,
                    "expert_share": expert_steps / max(len(writer), 1)}


def _collect_shards(driver, items, shard_dir: Path, out: Path, shard_episodes, workers, state_config,
                    max_horizon, success_only, progress_bar) -> dict:
    from tqdm import tqdm

    shard_dir.mkdir(parents=True, exist_ok=True)
    starts = list(range(0, len(items), shard_episodes))
    bar = tqdm(total=len(items), desc=f"collect {_label(driver)} (resumable)", disable=not progress_bar)
    totals = {"episodes": 0, "kept": 0, "samples": 0, "expert_steps": 0, "outcomes": {}}
    files = []
    for start in starts:
        ids = range(start, min(start + shard_episodes, len(items)))
        # Named by the items they hold, so growing the collection (more scenes) never mistakes
        # an old, shorter last shard for a complete one.
        stem = f"shard_{ids.start:06d}_{ids.stop:06d}"
        data_file, stats_file = shard_dir / f"{stem}.npz", shard_dir / f"{stem}.json"
        # Each shard records what collected it and which episodes, so a resumed collection with
        # another driver, expert or episode list is refused instead of merged (shards written
        # before this record existed carry none and are taken as they are).
        record = {"collector": _label(driver), "collector_spec": _collector_spec(driver),
                  "items": _items_digest([items[i] for i in ids]),
                  "success_only": success_only, "max_horizon": max_horizon}
        if stats_file.exists():  # written after its data file: the shard is complete
            stats = json.loads(stats_file.read_text())
            old = {k: stats[k] for k in record if k in stats}
            if old and old != {k: record[k] for k in old}:
                raise ValueError(f"{stats_file} was collected with {old}, not {record}: remove {shard_dir} "
                                 "or collect into another directory")
        else:
            writer, stats = _run_items(driver, [items[i] for i in ids], ids, workers, state_config,
                                       max_horizon, success_only, False)
            stats.update(record)
            stats["file"] = str(writer.save(data_file)) if len(writer) else None
            tmp = stats_file.with_name(stats_file.name + ".tmp")
            tmp.write_text(json.dumps(stats))
            tmp.replace(stats_file)
        if stats.get("file"):
            files.append(data_file)
        for key in ("episodes", "kept", "samples", "expert_steps"):
            totals[key] += stats[key]
        for o, c in stats["outcomes"].items():
            totals["outcomes"][o] = totals["outcomes"].get(o, 0) + c
        bar.update(len(ids))
        bar.set_postfix(samples=totals["samples"])
    bar.close()
    if not files:
        raise ValueError("no collision-free episodes to write")
    totals["out"] = str(merge_datasets(files, out))
    totals["shards"] = len(starts)
    totals["expert_share"] = totals["expert_steps"] / max(totals["samples"], 1)
    return totals
