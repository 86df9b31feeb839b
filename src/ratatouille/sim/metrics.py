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

Intervals (:func:`bootstrap_intervals`): the mean and a 95 % percentile bootstrap interval of
SR, CPM, NT, reward and normalised reward, resampling whole episodes (2,000 resamples from a
fixed seed, so deterministic) and recomputing each metric as above on every resample.
:func:`paired_difference` does the same for B - A on the same episodes, resampled jointly.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import asdict, dataclass, field, fields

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
    shield: dict = field(default_factory=dict)   # what the safety shield did: action -> steps (shielded runs)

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


def result_from_world(world, invalid_actions: int = 0, shield: dict | None = None) -> EpisodeResult:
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
        invalid_actions=int(invalid_actions), shield=dict(shield or {}))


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
        **_shield_summary(results),
    }


def _shield_summary(results: list[EpisodeResult]) -> dict:
    """Share of steps on which the safety shield changed the chunk, by action (shielded runs only)."""
    counts: Counter = Counter()
    for r in results:
        counts.update(r.shield)
    steps = sum(counts.values())
    if not steps:
        return {}
    return {"shield_intervention_rate": (steps - counts.get("kept", 0)) / steps,
            "shield_actions": {k: counts[k] / steps for k in sorted(counts)}}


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


# ---------------------------------------------------------------- intervals
#: The metrics that get a bootstrap interval (keys of :func:`summarize`).
CI_METRICS = ("success_rate", "collisions_per_meter", "navigation_time", "reward", "normalized_reward")
CI_LEVEL = 0.95
CI_RESAMPLES = 2000
CI_SEED = 0


def ci_method(resamples: int = CI_RESAMPLES, seed: int = CI_SEED, level: float = CI_LEVEL) -> dict:
    """How the intervals were made (stored beside them in the JSON)."""
    return {"kind": "percentile bootstrap over episodes", "level": level, "resamples": int(resamples),
            "seed": int(seed)}


def _arrays(results: list[EpisodeResult], reference: dict | None) -> dict:
    ref = np.array([reference.get(r.key, np.nan) if reference else np.nan for r in results], dtype=np.float64)
    paired = np.isfinite(ref)
    return {"success": np.array([r.success for r in results], dtype=np.float64),
            "collision": np.array([r.outcome == "collision" for r in results], dtype=np.float64),
            "distance": np.array([r.distance for r in results], dtype=np.float64),
            "time": np.array([r.time for r in results], dtype=np.float64),
            "reward": np.array([r.reward for r in results], dtype=np.float64),
            "paired": paired.astype(np.float64), "own_paired": np.where(paired, [r.reward for r in results], 0.0),
            "ref": np.where(paired, ref, 0.0)}


