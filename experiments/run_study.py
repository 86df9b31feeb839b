"""Run the sim-to-sim study of experiments/study.yaml, resuming where it stopped.

For every dataset a run needs (in run order): collect it with the simulator's
data-collection mix unless ``runs/study/data/<name>.npz`` exists. For every run:
train with ``ratatouille train`` (which itself resumes from ``last.pt``), then
evaluate the exported policy on the evaluation suite and write
``experiments/results/<run>.json``. A run whose result file exists is skipped, so
the study can span several sittings; ``--commit`` commits each result as it
lands. Expert references (for the normalised reward) are cached in
``experiments/cache``, one section per machine fingerprint (CPU model and SIMD features), so every
sitting on one kind of CPU normalises against the same numbers (the expert differs in its last
bits across CPUs; a result records the fingerprint of the machine that scored it).

    python experiments/run_study.py [--only NAME ...] [--max-runs N] [--workers 2] [--commit]
    python experiments/run_study.py --list
    python experiments/run_study.py --study v2 [--parallel 2] ...   # experiments/study_v2.yaml

Version 2 (``study_v2.yaml``): datasets may add the generator's training scenes and are
collected resumably by shards, or are whole-episode subsets of another dataset; up to
``--parallel`` runs train at once (one torch thread each: one per core); every run is scored
on each evaluation set by ``ratatouille eval --json`` (intervals, per-episode rows for paired
comparisons), and its result file holds those figures beside the training summary.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
STUDY = ROOT / "experiments" / "study.yaml"
RESULTS = ROOT / "experiments" / "results"
WORK = ROOT / "runs" / "study"
os.environ.setdefault("RATATOUILLE_CACHE", str(ROOT / "experiments" / "cache"))


def study_path(name: str) -> Path:
    """``v2`` -> experiments/study_v2.yaml; a path stays a path; default the first study."""
    if name in ("", "v1"):
        return STUDY
    if name.startswith("v") and name[1:].isdigit():
        return ROOT / "experiments" / f"study_{name}.yaml"
    return Path(name)


def load_study(path: Path = STUDY) -> dict:
    global RESULTS, WORK
    study = yaml.safe_load(path.read_text())
    if study.get("version", 1) >= 2:
        RESULTS, WORK = ROOT / study["results"], ROOT / study["work"]
    names = [r["name"] for r in study["runs"]]
    if len(set(names)) != len(names):
        raise ValueError(f"{path}: run names must be unique")
    for r in study["runs"]:
        if r["data"] not in study["datasets"]:
            raise ValueError(f"{path}: run {r['name']} uses unknown dataset {r['data']!r}")
    return study


def dataset_path(name: str) -> Path:
    return WORK / "data" / f"{name}.npz"


def collection_args(spec: dict) -> dict:
    """:func:`ratatouille.sim.collect.collect`'s driver, expert and episodes for a collected
    dataset's spec (the one reader of it: the study collects with these, experiments/mix_share.py
    pilots them). ``mix:`` gives the mix its own thresholds, ``expert:`` the expert (alone or the
    mix's) its own planner parameters; both are checked (a ValueError)."""
    from ratatouille.sim.collect import expert_from_spec, mix_from_spec
    from ratatouille.sim.scenarios import load_scenarios

    extra = []
    if spec.get("generated_train"):
        from ratatouille.sim.generator import generate
        extra = generate("train", spec["generated_train"], first=spec.get("generated_first", 0))
    driver = spec["driver"]
    if spec.get("mix") and driver != "mix":
        raise ValueError(f"'mix:' thresholds are for driver: mix, this dataset's driver is {driver!r}")
    if driver == "mix" and spec.get("mix"):
        driver = mix_from_spec(spec["mix"])
    return {"driver": driver, "expert": expert_from_spec(spec["expert"]) if spec.get("expert") else None,
            "scenarios": load_scenarios(spec["scenarios"]), "repeats": spec["repeats"], "seed": spec["seed"],
            "no_cw": spec.get("no_cw", False), "extra": extra}


def read_data_record(name: str) -> dict | None:
    """results/data_<name>.json (None when the dataset was never collected). An unreadable record
    is a ValueError: the study's runs trained on what it describes, so it is never overwritten."""
    record = RESULTS / f"data_{name}.json"
    if not record.exists():
        return None
    try:
        doc = json.loads(record.read_text())
    except ValueError as e:
        raise ValueError(f"dataset {name}: {record} is unreadable ({e}); restore it from git") from None
    if not isinstance(doc, dict):
        raise ValueError(f"dataset {name}: {record} is not a JSON object; restore it from git")
    return doc


def dataset_sha256(path: Path) -> str:
    """SHA-256 of a dataset's arrays (names, dtypes, shapes and bytes, in name order): two
    collections with this digest hold the same samples. The .npz's own bytes are not hashed: its
    zip entries carry the time they were written."""
    import numpy as np

    digest = hashlib.sha256()
    with np.load(path, allow_pickle=False) as npz:
        for key in sorted(npz.files):
            arr = np.ascontiguousarray(npz[key])
            digest.update(f"{key}|{arr.dtype.str}|{arr.shape}|".encode())
            digest.update(arr.tobytes())
    return digest.hexdigest()


def ensure_dataset(name: str, spec: dict, workers: int, commit: bool) -> Path:
    """Collect dataset ``name`` unless it is on disk; its statistics go to results/data_<name>.json.

    The record is checked before anything is collected: a dataset whose spec changed since its
    record was written is refused (collecting it again would file new data under the old spec)."""
    from ratatouille.sim.collect import collect

    path = dataset_path(name)
    first = read_data_record(name)
    collected_with = first.get("spec") if first else None
    if collected_with is not None and collected_with != spec:
        where = str(path) if path.exists() else f"results/data_{name}.json"
        raise ValueError(f"dataset {name}: {where} was collected with {collected_with}, the study now says "
                         f"{spec}; remove it (and its shards) or name the new one differently")
    if path.exists():
        return path
    path.parent.mkdir(parents=True, exist_ok=True)
    print(f"[study] collecting dataset {name}: {spec}", flush=True)
    t0 = time.perf_counter()
    if "subset_of" in spec:
        stats = subset_dataset(dataset_path(spec["subset_of"]), path, spec["samples"], spec["seed"])
    else:
        try:
            args = collection_args(spec)
        except ValueError as e:
            raise ValueError(f"dataset {name}: {e}") from None
        stats = collect(out=path, workers=workers, success_only=True, progress_bar=True,
                        shard_dir=WORK / "data" / f"{name}_shards" if args["extra"] else None, **args)
    from ratatouille.sim.evaluate import reference_fingerprint

    stats.update(spec=spec, collect_s=time.perf_counter() - t0, out=str(path.relative_to(ROOT)),
                 data_sha256=dataset_sha256(path), fingerprint=reference_fingerprint())
    print(f"[study] {name}: {stats['kept']}/{stats['episodes']} episodes, {stats['samples']} samples, "
          f"expert share {stats['expert_share']:.1%}", flush=True)
    if first is not None:
        stats = recollection_record(first, stats)
        print(f"[study] {name} was collected again (runs/ was lost): {stats['recollections'][-1]}", flush=True)
    write_result(RESULTS / f"data_{name}.json", stats, commit, f"study: dataset {name}")
    return path


def recollection_record(first: dict, again: dict) -> dict:
    """``first`` (the record the study's earlier runs trained on) with ``again``, a later collection
    of the same spec, appended to its ``recollections``. The first record is kept as it was: the
    expert is deterministic on one CPU but not across CPUs, so a collection on another machine can
    keep other samples. Which runs trained on which collection stays readable through
    ``data_sha256``, recorded here and in every run's result.

    ``same_samples_as_first`` compares the datasets' digests; a first record from before digests
    were kept can only show a difference (other sample counts: False), never sameness (None)."""
    keys = ("episodes", "kept", "samples", "expert_steps", "expert_share", "outcomes", "collect_s",
            "data_sha256", "subset_of_sha256", "fingerprint")
    entry = {k: again[k] for k in keys if k in again}
    if first.get("data_sha256") and again.get("data_sha256"):
        same = first["data_sha256"] == again["data_sha256"]
    else:
        same = False if again.get("samples") != first.get("samples") else None
    entry.update(date=time.strftime("%Y-%m-%d"), same_samples_as_first=same)
    return {**first, "recollections": [*first.get("recollections", []), entry]}


def subset_dataset(source: Path, out: Path, samples: int, seed: int) -> dict:
    """Whole episodes of ``source``, drawn in a seeded order until ``samples`` are reached."""
    import numpy as np
    import torch
    from ratatouille.learn.dataset import DemoDataset

    data = DemoDataset.load(source)
    episodes, sizes = torch.unique(data.episode, return_counts=True)
    perm = torch.randperm(len(episodes), generator=torch.Generator().manual_seed(seed))
    order, counts = episodes[perm], sizes[perm]
    keep = order[: int(torch.searchsorted(torch.cumsum(counts, 0), samples)) + 1]
    index = torch.nonzero(torch.isin(data.episode, keep)).flatten()
    data.subset(index).save(out)
    src = data.source[index].numpy()
    return {"episodes": int(len(keep)), "kept": int(len(keep)), "samples": int(len(index)),
            "expert_share": float(np.mean(src == 1)), "subset_of": str(source.relative_to(ROOT)),
            # which collection it was cut from: a source collected again elsewhere holds other samples
            "subset_of_sha256": dataset_sha256(source)}


def write_result(path: Path, doc: dict, commit: bool, message: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps(doc, indent=1, default=float) + "\n")
    tmp.replace(path)  # atomic: a sitting cut off mid-write leaves the old record, never half a file
    if commit:
        paths = [str(path.relative_to(ROOT))]
        if (RESULTS / "curves").exists():
            paths.append(str((RESULTS / "curves").relative_to(ROOT)))
        cache = ROOT / "experiments" / "cache"
        if cache.exists():
            paths.append(str(cache.relative_to(ROOT)))
        subprocess.run(["git", "add", *paths], cwd=ROOT, check=False)
        subprocess.run(["git", "commit", "-q", "-m", message, "--", *paths], cwd=ROOT, check=False)


def train_run(run: dict, schedule: str, data: Path, threads: int) -> Path:
    out = WORK / run["name"]
    cmd = [sys.executable, "-m", "ratatouille.cli", "train", "--data", str(data), "--out", str(out),
           "--preset", run["preset"], "--schedule", run.get("schedule", schedule), "--seed", str(run["seed"]),
           "--threads", str(threads), "--no-progress"]
    print(f"[study] training {run['name']}: {' '.join(cmd[3:])}", flush=True)
    subprocess.run(cmd, cwd=ROOT, check=True)
    return out


def evaluate_run(run: dict, out: Path, scenarios: str, workers: int) -> dict:
    from ratatouille.sim.evaluate import evaluate, expert_reference
    from ratatouille.sim.scenarios import load_scenarios

    suite = load_scenarios(scenarios)
    reference = expert_reference(suite, workers)
    t0 = time.perf_counter()
    res = evaluate(str(out / "policy.pt"), suite, workers, reference)
    summary = json.loads((out / "summary.json").read_text())
    return {"run": run, "train": summary, "eval_s": time.perf_counter() - t0, "scenarios": scenarios,
            "overall": res["overall"], "per_group": res["per_group"],
            "outcomes": _count(r.outcome for r in res["results"]),
            "checkpoint": str((out / "policy.pt").relative_to(ROOT))}


def start_training(run: dict, schedule: str, data: Path, threads: int) -> subprocess.Popen:
    """Version 2: a training run as a background process (its log in the run directory)."""
    out = WORK / run["name"]
    out.mkdir(parents=True, exist_ok=True)
    cmd = [sys.executable, "-m", "ratatouille.cli", "train", "--data", str(data), "--out", str(out),
           "--preset", run["preset"], "--schedule", run.get("schedule", schedule), "--seed", str(run["seed"]),
           "--threads", str(threads), "--no-progress"]
    print(f"[study] training {run['name']}: {' '.join(cmd[3:])}", flush=True)
    env = {**os.environ, "OMP_NUM_THREADS": str(threads)}
    log = (out / "train.log").open("a")
    return subprocess.Popen(cmd, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, env=env)


def evaluate_run_v2(run: dict, out: Path, sets: list[str], workers: int, data_sha256: str | None = None) -> dict:
    """Version 2: ``ratatouille eval --json`` on every evaluation set (intervals, per-episode rows).
    The result names the dataset it trained on by digest (``data_sha256``, taken when its training
    started) and the machine that scored it (``fingerprint``: the expert references it is
    normalised by are that machine's)."""
    from ratatouille.sim.evaluate import reference_fingerprint

    checkpoint = out / "policy.pt"
    evals, t0 = {}, time.perf_counter()
    for name in sets:
        dest = RESULTS / "evals" / f"{run['name']}__{name}.json"
        if not dest.exists():
            subprocess.run([sys.executable, "-m", "ratatouille.cli", "eval", "--checkpoint", str(checkpoint),
                            "--scenarios", name, "--workers", str(workers), "--json", str(dest), "--no-progress"],
                           cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
        doc = json.loads(dest.read_text())
        evals[name] = {k: doc[k] for k in ("success_rate", "collisions_per_meter", "navigation_time",
                                           "reward", "normalized_reward", "ci") if k in doc}
        evals[name]["episodes"] = len(doc["episodes"])
        evals[name]["outcomes"] = _count(e["outcome"] for e in doc["episodes"])
        evals[name]["per_episode"] = str(dest.relative_to(ROOT))
    summary = json.loads((out / "summary.json").read_text())
    doc = {"run": run, "train": summary, "eval_s": time.perf_counter() - t0, "evals": evals,
           "checkpoint": str(checkpoint.relative_to(ROOT)), "fingerprint": reference_fingerprint()}
    if data_sha256 is not None:
        doc["data_sha256"] = data_sha256
    return doc


def warm_validation_reference(study: dict, runs: list[dict], workers: int) -> None:
    """Compute the expert's returns on the runs' validation scenes once, with every worker, before
    the training processes (which would each compute them in one process) start."""
    from ratatouille.learn.presets import make_config
    from ratatouille.sim.evaluate import expert_reference
    from ratatouille.sim.scenarios import load_scenario_set

    for spec in {(r["preset"], r.get("schedule", study["schedule"])) for r in runs}:
        cfg = make_config(*spec)
        if cfg.best_metric == "closed_loop":
            scenes = [sc.with_seeds(sc.seeds[: cfg.val_episodes]) for sc in load_scenario_set(cfg.val_scenarios)]
            expert_reference(scenes, workers, progress_bar=True)


def main_v2(study: dict, runs: list[dict], args) -> int:
    """Train up to ``--parallel`` runs at once, then score each finished one on every set."""
    todo = [r for r in runs if not (RESULTS / f"{r['name']}.json").exists()]
    if args.max_runs is not None:
        todo = todo[: args.max_runs]
    sets = study["evaluation"]["scenarios"]
    while todo:
        batch, todo = todo[: args.parallel], todo[args.parallel:]
        for run in batch:
            ensure_dataset(run["data"], study["datasets"][run["data"]], args.workers, args.commit)
        warm_validation_reference(study, batch, args.workers)
        procs, digests, digest_of = [], {}, {}
        for run in batch:
            data = ensure_dataset(run["data"], study["datasets"][run["data"]], args.workers, args.commit)
            if data not in digest_of:          # two runs of one batch often share a dataset: hash it once
                digest_of[data] = dataset_sha256(data)
            digests[run["name"]] = digest_of[data]
            procs.append((run, start_training(run, study["schedule"], data, args.threads)))
        for run, proc in procs:
            if proc.wait() != 0:
                raise SystemExit(f"[study] training {run['name']} failed (see {WORK / run['name'] / 'train.log'})")
        for run, _ in procs:
            out = WORK / run["name"]
            doc = evaluate_run_v2(run, out, sets, args.workers, digests[run["name"]])
            keep_curves(run["name"], out)
            write_result(RESULTS / f"{run['name']}.json", doc, args.commit, f"study v2: {run['name']} result")
            line = "; ".join(f"{n}: SR {e['success_rate']:.3f} CPM {e['collisions_per_meter']:.4f} "
                             f"norm {e.get('normalized_reward') or float('nan'):.3f}" for n, e in doc["evals"].items())
            print(f"[study] {run['name']}: {line}", flush=True)
    return 0


def keep_curves(name: str, out: Path) -> None:
    """Copy the run's evaluation log (validation loss and closed-loop score per evaluation) and
    curves next to its result, so the report's claims about training curves are checkable."""
    dest = RESULTS / "curves"
    dest.mkdir(parents=True, exist_ok=True)
    for src, suffix in ((out / "eval.csv", "_eval.csv"), (out / "curves.png", "_curves.png")):
        if src.exists():
            shutil.copyfile(src, dest / f"{name}{suffix}")


def _count(items) -> dict:
    out: dict = {}
    for x in items:
        out[x] = out.get(x, 0) + 1
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", nargs="*", help="run only these runs (by name)")
    ap.add_argument("--max-runs", type=int, default=None, help="stop after this many new runs")
    ap.add_argument("--workers", type=int, default=2, help="simulator worker processes")
    ap.add_argument("--threads", type=int, default=1,
                    help="torch threads for training (1: robust on a shared machine)")
    ap.add_argument("--commit", action="store_true", help="git-commit each result file as it lands")
    ap.add_argument("--list", action="store_true", help="show which runs are done and stop")
    ap.add_argument("--study", default="", help="v2 (experiments/study_v2.yaml) or a study file; default the first")
    ap.add_argument("--parallel", type=int, default=2, help="version 2: training runs at once (one per core)")
    args = ap.parse_args(argv)

    study = load_study(study_path(args.study))
    runs = [r for r in study["runs"] if not args.only or r["name"] in args.only]
    if args.list:
        for r in runs:
            done = (RESULTS / f"{r['name']}.json").exists()
            print(f"{'done' if done else 'todo':5s} {r['name']:24s} {r['preset']:20s} data={r['data']} seed={r['seed']}")
        return 0
    if study.get("version", 1) >= 2:
        return main_v2(study, runs, args)
    new = 0
    for run in runs:
        result_file = RESULTS / f"{run['name']}.json"
        if result_file.exists():
            continue
        if args.max_runs is not None and new >= args.max_runs:
            break
        data = ensure_dataset(run["data"], study["datasets"][run["data"]], args.workers, args.commit)
        out = train_run(run, study["schedule"], data, args.threads)
        doc = evaluate_run(run, out, study["evaluation"]["scenarios"], args.workers)
        keep_curves(run["name"], out)
        write_result(result_file, doc, args.commit, f"study: {run['name']} result")
        o = doc["overall"]
        print(f"[study] {run['name']}: SR {o['success_rate']:.3f} CPM {o['collisions_per_meter']:.4f} "
              f"norm {o.get('normalized_reward', float('nan')):.3f}", flush=True)
        new += 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
