"""Episode runner: lock-step episodes inside a worker, worker processes across them.

Within a worker all its episodes advance together one step at a time, so a
learned policy answers them in one batched network call per step. With
``workers > 1`` the episodes are dealt round-robin to worker processes (each
with one torch thread); results come back in the original order, so the
output never depends on the number of workers. Workers are forked where the
platform allows it (no ``if __name__ == "__main__"`` guard needed in callers,
and no second torch import), else spawned.
"""

from __future__ import annotations

import fcntl
import hashlib
import json
import multiprocessing as mp
import os
import platform
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Callable

import numpy as np

from .drivers import make_driver
from .metrics import EpisodeResult, result_from_world, summarize, summarize_by
from .scenarios import Scenario, episodes, load_scenario_set, load_scenarios
from .world import World

# Bump when the simulator, reward or expert change behaviour: cached expert references are keyed by it.
SIM_VERSION = "sim-2"


def run_episodes(driver_spec, items: list[tuple[Scenario, int]], keep_logs: set[int] = frozenset(),
                 progress: Callable[[int], None] | None = None,
                 record_states=None) -> tuple[list[EpisodeResult], dict]:
    """Run ``items`` (scenario, seed) in lock-step in this process.

    ``record_states`` (a :class:`~ratatouille.core.state.StateConfig`) keeps every
    step's policy state and action for every episode (for ``collect``); they
    come back in ``logs`` under ``"states"`` and ``"actions"``.

    Returns
    -------
    results : list of EpisodeResult, in ``items`` order
    logs : dict
        index -> the world's :class:`~ratatouille.sim.world.EpisodeLog` plus
        path points, for the indices in ``keep_logs`` (for pictures).
    """
    driver = make_driver(driver_spec)
    worlds = [World(sc, seed) for sc, seed in items]
    invalid = [0] * len(worlds)
    info: list[dict] = [{} for _ in worlds]
    for w in worlds:
        driver.start(w)
    active = list(range(len(worlds)))
    while active:
        if record_states is not None:
            for i in active:
                worlds[i].log.states.append(worlds[i].state(record_states))
        decisions = driver.act_batch([worlds[i] for i in active])
        still = []
        for i, d in zip(active, decisions):
            w = worlds[i]
            step = w.step(d.action)
            invalid[i] += step.invalid_action
            w.log.sources.append(d.source)
            if i in keep_logs:
                w.log.chunks.append(None if d.chunk is None else d.chunk.copy())
            if step.done:
                info[i] = driver.episode_info(w)
                driver.finish(w)
                if progress:
                    progress(1)
            else:
                still.append(i)
        active = still
    results = [result_from_world(w, invalid[i], info[i].get("shield")) for i, w in enumerate(worlds)]
    logs = {i: {"log": worlds[i].log, "path": worlds[i].path.points, "scenario": worlds[i].scenario.name,
                "seed": worlds[i].seed, "outcome": worlds[i].outcome,
                "robot_radius": worlds[i].cfg.robot_radius, "human_radius": worlds[i].cfg.human_radius,
                "dt": worlds[i].cfg.dt,
                "dynamic": worlds[i].dynamic, "aggressive": worlds[i].aggressive}
            for i in keep_logs if i < len(worlds)}
    if record_states is not None:
        for i, w in enumerate(worlds):
            logs.setdefault(i, {}).update(states=w.log.states, actions=np.array(w.log.actions),
                                          sources=np.array(w.log.sources), outcome=w.outcome)
    return results, logs


def _worker(args):
    driver_spec, items, keep, queue, record_states = args
    import torch

    torch.set_num_threads(1)
    prog = (lambda n: queue.put(n)) if queue is not None else None
    return run_episodes(driver_spec, items, keep, prog, record_states)