def _resampled_metrics(a: dict, idx: np.ndarray) -> dict:
    """Every CI metric recomputed on each row of episode indices ``idx`` (B, n); NaN where undefined.

    The definitions are those of :func:`summarize`: ratio metrics (CPM, the normalised reward) are
    recomputed as ratios of the resampled sums, NT over the resample's successful episodes only.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        n = idx.shape[1]
        succ = a["success"][idx].sum(1)
        coll = a["collision"][idx].sum(1)
        dist = a["distance"][idx].sum(1)
        cpm = np.where(dist > 0, coll / dist, np.where(coll == 0, 0.0, np.nan))
        nt = np.where(succ > 0, (a["time"] * a["success"])[idx].sum(1) / succ, np.nan)
        npair = a["paired"][idx].sum(1)
        own, ref = a["own_paired"][idx].sum(1), a["ref"][idx].sum(1)
        # mean(own) / mean(ref) over the paired episodes of the resample; undefined unless ref's mean > 0
        norm = np.where((npair > 0) & (ref > 0), own / ref, np.nan)
        return {"success_rate": succ / n, "collisions_per_meter": cpm, "navigation_time": nt,
                "reward": a["reward"][idx].sum(1) / n, "normalized_reward": norm}


def _resample_indices(n: int, resamples: int, seed: int) -> np.ndarray:
    if resamples < 1:
        raise ValueError("resamples must be >= 1")
    return np.random.default_rng(seed).integers(0, n, size=(resamples, n))


def _percentile(values: np.ndarray, level: float) -> tuple[float, float] | None:
    v = values[np.isfinite(values)]
    if len(v) == 0:
        return None
    lo, hi = np.percentile(v, [50 * (1 - level), 50 * (1 + level)])
    return float(lo), float(hi)


def bootstrap_intervals(results: list[EpisodeResult], reference: dict | None = None,
                        resamples: int = CI_RESAMPLES, seed: int = CI_SEED, level: float = CI_LEVEL) -> dict:
    """The mean and a bootstrap interval of SR, CPM, NT, reward and normalised reward.

    Episodes are resampled with replacement (``resamples`` times, from
    ``numpy.random.default_rng(seed)``, so the interval is deterministic) and
    every metric is recomputed on each resample as :func:`summarize` defines it;
    the interval is the percentile interval of those values at ``level``.
    Resamples on which a metric is undefined (NT without a success) are left out.

    Returns
    -------
    dict
        metric -> ``{"mean": m, "low": lo, "high": hi}``; ``mean`` is :func:`summarize`'s
        value, and all three are None where the metric is undefined.
    """
    if not results:
        raise ValueError("no episode results to summarise")
    base = summarize(results, reference)
    boot = _resampled_metrics(_arrays(results, reference), _resample_indices(len(results), resamples, seed))
    out = {}
    for k in CI_METRICS:
        iv = _percentile(boot[k], level) if base[k] is not None else None
        out[k] = {"mean": base[k], "low": iv[0] if iv else None, "high": iv[1] if iv else None}
    return out


def mean_of_runs_intervals(runs: list[tuple[list[EpisodeResult], dict | None]], resamples: int = CI_RESAMPLES,
                           seed: int = CI_SEED, level: float = CI_LEVEL) -> dict:
    """The mean over runs (e.g. training seeds) of each CI metric, with a bootstrap interval.

    All runs must be on the same episodes; episodes are resampled jointly (one index draw for
    every run), each run's metric recomputed, and the runs' values averaged, so the interval is
    the episode-sampling uncertainty of the seed mean (not the seed-to-seed spread).
    ``runs`` holds (results, reference) pairs; same return form as :func:`bootstrap_intervals`.
    """
    if not runs:
        raise ValueError("no runs")
    first = runs[0][0]
    for rs, _ in runs[1:]:
        check_same_episodes(first, rs)
    aligned = [([{r.key: r for r in rs}[k.key] for k in first], ref) for rs, ref in runs]
    idx = _resample_indices(len(first), resamples, seed)
    means = [summarize(rs, ref) for rs, ref in aligned]
    boots = [_resampled_metrics(_arrays(rs, ref), idx) for rs, ref in aligned]
    out = {}
    for k in CI_METRICS:
        if any(m[k] is None for m in means):
            out[k] = {"mean": None, "low": None, "high": None}
            continue
        iv = _percentile(np.mean([b[k] for b in boots], axis=0), level)
        out[k] = {"mean": float(np.mean([m[k] for m in means])), "low": iv[0] if iv else None,
                  "high": iv[1] if iv else None}
    return out


def paired_difference(a: list[EpisodeResult], b: list[EpisodeResult], reference_a: dict | None = None,
                      reference_b: dict | None = None, resamples: int = CI_RESAMPLES, seed: int = CI_SEED,
                      level: float = CI_LEVEL) -> dict:
    """B - A for every CI metric, with a paired bootstrap interval (episodes resampled jointly).

    ``a`` and ``b`` must hold the same episodes (``EpisodeResult.key``), each once; ``b`` is matched
    to ``a``'s order. Raises ValueError when the episode sets differ.

    Returns
    -------
    dict
        metric -> ``{"a", "b", "diff", "low", "high", "excludes_zero"}``; ``diff`` is
        ``summarize(b) - summarize(a)`` (None where either is undefined).
    """
    check_same_episodes(a, b)
    by_key = {r.key: r for r in b}
    b = [by_key[r.key] for r in a]
    sa, sb = summarize(a, reference_a), summarize(b, reference_b)
    idx = _resample_indices(len(a), resamples, seed)
    ba = _resampled_metrics(_arrays(a, reference_a), idx)
    bb = _resampled_metrics(_arrays(b, reference_b), idx)
    out = {}
    for k in CI_METRICS:
        diff = None if sa[k] is None or sb[k] is None else float(sb[k] - sa[k])
        iv = _percentile(bb[k] - ba[k], level) if diff is not None else None
        out[k] = {"a": sa[k], "b": sb[k], "diff": diff, "low": iv[0] if iv else None,
                  "high": iv[1] if iv else None,
                  "excludes_zero": None if iv is None else bool(iv[0] > 0 or iv[1] < 0)}
    return out


def check_same_episodes(a: list[EpisodeResult], b: list[EpisodeResult]) -> None:
    """Raise ValueError unless ``a`` and ``b`` hold the same episodes (scenario|seed), each once."""
    for name, rs in (("A", a), ("B", b)):
        if not rs:
            raise ValueError(f"{name} has no episodes")
        dup = sorted(k for k, c in Counter(r.key for r in rs).items() if c > 1)
        if dup:
            raise ValueError(f"{name} holds episode(s) more than once: {', '.join(dup[:5])}")
    ka, kb = {r.key for r in a}, {r.key for r in b}
    if ka != kb:
        only_a, only_b = sorted(ka - kb), sorted(kb - ka)
        raise ValueError(f"the two runs are not on the same episodes: {len(only_a)} only in A "
                         f"({', '.join(only_a[:3])}{', ...' if len(only_a) > 3 else ''}), {len(only_b)} only in B "
                         f"({', '.join(only_b[:3])}{', ...' if len(only_b) > 3 else ''}); a paired comparison "
                         "needs the same scenario|seed keys in both")


def results_from_records(records: list[dict]) -> tuple[list[EpisodeResult], dict | None]:
    """EpisodeResults (and the expert reference, if recorded) from the ``episodes`` of an eval JSON.

    Keys that are not EpisodeResult fields are ignored, except ``expert_reward`` (written by
    ``ratatouille eval --json``), which becomes the reference: key -> the expert's return;
    None when no record carries one.
    """
    names = {f.name for f in fields(EpisodeResult)}
    results, reference = [], {}
    for d in records:
        kw = {k: v for k, v in d.items() if k in names}
        if kw.get("min_clearance", 0.0) is None:
            kw["min_clearance"] = float("inf")
        r = EpisodeResult(**kw)
        results.append(r)
        if d.get("expert_reward") is not None:
            reference[r.key] = float(d["expert_reward"])
    return results, (reference or None)


def _spec_for(v: float) -> str:
    """The number format :func:`format_table` would use for ``v``."""
    return "{:.4f}" if abs(v) < 0.1 and v != 0 else "{:.3f}" if abs(v) < 10 else "{:.1f}"


def fmt_interval(iv: dict | None, fmt: str | None = None) -> str:
    """``0.731 [0.648, 0.815]`` from a :func:`bootstrap_intervals` entry ("-" when undefined).

    The three numbers share one format: ``fmt`` (e.g. ``"{:.3f}"``), or the table's format for the
    largest of them in magnitude.
    """
    if iv is None or iv.get("mean") is None:
        return "-"
    vals = [iv["mean"]] + ([iv["low"], iv["high"]] if iv.get("low") is not None else [])
    if fmt is None:
        fmt = _spec_for(max(abs(v) for v in vals))
    if len(vals) == 1:
        return fmt.format(vals[0])
    return f"{fmt.format(vals[0])} [{fmt.format(vals[1])}, {fmt.format(vals[2])}]"


_CI_HEAD = ("SR", "CPM", "NT", "reward", "norm")


def format_ci_table(rows: dict, title: str) -> str:
    """A fixed-width table of means and intervals (name -> :func:`bootstrap_intervals` dict)."""
    cells = {name: [fmt_interval(ci.get(k)) for k in CI_METRICS] for name, ci in rows.items()}
    width = max([len(title)] + [len(k) for k in rows]) + 2
    col = max([len(h) for h in _CI_HEAD] + [len(c) for cs in cells.values() for c in cs]) + 2
    lines = [title.ljust(width) + "".join(h.rjust(col) for h in _CI_HEAD)]
    for name, cs in cells.items():
        lines.append(name.ljust(width) + "".join(c.rjust(col) for c in cs))
    return "\n".join(lines)
