"""The study at scale (experiments/study_v2.yaml) as a markdown section of docs/results.md.

Every figure comes from experiments/results/v2/*.json (written by ``run_study.py --study v2``)
and the per-episode files under experiments/results/v2/evals/: test-set scores with 95 %
percentile-bootstrap intervals, and paired differences on the same episodes (``ratatouille
compare``'s computation): Base against Ratatouille, each ingredient and variant against
Ratatouille, and Ratatouille on other data against it on the first dataset. ``experiments/report.py`` puts the section at
the top of docs/results.md; ``python experiments/report_v2.py`` prints it.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "experiments"))

import numpy as np  # noqa: E402

from ratatouille.sim.metrics import (CI_LEVEL, CI_METRICS, CI_RESAMPLES, CI_SEED, check_same_episodes,  # noqa: E402
                                     fmt_interval, paired_difference, results_from_records, summarize)
# The bootstrap's own pieces, so the pooled interval resamples exactly as the per-pair one does.
from ratatouille.sim.metrics import _arrays, _percentile, _resample_indices, _resampled_metrics  # noqa: E402

STUDY = ROOT / "experiments" / "study_v2.yaml"
RESULTS = ROOT / "experiments" / "results" / "v2"
#: The issue's goals for the shipped policy: (set, metric, bound, direction).
GOALS = [("suite27_x10", "success_rate", 0.90, ">="), ("suite27_x10", "collisions_per_meter", 0.010, "<="),
         ("generated_test", "success_rate", 0.85, ">="), ("suite27_x10", "normalized_reward", 0.7, ">="),
         ("generated_test", "normalized_reward", 0.7, ">=")]
METRICS = [("success_rate", "SR", "{:.3f}"), ("collisions_per_meter", "CPM", "{:.4f}"),
           ("navigation_time", "NT (s)", "{:.1f}"), ("normalized_reward", "norm.", "{:.3f}")]


def load() -> tuple[dict, dict]:
    import yaml

    study = yaml.safe_load(STUDY.read_text())
    results = {p.stem: json.loads(p.read_text()) for p in sorted(RESULTS.glob("*.json"))}
    return study, results


def episodes_of(path: str):
    doc = json.loads((ROOT / path).read_text())
    return results_from_records(doc["episodes"])


def run_rows(study: dict, results: dict, sets: list[str]) -> list[str]:
    head = "| run | preset | data | validation (best, step) | " + " | ".join(
        f"{s}: {label}" for s in sets for _, label, _ in METRICS if label in ("SR", "CPM", "norm.")) + " | wall time |"
    rows = [head, "|" + "---|" * (head.count("|") - 1)]
    for run in study["runs"]:
        r = results.get(run["name"])
        if r is None:
            rows.append(f"| {run['name']} | {run['preset']} | {run['data']} | not run yet |" + " |" * (3 * len(sets) + 1))
            continue
        t = r["train"]
        cells = []
        for s in sets:
            e = r["evals"][s]
            for key, label, fmt in METRICS:
                if label in ("SR", "CPM", "norm."):
                    cells.append(fmt_interval(e["ci"].get(key), fmt))
        rows.append(f"| {run['name']} | {run['preset']} | {run['data']} | {t['best_score']:.3f} (step {t.get('best_step', '?')}) | "
                    + " | ".join(cells) + f" | {t['elapsed_s'] / 60:.0f} min |")
    return rows


def base_pairs(study: dict, preset: str) -> list[tuple[str, str]]:
    """(Base, run) for every run of ``preset`` in the study that has a Base run on the same data,
    seed and schedule, in the study's order (run or not: the table says which have run)."""
    def key(r):
        return r["data"], r["seed"], r.get("schedule", study["schedule"])

    bases = {}
    for r in study["runs"]:
        if r["preset"] == "base":
            bases.setdefault(key(r), r["name"])
    return [(bases[key(r)], r["name"]) for r in study["runs"] if r["preset"] == preset and key(r) in bases]


