"""The presets of the paper's models and the training schedules.

``presets/presets.yaml`` holds the paper's models (as overrides of the Ratatouille defaults
of :class:`ratatouille.learn.config.TrainConfig`) and the schedules.
``make_config("base", "cpu")`` builds one.
"""

from __future__ import annotations

from dataclasses import replace
from importlib import resources

import yaml

from ratatouille.core.state import StateConfig
from ratatouille.policy.config import PolicyConfig

from .config import TrainConfig


def _load_presets() -> dict:
    text = resources.files("ratatouille.learn").joinpath("presets/presets.yaml").read_text()
    return yaml.safe_load(text)


def preset_names() -> list[str]:
    return list(_load_presets()["models"])


def schedule_names() -> list[str]:
    return list(_load_presets()["schedules"])


def scaled_schedule(steps: int) -> dict:
    """Schedule fields for a run of ``steps`` with the paper's ratios (P = steps/40, D = 0.375 steps).

    ``steps`` is rounded up to a multiple of 80 so that P is a multiple of ``eval_every`` (P / 2).
    """
    steps = max(80, -(-steps // 80) * 80)
    period = steps // 40
    return {"steps": steps, "perturb_period": period, "perturb_decay_start": int(0.375 * steps),
            "eval_every": period // 2, "log_every": max(1, period // 4), "checkpoint_every": period * 5}


def make_config(preset: str, schedule: str = "cpu", state: StateConfig | None = None,
                **overrides) -> TrainConfig:
    """The :class:`TrainConfig` of a named model and schedule, with optional overrides.

    ``overrides`` may hold any TrainConfig field; ``policy`` may be a dict of
    PolicyConfig fields merged over the preset's.
    """
    data = _load_presets()
    if preset not in data["models"]:
        raise ValueError(f"unknown preset {preset!r}; known: {', '.join(data['models'])}")
    if schedule not in data["schedules"]:
        raise ValueError(f"unknown schedule {schedule!r}; known: {', '.join(data['schedules'])}")
    model = dict(data["models"][preset] or {})
    policy_over = {**(model.pop("policy", None) or {}), **(overrides.pop("policy", None) or {})}
    policy = replace(PolicyConfig(), **policy_over)
    if state is not None:
        policy = replace(policy, state=state)
    merged = {**data["schedules"][schedule], **model, **overrides}
    return TrainConfig(preset=preset, schedule=schedule, policy=policy, **merged)
