"""Where the return goes: mean reward per episode, term by term, on the 108 suite episodes.

Evaluates the expert (the reference of the normalised reward) and the study's finished
Base and Ratatouille runs on the large dataset, and writes
experiments/results/reward_terms.json, which experiments/report.py tabulates. A few
minutes on one core (the expert's sampling MPC is most of it).

    python experiments/reward_terms.py [--workers 2]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from run_study import RESULTS, ROOT, load_study  # noqa: E402

OUT = RESULTS / "reward_terms.json"


def mean_terms(results) -> dict:
    """Mean over episodes of each reward term (a term an episode never met counts as 0)."""
    keys = sorted({k for r in results for k in r.terms})
    n = max(len(results), 1)
    return {k: sum(r.terms.get(k, 0.0) for r in results) / n for k in keys}


def main(argv: list[str] | None = None) -> int:
    from ratatouille.sim.evaluate import evaluate

    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--workers", type=int, default=1)
    args = ap.parse_args(argv)
    suite = load_study()["evaluation"]["scenarios"]
    drivers = {"expert": "expert"}
    for name in ("base_s0", "base_s1", "base_s2", "ratatouille_s0", "ratatouille_s1", "ratatouille_s2"):
        p = RESULTS / f"{name}.json"
        if p.exists():
            drivers[name] = str(ROOT / json.loads(p.read_text())["checkpoint"])
    doc = {"scenarios": suite, "models": {}}
    for name, spec in drivers.items():
        res = evaluate(spec, suite, args.workers)
        doc["models"][name] = {"reward": res["overall"]["reward"], "terms": mean_terms(res["results"])}
        print(f"{name}: reward {res['overall']['reward']:.1f} " +
              " ".join(f"{k} {v:.1f}" for k, v in doc["models"][name]["terms"].items()), flush=True)
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