def ratatouille_pairs(study: dict) -> tuple[list[tuple[str, str]], list[tuple[str, str]]]:
    """(Ratatouille, run) pairs of the study's order: each ablation or variant (any preset but
    ``ratatouille``, ``base`` and ``scand``) against the ``ratatouille`` run of its data, seed and
    schedule; and each ``ratatouille`` run on another dataset against the one on the study's
    first dataset with its seed and schedule (the data-regime comparison)."""
    def sched(r):
        return r.get("schedule", study["schedule"])

    first_data = reference_data(study)
    rat = {}
    for r in study["runs"]:
        if r["preset"] == "ratatouille":
            rat.setdefault((r["data"], r["seed"], sched(r)), r["name"])
    ablations = [(rat[(r["data"], r["seed"], sched(r))], r["name"]) for r in study["runs"]
                 if r["preset"] not in ("ratatouille", "base", "scand") and (r["data"], r["seed"], sched(r)) in rat]
    regimes = [(rat[(first_data, r["seed"], sched(r))], r["name"]) for r in study["runs"]
               if r["preset"] == "ratatouille" and r["data"] != first_data and (first_data, r["seed"], sched(r)) in rat]
    return ablations, regimes


def reference_data(study: dict) -> str:
    """The dataset of the study's first ``ratatouille`` run: what the data-regime runs compare with."""
    return next((r["data"] for r in study["runs"] if r["preset"] == "ratatouille"), next(iter(study["datasets"])))


def root_dataset(study: dict, name: str) -> str:
    """The collected dataset ``name`` is cut from (itself unless its spec has ``subset_of``)."""
    while "subset_of" in study["datasets"].get(name, {}):
        name = study["datasets"][name]["subset_of"]
    return name


def collection_digest(results: dict, study: dict, name: str) -> str | None:
    """The ``data_sha256`` of the collection run ``name`` trained on: of its dataset, or for a
    subset, of the dataset it was cut from (the ``subset_of_sha256`` of its data record, or of the
    record's recollection, whose file the run trained on). None where a digest was not recorded."""
    data = next(r["data"] for r in study["runs"] if r["name"] == name)
    digest = results[name].get("data_sha256")
    if digest is None or "subset_of" not in study["datasets"].get(data, {}):
        return digest
    first = results.get(f"data_{data}") or {}
    # the first record or a later collection of it (runs/ lost): the one whose file the run used
    cut = next((r for r in (first, *first.get("recollections", [])) if r.get("data_sha256") == digest), {})
    return cut.get("subset_of_sha256")


def one_collection(results: dict, study: dict, names) -> str:
    """Whether the runs ``names`` trained on one collection of their data (``data_sha256``; a
    subset counts as the collection it was cut from); "n/a" for runs on unrelated datasets."""
    data = {next(r["data"] for r in study["runs"] if r["name"] == n) for n in names}
    if len({root_dataset(study, d) for d in data}) > 1:
        return "n/a (other data)"
    digests = {collection_digest(results, study, n) for n in names}
    return "unknown (not all recorded)" if None in digests else ("yes" if len(digests) == 1 else "**no**")


def paired_rows(results: dict, pairs: list[tuple[str, str]], sets: list[str], study: dict | None = None) -> list[str]:
    """B - A on the same episodes, a row per pair and set (with ``study``: and whether A and B
    trained on one collection of the data; a dataset collected again on another CPU differs)."""
    collection = study is not None
    extra = " one collection of the data |" if collection else ""
    rows = ["| B - A | set | episodes | SR | CPM | NT (s) | normalised reward | norm. interval excludes 0 |" + extra,
            "|---|---|---|---|---|---|---|---|" + ("---|" if collection else "")]
    for a, b in pairs:
        if a not in results or b not in results:
            rows.append(f"| {b} - {a} | | not run yet | | | | | |" + (" |" if collection else ""))
            continue
        for s in sets:
            ra, ref_a = episodes_of(results[a]["evals"][s]["per_episode"])
            rb, ref_b = episodes_of(results[b]["evals"][s]["per_episode"])
            d = paired_difference(ra, rb, ref_a, ref_b)
            cells = []
            for key, _, fmt in METRICS:
                x = d[key]
                cells.append("-" if x["diff"] is None else fmt_interval(
                    {"mean": x["diff"], "low": x["low"], "high": x["high"]}, "{:+" + fmt[2:]))
            ex = d["normalized_reward"]["excludes_zero"]
            rows.append(f"| {b} - {a} | {s} | {len(ra)} | " + " | ".join(cells) + f" | {'yes' if ex else 'no'} |"
                        + (f" {one_collection(results, study, (a, b))} |" if collection else ""))
    return rows


