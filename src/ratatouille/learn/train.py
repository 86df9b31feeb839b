"""Behaviour cloning with every Ratatouille ingredient, in one readable loop.

Read top to bottom: set-up (distributed, data, model, optimiser), resume, then
the loop: sample a global batch -> flip augmentation -> loss of the chosen head
-> AdamW step -> evaluate -> (every P steps) reset to best + perturb ->
checkpoint. Runs the same under ``torchrun`` (DDP: gloo on CPU, NCCL on GPU;
each rank takes its slice of every global batch; rank 0 writes files).

Files written to ``out_dir``:

* ``last.pt``: resumable training checkpoint (weights, optimiser, RNG, step, best)
* ``best.pt``: policy file of the best evaluation so far (what gets shipped); its ONNX export
  ``best.onnx`` is brought up to date with each training checkpoint and at the end, not at every
  new best (an export costs ~0.4 s; a stale export carries the old file's hash, so the policy
  node refuses it rather than running other weights)
* ``policy.pt``: policy file written at the end (= best weights)
* ``train.csv``, ``eval.csv``: curves; ``curves.png``: their plot
* ``config.json``: the TrainConfig
"""

from __future__ import annotations

import copy
import csv
import json
import logging
import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import torch
import torch.distributed as dist
from torch import nn
from tqdm import tqdm

from .dataset import BevImages, DemoDataset
from .perturbation import periodic_perturbation
from ratatouille.policy import RatatouillePolicy, load_policy
from ratatouille.policy.checkpoint import build_from_payload, policy_payload, read_checkpoint, save_policy
from ratatouille.policy.onnx_export import write_export      # imports onnx itself only when it exports
from .config import TrainConfig
from ratatouille.core.state import StateBatch

log = logging.getLogger("ratatouille.learn.train")

Evaluator = Callable[[RatatouillePolicy], dict]   # returns at least {"score": float}; higher is better


class LossModule(nn.Module):
    """Wraps the policy so DDP sees the loss as ``forward`` (its gradient hooks need that)."""

    def __init__(self, policy: RatatouillePolicy):
        super().__init__()
        self.policy = policy

    def forward(self, *tensors: torch.Tensor) -> torch.Tensor:
        *fields, target, mask = tensors          # StateBatch's fields in order (bev may be None)
        return self.policy.loss(StateBatch(*fields), target, mask)


@dataclass
class DistInfo:
    rank: int = 0
    world: int = 1
    device: torch.device = torch.device("cpu")

    @property
    def main(self) -> bool:
        return self.rank == 0


def setup_distributed() -> DistInfo:
    """Initialise DDP when launched by torchrun (WORLD_SIZE > 1)."""
    world = int(os.environ.get("WORLD_SIZE", "1"))
    if world <= 1:
        return DistInfo()
    use_cuda = torch.cuda.is_available()
    dist.init_process_group("nccl" if use_cuda else "gloo")
    rank = dist.get_rank()
    device = torch.device(f"cuda:{int(os.environ.get('LOCAL_RANK', 0))}") if use_cuda else torch.device("cpu")
    if use_cuda:
        torch.cuda.set_device(device)
    return DistInfo(rank, world, device)


class GlobalBatchSampler:
    """Epoch-wise shuffled global batches, identical on every rank (shared seed).

    Each rank then takes its contiguous slice, as DistributedSampler would: the
    global batch is the same whatever the number of ranks.
    """

    def __init__(self, n: int, batch_size: int, seed: int):
        self.n, self.batch_size = n, batch_size
        self.generator = torch.Generator().manual_seed(seed)
        self.perm = torch.randperm(n, generator=self.generator)
        self.pos = 0

    def next(self) -> tuple[torch.Tensor, torch.Tensor]:
        """Global indices (B,) and flip decisions (B,) for the next step."""
        chunks, need = [], self.batch_size
        while need > 0:
            if self.pos >= self.n:
                self.perm = torch.randperm(self.n, generator=self.generator)
                self.pos = 0
            take = self.perm[self.pos:self.pos + need]
            chunks.append(take)
            self.pos += len(take)
            need -= len(take)
        flips = torch.rand(self.batch_size, generator=self.generator) < 0.5
        return torch.cat(chunks), flips

    def state_dict(self) -> dict:
        return {"rng": self.generator.get_state(), "perm": self.perm.clone(), "pos": self.pos}

    def load_state_dict(self, s: dict) -> None:
        self.generator.set_state(s["rng"])
        self.perm, self.pos = s["perm"].clone(), int(s["pos"])


