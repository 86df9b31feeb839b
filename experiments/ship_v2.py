"""Ship the study-at-scale's Ratatouille checkpoint chosen on validation: models/ratatouille_cpu.pt.

The rule (never a test set): among the finished ``ratatouille`` runs of experiments/study_v2.yaml
on a collected 100k dataset (any collection, not a subset), the highest "best" score of training, i.e. the normalised reward on the 108
validation episodes its exported weights achieved; and only if that beats the policy shipped
now, scored on the same 108 episodes. Otherwise the shipped policy stays and the card says why
(a product must not get worse because a study ran). The card (models/ratatouille_cpu.md) is
written from the run's result file, so every number in it comes from experiments/results/v2/;
``models/ratatouille_cpu.json`` records which run was shipped and which it replaced (the report
reads it). The first study's policy, shipped before any of these, is kept as
``models/ratatouille_cpu_v1.pt`` (older documents' figures refer to it); a study-v2 policy that
is replaced is named on the new card, and its checkpoint stays in its run directory.

    python experiments/ship_v2.py
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import os  # noqa: E402

from report_v2 import GOALS, RESULTS, ROOT, goal_rows, load, paired_rows  # noqa: E402

os.environ.setdefault("RATATOUILLE_CACHE", str(ROOT / "experiments" / "cache"))

from ratatouille.policy import load_policy  # noqa: E402
from ratatouille.policy.checkpoint import write_policy_contract  # noqa: E402
from ratatouille.policy.inference import write_onnx  # noqa: E402
from ratatouille.sim.metrics import fmt_interval  # noqa: E402

MODEL = ROOT / "models" / "ratatouille_cpu.pt"
CARD = ROOT / "models" / "ratatouille_cpu.md"
RECORD = ROOT / "models" / "ratatouille_cpu.json"
V1 = ROOT / "models" / "ratatouille_cpu_v1.pt"


#: Presets with every Ratatouille ingredient on: the recipe as cpu_long sets it, and the same at the
#: paper's weight decay coefficient (presets.yaml). An ablation or Base is never shipped.
RECIPE_PRESETS = ("ratatouille", "paper_weight_decay")


def candidates(study: dict, results: dict) -> list[dict]:
    full = {name for name, spec in study["datasets"].items() if "subset_of" not in spec}
    names = [r["name"] for r in study["runs"] if r["preset"] in RECIPE_PRESETS and r["data"] in full]
    return [results[n] for n in names if n in results]


def collector(spec: dict) -> str:
    """Who collected a dataset, in the card's words."""
    from ratatouille.sim.collect import expert_change_text, expert_from_spec, mix_from_spec

    what = ""
    if spec.get("expert"):
        what = ", ".join(f"`{k}` {t}" for k, t in expert_change_text(expert_from_spec(spec["expert"])).items())
    expert = f"the expert with {what} changed from the frozen expert's planner" if what else "the frozen expert"
    if spec["driver"] == "mix":
        mix = mix_from_spec(spec.get("mix") or {})
        return (f"the data-collection mix (the human-blind MPC drives and {expert} takes over "
                f"near people: when the humans' cost of the MPC's plan exceeds {mix.take_cost:g}, handing back "
                f"after {mix.release_steps} step(s) below {mix.release_cost:g}; docs/simulator.md)")
    if what:
        return f"{expert} (docs/simulator.md, \"An expert with more room\")"
    return "the frozen expert (docs/simulator.md)"


def bases_of(study: dict, results: dict, run: dict) -> list[tuple[str, str]]:
    """(name, data) of Base at the same seed and schedule on the same data; without one, every
    finished Base at that seed and schedule on other data ([]: none run)."""
    schedule = run.get("schedule", study["schedule"])
    bases = [(r["name"], r["data"]) for r in study["runs"]
             if r["preset"] == "base" and r["seed"] == run["seed"] and r["name"] in results
             and r.get("schedule", study["schedule"]) == schedule]
    same = [b for b in bases if b[1] == run["data"]]
    return same[:1] or bases