def pooled_paired_difference(pairs: list[tuple[list, dict | None, list, dict | None]],
                             resamples: int = CI_RESAMPLES, seed: int = CI_SEED, level: float = CI_LEVEL) -> dict:
    """B - A averaged over seeds: ``pairs`` holds one (A episodes, A's reference, B episodes, B's
    reference) per seed, every run on the same episodes.

    Returns metric -> ``{"diff", "per_seed", "low", "high"}``. ``diff`` is the mean over seeds of
    each seed's ``summarize(B) - summarize(A)`` (``per_seed``); the interval is a percentile
    bootstrap that resamples the episodes jointly across every run, the seeds fixed: how sure the
    mean of *these* seeds is on these episodes. It says nothing of seeds not run; with two or three
    seeds no interval over seeds is worth printing, so ``per_seed`` shows their spread instead."""
    if not pairs:
        raise ValueError("no pairs to pool")
    keys = [r.key for r in pairs[0][0]]
    diffs, point = {k: [] for k in CI_METRICS}, {k: [] for k in CI_METRICS}
    idx = _resample_indices(len(keys), resamples, seed)
    for a, ref_a, b, ref_b in pairs:
        check_same_episodes(pairs[0][0], a)
        check_same_episodes(a, b)
        order = {r.key: r for r in a}, {r.key: r for r in b}
        a, b = [order[0][k] for k in keys], [order[1][k] for k in keys]
        sa, sb = summarize(a, ref_a), summarize(b, ref_b)
        ra, rb = _resampled_metrics(_arrays(a, ref_a), idx), _resampled_metrics(_arrays(b, ref_b), idx)
        for k in CI_METRICS:
            point[k].append(None if sa[k] is None or sb[k] is None else float(sb[k] - sa[k]))
            diffs[k].append(rb[k] - ra[k])
    out = {}
    for k in CI_METRICS:
        if any(x is None for x in point[k]):
            out[k] = {"diff": None, "per_seed": point[k], "low": None, "high": None}
            continue
        iv = _percentile(np.stack(diffs[k]).mean(0), level)
        out[k] = {"diff": float(np.mean(point[k])), "per_seed": point[k],
                  "low": iv[0] if iv else None, "high": iv[1] if iv else None}
    return out


def pooled_rows(results: dict, pairs: list[tuple[str, str]], sets: list[str], study: dict) -> list[str]:
    """One row per (preset, dataset, schedule) and set: the pairs of it that have run, pooled over
    their seeds (only where at least two different seeds have). The last column says whether
    every run of the row trained on one collection of the dataset (its ``data_sha256``): a
    dataset collected again on another CPU holds other samples."""
    spec = {r["name"]: (r["preset"], r["data"], r.get("schedule", study["schedule"])) for r in study["runs"]}
    seed_of = {r["name"]: r["seed"] for r in study["runs"]}
    groups: dict = {}
    for a, b in pairs:
        if a in results and b in results:
            groups.setdefault(spec[b], []).append((a, b))
    rows = ["| B - A, mean over seeds | data | set | seeds | SR | CPM | NT (s) | normalised reward | "
            "norm., each seed | one collection of the data |", "|---|---|---|---|---|---|---|---|---|---|"]
    for (preset, data, _), group in groups.items():
        if len({seed_of[b] for _, b in group}) < 2:
            continue
        same = one_collection(results, study, [n for pair in group for n in pair])
        for s in sets:
            runs = []
            for a, b in group:
                ra, ref_a = episodes_of(results[a]["evals"][s]["per_episode"])
                rb, ref_b = episodes_of(results[b]["evals"][s]["per_episode"])
                runs.append((ra, ref_a, rb, ref_b))
            d = pooled_paired_difference(runs)
            cells = []
            for key, _, fmt in METRICS:
                x = d[key]
                cells.append(fmt_interval({"mean": x["diff"], "low": x["low"], "high": x["high"]}, "{:+" + fmt[2:]))
            each = ", ".join("-" if v is None else f"{v:+.3f}" for v in d["normalized_reward"]["per_seed"])
            seeds = ", ".join(str(seed_of[b]) for _, b in group)
            rows.append(f"| {preset} - {spec[group[0][0]][0]} | {data} | {s} | {seeds} | " + " | ".join(cells)
                        + f" | {each} | {same} |")
    return rows if len(rows) > 2 else []


