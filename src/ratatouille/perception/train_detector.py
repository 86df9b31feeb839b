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
import time
from dataclasses import asdict
from pathlib import Path

import numpy as np
import torch

from .metrics import evaluate_detections
from .preprocess import network_channels, range_to_u8, reflec_to_u8
from .synth_data import make_frames, make_renderer
from .train_config import DetectorTrainConfig
from .yolox import YOLOX, load_checkpoint, postprocess, save_checkpoint, yolox_config
from .yolox.loading import load_yolox_state_dict
from .yolox.loss import yolox_loss


class CropSampler:
    """Random augmented crops of the training frames, with their boxes."""

    def __init__(self, frames, cfg: DetectorTrainConfig, rng: np.random.Generator):
        self.r8 = np.stack([reflec_to_u8(f.reflec) for f in frames])
        self.g8 = np.stack([range_to_u8(f.range) for f in frames])
        self.boxes = [f.boxes[~f.box_ignore] for f in frames]
        self.cfg, self.rng = cfg, rng

    def sample(self):
        cfg, rng = self.cfg, self.rng
        w, cw = self.r8.shape[2], cfg.crop
        imgs, targets = [], []
        for i in rng.integers(0, len(self.r8), cfg.batch):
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
def predict_frames(model: YOLOX, frames, channels: str, score_threshold: float = 0.01):
    """(boxes, scores) of each full frame (low threshold: for AP)."""
    model.eval()
    out = []
    for f in frames:
        x = torch.from_numpy(network_channels(reflec_to_u8(f.reflec), range_to_u8(f.range), channels)[None])
        det = postprocess(model(x)[0].numpy(), score_threshold, 0.45, classes=(0,),
                          image_size=(x.shape[3], x.shape[2]))
        out.append((det.boxes, det.scores))
    return out


def evaluate_model(model: YOLOX, frames, channels: str, max_range: float = 10.0) -> dict:
    return evaluate_detections(frames, predict_frames(model, frames, channels), max_range=max_range)


def train_detector(cfg: DetectorTrainConfig, out: Path, progress: bool = True) -> dict:
    """Train, evaluate and write ``out/detector.pth``, ``train.csv``, ``eval.json``, ``curves.png``."""
    from tqdm import tqdm

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    rng = np.random.default_rng(cfg.seed)
    # The --init checkpoint is checked before minutes of frame generation.
    init_weights = load_checkpoint(cfg.init)[0].state_dict() if cfg.init else None
    t_start = time.time()
    renderer = make_renderer(cfg.width)
    train_frames = make_frames(cfg.seed, cfg.frames, renderer, progress=progress)
    val_frames = make_frames(cfg.val_seed, cfg.val_frames, renderer)
    t_data = time.time() - t_start
    sampler = CropSampler(train_frames, cfg, rng)
    n_people = int(sum((~f.box_ignore).sum() for f in train_frames))

    model = YOLOX(yolox_config(cfg.model, num_classes=1))
    if cfg.init:
        # A ValueError (one line: not a safe checkpoint, or weights that do not fit) for the CLI.
        load_yolox_state_dict(model, init_weights)
    ema = EMA(model, cfg.ema_decay)
    opt = torch.optim.AdamW(model.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda s: min(1.0, (s + 1) / cfg.warmup) * 0.5 *
                                              (1 + math.cos(math.pi * min(s, cfg.steps) / cfg.steps)))
    rows, evals = [], []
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
            res = evaluate_model(ema.model, val_frames, cfg.channels)
            evals.append({"step": step + 1, "ap50": res["ap50"]})
            bar.write(f"step {step + 1}: validation AP50 (<= 10 m) {res['ap50']:.3f}")
    train_s = time.time() - t_start

    with open(out / "train.csv", "w", newline="") as fh:
        wr = csv.DictWriter(fh, fieldnames=list(rows[0]))
        wr.writeheader()
        wr.writerows(rows)
    meta = {"channels": cfg.channels, "person_class": 0, "classes": ["person"],
            "input": {"height": 128, "width": cfg.width, "train_crop": cfg.crop},
            "train": {**asdict(cfg), "wall_s": round(train_s, 1), "data_s": round(t_data, 1),
                      "train_people": n_people, "validation": evals}}
    save_checkpoint(out / "detector.pth", ema.model, meta)
    summary = {"validation": evals, "wall_s": train_s, "data_s": t_data, "train_people": n_people}
    (out / "eval.json").write_text(json.dumps(summary, indent=2))
    plot_curves(rows, evals, out / "curves.png")
    return summary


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
