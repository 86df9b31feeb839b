"""How closely each study-v2 policy imitates the expert, and how mirror-symmetric it is.

For every finished run of ``experiments/study_v2.yaml`` (its ``runs/study_v2/<name>/policy.pt``):

* the first action of the decoded chunk against the expert's, on a seeded sample of the
  run's training states (``--samples``; the episodes its trainer kept for training, by the
  run's own seed and validation share): mean and median |omega error| and |v error|; training
  states, so this measures fit, not generalisation;
* which way it turns: the share of first actions whose omega falls in another of the hybrid
  head's three equal bins (left / straight / right) than the expert's, and the omega error on
  those and on the rest (for every head, so Base and Ratatouille compare);
* the L2 norm of all its weights (``weight_norm``): how far weight decay shrank the network;
* the mirror asymmetry: omega(s) + omega(flip(s)), which is 0 for a policy that turns left in
  a mirrored scene exactly as much as it turns right in the original (flip augmentation
  trains towards it);
* the outcomes of its ``suite27_x10`` episodes by path shape (from the per-episode file).

Each run is scored twice: its exported ``policy.pt`` (the best on validation) and the network
of its last step (``last.pt``), so an earlier export cannot explain a gap. Writes
``experiments/results/v2/imitation_error.json`` (merged into what is there, so a checkout
without the run directories keeps the recorded figures) and prints a table; docs/results.md's
discussion (experiments/discussion_v2.md) cites it.

    OMP_NUM_THREADS=1 python experiments/imitation_error.py [--samples 4096] [--only RUN,...]
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

import numpy as np
import torch
import yaml

from ratatouille.policy.heads import omega_bin

ROOT = Path(__file__).resolve().parents[1]
STUDY = ROOT / "experiments" / "study_v2.yaml"


@torch.inference_mode()
def fit_figures(policy, data, idx: torch.Tensor) -> dict:
    """Imitation error and mirror asymmetry of ``policy`` on the states ``idx`` of ``data``."""
    states, target, _ = data.batch(idx, policy.config.horizon)
    first = policy.predict_action_chunk(states)[:, 0].numpy()
    mirrored = policy.predict_action_chunk(states.flipped(torch.ones(len(idx), dtype=torch.bool)))[:, 0].numpy()
    expert = target[:, 0].numpy()
    omega_err, v_err = np.abs(first[:, 1] - expert[:, 1]), np.abs(first[:, 0] - expert[:, 0])
    asym = np.abs(first[:, 1] + mirrored[:, 1])
    # The hybrid head's three omega bins (left / straight / right), applied to any head's action:
    # how often the first action turns the other way than the expert's, and what that costs.
    omega_max, bins = policy.config.omega_max, policy.config.omega_bins
    wrong = (omega_bin(torch.from_numpy(first[:, 1]), omega_max, bins)
             != omega_bin(torch.from_numpy(expert[:, 1]), omega_max, bins)).numpy()
    extra = {}
    sequences = getattr(policy.head, "sequences", None)
    if sequences is not None:
        # The hybrid head decodes the most probable bin sequence; deciding the first step's bin by
        # its total probability (then that bin's best sequence) is the alternative for a policy
        # that executes only the first step.
        out = policy(states)
        first_bin = sequences[:, 0]
        marginal = torch.stack([out.probs[:, first_bin == b].sum(-1) for b in range(bins)], -1).argmax(-1)
        k = out.probs.masked_fill(first_bin[None, :] != marginal[:, None], -1.0).argmax(-1)
        by_marginal = out.chunks[torch.arange(len(k)), k, 0].numpy()
        extra = {"omega_abs_error_mean_first_bin_decode": float(np.abs(by_marginal[:, 1] - expert[:, 1]).mean()),
                 "first_bin_decode_differs_share": float((first_bin[out.logits.argmax(-1)] != marginal)
                                                         .float().mean())}
    return {**extra, "omega_abs_error_mean": float(omega_err.mean()), "omega_abs_error_median": float(np.median(omega_err)),
            "v_abs_error_mean": float(v_err.mean()), "v_abs_error_median": float(np.median(v_err)),
            "mirror_asymmetry_median": float(np.median(asym)), "mirror_asymmetry_p90": float(np.quantile(asym, 0.9)),
            "omega_wrong_bin_share": float(wrong.mean()),
            "omega_abs_error_mean_right_bin": float(omega_err[~wrong].mean()),
            "omega_abs_error_mean_wrong_bin": float(omega_err[wrong].mean()) if wrong.any() else None,
            "omega_error_share_from_wrong_bin": float(omega_err[wrong].sum() / omega_err.sum())}


def outcomes_by_shape(per_episode: Path) -> dict:
    """``suite27_x10`` outcome counts per path shape (straight, circle_cw, circle_ccw)."""
    counts: dict[str, Counter] = {}
    for ep in json.loads(per_episode.read_text())["episodes"]:
        shape = ep["scenario"].rsplit("_s", 1)[0]
        counts.setdefault(shape, Counter())[ep["outcome"]] += 1
    return {shape: dict(sorted(c.items())) for shape, c in sorted(counts.items())}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--samples", type=int, default=4096, help="training states scored per run")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--only", default="", help="comma-separated run names (default: every finished run)")
    args = ap.parse_args(argv)
    only = {n for n in args.only.split(",") if n}
    torch.set_num_threads(1)
    from ratatouille.learn.dataset import DemoDataset
    from ratatouille.policy.checkpoint import load_policy

    from ratatouille.policy.checkpoint import build_from_payload, read_checkpoint

    study = yaml.safe_load(STUDY.read_text())
    work, results = ROOT / study["work"], ROOT / study["results"]
    out = results / "imitation_error.json"
    rows = json.loads(out.read_text()) if out.exists() else {}
    datasets: dict[str, DemoDataset] = {}
    scored = 0
    for run in study["runs"]:
        if only and run["name"] not in only:
            continue
        checkpoint, last = work / run["name"] / "policy.pt", work / run["name"] / "last.pt"
        data_path = work / "data" / f"{run['data']}.npz"
        if not checkpoint.exists() or not data_path.exists():
            continue
        if run["data"] not in datasets:
            datasets[run["data"]] = DemoDataset.load(data_path)
        cfg = json.loads((work / run["name"] / "config.json").read_text())      # what the trainer ran
        data, _ = datasets[run["data"]].split_by_episode(cfg["val_fraction"], cfg["seed"])   # its split
        idx = torch.from_numpy(np.random.default_rng(args.seed).choice(len(data), args.samples, replace=False))
        policy = load_policy(checkpoint)
        row = {"preset": run["preset"], "samples": args.samples, "states": "training split",
               # the L2 norm of all its weights: how far weight decay shrank the network
               "weight_norm": float(torch.sqrt(sum((p.detach() ** 2).sum() for p in policy.parameters()))),
               **fit_figures(policy, data, idx)}
        if last.exists():
            payload = read_checkpoint(last)
            row["last_step"] = int(payload["step"])
            row["last"] = fit_figures(build_from_payload(payload, str(last)), data, idx)
        per_episode = results / "evals" / f"{run['name']}__suite27_x10.json"
        if per_episode.exists():
            row["suite27_x10_outcomes"] = outcomes_by_shape(per_episode)
        rows[run["name"]] = row
        scored += 1
        last_err = f"  (last step: {row['last']['omega_abs_error_mean']:.4f})" if "last" in row else ""
        print(f"{run['name']:<20} |omega err| mean {row['omega_abs_error_mean']:.4f}{last_err} median "
              f"{row['omega_abs_error_median']:.4f}  |v err| mean {row['v_abs_error_mean']:.4f}  "
              f"mirror asymmetry median {row['mirror_asymmetry_median']:.4f} p90 {row['mirror_asymmetry_p90']:.4f}  "
              f"wrong bin {row['omega_wrong_bin_share']:.3f} (error {row['omega_abs_error_mean_wrong_bin']:.3f}; "
              f"right bin {row['omega_abs_error_mean_right_bin']:.4f})", flush=True)
    if not scored:
        print(f"no finished run with its data under {work.relative_to(ROOT)}: {out.relative_to(ROOT)} left as it is")
        return 1
    out.write_text(json.dumps(rows, indent=1) + "\n")
    print(f"wrote {out.relative_to(ROOT)} ({scored} runs scored now)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
