"""``ratatouille train-detector``: a single-class YOLOX person detector on synthetic Ouster frames.

Recipe (YOLOX's, sized for a CPU): SimOTA assignment with the IoU, objectness and class losses
(:mod:`.yolox.loss`); AdamW with a linear warm-up and a cosine decay; an exponential moving average
of the weights (YOLOX's ``ModelEMA``), which is what is evaluated and shipped.

Augmentation suited to a 360-degree LiDAR image (no mosaic: pasting unrelated scenes side by side
would break the range/column geometry the position rule relies on):

* column roll + crop: a random start column, ``crop`` columns with wrap-around (a rotation of the
  robot about its vertical axis is exactly a column roll of a destaggered image);
* horizontal flip (a mirrored world is a valid world);
* reflectivity jitter: gain and gamma, as the auto-exposure varies;
* extra missing returns (both channels zeroed).

Training runs on ``crop``-column crops (all 128 rows); inference on full frames (e.g. 128 x 1024).
"""

from __future__ import annotations

import csv
import json
import math
import os
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from ratatouille.core.contract import file_sha256

from .detector import column_repeat, unwiden_boxes, widen
from .eval_real import choose_threshold, false_positive_scores, fp_per_frame
from .metrics import evaluate_detections
from .preprocess import network_channels, range_to_u8, reflec_to_u8
from .clutter import GROUP_SHARE, check_group_share
from .synth_data import make_frames, make_realistic_frames, make_renderer, sensor_shares
from .train_config import DetectorTrainConfig
from .yolox import NMS_IOU, YOLOX, load_checkpoint, postprocess, save_checkpoint, yolox_config
from .yolox.loading import load_yolox_state_dict
from .yolox.loss import yolox_loss