def run_parallel(driver_spec, items: list[tuple[Scenario, int]], workers: int = 1,
                 keep_logs: set[int] = frozenset(), progress_bar: bool = False,
                 desc: str = "episodes", record_states=None) -> tuple[list[EpisodeResult], dict]:
    """:func:`run_episodes` over ``workers`` processes (1 = this process)."""
    from tqdm import tqdm

    bar = tqdm(total=len(items), desc=desc, disable=not progress_bar, leave=False)
    try:
        if workers <= 1 or len(items) <= 1:
            return run_episodes(driver_spec, items, set(keep_logs), bar.update, record_states)
        workers = min(workers, len(items))
        ctx = mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn")
        with ctx.Manager() as manager, ProcessPoolExecutor(workers, mp_context=ctx) as pool:
            queue = manager.Queue()
            shards = [list(range(k, len(items), workers)) for k in range(workers)]
            futs = [pool.submit(_worker, (driver_spec, [items[i] for i in sh],
                                          {j for j, i in enumerate(sh) if i in keep_logs}, queue,
                                          record_states))
                    for sh in shards]
            done = 0
            while done < len(items):
                if all(f.done() for f in futs) and queue.empty():
                    break
                try:
                    done += queue.get(timeout=0.2)
                    bar.update(1)
                except Exception:  # queue.Empty: poll again (and notice a crashed worker)
                    pass
            results: list = [None] * len(items)
            logs = {}
            for sh, f in zip(shards, futs):
                res, lg = f.result()
                for j, i in enumerate(sh):
                    results[i] = res[j]
                    if j in lg:
                        logs[i] = lg[j]
            return results, logs
    finally:
        bar.close()


# ------------------------------------------------------------------ expert reference
def _episode_key(sc: Scenario, seed: int) -> str:
    # The scenario's own spec (walkers and start offset included when set), so two scenarios that
    # differ in any of it never share a cached return.
    spec = {"v": SIM_VERSION, **sc.spec(), "seed": seed}
    return hashlib.sha1(json.dumps(spec, sort_keys=True, default=str).encode()).hexdigest()


def cache_dir() -> Path:
    """Where expert references are cached (``$RATATOUILLE_CACHE`` or ``~/.cache/ratatouille``)."""
    return Path(os.environ.get("RATATOUILLE_CACHE", Path.home() / ".cache" / "ratatouille"))


#: The modules whose code decides an expert episode's return: a change to any of them makes
#: every cached return stale.
_REFERENCE_MODULES = ("ratatouille.core.geometry", "ratatouille.core.paths", "ratatouille.core.state",
                      "ratatouille.sim.config", "ratatouille.sim.drivers", "ratatouille.sim.expert",
                      "ratatouille.sim.metrics", "ratatouille.sim.mpc", "ratatouille.sim.reward",
                      "ratatouille.sim.rollout", "ratatouille.sim.scenarios", "ratatouille.sim.world")


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _cpu_features() -> str:
    """The SIMD features numpy dispatches its kernels on here, space-separated: machines with one
    ``model name`` (these VMs print a generic "AMD EPYC") may differ in them, and so in a CEM
    expert's last bits. Falls back to the kernel's ``flags`` line where numpy does not say."""
    try:
        from numpy.core._multiarray_umath import __cpu_features__ as features
        return " ".join(sorted(name for name, on in features.items() if on))
    except ImportError:
        pass
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return " ".join(sorted(line.split(":", 1)[1].split()))
    except OSError:
        pass
    return "unknown"


def reference_fingerprint() -> dict:
    """Everything that changes an expert return besides the episode itself.

    The simulator's code, the numeric libraries' versions and the CPU (its model name and the
    SIMD features numpy uses on it): the same episode
    gives bit-identical returns on every run of one machine and with any number of workers, but
    not across CPUs (vectorised maths differs in the last bits, and a CEM expert amplifies that).
    A cache made elsewhere is rebuilt here rather than compared.
    """
    import importlib

    code = hashlib.sha256()
    for name in _REFERENCE_MODULES:
        code.update(Path(importlib.import_module(name).__file__).read_bytes())
    import pyrvo

    return {"sim_version": SIM_VERSION, "code_sha256": code.hexdigest(), "python": platform.python_version(),
            "numpy": np.__version__, "pyrvo": getattr(pyrvo, "__version__", _dist_version("pyrvo")),
            "machine": platform.machine(), "cpu": _cpu_model(), "cpu_features": _cpu_features()}


def _dist_version(name: str) -> str:
    from importlib.metadata import PackageNotFoundError, version
    try:
        return version(name)
    except PackageNotFoundError:
        return "unknown"


