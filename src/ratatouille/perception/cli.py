"""``ratatouille train-detector`` argument parsing (torch is imported only when it runs)."""

from __future__ import annotations

import json
from dataclasses import asdict, fields
from pathlib import Path


def add_subcommand(sub) -> None:
    from .train_config import DetectorTrainConfig

    p = sub.add_parser("train-detector", help="train a YOLOX person detector on synthetic Ouster frames")
    p.add_argument("--out", required=True, help="output directory (detector.pth, train.csv, eval.json, curves.png)")
    for f in fields(DetectorTrainConfig):
        default = getattr(DetectorTrainConfig(), f.name)
        p.add_argument("--" + f.name.replace("_", "-"), type=type(default), default=default,
                       help=f"(default {default})")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_cmd_train_detector)

    from .eval_real import add_subcommand as add_eval_detector
    add_eval_detector(sub)


def _cmd_train_detector(args) -> int:
    from .train_config import DetectorTrainConfig
    from .train_detector import train_detector

    cfg = DetectorTrainConfig(**{k: getattr(args, k) for k in asdict(DetectorTrainConfig())})
    summary = train_detector(cfg, Path(args.out), progress=not args.no_progress)
    print(json.dumps({k: summary[k] for k in ("validation", "wall_s", "train_people")}))
    return 0