class CropSampler:
    """Random augmented crops of the training frames (any widths), with their boxes.

    ``hotspots`` maps a frame index to columns where the detector fired on a people-free real
    scan (mined hard negatives): with ``hard_negative_share`` a crop of such a frame is placed
    over one of them.
    """

    def __init__(self, frames, cfg: DetectorTrainConfig, rng: np.random.Generator):
        self.r8 = [reflec_to_u8(f.reflec) for f in frames]
        self.g8 = [range_to_u8(f.range) for f in frames]
        self.boxes = [f.boxes[~f.box_ignore] for f in frames]
        self.cfg, self.rng = cfg, rng
        self.hotspots: dict[int, np.ndarray] = {}

    def sample(self):
        cfg, rng = self.cfg, self.rng
        cw = cfg.crop
        imgs, targets = [], []
        for i in rng.integers(0, len(self.r8), cfg.batch):
            w = self.r8[i].shape[1]
            spots = self.hotspots.get(int(i))
            if spots is not None and len(spots) and rng.random() < cfg.hard_negative_share:
                s = int(spots[rng.integers(len(spots))] - rng.integers(cw // 8, cw - cw // 8)) % w
            else:
                s = int(rng.integers(w))
            cols = (s + np.arange(cw)) % w
            r, g = self.r8[i][:, cols].astype(np.float32), self.g8[i][:, cols]
            boxes = []
            for u0, v0, u1, v1 in self.boxes[i]:
                a = (u0 - s) % w
                for lo in (a, a - w):               # the box, or its wrapped copy
                    x0, x1 = max(lo, 0.0), min(lo + (u1 - u0), float(cw))
                    if x1 - x0 >= max(2.0, 0.5 * (u1 - u0)):
                        boxes.append([x0, v0, x1, v1])
            boxes = np.asarray(boxes, dtype=np.float32).reshape(-1, 4)
            if rng.random() < 0.5:
                r, g = r[:, ::-1], g[:, ::-1]
                boxes[:, [0, 2]] = cw - boxes[:, [2, 0]]
            r = 255.0 * np.clip((r / 255.0) ** rng.uniform(0.7, 1.4) * rng.uniform(0.7, 1.3), 0, 1)
            drop = rng.random(r.shape) < rng.uniform(0, 0.03)
            r = np.where(drop, 0, r).astype(np.uint8)
            g = np.where(drop, 0, g).astype(np.uint8)
            imgs.append(network_channels(r, g, cfg.channels))
            t = np.zeros((len(boxes), 5), dtype=np.float32)
            t[:, 1] = (boxes[:, 0] + boxes[:, 2]) / 2
            t[:, 2] = (boxes[:, 1] + boxes[:, 3]) / 2
            t[:, 3] = boxes[:, 2] - boxes[:, 0]
            t[:, 4] = boxes[:, 3] - boxes[:, 1]
            targets.append(torch.from_numpy(t))
        return torch.from_numpy(np.stack(imgs)), targets


class EMA:
    """Exponential moving average of the weights; the decay ramps up as in YOLOX's ModelEMA."""

    def __init__(self, model: torch.nn.Module, decay: float, ramp: float = 150.0):
        import copy
        self.model = copy.deepcopy(model).eval()
        self.decay, self.ramp, self.updates = decay, ramp, 0
        for p in self.model.parameters():
            p.requires_grad_(False)

    @torch.no_grad()
    def update(self, model: torch.nn.Module) -> None:
        self.updates += 1
        d = self.decay * (1 - math.exp(-self.updates / self.ramp))
        src = model.state_dict()
        for k, v in self.model.state_dict().items():
            if v.dtype.is_floating_point:
                v.mul_(d).add_(src[k].detach(), alpha=1 - d)
            else:
                v.copy_(src[k])


@torch.inference_mode()
def predict_frames(model: YOLOX, frames, channels: str, score_threshold: float = 0.01, min_columns: int = 0):
    """(boxes, scores) of each full frame (low threshold: for AP), frames narrower than
    ``min_columns`` widened as the node widens them (:mod:`.detector`), boxes in the frame's columns."""
    model.eval()
    out = []
    for f in frames:
        k = column_repeat(f.reflec.shape[1], min_columns)
        planes = reflec_to_u8(widen(f.reflec, k)), range_to_u8(widen(f.range, k))
        x = torch.from_numpy(network_channels(*planes, channels)[None])
        det = postprocess(model(x)[0].numpy(), score_threshold, NMS_IOU, classes=(0,),
                          image_size=(x.shape[3], x.shape[2]))
        out.append((unwiden_boxes(det.boxes, k), det.scores))
    return out


def evaluate_model(model: YOLOX, frames, channels: str, max_range: float = 10.0, min_columns: int = 0) -> dict:
    return evaluate_detections(frames, predict_frames(model, frames, channels, min_columns=min_columns),
                               max_range=max_range)


def _names(text: str) -> list[str]:
    return [n.strip() for n in text.split(",") if n.strip()]


def mine_hard_negatives(model: YOLOX, scans, channels: str, score: float = 0.2, min_columns: int = 0) -> list[np.ndarray]:
    """Centre columns of the detections at or above ``score`` on each people-free scan."""
    out = []
    for boxes, scores in predict_frames(model, scans, channels, score_threshold=score, min_columns=min_columns):
        out.append(((boxes[:, 0] + boxes[:, 2]) / 2).astype(np.int64) if len(boxes) else np.zeros(0, np.int64))
    return out


def real_fp_scores(model: YOLOX, scans, channels: str, min_columns: int = 0) -> dict[str, np.ndarray]:
    """Scores of every detection (>= 0.05) on each people-free scan: all false positives."""
    found = predict_frames(model, scans, channels, score_threshold=0.05, min_columns=min_columns)
    return {s.name: sc for s, (_b, sc) in zip(scans, found)}


def _background_data(cfg: DetectorTrainConfig):
    """(training scans, validation scans, composited frames, their scan index) from --backgrounds."""
    from .composite import Background, composite_frames
    from .real_data import load_scans

    scans = load_scans(cfg.backgrounds)
    val_names = set(_names(cfg.val_backgrounds))
    train_names = set(_names(cfg.background_names)) or {s.name for s in scans} - val_names
    overlap = train_names & val_names
    if overlap:
        raise ValueError(f"scans both trained on and held out: {', '.join(sorted(overlap))}")
    unknown = (train_names | val_names) - {s.name for s in scans}
    if unknown:
        raise ValueError(f"{cfg.backgrounds}: no scans named {', '.join(sorted(unknown))}")
    train = [s for s in scans if s.name in train_names]
    val = [s for s in scans if s.name in val_names]
    frames, owner = [], []
    if train and cfg.background_frames:
        bgs = [Background.of(s) for s in train]
        frames = composite_frames(bgs, cfg.background_frames, cfg.seed + 1000)
        owner = [i % len(train) for i in range(len(frames))]
    return train, val, frames, owner


def train_detector(cfg: DetectorTrainConfig, out: Path, progress: bool = True) -> dict:
    """Train, evaluate and write ``out/detector.pth``, ``train.csv``, ``eval.json``, ``curves.png``."""
    from tqdm import tqdm

    # The sensor shares and the --init checkpoint are checked before minutes of frame generation,
    # and before the run directory or the process's torch threads are touched.
    if cfg.world not in ("v1", "realistic"):
        raise ValueError(f"world must be 'v1' or 'realistic', got {cfg.world!r}")
    sensor_shares(cfg.sensor_shares)
    if cfg.sensor_shares and cfg.world != "realistic":
        raise ValueError(f"--sensor-shares weights the realistic world's sensors; --world is {cfg.world!r}")
    check_group_share(cfg.group_share)
    if cfg.group_share != GROUP_SHARE and cfg.world != "realistic":
        raise ValueError(f"--group-share sets the realistic world's groups; --world is {cfg.world!r}")
    init_weights = load_checkpoint(cfg.init)[0].state_dict() if cfg.init else None
    # The file an --init path names is often the shipped model, which this run may replace: its hash says
    # which weights it was.
    init_sha256 = file_sha256(cfg.init) if cfg.init else ""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    t_start = time.time()
    if cfg.world == "v1":
        renderer = make_renderer(cfg.width)
        train_frames = make_frames(cfg.seed, cfg.frames, renderer, progress=progress)
        val_frames = make_frames(cfg.val_seed, cfg.val_frames, renderer)
    else:   # realistic (checked above)
        train_frames = make_realistic_frames(cfg.seed, cfg.frames, progress=progress, shares=cfg.sensor_shares,
                                             group_share=cfg.group_share)
        val_frames = make_realistic_frames(cfg.val_seed, cfg.val_frames)
    bg_train, bg_val, bg_frames, bg_owner = _background_data(cfg) if cfg.backgrounds else ([], [], [], [])
    n_synth = len(train_frames)
    # the people-free scans themselves are training frames too (every detection on one is wrong)
    train_frames = train_frames + bg_frames + [_scan_frame(s) for s in bg_train]
    scan_of_frame = {n_synth + k: o for k, o in enumerate(bg_owner)}
    scan_of_frame.update({n_synth + len(bg_frames) + k: k for k in range(len(bg_train))})
    t_data = time.time() - t_start
    sampler = CropSampler(train_frames, cfg, rng)
    n_people = int(sum((~f.box_ignore).sum() for f in train_frames))

    def mine(net):
        if not bg_train or cfg.hard_negative_share <= 0:
            return 0
        cols = mine_hard_negatives(net, bg_train, cfg.channels, min_columns=cfg.width)
        sampler.hotspots = {i: cols[k] for i, k in scan_of_frame.items()}
        return int(sum(len(c) for c in cols))

    model = YOLOX(yolox_config(cfg.model, num_classes=1))
    if cfg.init:
        # A ValueError (one line: not a safe checkpoint, or weights that do not fit) for the CLI.
        load_yolox_state_dict(model, init_weights)
    ema = EMA(model, cfg.ema_decay)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda s: min(1.0, (s + 1) / cfg.warmup) * 0.5 *
                                              (1 + math.cos(math.pi * min(s, cfg.steps) / cfg.steps)))
    rows, evals = [], []
    mined = [mine(ema.model)] if cfg.init else []
    bar = tqdm(range(cfg.steps), desc="train-detector", disable=not progress)
    for step in bar:
        model.train()
        x, targets = sampler.sample()
        losses = yolox_loss(model, model.raw_levels(x), targets)
        opt.zero_grad(set_to_none=True)
        losses["total"].backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 10.0)
        opt.step()
        sched.step()
        ema.update(model)
        row = {"step": step + 1, "lr": opt.param_groups[0]["lr"], "num_fg": losses["num_fg"],
               **{k: float(losses[k].detach()) for k in ("total", "iou", "obj", "cls")}}
        rows.append(row)
        bar.set_postfix(loss=f"{row['total']:.2f}", iou=f"{row['iou']:.2f}")
        if (step + 1) % cfg.eval_every == 0 or step + 1 == cfg.steps:
            # scored as the node will run it: frames narrower than the checkpoint's width widened
            res = evaluate_model(ema.model, val_frames, cfg.channels, min_columns=cfg.width)
            entry = {"step": step + 1, "ap50": res["ap50"]}
            note = ""
            if bg_val:
                fps = real_fp_scores(ema.model, bg_val, cfg.channels, cfg.width)
                entry["real_fp_per_frame_at_0.4"] = fp_per_frame(list(fps.values()), 0.4)
                note = f", held-out real FP/frame at 0.4 {entry['real_fp_per_frame_at_0.4']:.2f}"
            evals.append(entry)
            bar.write(f"step {step + 1}: validation AP50 (<= 10 m) {res['ap50']:.3f}{note}")
            if step + 1 < cfg.steps:
                mined.append(mine(ema.model))
    train_s = time.time() - t_start
    threshold = _choose_threshold(ema.model, cfg, bg_train, val_frames)
    if bg_val:
        held = real_fp_scores(ema.model, bg_val, cfg.channels, cfg.width)
        threshold["held_out_real_fp_per_frame"] = fp_per_frame(list(held.values()), threshold["threshold"])
        threshold["held_out_real_fp"] = {k: int(np.sum(v >= threshold["threshold"])) for k, v in held.items()}
        threshold["held_out_real_scores"] = {k: [round(float(x), 3) for x in np.sort(v)[::-1][:5]]
                                             for k, v in held.items()}

    with open(out / "train.csv", "w", newline="") as fh:
        wr = csv.DictWriter(fh, fieldnames=list(rows[0]))
        wr.writeheader()
        wr.writerows(rows)
    meta = {"channels": cfg.channels, "person_class": 0, "classes": ["person"],
            "input": {"height": 128, "width": cfg.width, "train_crop": cfg.crop},
            "threshold": threshold["threshold"],
            # the scans' folder and the starting weights by name only (a path on the training machine means
            # nothing on the robot; made absolute first, so "." names the folder, without following links);
            # the scans are listed by name below and the starting weights are identified by their SHA-256
            "train": {**asdict(cfg),
                      "backgrounds": Path(os.path.abspath(cfg.backgrounds)).name if cfg.backgrounds else "",
                      "init": Path(cfg.init).name if cfg.init else "", "init_sha256": init_sha256,
                      "wall_s": round(train_s, 1), "data_s": round(t_data, 1),
                      "train_people": n_people, "validation": evals, "threshold_choice": threshold,
                      "background_scans": [s.name for s in bg_train], "held_out_scans": [s.name for s in bg_val],
                      "hard_negatives_mined": mined}}
    save_checkpoint(out / "detector.pth", ema.model, meta)
    summary = {"validation": evals, "wall_s": train_s, "data_s": t_data, "train_people": n_people,
               "threshold": threshold}
    (out / "eval.json").write_text(json.dumps(summary, indent=2))
    plot_curves(rows, evals, out / "curves.png")
    return summary


