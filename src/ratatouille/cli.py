"""The ``ratatouille`` command: one subcommand per job.

``ratatouille train``    behaviour cloning from a dataset (also under torchrun)
``ratatouille presets``  list the paper's models and the schedules
``ratatouille info``     print a checkpoint's config and provenance
``ratatouille launch``   start a stack of ROS nodes as separate processes
``ratatouille extract`` / ``collect-bags`` / ``replay`` / ``bag-check``   bags (docs/bags.md)
``ratatouille scenes``   procedural scenes (the generator, docs/simulator.md)
``ratatouille contract`` write the state contract beside a policy checkpoint
``ratatouille export-onnx``  export a policy or detector checkpoint for the nodes' ONNX Runtime backend
``ratatouille stack-eval``  the ROS stack closed loop on simulator episodes (the main job)
``ratatouille eval``     closed-loop evaluation in the simulator (:mod:`ratatouille.sim.cli`)
``ratatouille collect``  simulated demonstrations into a dataset
``ratatouille demo``     collect -> train -> evaluate, offline, no ROS
``ratatouille train-detector``  the YOLOX person detector on synthetic Ouster frames

Each subcommand lives with its room (``sim/cli.py``, ``bags/cli.py``, ``stack/*.py``,
``perception/cli.py``); this module only assembles them.
"""

from __future__ import annotations

import argparse
import json
import logging
import sys

log = logging.getLogger("ratatouille")


def _cmd_train(args: argparse.Namespace) -> int:
    from ratatouille.learn.presets import make_config
    from ratatouille.learn.train import train

    overrides = {}
    for name in ("steps", "batch_size", "seed", "lr", "best_metric", "val_scenarios", "val_episodes"):
        value = getattr(args, name)
        if value is not None:
            overrides[name] = value
    if args.horizon is not None:
        overrides["policy"] = {"horizon": args.horizon}
    cfg = make_config(args.preset, args.schedule, **overrides)
    if args.threads:
        import torch
        # On a busy machine one thread is many times faster than two: OpenMP threads that
        # wait for each other at every op lose far more than the second core gives.
        torch.set_num_threads(args.threads)
    evaluator = None
    if cfg.best_metric == "closed_loop":
        from .sim.evaluate import make_closed_loop_evaluator
        evaluator = make_closed_loop_evaluator(cfg.val_scenarios, cfg.val_episodes)
    summary = train(cfg, args.data, args.out, resume=not args.no_resume, evaluator=evaluator,
                    progress=not args.no_progress, stop_at_step=args.stop_at_step)
    print(json.dumps(summary))
    return 0


def _cmd_presets(args: argparse.Namespace) -> int:
    from ratatouille.learn.presets import make_config, preset_names, schedule_names

    for schedule in schedule_names():
        cfg = make_config("ratatouille", schedule)
        print(f"schedule {schedule}: steps={cfg.steps} P={cfg.perturb_period} D={cfg.perturb_decay_start} "
              f"eval_every={cfg.eval_every}")
    for name in preset_names():
        c = make_config(name, "cpu")
        print(f"{name:20s} head={c.policy.head:10s} H={c.policy.horizon} path={c.policy.path_embed_dim:3d} "
              f"flip={c.flip!s:5s} perturb={c.perturb!s:5s} reset={c.reset_to_best!s:5s} "
              f"opt={c.optimizer} wd={c.weight_decay:g}")
    return 0


def _cmd_contract(args: argparse.Namespace) -> int:
    from ratatouille.core.contract import read_contract
    from ratatouille.policy.checkpoint import build_from_payload, read_checkpoint, write_policy_contract

    config = build_from_payload(read_checkpoint(args.checkpoint), args.checkpoint).config
    path = write_policy_contract(args.checkpoint, config)
    print(f"{path}: {read_contract(args.checkpoint).state}")
    return 0


def _cmd_export_onnx(args: argparse.Namespace) -> int:
    from .policy.checkpoint import FORMAT, safe_torch_load

    payload = safe_torch_load(args.checkpoint)
    if isinstance(payload, dict) and payload.get("format") == FORMAT:
        from .policy.inference import load_inference, write_onnx

        path = write_onnx(args.checkpoint, args.out)
        session = load_inference(args.checkpoint, "onnxruntime", onnx_file=path)   # loads and matches
        print(f"{path}: policy from {args.checkpoint} (SHA-256 {session.checkpoint_sha256[:12]})")
        return 0
    from .core.contract import file_sha256
    from .perception.detector import DEFAULT_SIZE, check_export, write_onnx as write_detector_onnx

    try:
        height, width = (int(v) for v in args.size.lower().split("x")) if args.size else DEFAULT_SIZE
    except ValueError:
        raise ValueError(f"--size must be ROWSxCOLUMNS (e.g. 128x1024), got {args.size!r}") from None
    path = write_detector_onnx(args.checkpoint, height, width, args.out, args.model_name or None)
    check_export(path, file_sha256(args.checkpoint), height, width)
    print(f"{path}: detector from {args.checkpoint} for {height} x {width} images")
    return 0


