"""Training-curve plot (matplotlib, headless)."""

from __future__ import annotations

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def _read(path: Path) -> list[dict]:
    if not path.exists():
        return []
    with path.open() as f:
        return list(csv.DictReader(f))


def plot_training_curves(run_dir: str | Path) -> Path:
    """Plot ``train.csv`` / ``eval.csv`` of a run into ``curves.png``; returns its path."""
    run = Path(run_dir)
    train, evals = _read(run / "train.csv"), _read(run / "eval.csv")
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    if train:
        ax1.plot([int(r["step"]) for r in train], [float(r["loss"]) for r in train], label="train loss")
    if evals:
        steps = [int(r["step"]) for r in evals]
        ax1.plot(steps, [float(r["val_loss"]) for r in evals], label="validation loss")
        ax2.plot(steps, [float(r["score"]) for r in evals], label="score")
        ax2.plot(steps, [float(r["best_score"]) for r in evals], "--", label="best score")
        for r in evals:
            if "perturb" in r["event"]:
                ax2.axvline(int(r["step"]), color="grey", alpha=0.3, lw=0.8)
    ax1.set_ylabel("loss")
    ax1.set_yscale("log")
    ax1.legend()
    ax2.set_xlabel("step")
    ax2.set_ylabel("score (higher is better)")
    ax2.legend()
    ax2.set_title("grey lines: weight perturbations", fontsize=8)
    fig.tight_layout()
    out = run / "curves.png"
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return out