def expert_reference(scenarios: list[Scenario], workers: int = 1, use_cache: bool = True,
                     progress_bar: bool = False) -> dict:
    """The expert's return on every episode of ``scenarios``: ``EpisodeResult.key`` -> return.

    Returns are cached on disk by a hash of each episode's full specification, under the
    :func:`reference_fingerprint` of this code on this machine; a cache with another
    fingerprint is stale and rebuilt, so only new episodes are simulated. A section written
    before fingerprints named the CPU's features is taken over only after a few of its episodes
    re-simulate bit-identically here (:func:`_adopt_unfeatured_section`).
    """
    cache = _read_cache() if use_cache else {}
    items = episodes(scenarios)
    missing = [(sc, seed) for sc, seed in items if _episode_key(sc, seed) not in cache]
    if missing and use_cache:
        cache.update(_adopt_unfeatured_section(missing, workers))
        missing = [(sc, seed) for sc, seed in items if _episode_key(sc, seed) not in cache]
    if missing:
        res, _ = run_parallel("expert", missing, workers, progress_bar=progress_bar, desc="expert reference")
        new = {_episode_key(sc, seed): r.reward for (sc, seed), r in zip(missing, res)}
        cache.update(new)
        if use_cache:
            _write_cache(new)
    return {f"{sc.name}|{seed}": cache[_episode_key(sc, seed)] for sc, seed in items}


#: Episodes re-simulated before a section without ``cpu_features`` is taken as this machine's.
_ADOPTION_CHECKS = 2


def _adopt_unfeatured_section(items: list[tuple[Scenario, int]], workers: int) -> dict:
    """The returns of a section made by this code on a CPU of this model name before fingerprints
    recorded the CPU's features, if the first :data:`_ADOPTION_CHECKS` of ``items`` it holds give
    bit-identical returns here; they are then written under this machine's fingerprint. {} when
    no such section passes (one that fails is left as it is: it may be another machine's)."""
    fp = reference_fingerprint()
    for sec in _read_sections():
        old = sec["fingerprint"]
        if "cpu_features" in old or not _same_code(old, fp) or \
                (old.get("cpu"), old.get("machine")) != (fp["cpu"], fp["machine"]):
            continue
        held = [(sc, seed) for sc, seed in items if _episode_key(sc, seed) in sec["returns"]][:_ADOPTION_CHECKS]
        if not held:
            continue
        res, _ = run_parallel("expert", held, workers)
        if all(r.reward == sec["returns"][_episode_key(sc, seed)] for (sc, seed), r in zip(held, res)):
            _write_cache(dict(sec["returns"]))
            return dict(sec["returns"])
    return {}


def _cache_path() -> Path:
    return cache_dir() / "expert_reference.json"


#: The fingerprint's fields that name the machine, not the code: a cache made under the same code
#: and libraries on another CPU is kept beside this CPU's (a study that resumes on another machine
#: finds its own returns again), never used here (one without ``cpu_features``, from before they
#: were recorded, is adopted by a machine of its model name that reproduces it).
_MACHINE_FIELDS = ("cpu", "cpu_features", "machine")


def _same_code(a: dict, b: dict) -> bool:
    strip = lambda fp: {k: v for k, v in fp.items() if k not in _MACHINE_FIELDS}  # noqa: E731
    return strip(a) == strip(b)


def _read_sections() -> list[dict]:
    """The cache file's sections, ``{"fingerprint": ..., "returns": ...}`` each ([] when missing or
    corrupt). A file of one section (``{"fingerprint", "returns"}``: the format before sections)
    reads as that section."""
    path = _cache_path()
    try:
        doc = json.loads(path.read_text()) if path.exists() else {}
    except (OSError, ValueError):
        return []  # a corrupt cache is rebuilt, never trusted
    if not isinstance(doc, dict):
        return []
    sections = [doc] if "fingerprint" in doc else doc.get("caches", [])
    if not isinstance(sections, list):
        return []
    return [sec for sec in sections if isinstance(sec, dict) and isinstance(sec.get("fingerprint"), dict)
            and isinstance(sec.get("returns"), dict)]


def _read_cache() -> dict:
    """The cached returns made under this fingerprint ({} when missing, corrupt or stale)."""
    fp = reference_fingerprint()
    for sec in _read_sections():
        if sec["fingerprint"] == fp:
            return dict(sec["returns"])
    return {}  # made by other code, libraries or another CPU: rebuilt, never compared


