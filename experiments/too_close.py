"""How close the study-v2 policies pass people, and what that costs their normalised reward.

Reads the per-episode files of every scored run (``experiments/results/v2/evals``) and reports,
per run and test set: the too-close steps (clearance under the reward's 0.22 m, -15 each) per
episode and the share of episodes with any, the per-episode smallest clearance (p10 and p50),
the normalised reward, and the normalised reward with the too-close penalty taken out of the
policy's return (an accounting figure: how much of the gap to the expert that one term is, not
a score). No simulation; writes ``experiments/results/v2/too_close.json``.

    python experiments/too_close.py
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
EVALS = ROOT / "experiments" / "results" / "v2" / "evals"
OUT = ROOT / "experiments" / "results" / "v2" / "too_close.json"


def figures(episodes: list[dict], penalty: float) -> dict:
    """Too-close figures of one run on one test set (``penalty``: the reward per too-close step)."""
    steps = np.array([e["terms"].get("too_close", 0.0) / penalty for e in episodes])
    clear = np.array([np.inf if e["min_clearance"] is None else e["min_clearance"] for e in episodes])
    ret = np.array([e["reward"] for e in episodes])
    ref = np.array([e["expert_reward"] for e in episodes], dtype=float)
    penalties = np.array([e["terms"].get("too_close", 0.0) for e in episodes])
    return {"episodes": len(episodes), "too_close_steps_per_episode": float(steps.mean()),
            "episodes_with_too_close": float(np.mean(steps > 0)),
            "min_clearance_p10": float(np.percentile(clear, 10)),
            "min_clearance_p50": float(np.percentile(clear, 50)),
            "normalized_reward": float(ret.sum() / ref.sum()),
            "normalized_reward_without_too_close": float((ret - penalties).sum() / ref.sum())}


def main() -> int:
    from ratatouille.sim.reward import RewardConfig

    penalty = RewardConfig().too_close
    doc = {}
    for path in sorted(EVALS.glob("*__*.json")):
        run, test_set = path.stem.split("__")
        doc.setdefault(run, {})[test_set] = figures(json.loads(path.read_text())["episodes"], penalty)
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print("| run | test set | too-close steps / episode | episodes with any | min clearance p10 | p50 "
          "| normalised reward | without the too-close penalty |")
    print("|---|---|---|---|---|---|---|---|")
    for run, sets in doc.items():
        for name, f in sets.items():
            print(f"| {run} | {name} | {f['too_close_steps_per_episode']:.2f} | {f['episodes_with_too_close']:.2f} "
                  f"| {f['min_clearance_p10']:.3f} | {f['min_clearance_p50']:.3f} | {f['normalized_reward']:.3f} "
                  f"| {f['normalized_reward_without_too_close']:.3f} |")
    print(f"wrote {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
