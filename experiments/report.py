"""Write docs/results.md (and its figures) from experiments/results/*.json.

Every number in the report comes from a result file written by
experiments/run_study.py; runs not yet done show as "pending". The hand-written
discussion lives in experiments/discussion.md and is included verbatim.

    python experiments/report.py [--trajectory]   # --trajectory also redraws the nine-human figure
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run_study import RESULTS, ROOT, load_study  # noqa: E402
from ship import GOALS, best_run, ratatouille_runs  # noqa: E402

from ratatouille.sim.metrics import (  # noqa: E402
    bootstrap_intervals, mean_of_runs_intervals, paired_difference, results_from_records)

DOC = ROOT / "docs" / "results.md"
FIG = ROOT / "docs" / "figures"
METRICS = [("success_rate", "SR", "{:.3f}"), ("collisions_per_meter", "CPM", "{:.4f}"),
           ("navigation_time", "NT (s)", "{:.1f}"), ("normalized_reward", "norm. reward", "{:.3f}")]
# The paper's real-to-sim success rates (its Figure "Real-to-sim success rates" and text).
PAPER_SR = {"base": 0.278, "ratatouille": 0.981, "continuous": 0.935}
ABLATIONS = ["base", "ratatouille", "no_flip", "no_perturbation", "no_reset_to_best", "path_embedding_128",
             "adam", "no_weight_decay", "continuous", "discrete", "h1"]


def load_results() -> dict:
    return {p.stem: json.loads(p.read_text()) for p in sorted(RESULTS.glob("*.json"))}


def fmt(x, f) -> str:
    return "-" if x is None or x != x else f.format(x)


def mean_sd(values: list[float]) -> tuple[float, float]:
    if not values:
        return float("nan"), float("nan")
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


CI_HEAD = "95% CIs (" + "; ".join(m[1].split(" (")[0] for m in METRICS) + ")"


def episodes_of(r: dict | None):
    """(EpisodeResults, expert reference or None) of a result file's per-episode records, or None
    when it holds none (then every interval shows as "-": nothing is invented)."""
    recs = (r or {}).get("episodes")
    if not isinstance(recs, list) or not recs or not isinstance(recs[0], dict):
        return None
    return results_from_records(recs)


def fmt_ci(ci: dict | None) -> str:
    """The bootstrap intervals of METRICS, "[lo, hi]; ..." ("-" for each one undefined), or "-"."""
    if ci is None:
        return "-"
    cells = []
    for key, _, f in METRICS:
        iv = ci.get(key) or {}
        cells.append("-" if iv.get("low") is None else f"[{fmt(iv['low'], f)}, {fmt(iv['high'], f)}]")
    return "; ".join(cells)


def run_ci(r: dict | None) -> str:
    ep = episodes_of(r)
    return "-" if ep is None else fmt_ci(bootstrap_intervals(*ep))


def seeds_ci(rs: list[dict]) -> str:
    """The episode-bootstrap interval of the mean over seeds (all runs on the same episodes)."""
    eps = [episodes_of(r) for r in rs]
    if not eps or any(e is None for e in eps):
        return "-"
    try:
        return fmt_ci(mean_of_runs_intervals(eps))
    except ValueError:  # not the same episodes
        return "-"


def diff_ci(a: dict, b: dict, key: str, f: str) -> str:
    """B - A [paired 95% CI] of ``key`` on the same episodes; "-" without per-episode records."""
    ea, eb = episodes_of(a), episodes_of(b)
    if ea is None or eb is None:
        return "-"
    try:
        d = paired_difference(ea[0], eb[0], ea[1], eb[1])[key]
    except ValueError:  # not the same episodes
        return "-"
    if d["diff"] is None:
        return "-"
    sign = "+" if d["diff"] >= 0 else ""
    iv = "" if d["low"] is None else f" [{fmt(d['low'], f)}, {fmt(d['high'], f)}]"
    return f"{sign}{fmt(d['diff'], f)}{iv}"


def runs_of(results: dict, preset: str, data: str, schedule: str | None = None) -> list[dict]:
    """Finished runs of ``preset`` on ``data``; ``schedule`` None means the study's default schedule."""
    return [r for r in results.values() if "run" in r and r["run"]["preset"] == preset and r["run"]["data"] == data
            and r["run"].get("schedule") == schedule]


