"""The safety shield's effect on the shipped policy: paired evaluations, and the margin chosen on validation.

Runs ``ratatouille eval`` on the same episodes without the shield, with the default margin
(``ShieldConfig().margin``, the reward's too-close clearance) and with each margin of ``MARGINS``
on the validation suite only; the margin with the highest validation SR (ties: the lower CPM) is
then evaluated on the test sets. Every run writes its per-episode JSON to
``experiments/results/shield/``; ``experiments/report.py`` turns them into the report's shield
section (paired differences with intervals). Resumable: a run whose JSON exists is skipped.

    python experiments/shield_eval.py [--workers 1]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run_study import ROOT  # noqa: E402  (sets RATATOUILLE_CACHE to the study's)

OUT = ROOT / "experiments" / "results" / "shield"
MODEL = "models/ratatouille_cpu.pt"
MARGINS = (0.0, 0.05, 0.1, 0.15, 0.22)
VALIDATION = "validation"
TEST_SETS = ("suite27", "suite27_x10", "generated_test")


def run(scenarios: str, tag: str, workers: int, margin: float | None = None, shield: bool = True) -> dict:
    out = OUT / f"{scenarios}__{tag}.json"
    if not out.exists():
        cmd = [sys.executable, "-m", "ratatouille.cli", "eval", "--checkpoint", MODEL, "--scenarios", scenarios,
               "--workers", str(workers), "--no-progress", "--json", str(out)]
        if shield:
            cmd += ["--shield"] + ([] if margin is None else ["--shield-margin", str(margin)])
        print("[shield]", " ".join(cmd[2:]), flush=True)
        subprocess.run(cmd, cwd=ROOT, check=True, env={**os.environ, "OMP_NUM_THREADS": "1"},
                       stdout=subprocess.DEVNULL)
    return json.loads(out.read_text())


def chosen_margin(workers: int) -> float:
    """The margin of the highest validation SR (ties: the lower CPM, then the smaller margin)."""
    scores = []
    for m in MARGINS:
        d = run(VALIDATION, f"margin_{m}", workers, m)
        scores.append((-d["success_rate"], d["collisions_per_meter"], m))
    return sorted(scores)[0][2]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args()
    OUT.mkdir(parents=True, exist_ok=True)
    run(VALIDATION, "none", args.workers, shield=False)
    margin = chosen_margin(args.workers)
    (OUT / "chosen_margin.json").write_text(json.dumps({"margin": margin, "on": VALIDATION, "candidates": MARGINS}))
    for s in TEST_SETS:
        run(s, "none", args.workers, shield=False)
        run(s, "default", args.workers)
        run(s, f"margin_{margin}", args.workers, margin)
    print(f"[shield] chosen margin {margin} m on {VALIDATION}; results in {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