#: The paper's real-world table (Real-to-Real): SR, CPM and NT (s) of the three learned systems.
PAPER_REAL_WORLD = {"base": (0.38, 0.06, 23.3), "ratatouille": (0.79, 0.01, 28.2), "scand": (0.25, 0.08, 37.5)}


def scand_lines(results: dict, sets: list[str], seed: int = 0) -> list[str]:
    """SCAND beside Base and Ratatouille of the same seed, and the ordering against the paper's."""
    names = {"base": f"base_s{seed}", "ratatouille": f"ratatouille_s{seed}", "scand": f"scand_s{seed}"}
    if any(n not in results for n in names.values()):
        return ["SCAND (`scand_s0`) is not run yet."]
    rows = ["| system | " + " | ".join(f"{s} SR | {s} CPM | {s} NT (s)" for s in sets) + " |",
            "|---|" + "---|" * (3 * len(sets))]
    for system, run in names.items():
        cells = []
        for s in sets:
            e = results[run]["evals"][s]
            ci = e["ci"]
            cells += [f"{e['success_rate']:.3f} [{ci['success_rate']['low']:.3f}, {ci['success_rate']['high']:.3f}]",
                      f"{e['collisions_per_meter']:.4f}", f"{e['navigation_time']:.1f}"]
        rows.append(f"| {system} (`{run}`) | " + " | ".join(cells) + " |")
    lines = rows + [""]
    order_paper = sorted(PAPER_REAL_WORLD, key=lambda k: -PAPER_REAL_WORLD[k][0])
    lines.append("Paper, real world (SR / CPM / NT): " + "; ".join(
        f"{k} {v[0]:.2f} / {v[1]:.2f} / {v[2]:.1f} s" for k, v in PAPER_REAL_WORLD.items())
        + f": SR order {' > '.join(order_paper)}, SCAND the slowest with the highest CPM.\n")
    for s in sets:
        sr = {k: results[n]["evals"][s]["success_rate"] for k, n in names.items()}
        cpm = {k: results[n]["evals"][s]["collisions_per_meter"] for k, n in names.items()}
        nt = {k: results[n]["evals"][s]["navigation_time"] for k, n in names.items()}
        order = sorted(sr, key=lambda k: -sr[k])
        facts = [f"SR order {' > '.join(order)} ({'the paper' + chr(39) + 's' if order == order_paper else 'not the paper' + chr(39) + 's'})",
                 f"SCAND {'has' if max(cpm, key=cpm.get) == 'scand' else 'does not have'} the highest CPM",
                 f"SCAND {'is' if max(nt, key=nt.get) == 'scand' else 'is not'} the slowest"]
        lines.append(f"On `{s}`: " + "; ".join(facts) + ".")
    return lines


def goal_rows(result: dict) -> list[str]:
    rows = ["| set | metric | goal | shipped policy [95% CI] | met | by how much |", "|---|---|---|---|---|---|"]
    for s, key, bound, op in GOALS:
        ci = result["evals"][s]["ci"][key]
        v = ci["mean"]
        met = v >= bound if op == ">=" else v <= bound
        rows.append(f"| {s} | {key} | {op} {bound:g} | {fmt_interval(ci)} | {'yes' if met else 'no'} | "
                    f"{'' if met else f'{abs(v - bound):.3g} short'} |")
    return rows