def _cmd_info(args: argparse.Namespace) -> int:
    from .policy.checkpoint import read_checkpoint

    payload = read_checkpoint(args.checkpoint)
    print(json.dumps({"config": json.loads(payload["config"]), "meta": json.loads(payload.get("meta", "{}"))},
                     indent=2))
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="ratatouille", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-v", "--verbose", action="store_true", help="debug logging")
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("train", help="behaviour cloning (DDP under torchrun)")
    p.add_argument("--data", required=True, help="dataset .npz (see ratatouille.learn.dataset)")
    p.add_argument("--out", required=True, help="run directory")
    p.add_argument("--preset", default="ratatouille", help="model preset (ratatouille presets)")
    p.add_argument("--schedule", default="cpu", help="a schedule of presets.yaml (`ratatouille presets` lists them)")
    p.add_argument("--steps", type=int)
    p.add_argument("--batch-size", type=int)
    p.add_argument("--seed", type=int)
    p.add_argument("--lr", type=float)
    p.add_argument("--horizon", type=int, help="override the preset's action horizon H")
    p.add_argument("--best-metric", choices=["val_loss", "closed_loop"])
    p.add_argument("--val-scenarios", help="scenario YAML for --best-metric closed_loop")
    p.add_argument("--val-episodes", type=int, help="episodes per validation scenario")
    p.add_argument("--stop-at-step", type=int, help="pause at this step (resume later)")
    p.add_argument("--no-resume", action="store_true", help="ignore an existing last.pt")
    p.add_argument("--threads", type=int, default=1,
                   help="torch threads per process (default 1: on a shared machine one thread per process "
                        "is several times faster than OpenMP threads waiting for each other; 0 = torch's choice)")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_cmd_train)

    p = sub.add_parser("presets", help="list model presets and schedules")
    p.set_defaults(func=_cmd_presets)

    p = sub.add_parser("info", help="show a checkpoint's config and provenance")
    p.add_argument("checkpoint")
    p.set_defaults(func=_cmd_info)

    p = sub.add_parser("contract", help="write the state contract (NAME.state.json) beside a policy checkpoint")
    p.add_argument("checkpoint")
    p.set_defaults(func=_cmd_contract)

    p = sub.add_parser("export-onnx", help="export a policy (NAME.onnx) or detector (NAME.ROWSxCOLS.onnx) "
                                           "checkpoint to ONNX beside it, for the nodes' ONNX Runtime backend")
    p.add_argument("checkpoint")
    p.add_argument("--out", help="where to write it (default: beside the checkpoint)")
    p.add_argument("--size", help="detector: the sensor's image size ROWSxCOLUMNS (default 128x1024)")
    p.add_argument("--model-name", default="", help="detector, official checkpoints: nano, tiny, s, ...")
    p.set_defaults(func=_cmd_export_onnx)

    from ratatouille.bags.cli import add_check_subcommand as add_bag_check
    from ratatouille.bags.cli import add_subcommand as add_extract
    from ratatouille.core.contract import SHIPPED_POLICY
    from ratatouille.perception.cli import add_subcommand as add_train_detector
    from ratatouille.sim.cli import add_subcommands as add_sim_commands
    from ratatouille.sim.generator import add_subcommand as add_scenes
    from ratatouille.stack.collect_bags import add_subcommand as add_collect_bags
    from ratatouille.stack.demo import add_subcommand as add_demo
    from ratatouille.stack.launch import add_subcommand as add_launch
    from ratatouille.stack.replay_run import add_subcommand as add_replay
    from ratatouille.stack.stack_eval import add_subcommand as add_stack_eval
    add_launch(sub)
    add_stack_eval(sub, SHIPPED_POLICY)
    add_train_detector(sub)
    add_extract(sub)
    add_bag_check(sub)
    add_collect_bags(sub)
    add_replay(sub)
    add_sim_commands(sub)
    add_scenes(sub)
    add_demo(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    logging.basicConfig(level=logging.DEBUG if args.verbose else logging.INFO,
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    try:
        return int(args.func(args) or 0)
    except (ValueError, FileNotFoundError) as exc:
        log.error("%s", exc)
        return 2


if __name__ == "__main__":
    sys.exit(main())
