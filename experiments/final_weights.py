"""Checkpoint selection as an ingredient: each run's final weights against its exported "best".

Every run of the study, Base included, exports the weights of its best closed-loop validation
score (20 evaluations on 27 validation episodes), so Base gets a model selection that naive BC
does not have. This evaluates each Base and Ratatouille run's *final* weights (``last.pt``,
the network at the last step) on the 108 suite episodes and writes
experiments/results/final_weights.json, which experiments/report.py tabulates.

    python experiments/final_weights.py [--workers 2]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run_study import RESULTS, ROOT, load_study  # noqa: E402

OUT = RESULTS / "final_weights.json"
RUNS = ["base_s0", "base_s1", "base_s2", "ratatouille_s0", "ratatouille_s1", "ratatouille_s2"]
KEYS = ("success_rate", "collisions_per_meter", "navigation_time", "normalized_reward")


def main(argv: list[str] | None = None) -> int:
    from ratatouille.policy.checkpoint import read_checkpoint
    from ratatouille.sim.evaluate import evaluate, expert_reference
    from ratatouille.sim.scenarios import load_scenarios

    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    suite = load_scenarios(load_study()["evaluation"]["scenarios"])
    reference = expert_reference(suite, args.workers)
    doc = {}
    for name in RUNS:
        last = ROOT / "runs" / "study" / name / "last.pt"
        if not (RESULTS / f"{name}.json").exists() or not last.exists():
            print(f"{name}: no finished run with last.pt here; skipped")
            continue
        step = int(read_checkpoint(last)["step"])
        res = evaluate(str(last), suite, args.workers, reference)
        doc[name] = {"step": step, **{k: res["overall"][k] for k in KEYS}}
        print(f"{name} final (step {step}): " + " ".join(f"{k} {doc[name][k]:.4f}" for k in KEYS), flush=True)
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
