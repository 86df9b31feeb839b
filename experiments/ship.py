"""Ship the study's best Ratatouille checkpoint: models/ratatouille_cpu.pt and its card.

"Best" is the highest normalised reward on the 108 evaluation episodes among the
finished runs of the ``ratatouille`` preset on the ``large`` dataset (the paper's
primary simulation metric). The card is written from the run's result file, so
every number in it comes from experiments/results/.

    python experiments/ship.py

Since the study at scale, ``models/ratatouille_cpu.pt`` is ``experiments/ship_v2.py``'s (it records
the run in ``models/ratatouille_cpu.json``) and the first study's policy is kept as
``models/ratatouille_cpu_v1.pt``; this script then refuses rather than overwrite the shipped policy.
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run_study import RESULTS, ROOT, load_study  # noqa: E402

from ratatouille.policy import load_policy  # noqa: E402
from ratatouille.policy.checkpoint import write_policy_contract  # noqa: E402
from ratatouille.policy.inference import write_onnx  # noqa: E402

MODEL = ROOT / "models" / "ratatouille_cpu.pt"
CARD = ROOT / "models" / "ratatouille_cpu.md"


#: The issue-7 goals for the shipped policy on the 108 suite episodes: (metric, bound, direction).
GOALS = [("success_rate", 0.90, ">="), ("collisions_per_meter", 0.01, "<="), ("normalized_reward", 0.90, ">=")]


def ratatouille_runs(results: list[dict]) -> list[dict]:
    """The finished runs of the full recipe on the large dataset (the candidates for shipping)."""
    return [r for r in results if "run" in r and r["run"]["preset"] == "ratatouille" and r["run"]["data"] == "large"]


def best_run(runs: list[dict]) -> dict:
    """The shipping rule: the highest normalised reward on the 108 episodes."""
    return max(runs, key=lambda r: r["overall"]["normalized_reward"])


def main() -> int:
    record = ROOT / "models" / "ratatouille_cpu.json"
    if record.exists():
        shipped = json.loads(record.read_text()).get("run", "?")
        print(f"error: {MODEL.relative_to(ROOT)} is the study at scale's {shipped} ({record.relative_to(ROOT)}); "
              "experiments/ship_v2.py ships it. The first study's policy is models/ratatouille_cpu_v1.pt",
              file=sys.stderr)
        return 2
    study = load_study()
    runs = ratatouille_runs([json.loads(p.read_text()) for p in sorted(RESULTS.glob("*.json"))])
    if not runs:
        print("no finished ratatouille run on the large dataset yet")
        return 1
    best = best_run(runs)
    shutil.copyfile(ROOT / best["checkpoint"], MODEL)
    # The state node reads the shipped model's state contract beside it (ratatouille.core.contract).
    write_policy_contract(MODEL, load_policy(MODEL).config)
    write_onnx(MODEL)          # the policy node's ONNX Runtime backend reads it (checked by hash)
    run, o, data = best["run"], best["overall"], json.loads((RESULTS / "data_large.json").read_text())
    spec = study["datasets"]["large"]
    others = ", ".join(f"{r['run']['name']} {r['overall']['normalized_reward']:.3f}" for r in runs if r is not best)
    groups = "; ".join(f"{g} SR {v['success_rate']:.3f}, normalised {v['normalized_reward']:.3f}"
                       for g, v in best["per_group"].items())
    outcomes = ", ".join(f"{v} {k}" for k, v in sorted(best["outcomes"].items(), key=lambda kv: -kv[1]))
    CARD.write_text(f"""# Model card: `ratatouille_cpu.pt`

The policy the main job runs: the full Ratatouille recipe (hybrid head with 3 omega bins, H = 3,
path embedding 16, AdamW lr 1e-3 / weight decay 5e-3, flip augmentation, weight perturbation with
reset to best) trained by this project's trainer on simulated demonstrations. It is study run
`{run['name']}` (written by `experiments/ship.py` from `experiments/results/{run['name']}.json`).
`ratatouille info models/ratatouille_cpu.pt` prints its config and provenance.

## Data

`{spec['driver']}` driver (path-tracking MPC, the privileged expert taking over when humans require it)
on the 27 scenario types x {spec['repeats']} fresh seeds (seed {spec['seed']}; never an evaluation seed),
successful episodes only: {data['kept']} of {data['episodes']} episodes, {data['samples']:,} samples,
{data['expert_share']:.1%} of actions the expert's (the paper's real data: 27 %).

## Training

`ratatouille train --preset ratatouille --schedule {study['schedule']} --seed {run['seed']} --threads 1`:
4,800 steps, batch 256, perturbation every 960 steps (see `src/ratatouille/learn/presets/presets.yaml`
for why not the paper's ratio), "best" = closed-loop normalised reward on the 27 validation
episodes every 240 steps (best {best['train']['best_score']:.3f}). Wall time of its last sitting on
the project's 2-core CPU machine, shared with other jobs: {best['train']['elapsed_s']:.0f} s.

## Scores on the 108 suite episodes (`ratatouille eval --scenarios suite27`)

| SR | CPM | NT (s) | reward | normalised reward |
|---|---|---|---|---|
| {o['success_rate']:.3f} | {o['collisions_per_meter']:.4f} | {o['navigation_time']:.1f} | {o['reward']:.1f} | {o['normalized_reward']:.3f} |

Outcomes: {outcomes}. By path: {groups}.
Chosen as the best of the finished seeds by this same suite's normalised reward (others: {others}),
so these figures are slightly optimistic for a fresh seed.

**The issue-7 goals (SR >= 0.90, CPM <= 0.01, normalised reward >= 0.9) are not met**; see
`docs/results.md` for by how much, what was tried and why we think so.

## Limits

Trained on simulated ORCA crowds with ground-truth human positions; not validated on the robot, on
perceived humans, or in crowds denser than 9 people. `models/no_perturbation_cpu.pt` (its own card)
is the earlier shipped policy, kept for comparison.
""")
    print(f"shipped {run['name']} -> {MODEL.relative_to(ROOT)} (normalised reward {o['normalized_reward']:.3f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