def seed_table(results: dict, rows: list[tuple[str, str, str]]) -> str:
    head = "| model | data | seeds | " + " | ".join(m[1] for m in METRICS) + f" | {CI_HEAD}, seed mean |"
    lines = [head, "|" + "---|" * (4 + len(METRICS))]
    for label, preset, data in rows:
        rs = runs_of(results, preset, data)
        cells = []
        for key, _, f in METRICS:
            m, sd = mean_sd([r["overall"][key] for r in rs if r["overall"].get(key) == r["overall"].get(key)])
            cells.append("pending" if not rs else (fmt(m, f) + (f" ± {fmt(sd, f)}" if len(rs) > 1 else "")))
        lines.append(f"| {label} | {data} | {len(rs)} | " + " | ".join(cells) + f" | {seeds_ci(rs) if rs else ''} |")
    return "\n".join(lines)


def run_table(results: dict, names: list[str]) -> str:
    lines = ["| run | preset | data | seed | " + " | ".join(m[1] for m in METRICS)
             + f" | {CI_HEAD} | outcomes | train (s) |",
             "|" + "---|" * (7 + len(METRICS))]
    for name in names:
        r = results.get(name)
        if r is None:
            lines.append(f"| {name} | | | | " + " | ".join("pending" for _ in METRICS) + " | | | |")
            continue
        o, run = r["overall"], r["run"]
        outcomes = ", ".join(f"{k} {v}" for k, v in sorted(r["outcomes"].items(), key=lambda kv: -kv[1]))
        lines.append(f"| {name} | {run['preset']} | {run['data']} | {run['seed']} | "
                     + " | ".join(fmt(o.get(k), f) for k, _, f in METRICS)
                     + f" | {run_ci(r)} | {outcomes} | {r['train'].get('elapsed_s', float('nan')):.0f} |")
    return "\n".join(lines)


def group_table(results: dict, names: list[str]) -> str:
    groups = ["straight", "circle_cw", "circle_ccw"]
    lines = ["| run | " + " | ".join(f"SR {g}" for g in groups) + " | " + " | ".join(f"norm {g}" for g in groups) + " |",
             "|" + "---|" * (1 + 2 * len(groups))]
    for name in names:
        r = results.get(name)
        if r is None:
            lines.append(f"| {name} | " + " | ".join("pending" for _ in range(2 * len(groups))) + " |")
            continue
        pg = r["per_group"]
        lines.append(f"| {name} | " + " | ".join(fmt(pg.get(g, {}).get("success_rate"), "{:.3f}") for g in groups)
                     + " | " + " | ".join(fmt(pg.get(g, {}).get("normalized_reward"), "{:.3f}") for g in groups) + " |")
    return "\n".join(lines)


def goal_table(results: dict) -> str:
    """The shipped run (ship.py's rule) against each goal, with the margin."""
    runs = ratatouille_runs(list(results.values()))
    if not runs:
        return "pending"
    best = best_run(runs)
    lines = [f"Shipped by the first study: `{best['run']['name']}` (now `models/ratatouille_cpu_v1.pt`, chosen by "
             "`experiments/ship.py`: the highest normalised reward of the Ratatouille seeds).\n",
             "| metric | goal | shipped | margin | met |", "|---|---|---|---|---|"]
    for key, bound, op in GOALS:
        v = best["overall"][key]
        f = next(f for k, _, f in METRICS if k == key)
        met = v >= bound if op == ">=" else v <= bound
        margin = v - bound
        lines.append(f"| {next(n for k, n, _ in METRICS if k == key)} | {op} {fmt(bound, f)} | {fmt(v, f)} | "
                     f"{'+' if margin >= 0 else ''}{fmt(margin, f)} | {'yes' if met else '**no**'} |")
    return "\n".join(lines)