def main() -> int:
    study, results = load()
    runs = candidates(study, results)
    if not runs:
        print(f"no finished run of study v2 with the recipe ({', '.join(RECIPE_PRESETS)}) yet")
        return 1
    best = max(runs, key=lambda r: r["train"]["best_score"])
    record = json.loads(RECORD.read_text()) if RECORD.exists() else {}
    if record.get("run") == best["run"]["name"]:
        # the card is rewritten from the result files (new Base runs, wording), the model is not touched
        write_card(study, results, runs, best, record.get("replaced_run"), record.get("replaced_validation_score"))
        print(f"{best['run']['name']} is shipped already (validation {best['train']['best_score']:.3f}); "
              f"rewrote {CARD.relative_to(ROOT)}")
        return 0
    incumbent = shipped_validation_score(study, record)
    if incumbent is not None and incumbent >= best["train"]["best_score"]:
        print(f"kept {MODEL.relative_to(ROOT)}: its validation score {incumbent:.3f} is not beaten by "
              f"{best['run']['name']} ({best['train']['best_score']:.3f})")
        # The shipped run's own record (checkpoint, step, what it replaced) stays: its card cites it.
        RECORD.write_text(json.dumps({**record, "kept": str(MODEL.relative_to(ROOT)), "validation_score": incumbent,
                                      "best_candidate": best["run"]["name"],
                                      "best_candidate_validation_score": best["train"]["best_score"]},
                                     indent=1) + "\n")
        score_kept_model(study)
        return 0
    if not V1.exists() and MODEL.exists():
        shutil.copyfile(MODEL, V1)
        shutil.copyfile(MODEL.with_suffix(".md"), V1.with_suffix(".md"))
        write_policy_contract(V1, load_policy(V1).config)
        write_onnx(V1)
    shutil.copyfile(ROOT / best["checkpoint"], MODEL)
    write_policy_contract(MODEL, load_policy(MODEL).config)
    write_onnx(MODEL)          # the policy node's ONNX Runtime backend reads it (checked by hash)
    run, train = best["run"], best["train"]
    RECORD.write_text(json.dumps({"run": run["name"], "checkpoint": best["checkpoint"],
                                  "validation_score": train["best_score"], "best_step": train.get("best_step"),
                                  "replaced_run": record.get("run"), "replaced_validation_score": incumbent},
                                 indent=1) + "\n")
    write_card(study, results, runs, best, record.get("run"), incumbent)
    print(f"shipped {run['name']} -> {MODEL.relative_to(ROOT)} (validation {train['best_score']:.3f})")
    return 0


def write_card(study: dict, results: dict, runs: list[dict], best: dict, replaced_run: str | None,
               incumbent: float | None) -> None:
    """models/ratatouille_cpu.md for the shipped run ``best``, every number from the result files."""
    run, train = best["run"], best["train"]
    data = results[f"data_{run['data']}"]
    spec = study["datasets"][run["data"]]
    others = [f"{r['run']['name']} {r['train']['best_score']:.3f}" for r in runs if r is not best]
    if incumbent is not None and not replaced_run:   # a study run shipped before is listed above
        others.append(f"the policy shipped before it, now `models/ratatouille_cpu_v1.pt`, {incumbent:.3f}")
    elif replaced_run:
        others = [o + (" (shipped before it)" if o.startswith(replaced_run + " ") else "") for o in others]
    others = ", ".join(others) or "none yet"
    sets = study["evaluation"]["scenarios"]
    test_rows = ["| set | episodes | SR | CPM | NT (s) | normalised reward | outcomes |", "|---|---|---|---|---|---|---|"]
    for s in sets:
        e = best["evals"][s]
        ci = e["ci"]
        outcomes = ", ".join(f"{k} {v}" for k, v in sorted(e["outcomes"].items(), key=lambda kv: -kv[1]))
        test_rows.append(f"| {s} | {e['episodes']} | {fmt_interval(ci['success_rate'], '{:.3f}')} | "
                         f"{fmt_interval(ci['collisions_per_meter'], '{:.4f}')} | "
                         f"{fmt_interval(ci['navigation_time'], '{:.1f}')} | "
                         f"{fmt_interval(ci['normalized_reward'], '{:.3f}')} | {outcomes} |")
    from ratatouille.learn.presets import make_config
    cfg = make_config(run["preset"], run.get("schedule", study["schedule"]))
    bases = bases_of(study, results, run)
    same_data = bool(bases) and bases[0][1] == run["data"]
    if not bases:
        base_text = "Base has not been run at this seed yet."
    else:
        base_text = ("`" + bases[0][0] + "`, on the same data:" if same_data else
                     "Base on this run's data has not been run yet. Below is Base at the same seed on other "
                     "data (" + ", ".join(f"`{b}` on `{d}`" for b, d in bases) + "): these pairs differ in the "
                     "data as well as the recipe, so they are no evidence that the recipe beats Base.")
        base_text += "\n\n" + "\n".join(paired_rows(results, [(b, run["name"]) for b, _ in bases], sets))
    missed = [g for g in GOALS if not _met(best, g)]
    CARD.write_text(f"""# Model card: `ratatouille_cpu.pt`

The policy the main job and the policy node run: the full Ratatouille recipe (hybrid head with 3
omega bins, H = 3, path embedding 16, AdamW, flip augmentation, weight perturbation with reset to
best) trained by this project's trainer on simulated demonstrations (Data, below). It is run
`{run['name']}` of the study at scale (`experiments/study_v2.yaml`), chosen on validation by
`experiments/ship_v2.py`. `ratatouille info models/ratatouille_cpu.pt` prints its config and
provenance. The first study's policy is `models/ratatouille_cpu_v1.pt` (its own card); the policy
shipped before this one is named under Training.
{"" if run["preset"] == "ratatouille" else f"Its preset, `{run['preset']}`, is the recipe with AdamW's weight decay at {cfg.weight_decay:g}, the paper's coefficient (the `ratatouille` preset on this schedule uses {make_config('ratatouille', run.get('schedule', study['schedule'])).weight_decay:g}; docs/training.md, Presets)."}

## Data

`{run['data']}`: {collector(spec)}, on {spec.get('generated_train', 0):,} generator
training scenes and the suite's 27 scenario types x {spec['repeats']} fresh seeds (seed {spec['seed']});
goal-reaching episodes only: {data['kept']:,} of {data['episodes']:,} episodes, {data['samples']:,} samples.
No test scene or seed is in it (docs/simulator.md, "Seed ranges").

## Training

`ratatouille train --preset {run['preset']} --schedule {study['schedule']} --seed {run['seed']} --threads 1`
(docs/training.md, "The long CPU schedule"): {train['steps']:,} steps at batch {cfg.batch_size}, lr {cfg.lr:g}, weight
decay {cfg.weight_decay:g}, perturbation every {cfg.perturb_period:,} steps, "best" = normalised reward on
`{cfg.val_scenarios}` every {cfg.eval_every:,} steps from step {cfg.best_after:,}, with a {cfg.best_margin:g} margin. Exported weights: step {train.get('best_step')}, validation
normalised reward {train['best_score']:.3f}. Wall time: {train['elapsed_s'] / 60:.0f} min on the 2-core
CPU machine, one thread, beside a second training run. Candidates it beat on validation: {others}.

## Test sets (never used to choose; 95 % bootstrap intervals over episodes)

{chr(10).join(test_rows)}

## Against the goals

{chr(10).join(goal_rows(best))}

{"All goals are met." if not missed else f"{len(missed)} of {len(GOALS)} goals are missed; docs/results.md says by how much and what was tried."}

## Against Base (same schedule and seed; paired, B - A)

{base_text}

## Limits

Trained on simulated ORCA crowds with ground-truth human positions; not validated on the robot or
on perceived humans. The normalised reward is against the frozen expert of docs/simulator.md.
""")


