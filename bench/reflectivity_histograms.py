"""Reflectivity statistics of the network's input: real scans vs the two synthetic renderings.

    python bench/reflectivity_histograms.py [--real-dir DIR (default: real_ouster in the external data folder, perception.real_data)] [--frames 60] [--figure PATH]

For each source: the histogram of the 8-bit reflectivity channel (``reflec >> 8``) over returned
pixels (each frame weighted equally), the share of saturated returns, the median and 90th
percentile, and the share of pixels with a reflectivity but no range; and the Jensen-Shannon
distance (base 2: 0 = the same, 1 = disjoint) of each synthetic histogram to the real one. Not a
pass/fail test: the figures go into docs/perception.md. The last line is a JSON summary.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))

from ratatouille.perception.clutter import realistic_scene  # noqa: E402
from ratatouille.perception.preprocess import reflec_to_u8  # noqa: E402
from ratatouille.perception.real_data import DEFAULT_REAL_DIR, load_scans  # noqa: E402
from ratatouille.perception.render import random_scene  # noqa: E402
from ratatouille.perception.synth_data import REALISTIC_SENSOR, make_renderer  # noqa: E402

BINS = np.arange(0, 257, 8)


def frame_stats(reflec: np.ndarray, range_counts: np.ndarray) -> dict:
    v = range_counts > 0
    u8 = reflec_to_u8(reflec[v]).astype(np.float64)
    hist = np.histogram(u8, bins=BINS)[0].astype(np.float64)
    return {"hist": hist / max(hist.sum(), 1), "saturated": float(np.mean(reflec[v] == 65535)) if v.any() else 0.0,
            "median": float(np.median(u8)) if u8.size else 0.0, "p90": float(np.percentile(u8, 90)) if u8.size else 0.0,
            "reflec_without_range": float(np.mean((reflec > 0) & ~v))}


def summarise(stats: list[dict]) -> dict:
    out = {"frames": len(stats), "hist": np.mean([s["hist"] for s in stats], axis=0)}
    for k in ("saturated", "median", "p90", "reflec_without_range"):
        vals = np.array([s[k] for s in stats])
        out[k] = {"mean": round(float(vals.mean()), 3), "min": round(float(vals.min()), 3),
                  "max": round(float(vals.max()), 3)}
    return out


def js_distance(p: np.ndarray, q: np.ndarray) -> float:
    p, q = p / p.sum(), q / q.sum()
    m = (p + q) / 2

    def kl(a, b):
        nz = a > 0
        return float(np.sum(a[nz] * np.log2(a[nz] / b[nz])))

    return float(np.sqrt(max(0.5 * kl(p, m) + 0.5 * kl(q, m), 0.0)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--real-dir", default=str(DEFAULT_REAL_DIR))
    ap.add_argument("--frames", type=int, default=60, help="synthetic frames per rendering")
    ap.add_argument("--seed", type=int, default=9)
    ap.add_argument("--figure", default="", help="write the histograms here (PNG)")
    args = ap.parse_args()

    sources = {"real": summarise([frame_stats(s.reflec, s.range) for s in load_scans(args.real_dir)])}
    old = make_renderer(1024)
    new = make_renderer(1024, REALISTIC_SENSOR)
    old_stats, new_stats = [], []
    for i in range(args.frames):
        rng = np.random.default_rng(args.seed * 100_000 + i)
        f = old.render(random_scene(rng, old.ground_z), rng)
        old_stats.append(frame_stats(f.reflec, f.range))
        rng = np.random.default_rng(args.seed * 100_000 + i)
        f = new.render(realistic_scene(rng, new.ground_z), rng)
        new_stats.append(frame_stats(f.reflec, f.range))
    sources["synthetic_v1 (random_scene, percentile99)"] = summarise(old_stats)
    sources["synthetic_v2 (realistic_scene, ouster)"] = summarise(new_stats)
    real_hist = sources["real"]["hist"]
    for name, s in sources.items():
        s["js_distance_to_real"] = round(js_distance(s["hist"], real_hist), 3)
        print(f"{name:45s} JS {s['js_distance_to_real']:.3f}  saturated {s['saturated']['mean']:.3f} "
              f"median {s['median']['mean']:.0f} p90 {s['p90']['mean']:.0f} "
              f"reflectivity without range {s['reflec_without_range']['mean']:.3f}")
    if args.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(8, 4))
        centres = (BINS[:-1] + BINS[1:]) / 2
        for name, s in sources.items():
            ax.step(centres, s["hist"], where="mid", label=f"{name} (JS {s['js_distance_to_real']:.2f})")
        ax.set_yscale("log")
        ax.set_xlabel("8-bit reflectivity (reflec >> 8), returned pixels")
        ax.set_ylabel("share of pixels (frames weighted equally)")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(args.figure, dpi=90)
    print(json.dumps({k: {kk: (vv.round(4).tolist() if isinstance(vv, np.ndarray) else vv) for kk, vv in s.items()}
                      for k, s in sources.items()}))


if __name__ == "__main__":
    main()