def seed_pair_table(results: dict) -> str:
    """Ratatouille against Base seed by seed: the issue asks for Ratatouille ahead on all 3."""
    lines = ["| seed | SR Base | SR Ratatouille | ahead on SR | norm. Base | norm. Ratatouille | ahead on norm. "
             "| SR R - B [paired 95% CI] | norm. R - B [paired 95% CI] |",
             "|---|---|---|---|---|---|---|---|---|"]
    ahead = []
    for seed in range(3):
        b, r = results.get(f"base_s{seed}"), results.get(f"ratatouille_s{seed}")
        if b is None or r is None:
            lines.append(f"| {seed} | pending | | | | | | | |")
            continue
        bo, ro = b["overall"], r["overall"]
        sr_ahead = ro["success_rate"] > bo["success_rate"]
        nr_ahead = ro["normalized_reward"] > bo["normalized_reward"]
        ahead.append(sr_ahead and nr_ahead)
        lines.append(f"| {seed} | {bo['success_rate']:.3f} | {ro['success_rate']:.3f} | {'yes' if sr_ahead else 'no'} | "
                     f"{bo['normalized_reward']:.3f} | {ro['normalized_reward']:.3f} | {'yes' if nr_ahead else 'no'} | "
                     f"{diff_ci(b, r, 'success_rate', '{:.3f}')} | {diff_ci(b, r, 'normalized_reward', '{:.3f}')} |")
    lines.append(f"\nRatatouille ahead of Base on both in {sum(ahead)} of {len(ahead)} seed pairs "
                 f"(goal: all 3).")
    return "\n".join(lines)


def terms_table() -> str:
    """Mean reward per episode by term (experiments/reward_terms.py), expert first."""
    path = RESULTS / "reward_terms.json"
    if not path.exists():
        return "pending (`python experiments/reward_terms.py`)"
    models = json.loads(path.read_text())["models"]
    keys = sorted({k for m in models.values() for k in m["terms"]})
    lines = ["| model | return | " + " | ".join(keys) + " |", "|" + "---|" * (2 + len(keys))]
    for name, m in models.items():
        lines.append(f"| {name} | {m['reward']:.1f} | " + " | ".join(f"{m['terms'].get(k, 0.0):.1f}" for k in keys) + " |")
    return "\n".join(lines)


def selection_table(results: dict) -> str:
    """Exported (best closed-loop validation) weights against the final weights of the same run."""
    path = RESULTS / "final_weights.json"
    if not path.exists():
        return "pending (`python experiments/final_weights.py`)"
    final = json.loads(path.read_text())
    lines = ["| run | weights | " + " | ".join(m[1] for m in METRICS) + " |", "|" + "---|" * (2 + len(METRICS))]
    for name, fin in final.items():
        best = results[name]["overall"]
        step = last_best_step(name)
        label = "best" if step is None else f"best (step {step})"
        lines.append(f"| {name} | {label} | " + " | ".join(fmt(best.get(k), f) for k, _, f in METRICS) + " |")
        lines.append(f"| {name} | final (step {fin['step']}) | " + " | ".join(fmt(fin.get(k), f) for k, _, f in METRICS) + " |")
    return "\n".join(lines)


def last_best_step(name: str) -> int | None:
    """The step of the run's last "best" event in its committed evaluation log (the exported weights)."""
    import csv

    path = RESULTS / "curves" / f"{name}_eval.csv"
    if not path.exists():
        return None
    steps = [int(row["step"]) for row in csv.DictReader(path.open()) if "best" in row["event"]]
    return steps[-1] if steps else None