def make_optimizer(cfg: TrainConfig, params) -> torch.optim.Optimizer:
    # fused: one kernel over all parameters instead of a loop of small ops (measured x1.035 per
    # step on CPU; the update is the same up to rounding).
    opts = {"lr": cfg.lr, "weight_decay": cfg.weight_decay, "fused": cfg.fused_optimizer or None}
    if cfg.optimizer == "adamw":
        return torch.optim.AdamW(params, **opts)
    return torch.optim.Adam(params, **opts)  # coupled L2


@torch.no_grad()
def validation_loss(policy: RatatouillePolicy, data: DemoDataset, batch_size: int = 1024,
                    bev: BevImages | None = None) -> float:
    """Mean loss over ``data`` in eval mode, without augmentation (``bev``: its BEV images).

    Each batch goes to the policy's device (a GPU rank's network under torchrun)."""
    was = policy.training
    policy.eval()
    total, n = 0.0, 0
    h = policy.config.horizon
    device = next(policy.parameters()).device
    for start in range(0, len(data), batch_size):
        idx = torch.arange(start, min(start + batch_size, len(data)))
        states, target, mask = data.batch(idx, h)
        if bev is not None:
            states.bev = bev.batch(idx)
        states, target, mask = states.to(device), target.to(device), mask.to(device)
        total += float(policy.loss(states, target, mask)) * len(idx)
        n += len(idx)
    policy.train(was)
    return total / max(n, 1)


def _flip_targets(target: torch.Tensor, which: torch.Tensor) -> torch.Tensor:
    out = target.clone()
    out[..., 1] = torch.where(which[:, None], -out[..., 1], out[..., 1])
    return out


def flip_batch(states: StateBatch, target: torch.Tensor, which: torch.Tensor) -> tuple[StateBatch, torch.Tensor]:
    """Flip augmentation: the samples where ``which`` is True are mirrored left-right, the state
    (y -> -y, headings and omega negated) and its target chunk (omega negated) together."""
    return states.flipped(which), _flip_targets(target, which)


def _lock_run_dir(out: Path):
    """Hold an exclusive lock on ``out`` for this process (released when it ends).

    Two trainers on one run directory (a second study runner, say) would interleave their rows
    and overwrite each other's checkpoints; the second one is refused instead.
    """
    import fcntl

    handle = (out / ".train.lock").open("w")
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        handle.close()
        raise RuntimeError(f"{out}: another training process is writing to this run directory") from None
    return handle


