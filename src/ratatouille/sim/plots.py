"""Pictures of evaluations: success bars, trajectory PNGs and episode GIFs (matplotlib Agg)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402

from .rollout import rollout  # noqa: E402


def success_error(per_scenario: dict) -> np.ndarray | None:
    """The (2, n) distances below and above each success rate to its interval's ends.

    From each summary's ``ci`` entry (:func:`~ratatouille.sim.metrics.bootstrap_intervals`);
    None when any summary has no interval (then no error bars are drawn).
    """
    err = []
    for m in per_scenario.values():
        iv = (m.get("ci") or {}).get("success_rate") or {}
        if iv.get("low") is None or iv.get("high") is None:
            return None
        sr = m["success_rate"]
        err.append((max(sr - iv["low"], 0.0), max(iv["high"] - sr, 0.0)))
    return np.array(err, dtype=float).T if err else None


def success_bars(per_scenario: dict, out: str | Path, title: str = "") -> Path:
    """Bar chart of the success rate per scenario, with its bootstrap interval as error bars
    where the summaries carry one (``ci``, as ``ratatouille eval`` adds)."""
    names = list(per_scenario)
    sr = [per_scenario[n]["success_rate"] for n in names]
    yerr = success_error(per_scenario)
    fig, ax = plt.subplots(figsize=(max(6, 0.35 * len(names)), 4))
    ax.bar(range(len(names)), sr, color="tab:green", yerr=yerr, capsize=2 if yerr is not None else 0,
           error_kw={"elinewidth": 0.8, "ecolor": "k"})
    ax.set_xticks(range(len(names)), names, rotation=75, fontsize=7)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate" if yerr is None else "success rate (95% bootstrap CI)")
    ax.set_title(title)
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def _chunk_xy(pose: np.ndarray, chunk: np.ndarray | None, dt: float) -> np.ndarray | None:
    if chunk is None or not np.all(np.isfinite(chunk)):
        return None
    return np.vstack([pose[None, :2], rollout(pose, np.clip(chunk, [0, -1], [1, 1])[None], dt)[0, :, :2]])


#: Human colours, by kind (the legend of every episode picture says the same).
HUMAN_KINDS = {"standing": "tab:gray", "walking": "tab:orange", "aggressive walker": "tab:red"}


def _setup(ax, ep: dict) -> None:
    path = ep["path"]
    ax.plot(path[:, 0], path[:, 1], "k--", lw=0.8, label="taught path")
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"{ep['scenario']} seed {ep['seed']}: {ep['outcome']}", fontsize=9)
    kinds = {_kind(ep, i) for i in range(len(ep["dynamic"]))}
    for kind, colour in HUMAN_KINDS.items():
        if kind in kinds:      # legend entries only for the kinds in this episode
            ax.plot([], [], "o", color=colour, alpha=0.6, label=f"person: {kind}")


def _kind(ep: dict, i: int) -> str:
    if not ep["dynamic"][i]:
        return "standing"
    return "aggressive walker" if ep["aggressive"][i] else "walking"


def _human_colour(ep: dict, i: int) -> str:
    return HUMAN_KINDS[_kind(ep, i)]


def trajectory_png(ep: dict, out: str | Path) -> Path:
    """Robot and human trajectories of one logged episode, with chunks drawn every 8 steps."""
    lg = ep["log"]
    poses, humans = np.array(lg.poses), np.array(lg.humans)
    fig, ax = plt.subplots(figsize=(6, 6))
    _setup(ax, ep)
    for i in range(humans.shape[1]):
        c = _human_colour(ep, i)
        ax.plot(humans[:, i, 0], humans[:, i, 1], color=c, lw=0.8, alpha=0.7)
        ax.add_patch(plt.Circle(humans[-1, i], ep["human_radius"], color=c, alpha=0.5))
    ax.plot(poses[:, 0], poses[:, 1], color="tab:blue", lw=1.5, label="robot")
    ax.add_patch(plt.Circle(poses[-1, :2], ep["robot_radius"], color="tab:blue", alpha=0.5))
    labelled = False
    for k in range(0, len(lg.chunks), 8):
        xy = _chunk_xy(poses[k], lg.chunks[k], ep["dt"])
        if xy is not None:
            # Drawn over the driven path: markers at each predicted step keep it visible.
            ax.plot(xy[:, 0], xy[:, 1], color="tab:purple", lw=2.0, marker="o", ms=3,
                    label=None if labelled else "predicted chunk")
            labelled = True
    ax.legend(loc="upper right", fontsize=7)
    fig.tight_layout()
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out


def episode_gif(ep: dict, out: str | Path, fps: int = 8) -> Path:
    """Animation of one logged episode: robot, humans and the predicted action chunk."""
    lg = ep["log"]
    poses, humans = np.array(lg.poses), np.array(lg.humans)
    fig, ax = plt.subplots(figsize=(5, 5))
    _setup(ax, ep)
    allxy = np.vstack([poses[:, :2], humans.reshape(-1, 2), ep["path"]])
    lo, hi = allxy.min(axis=0) - 1.0, allxy.max(axis=0) + 1.0
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    robot = plt.Circle(poses[0, :2], ep["robot_radius"], color="tab:blue", alpha=0.6)
    ax.add_patch(robot)
    heads = [plt.Circle(humans[0, i], ep["human_radius"], color=_human_colour(ep, i), alpha=0.6)
             for i in range(humans.shape[1])]
    for h in heads:
        ax.add_patch(h)
    (trail,) = ax.plot([], [], color="tab:blue", lw=1.0)
    (chunk_line,) = ax.plot([], [], color="tab:purple", lw=2.0, marker="o", ms=2)
    label = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", fontsize=8)
    ax.plot([], [], color="tab:blue", lw=1.0, label="robot")
    ax.plot([], [], color="tab:purple", lw=2.0, marker="o", ms=2, label="executed chunk")
    ax.legend(loc="upper right", fontsize=6)

    def frame(k):
        robot.center = tuple(poses[k, :2])
        for i, h in enumerate(heads):
            h.center = tuple(humans[k, i])
        trail.set_data(poses[: k + 1, 0], poses[: k + 1, 1])
        xy = _chunk_xy(poses[k], lg.chunks[k], ep["dt"]) if k < len(lg.chunks) else None
        chunk_line.set_data(*(xy.T if xy is not None else ([], [])))
        label.set_text(f"t = {ep['dt'] * k:.2f} s")
        return [robot, trail, chunk_line, label, *heads]

    anim = FuncAnimation(fig, frame, frames=len(poses), blit=False)
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    anim.save(out, writer=PillowWriter(fps=fps))
    plt.close(fig)
    return out