def ablation_chart(results: dict, path: Path) -> Path | None:
    names, sr, norm = [], [], []
    for preset in ABLATIONS:
        rs = runs_of(results, preset, "large")
        if rs:
            names.append(preset)
            sr.append(statistics.fmean(r["overall"]["success_rate"] for r in rs))
            norm.append(statistics.fmean(r["overall"]["normalized_reward"] for r in rs))
    if not names:
        return None
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, vals, title in ((axes[0], sr, "success rate"), (axes[1], norm, "normalised reward")):
        colours = ["tab:red" if n == "base" else "tab:green" if n == "ratatouille" else "tab:gray" for n in names]
        ax.barh(names, vals, color=colours)
        ax.set_title(title)
        ax.axvline(0, color="k", lw=0.5)
    axes[0].invert_yaxis()                    # the y axis is shared: invert it once, base on top
    fig.suptitle("Ablations on the 108 suite episodes (mean over seeds)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def horizon_curve(results: dict, path: Path) -> Path | None:
    pts = []
    for h, preset in ((1, "h1"), (2, "h2"), (3, "ratatouille"), (4, "h4"), (5, "h5")):
        rs = runs_of(results, preset, "large")
        if rs:
            pts.append((h, statistics.fmean(r["overall"]["success_rate"] for r in rs),
                        statistics.fmean(r["overall"]["normalized_reward"] for r in rs)))
    if not pts:
        return None
    fig, ax = plt.subplots(figsize=(5, 3.5))
    hs = [p[0] for p in pts]
    ax.plot(hs, [p[1] for p in pts], "o-", label="success rate")
    ax.plot(hs, [p[2] for p in pts], "s-", label="normalised reward")
    ax.set_xlabel("action horizon H")
    ax.set_xticks([1, 2, 3, 4, 5])
    ax.legend()
    ax.set_title("Action-chunking horizon")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def trajectory_figure(results: dict, path: Path) -> Path | None:
    """The best Ratatouille run among nine humans (3 static, 6 dynamic), chunks drawn."""
    from ratatouille.sim.evaluate import evaluate
    from ratatouille.sim.plots import trajectory_png
    from ratatouille.sim.scenarios import load_scenarios

    rs = runs_of(results, "ratatouille", "large")
    if not rs:
        return None
    best = max(rs, key=lambda r: r["overall"]["normalized_reward"])
    scenario = [sc for sc in load_scenarios("suite27") if sc.name == "circle_ccw_s3_d6"][0]
    out = evaluate(str(ROOT / best["checkpoint"]), [scenario], keep_logs=set(range(len(scenario.seeds))))
    outcomes = [r.outcome for r in out["results"]]
    # The first successful episode of the four is drawn (the caption lists all four outcomes).
    pick = next((i for i, o in enumerate(outcomes) if o == "goal"), 0)
    trajectory_png(out["logs"][pick], path)
    (path.with_suffix(".txt")).write_text(
        f"{best['run']['name']}, {scenario.name}: outcomes of the 4 suite seeds {outcomes}; drawn: seed "
        f"{scenario.seeds[pick]} ({outcomes[pick]})\n")
    return path


SHIELD = RESULTS / "shield"


def _shield_run(scenarios: str, tag: str) -> dict | None:
    p = SHIELD / f"{scenarios}__{tag}.json"
    return json.loads(p.read_text()) if p.exists() else None


def shield_section() -> str:
    """The safety shield's paired effect on the shipped policy (experiments/shield_eval.py's runs)."""
    chosen = SHIELD / "chosen_margin.json"
    if not chosen.exists():
        return "Pending: `python experiments/shield_eval.py` has not been run.\n"
    margin = json.loads(chosen.read_text())["margin"]
    lines = ["The first study's shipped policy with and without the safety shield (`docs/shield.md`) on the same episodes:",
             "B - A with a paired 95% bootstrap interval (2,000 resamples, seed 0). The margin is a clearance",
             f"between surfaces; {margin} m was chosen on `validation` only (highest SR, then lowest CPM), the",
             "default is the reward's too-close clearance. Goal (issue 13): CPM <= 0.005 and SR at least 0.05",
             "higher at no more than 10% longer NT.\n",
             "| scenarios | shield | SR | CPM | NT (s) | norm. reward | SR B - A | CPM B - A | NT B - A |",
             "|---|---|---|---|---|---|---|---|---|"]
    for s in ("suite27", "suite27_x10", "generated_test"):
        base = _shield_run(s, "none")
        if base is None:
            continue
        ra, ref_a = results_from_records(base["episodes"])
        lines.append(f"| `{s}` | none | " + " | ".join(fmt(base.get(k), f) for k, _, f in METRICS) + " | | | |")
        for tag, label in (("default", "default margin"), (f"margin_{margin}", f"margin {margin} m")):
            b = _shield_run(s, tag)
            if b is None:
                continue
            rb, ref_b = results_from_records(b["episodes"])
            d = paired_difference(ra, rb, ref_a, ref_b)
            cells = []
            for k, f in (("success_rate", "{:+.3f}"), ("collisions_per_meter", "{:+.4f}"), ("navigation_time", "{:+.2f}")):
                x = d[k]
                cells.append("-" if x["diff"] is None else
                             f"{f.format(x['diff'])} [{f.format(x['low'])}, {f.format(x['high'])}]")
            lines.append(f"| `{s}` | {label} | " + " | ".join(fmt(b.get(k), f) for k, _, f in METRICS) + " | "
                         + " | ".join(cells) + " |")
    lines += ["", "What the shield trades: at the default margin it stops the robot often (the simulator ends an",
              "episode after 1.5 s without progress: \"stuck\") and SR falls, while the normalised reward rises;",
              "at margin 0 it finishes more episodes but passes people closer than the reward's 0.22 m, so the",
              "too-close penalty lowers the normalised reward. Either way collisions fall by a factor of 3-10.",
              "", "Margins tried on `validation` (the policy alone first):\n", "| margin | SR | CPM | NT (s) |",
              "|---|---|---|---|"]
    for tag in ["none"] + [p.stem.split("__")[1] for p in sorted(SHIELD.glob("validation__margin_*.json"))]:
        v = _shield_run("validation", tag)
        if v is not None:
            lines.append(f"| {tag.replace('margin_', '')} | " + " | ".join(
                fmt(v.get(k), f) for k, _, f in METRICS[:3]) + " |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--trajectory", action="store_true", help="redraw the trajectory figure (runs one episode)")
    args = ap.parse_args(argv)
    study, results = load_study(), load_results()
    FIG.mkdir(parents=True, exist_ok=True)
    ablation_chart(results, FIG / "ablations.png")
    horizon_curve(results, FIG / "horizon.png")
    if args.trajectory:
        trajectory_figure(results, FIG / "trajectory_nine_humans.png")

    data_rows = ["| dataset | collection | episodes kept | samples | expert share |", "|---|---|---|---|---|"]
    for name, spec in study["datasets"].items():
        d = results.get(f"data_{name}")
        what = f"{spec['driver']}, {spec['scenarios']} x {spec['repeats']} seeds (seed {spec['seed']})" + (
            ", no clockwise paths" if spec.get("no_cw") else "")
        data_rows.append(f"| {name} | {what} | " + (f"{d['kept']}/{d['episodes']} | {d['samples']} | {d['expert_share']:.1%} |"
                                                    if d else "pending | | |"))
    names = [r["name"] for r in study["runs"]]
    done = sum(n in results for n in names)
    from report_v2 import section as study_v2_section

    parts = [
        "# The sim-to-sim study\n",
        study_v2_section(),
        "## The first study: 28k samples, `cpu_p960`\n",
        "Generated by `python experiments/report.py` from `experiments/results/*.json`, which",
        "`python experiments/run_study.py` writes (configuration: `experiments/study.yaml`, schedule",
        f"`{study['schedule']}`, evaluation on the 108 episodes of `{study['evaluation']['scenarios']}`).",
        f"Runs done: {done} of {len(names)}" + ("." if done == len(names) else
                                                 "; the rest show as pending and fill in when the study resumes.") + "\n",
        "## Data\n", "\n".join(data_rows), "",
        "## Base vs Ratatouille\n",
        "95% CIs: percentile bootstrap over the evaluation episodes (2,000 resamples, seed 0; `docs/simulator.md`,",
        "\"Intervals and paired comparison\"); \"-\" where a result file holds no per-episode records.\n",
        seed_table(results, [("Base", "base", "large"), ("Ratatouille", "ratatouille", "large"),
                             ("Base", "base", "small"), ("Ratatouille", "ratatouille", "small")]), "",
        "### Seed by seed\n", seed_pair_table(results), "",
        "## The first study's shipped policy against the goals\n", goal_table(results), "",
        "## Every run\n", run_table(results, names), "",
        "## Checkpoint selection (exported best against final weights)\n",
        "Every run, Base included, exports the weights of its best closed-loop validation score;",
        "`python experiments/final_weights.py` evaluates the same runs' final weights.\n",
        selection_table(results), "",
        "## Where the return goes (mean per episode by reward term, 108 episodes)\n",
        "Written by `python experiments/reward_terms.py`; the terms are those of `docs/simulator.md`.\n",
        terms_table(), "",
        "![ablations](figures/ablations.png)\n",
        "## Training length (the same data, 3x the steps: `cpu_p960_x3`)\n",
        run_table(results, ["ratatouille_s0", "ratatouille_long_s0", "base_s0", "base_long_s0"]), "",
        "## Selection noise (\"best\" judged on 54 validation episodes, not 27: `cpu_p960_val2`)\n",
        run_table(results, ["ratatouille_s0", "ratatouille_val2_s0"]), "",
        "## Action horizon\n", "H = 3 is the Ratatouille preset (3 seeds, the mean in the figure).\n",
        run_table(results, ["h1_s0", "h2_s0", "ratatouille_s0", "ratatouille_s1", "ratatouille_s2", "h4_s0", "h5_s0"]), "",
        "![horizon](figures/horizon.png)\n",
        "## Flip augmentation (trained without clockwise paths, evaluated on all)\n",
        group_table(results, ["ratatouille_s0", "no_flip_s0", "flip_nocw_s0", "no_flip_nocw_s0", "base_s0", "base_nocw_s0"]), "",
        "## The safety shield (the first study's shipped policy, `models/ratatouille_cpu_v1.pt`, paired)\n", shield_section(),
        "## Ratatouille among nine humans\n",
        "Circle (counter-clockwise), 3 static and 6 dynamic humans; the purple segments are the predicted",
        "3-step chunks every 2 s (`python experiments/report.py --trajectory`).",
        (FIG / "trajectory_nine_humans.txt").read_text() if (FIG / "trajectory_nine_humans.txt").exists() else "",
        "![trajectory](figures/trajectory_nine_humans.png)\n",
        "## Reproduce\n",
        "```bash\n.venv/bin/python experiments/run_study.py --commit   # resumes; --list shows progress\n"
        ".venv/bin/python experiments/reward_terms.py              # the reward-term table\n"
        ".venv/bin/python experiments/final_weights.py             # the checkpoint-selection table\n"
        ".venv/bin/python experiments/ship.py                      # the first study's policy (now models/ratatouille_cpu_v1.pt);\n"
        "                                                          # it refuses to overwrite a policy ship_v2.py shipped\n"
        ".venv/bin/python experiments/shield_eval.py               # the safety shield's paired evaluations\n"
        ".venv/bin/python experiments/report.py --trajectory\n```\n",
    ]
    discussion = ROOT / "experiments" / "discussion.md"
    if discussion.exists():
        parts += [discussion.read_text()]
    DOC.write_text("\n".join(parts))
    print(f"wrote {DOC.relative_to(ROOT)} ({done}/{len(names)} runs)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