def score_kept_model(study: dict) -> None:
    """The kept policy on the study's test sets, as a result file beside the runs' (for the report)."""
    import subprocess

    evals = {}
    for name in study["evaluation"]["scenarios"]:
        dest = RESULTS / "evals" / f"shipped__{name}.json"
        if not dest.exists():
            subprocess.run([sys.executable, "-m", "ratatouille.cli", "eval", "--checkpoint", str(MODEL), "--scenarios",
                            name, "--workers", "2", "--json", str(dest), "--no-progress"], cwd=ROOT, check=True,
                           stdout=subprocess.DEVNULL)
        doc = json.loads(dest.read_text())
        evals[name] = {k: doc[k] for k in ("success_rate", "collisions_per_meter", "navigation_time", "reward",
                                           "normalized_reward", "ci")}
        evals[name]["episodes"] = len(doc["episodes"])
        evals[name]["per_episode"] = str(dest.relative_to(ROOT))
    record = json.loads(RECORD.read_text())
    record["evals"] = evals
    RECORD.write_text(json.dumps(record, indent=1) + "\n")


def shipped_validation_score(study: dict, record: dict) -> float | None:
    """The policy shipped now, scored by the trainer's own rule on the schedule's validation set."""
    if not MODEL.exists():
        return None
    if record.get("run") or record.get("kept"):
        return float(record["validation_score"])   # a study-v2 checkpoint: scored by its training
    from ratatouille.learn.presets import make_config
    from ratatouille.sim.evaluate import make_closed_loop_evaluator

    cfg = make_config("ratatouille", study["schedule"])
    score = make_closed_loop_evaluator(cfg.val_scenarios, cfg.val_episodes, workers=2)(str(MODEL))["score"]
    print(f"shipped policy now: validation score {score:.3f}")
    return float(score)


def _met(result: dict, goal) -> bool:
    s, key, bound, op = goal
    v = result["evals"][s]["ci"][key]["mean"]
    return v >= bound if op == ">=" else v <= bound


if __name__ == "__main__":
    sys.exit(main())