def _write_csv(path: Path, header: list[str], rows: list[list], keep_upto: int | None = None) -> None:
    """Append rows; with ``keep_upto`` first drop rows past that step (exact resume)."""
    if keep_upto is not None and path.exists():
        with path.open() as f:
            old = [r for r in csv.reader(f)][1:]
        old = [r for r in old if int(r[0]) <= keep_upto]
        with path.open("w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            w.writerows(old)
    new = not path.exists()
    with path.open("a", newline="") as f:
        w = csv.writer(f)
        if new:
            w.writerow(header)
        w.writerows(rows)


TRAIN_HEADER = ["step", "loss", "data_ms", "step_ms", "elapsed_s"]
EVAL_HEADER = ["step", "val_loss", "score", "best_score", "event"]


def train(cfg: TrainConfig, data_path: str | Path, out_dir: str | Path, resume: bool = True,
          evaluator: Evaluator | None = None, progress: bool = True,
          stop_at_step: int | None = None) -> dict:
    """Train a policy; returns a summary dict (best score, steps, timings).

    Parameters
    ----------
    cfg : TrainConfig
    data_path : path of a dataset written by :class:`~ratatouille.learn.dataset.DatasetWriter`
    out_dir : run directory (see the module docstring)
    resume : continue from ``out_dir/last.pt`` when it exists (exact resume)
    evaluator : closed-loop scorer used when ``cfg.best_metric == "closed_loop"``
    progress : show a progress bar
    stop_at_step : pause there (checkpoint written) so a later call resumes; for
        runs spread over several sittings
    """
    # ---- set-up -------------------------------------------------------------------------
    dinfo = setup_distributed()
    out = Path(out_dir)
    run_lock = None
    if dinfo.main:
        out.mkdir(parents=True, exist_ok=True)
        run_lock = _lock_run_dir(out)
        (out / "config.json").write_text(json.dumps(cfg.to_dict(), indent=2, sort_keys=True))
    if cfg.batch_size % dinfo.world:
        raise ValueError(f"batch_size {cfg.batch_size} is not divisible by {dinfo.world} ranks")
    local_b = cfg.batch_size // dinfo.world

    data = DemoDataset.load(data_path)
    if data.state_config != cfg.policy.state:
        raise ValueError(f"{data_path}: dataset state config {data.state_config} differs from the "
                         f"policy's {cfg.policy.state}")
    train_data, val_data = data.split_by_episode(cfg.val_fraction, cfg.seed)
    if len(val_data) == 0:
        log.warning("no validation episodes; validation loss is computed on training samples")
        val_data = train_data
    if len(val_data) > cfg.val_max_samples:  # a fixed, evenly spread subset keeps evaluation cheap
        val_data = val_data.subset(torch.linspace(0, len(val_data) - 1, cfg.val_max_samples).long())
    h = cfg.policy.horizon
    # A BEV policy's images are cast once from the stored humans (what the simulator gives it).
    train_bev = val_bev = None
    if cfg.policy.encoder == "bev":
        t_bev = time.perf_counter()
        train_bev, val_bev = BevImages(train_data, cfg.policy.bev), BevImages(val_data, cfg.policy.bev)
        log.info("BEV images of %d samples cast in %.1f s", len(train_data) + len(val_data),
                 time.perf_counter() - t_bev)

    torch.manual_seed(cfg.seed)
    policy = RatatouillePolicy(cfg.policy, torch.Generator().manual_seed(cfg.seed)).to(dinfo.device)
    loss_module: nn.Module = LossModule(policy)
    if dinfo.world > 1:
        loss_module = nn.parallel.DistributedDataParallel(
            loss_module, device_ids=[dinfo.device.index] if dinfo.device.type == "cuda" else None)
    optimizer = make_optimizer(cfg, policy.parameters())
    sampler = GlobalBatchSampler(len(train_data), cfg.batch_size, cfg.seed + 1)
    step, best_score, best_state = 0, float("-inf"), copy.deepcopy(policy.state_dict())
    best_step, t_start = 0, time.perf_counter()
    # Seconds of earlier sittings (training, evaluation and saving), so a resumed run reports its
    # total; a checkpoint written before it was recorded leaves the total partial (flagged).
    elapsed_before, elapsed_partial = 0.0, False

    def elapsed() -> float:
        return elapsed_before + time.perf_counter() - t_start

    # ---- resume -------------------------------------------------------------------------
    last = out / "last.pt"
    if resume and last.exists():
        ckpt = read_checkpoint(last)
        saved_cfg = TrainConfig.from_dict(json.loads(ckpt["train_config"]))
        if saved_cfg != cfg:
            raise ValueError(f"{last}: was written by a different training config; "
                             "use a new --out directory or the same config")
        policy.load_state_dict(build_from_payload(ckpt, str(last)).state_dict())
        optimizer.load_state_dict(ckpt["optimizer"])
        sampler.load_state_dict(ckpt["sampler"])
        torch.set_rng_state(ckpt["torch_rng"])
        step, best_score, best_state = int(ckpt["step"]), float(ckpt["best_score"]), ckpt["best_state_dict"]
        best_step = int(ckpt.get("best_step", 0))
        elapsed_partial = "elapsed_s" not in ckpt and step > 0
        elapsed_before = float(ckpt.get("elapsed_s", 0.0))
        if elapsed_partial:
            log.warning("%s records no elapsed time: elapsed_s will count this sitting only", last)
        log.info("resumed from %s at step %d", last, step)
    if dinfo.main:
        _write_csv(out / "train.csv", TRAIN_HEADER, [], keep_upto=step)
        _write_csv(out / "eval.csv", EVAL_HEADER, [], keep_upto=step)

    def save_training_checkpoint() -> None:
        if not dinfo.main:
            return
        payload = policy_payload(policy, {"preset": cfg.preset, "step": step})
        payload.update(train_config=cfg.to_json(), optimizer=optimizer.state_dict(),
                       sampler=sampler.state_dict(), torch_rng=torch.get_rng_state(), step=step,
                       best_score=best_score, best_state_dict=best_state, best_step=best_step,
                       elapsed_s=elapsed())
        tmp = last.with_name("last.pt.tmp")
        torch.save(payload, tmp)
        tmp.replace(last)

    # best.pt rewritten since best.onnx was last exported (after a resume: perhaps, by a sitting
    # that stopped between a new best and its checkpoint)
    best_export_due = resume and (out / "best.pt").exists()

    def best_policy() -> RatatouillePolicy:
        """A CPU copy of the network with the best weights, for the files (the live one trains on)."""
        kept = copy.deepcopy(policy).cpu()
        kept.load_state_dict(best_state)
        return kept

    def export_best() -> None:
        nonlocal best_export_due
        if dinfo.main and best_export_due:
            # Exported from the file itself, so the export's hash and weights are the file's even
            # when a lost sitting wrote best.pt after the checkpoint this one resumed from. Building
            # the network draws from torch's global RNG; the fork keeps a resumed run's RNG state
            # the same as a straight run's.
            with torch.random.fork_rng(devices=[]):
                write_export(out / "best.pt", load_policy(out / "best.pt"))
            best_export_due = False

    def evaluate() -> tuple[float, dict]:
        val = validation_loss(policy, val_data, bev=val_bev)
        if cfg.best_metric == "closed_loop":
            if evaluator is None:
                raise ValueError("best_metric closed_loop needs an evaluator")
            metrics = evaluator(policy)
            return float(metrics["score"]), {"val_loss": val, **metrics}
        return -val, {"val_loss": val}

    # ---- loop ---------------------------------------------------------------------------
    policy.train()
    bar = tqdm(total=cfg.steps, initial=step, disable=not (progress and dinfo.main),
               desc=f"train {cfg.preset}", dynamic_ncols=True)
    rows, window = [], []
    data_s = step_s = 0.0
    end = cfg.steps if stop_at_step is None else min(cfg.steps, stop_at_step)
    while step < end:
        t0 = time.perf_counter()
        idx, flips = sampler.next()
        mine = slice(dinfo.rank * local_b, (dinfo.rank + 1) * local_b)
        idx, flips = idx[mine], flips[mine]
        states, target, mask = train_data.batch(idx, h)
        if train_bev is not None:
            states.bev = train_bev.batch(idx)
        if cfg.flip:
            states, target = flip_batch(states, target, flips)
        states, target, mask = states.to(dinfo.device), target.to(dinfo.device), mask.to(dinfo.device)
        t1 = time.perf_counter()

        loss = loss_module(*(getattr(states, f) for f in states.__dataclass_fields__), target, mask)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
        step += 1
        t2 = time.perf_counter()
        data_s += t1 - t0
        step_s += t2 - t0
        window.append(float(loss.detach()))

        if step % cfg.log_every == 0 or step == cfg.steps:
            rows.append([step, sum(window) / len(window), 1e3 * data_s / len(window),
                         1e3 * step_s / len(window), elapsed()])
            bar.set_postfix(loss=f"{rows[-1][1]:.4f}", best=f"{best_score:.4f}")
            window, data_s, step_s = [], 0.0, 0.0

        if step % cfg.eval_every == 0 or step == cfg.steps:
            score, metrics = evaluate()
            event = ""
            if step >= cfg.best_after and score > best_score + cfg.best_margin:
                best_score, best_state, event = score, copy.deepcopy(policy.state_dict()), "best"
                best_step = step
                if dinfo.main:
                    save_policy(out / "best.pt", best_policy(), {"preset": cfg.preset, "step": step, **metrics},
                                onnx=False)
                    best_export_due = True
            if cfg.perturb and step % cfg.perturb_period == 0 and step < cfg.steps:
                reset = cfg.reset_to_best and best_step > 0      # nothing to restore before a best
                alpha = periodic_perturbation(
                    policy, best_state, step, alpha=cfg.perturb_alpha, decay=cfg.perturb_decay,
                    decay_start=cfg.perturb_decay_start, period=cfg.perturb_period,
                    reset_to_best=reset, seed=cfg.seed)
                note = f", reset to step {best_step}" if reset else (", no best yet" if cfg.reset_to_best else "")
                event += f" perturb({alpha:.4g}{note})"
            if dinfo.main:
                _write_csv(out / "train.csv", TRAIN_HEADER, rows)
                _write_csv(out / "eval.csv", EVAL_HEADER,
                           [[step, metrics["val_loss"], score, best_score, event.strip()]])
                rows = []

        if step % cfg.checkpoint_every == 0 or step == end:
            if dinfo.main and rows:      # the rows since the last evaluation must survive a pause
                _write_csv(out / "train.csv", TRAIN_HEADER, rows)
                rows = []
            save_training_checkpoint()
            export_best()
        bar.update(1)
    bar.close()
    export_best()     # a sitting resumed at its last step runs no loop (and no checkpoint) at all

    # ---- export -------------------------------------------------------------------------
    summary = {"preset": cfg.preset, "schedule": cfg.schedule, "steps": step, "best_score": best_score,
               "best_step": best_step,
               "elapsed_s": elapsed(), "finished": step >= cfg.steps}
    if elapsed_partial:
        summary["elapsed_partial"] = True
    if dinfo.main and step >= cfg.steps:
        final = best_policy()
        save_policy(out / "policy.pt", final, {"preset": cfg.preset, "step": step, "best_score": best_score,
                                               "best_step": best_step,
                                               "train_config": cfg.to_dict()})
        try:
            from ratatouille.learn.curves import plot_training_curves
            plot_training_curves(out)
        except Exception as exc:  # a plot must never lose a finished run
            log.warning("could not plot the training curves: %s", exc)
        (out / "summary.json").write_text(json.dumps(summary, indent=2))
    if dinfo.world > 1:
        dist.barrier()
        dist.destroy_process_group()
    if run_lock is not None:
        run_lock.close()
    return summary