def _write_cache(new: dict) -> None:
    """Add ``new`` to this fingerprint's section; keep other CPUs' sections of the same code and
    libraries, drop every section made by other code (stale on every machine). Writers take a lock
    on a file beside the cache (two study runs scored at once would otherwise lose each other's
    new returns between read and replace); readers need none, the replace is atomic."""
    path = _cache_path()
    fp = reference_fingerprint()
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path.with_name(f"{path.name}.lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        sections = _read_sections()
        mine = next((sec["returns"] for sec in sections if sec["fingerprint"] == fp), {})
        kept = [sec for sec in sections if sec["fingerprint"] != fp and _same_code(sec["fingerprint"], fp)]
        kept.append({"fingerprint": fp, "returns": {**mine, **new}})
        kept.sort(key=lambda sec: json.dumps(sec["fingerprint"], sort_keys=True))
        tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
        tmp.write_text(json.dumps({"caches": kept}, indent=1, sort_keys=True))
        tmp.replace(path)  # atomic: concurrent readers see the old or the new file


def store_reference(items: list[tuple[Scenario, int]], results: list[EpisodeResult]) -> None:
    """Cache the returns of an expert run (``eval --driver expert``) as the reference."""
    _write_cache({_episode_key(sc, seed): r.reward for (sc, seed), r in zip(items, results)})


# ------------------------------------------------------------------ top level
def evaluate(driver_spec, scenarios: list[Scenario] | str | Path, workers: int = 1,
             reference: dict | None = None, keep_logs: set[int] = frozenset(),
             progress_bar: bool = False) -> dict:
    """Run every episode of ``scenarios`` with a driver and summarise.

    Returns
    -------
    dict
        ``overall``, ``per_group`` and ``per_scenario`` summaries (see
        :func:`~ratatouille.sim.metrics.summarize`), ``episodes`` (one dict per
        episode) and ``logs`` (for :mod:`.plots`).
    """
    if not isinstance(scenarios, list):
        scenarios = load_scenarios(scenarios)
    items = episodes(scenarios)
    results, logs = run_parallel(driver_spec, items, workers, keep_logs, progress_bar)
    return {
        "overall": summarize(results, reference),
        "per_group": summarize_by(results, "group", reference),
        "per_scenario": summarize_by(results, "scenario", reference),
        "episodes": [r.to_dict() for r in results],
        "results": results,
        "logs": logs,
    }


def closed_loop_score(policy, scenarios: list[Scenario] | str | Path = "validation",
                      episodes_per_scenario: int | None = None, workers: int = 1,
                      reference: dict | None = None) -> dict:
    """Closed-loop metrics of a policy, e.g. the trainer's "best checkpoint" criterion.

    Parameters
    ----------
    policy : policy object or checkpoint path
        Anything :class:`~ratatouille.sim.drivers.PolicyDriver` accepts (with
        ``workers > 1`` it must pickle; a checkpoint path always does).
    scenarios : list of Scenario, or a scenario file / shipped suite name
        Default: the shipped ``validation`` suite (seeds differ from suite27's).
    episodes_per_scenario : int, optional
        Use only the first this-many seeds of each scenario.
    workers : int
    reference : dict, optional
        Expert returns per episode; computed (and cached) when omitted.

    Returns
    -------
    dict
        ``success_rate``, ``collisions_per_meter``, ``navigation_time``,
        ``reward``, ``normalized_reward`` (plus the other overall metrics).
    """
    if not isinstance(scenarios, list):
        scenarios = load_scenario_set(str(scenarios))
    if episodes_per_scenario is not None:
        scenarios = [sc.with_seeds(sc.seeds[:episodes_per_scenario]) for sc in scenarios]
    if reference is None:
        reference = expert_reference(scenarios, workers)
    return evaluate(policy, scenarios, workers, reference)["overall"]


def make_closed_loop_evaluator(scenarios: list[Scenario] | str | Path = "validation",
                               episodes_per_scenario: int | None = None, workers: int = 1):
    """A ``policy -> dict`` scorer for the trainer's ``best_metric = "closed_loop"``.

    The expert reference is computed (or read from the cache) once, here. The
    returned dict holds only numbers: the metrics of :func:`closed_loop_score`
    (NaN where undefined) and ``score`` = the normalised reward (the paper's
    primary simulation metric), or the raw reward if there is no usable reference.
    """
    if not isinstance(scenarios, list):
        scenarios = load_scenario_set(str(scenarios))
    if episodes_per_scenario is not None:
        scenarios = [sc.with_seeds(sc.seeds[:episodes_per_scenario]) for sc in scenarios]
    reference = expert_reference(scenarios, workers)

    def evaluator(policy) -> dict:
        m = closed_loop_score(policy, scenarios, None, workers, reference)
        keys = ("success_rate", "collisions_per_meter", "navigation_time", "reward", "normalized_reward")
        out = {k: float("nan") if m[k] is None else float(m[k]) for k in keys}
        out["score"] = m["normalized_reward"] if m["normalized_reward"] is not None else m["reward"]
        return out

    return evaluator
