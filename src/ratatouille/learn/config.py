"""The configuration of one training run (:class:`TrainConfig`): every knob, validated.

Presets (``presets/presets.yaml``, :mod:`ratatouille.learn.presets`) are overrides of these
defaults; the trainer (:mod:`ratatouille.learn.train`) reads nothing else.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field, fields

from ratatouille.policy.config import PolicyConfig

OPTIMIZERS = ("adamw", "adam")
BEST_METRICS = ("val_loss", "closed_loop")


@dataclass(frozen=True)
class TrainConfig:
    """One training run. Defaults are Ratatouille's (paper section "Ingredients").

    Parameters
    ----------
    policy : PolicyConfig
        Network and head.
    steps, batch_size : int
        Gradient steps and global batch size (split across DDP ranks).
    optimizer : {"adamw", "adam"}
        ``adam`` applies ``weight_decay`` as coupled L2 (the paper's ablation).
    lr, weight_decay : float
    flip : bool
        Flip augmentation: each sample is mirrored with probability 1/2.
    perturb : bool
        Weight perturbation every ``perturb_period`` steps:
        w <- (1 - a) w + a w_fresh with ``a = perturb_alpha * perturb_decay ** k``,
        ``k = max(0, (step - perturb_decay_start) // perturb_period)``.
    reset_to_best : bool
        Before perturbing, restore the best weights so far.
    best_metric : {"val_loss", "closed_loop"}
        What "best" means: lowest validation loss, or the highest closed-loop
        score on ``val_scenarios`` (needs the simulator).
    val_scenarios : str
        Scenario files for the closed-loop score, comma-separated (``name`` or
        ``name:K`` for its first K scenarios), e.g. ``validation,generated_validation:54``.
    best_margin : float
        A challenger becomes "best" only if its score beats the incumbent's by more
        than this: one closed-loop evaluation is noisy, and reset-to-best should not
        keep restoring a lucky early network.
    best_after : int
        No network before this step can become "best" (and so none is restored by a reset):
        an early network that scores well by luck in one noisy evaluation would otherwise be
        restored at every perturbation and the run would never get past it. Until then a
        perturbation perturbs the current weights.
    fused_optimizer : bool
        Use the optimiser's fused kernel (one pass over all parameters; same update).
    eval_every, log_every, checkpoint_every : int
        Steps between evaluations, CSV rows and resumable checkpoints.
    val_fraction : float
        Share of episodes held out for validation.
    val_max_samples : int
        Validation loss uses at most this many (evenly spread) held-out samples.
    seed : int
        Seeds initialisation, batch order, flips and fresh networks.
    """

    preset: str = "ratatouille"
    schedule: str = "custom"
    policy: PolicyConfig = field(default_factory=PolicyConfig)
    steps: int = 2_000_000
    batch_size: int = 256
    optimizer: str = "adamw"
    lr: float = 1e-4
    weight_decay: float = 5e-3
    flip: bool = True
    perturb: bool = True
    perturb_period: int = 50_000
    perturb_alpha: float = 0.3
    perturb_decay: float = 0.9
    perturb_decay_start: int = 750_000
    reset_to_best: bool = True
    best_metric: str = "val_loss"
    val_scenarios: str = ""
    val_episodes: int = 1
    best_margin: float = 0.0
    best_after: int = 0
    fused_optimizer: bool = True
    eval_every: int = 10_000
    log_every: int = 1_000
    checkpoint_every: int = 10_000
    val_fraction: float = 0.1
    val_max_samples: int = 4096
    seed: int = 0

    def __post_init__(self) -> None:
        if self.optimizer not in OPTIMIZERS:
            raise ValueError(f"optimizer must be one of {OPTIMIZERS}")
        if self.best_metric not in BEST_METRICS:
            raise ValueError(f"best_metric must be one of {BEST_METRICS}")
        if self.best_metric == "closed_loop" and not self.val_scenarios:
            raise ValueError("best_metric closed_loop needs val_scenarios (a scenario YAML file)")
        for name in ("steps", "batch_size", "perturb_period", "eval_every", "log_every", "checkpoint_every"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1")
        if not 0.0 <= self.perturb_alpha <= 1.0 or not 0.0 < self.perturb_decay <= 1.0:
            raise ValueError("perturb_alpha must be in [0, 1] and perturb_decay in (0, 1]")
        if self.perturb and self.perturb_period % self.eval_every:
            raise ValueError("perturb_period must be a multiple of eval_every (the best is known then)")
        if self.best_margin < 0.0 or self.best_after < 0:
            raise ValueError("best_margin and best_after must be >= 0")
        if not 0.0 <= self.val_fraction < 1.0:
            raise ValueError("val_fraction must be in [0, 1)")

    def to_dict(self) -> dict:
        return asdict(self)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), sort_keys=True)

    @classmethod
    def from_dict(cls, d: dict) -> "TrainConfig":
        known = {f.name for f in fields(cls)}
        unknown = set(d) - known
        if unknown:
            raise ValueError(f"unknown training config keys: {sorted(unknown)}")
        d = dict(d)
        if isinstance(d.get("policy"), dict):
            d["policy"] = PolicyConfig.from_dict(d["policy"])
        return cls(**d)