def _scan_frame(scan):
    """A people-free scan as a training frame without labels."""
    from .render import Frame
    return Frame(scan.reflec, scan.range, np.zeros((0, 4), np.float32), np.zeros(0, np.int64), np.zeros(0, bool),
                 np.zeros((0, 2)))


def _choose_threshold(model: YOLOX, cfg: DetectorTrainConfig, scans, val_frames) -> dict:
    """The stored score threshold: the lowest with at most ``target_fp`` false positives per
    frame on the training scans ``scans`` and on the synthetic validation frames (never on the
    held-out scans, which only report what that threshold does); the node's 0.4 without scans."""
    syn = [false_positive_scores(b, s, f.boxes, f.box_ignore)
           for f, (b, s) in zip(val_frames, predict_frames(model, val_frames, cfg.channels, 0.05, cfg.width))]
    if not scans:
        return {"threshold": 0.4, "basis": "no real scans: the node's default",
                "synthetic_fp_per_frame": fp_per_frame(syn, 0.4)}
    fps = real_fp_scores(model, scans, cfg.channels, cfg.width)
    t = max(choose_threshold(list(fps.values()), cfg.target_fp), choose_threshold(syn, cfg.target_fp))
    return {"threshold": t, "basis": "training real scans " + ", ".join(sorted(fps))
            + " and the synthetic validation frames",
            "real_fp_per_frame": fp_per_frame(list(fps.values()), t),
            "synthetic_fp_per_frame": fp_per_frame(syn, t), "target": cfg.target_fp}


def plot_curves(rows, evals, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = np.array([r["step"] for r in rows])
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    k = max(1, len(rows) // 50)
    for name in ("total", "iou", "obj", "cls"):
        v = np.array([r[name] for r in rows])
        smooth = np.convolve(v, np.ones(k) / k, mode="valid")
        ax[0].plot(steps[k - 1:], smooth, label=name)
    ax[0].set_yscale("log")
    ax[0].set_xlabel("step")
    ax[0].set_title("training losses (moving mean)")
    ax[0].legend()
    ax[1].plot([e["step"] for e in evals], [e["ap50"] for e in evals], "o-")
    ax[1].set_ylim(0, 1)
    ax[1].set_xlabel("step")
    ax[1].set_title("validation AP50, people within 10 m (EMA weights)")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