def section() -> str:
    study, results = load()
    sets = study["evaluation"]["scenarios"]
    data_rows = ["| dataset | collection | episodes kept | samples | expert share |", "|---|---|---|---|---|"]
    for name, spec in study["datasets"].items():
        d = results.get(f"data_{name}")
        what = ", ".join(f"{k} {v}" for k, v in spec.items())
        data_rows.append(f"| {name} | {what} | " + (f"{d['kept']}/{d['episodes']} | {d['samples']:,} | {d['expert_share']:.1%} |"
                                                    if d else "not collected yet | | |"))
    done = [r["name"] for r in study["runs"] if r["name"] in results]
    pairs = base_pairs(study, "ratatouille")
    # The shipped recipe (Ratatouille at the paper's weight decay) against Base, each pair on one
    # dataset and seed: the goal's "Ratatouille ahead of Base" for the recipe that ships.
    shipped_pairs = base_pairs(study, "paper_weight_decay")
    ablations, regimes = ratatouille_pairs(study)
    paired_names = {n for pair in ablations + regimes for n in pair}
    unpaired = [r["name"] for r in study["runs"]
                if r["preset"] not in ("ratatouille", "base", "scand") and r["name"] not in paired_names]
    parts = [
        "## At scale: 100k samples, `cpu_long` (study v2)\n",
        "Configuration `experiments/study_v2.yaml`, run by `python experiments/run_study.py --study v2`",
        f"(resumable), schedule `{study['schedule']}` (docs/training.md). Runs done: {len(done)} of",
        f"{len(study['runs'])}; the rest are listed as not run yet and fill in when the study resumes.",
        "Every run is scored on the held-out test sets (`suite27_x10`: 270 episodes, `generated_test`:",
        "500 scenes); \"best\" during training and the shipped checkpoint are chosen on validation scenes",
        "only (the validation column: normalised reward on 108 validation episodes). Intervals: 95 %",
        "percentile bootstrap over episodes (2,000 resamples, seed 0); the normalised reward is",
        "against the frozen expert of docs/simulator.md.\n",
        "### Data\n", "\n".join(data_rows), "",
        "### Every run, on the test sets\n", "\n".join(run_rows(study, results, sets)), "",
        "### Base vs Ratatouille, paired on the same episodes\n",
        "\n".join(paired_rows(results, pairs, sets)), "",
        *(["Pooled over seeds: the mean of the seeds' paired differences on the same episodes. Its "
           "interval resamples the episodes with these seeds fixed, so it does not cover what another "
           "seed would do; the seeds' own differences are beside it.\n",
           "\n".join(pooled), ""] if (pooled := pooled_rows(results, pairs + shipped_pairs, sets, study)) else []),
        "The shipped recipe (`paper_weight_decay`: Ratatouille at the paper's weight decay) against "
        "Base, on the same data and seed:\n",
        "\n".join(paired_rows(results, shipped_pairs, sets)), "",
        "### Each ingredient and variant against Ratatouille, paired on the same episodes\n",
        "Each run against the `ratatouille` run of its data, seed and schedule, where the study has "
        "one (one seed each unless listed twice"
        + (f"; without one: {', '.join(f'`{n}`' for n in unpaired)}" if unpaired else "")
        + "). The last column says whether the two trained on one collection of the data.\n",
        "\n".join(paired_rows(results, ablations, sets, study)), "",
        *(["The data regime: Ratatouille on other data against Ratatouille on "
           f"`{reference_data(study)}`, same seed and schedule:\n",
           "\n".join(paired_rows(results, regimes, sets, study)), ""] if regimes else []),
        "### SCAND: the bird's-eye-view baseline (docs/scand.md)\n",
        "Seed 0 of each, the same data, schedule and test sets; SR with its 95 % interval.\n",
        "\n".join(scand_lines(results, sets)), "",
        "Paired on the same episodes:\n",
        "\n".join(paired_rows(results, [("base_s0", "scand_s0"), ("scand_s0", "ratatouille_s0")], sets))
        if all(n in results for n in ("base_s0", "scand_s0", "ratatouille_s0")) else "(when `scand_s0` has run)", "",
    ]
    ship = ROOT / "models" / "ratatouille_cpu.json"
    if ship.exists():
        shipped = json.loads(ship.read_text())
        if shipped.get("run") in results:
            parts += ["### The shipped policy against the goals\n",
                      f"`models/ratatouille_cpu.pt` is `{shipped['run']}` (chosen on validation).\n",
                      "\n".join(goal_rows(results[shipped["run"]])), ""]
        elif shipped.get("kept") and "evals" in shipped:
            parts += ["### The shipped policy against the goals\n",
                      f"The shipped policy was **kept**: on the 108 validation episodes it scores "
                      f"{shipped['validation_score']:.3f}, and the best study-v2 Ratatouille run "
                      f"(`{shipped['best_candidate']}`) only {shipped['best_candidate_validation_score']:.3f} "
                      "(`experiments/ship_v2.py` ships a new checkpoint only when it is better on validation). "
                      "The kept policy on the test sets, against the frozen expert:\n",
                      "\n".join(goal_rows(shipped)), ""]
    discussion = ROOT / "experiments" / "discussion_v2.md"
    if discussion.exists():
        parts += [discussion.read_text()]
    return "\n".join(parts)


if __name__ == "__main__":
    print(section())
