"""Trainer: perturbation, reset to best, exact resume, DDP agreement, presets."""

import json
import os
import socket
import subprocess
import sys
from dataclasses import replace

import pytest
import torch

from ratatouille.learn.perturbation import periodic_perturbation, perturbation_alpha, fresh_network
from ratatouille.policy import PolicyConfig, RatatouillePolicy, load_policy
from ratatouille.policy.checkpoint import read_checkpoint
from ratatouille.learn.presets import make_config, preset_names
from ratatouille.learn.train import GlobalBatchSampler, train
from synthetic import write_random_dataset


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    return write_random_dataset(tmp_path_factory.mktemp("data") / "demo.npz", n_episodes=6, steps=24, seed=0)


def test_alpha_schedule_paper_numbers():
    a = lambda s: perturbation_alpha(s, 0.3, 0.9, 750_000, 50_000)  # noqa: E731
    assert a(50_000) == 0.3 and a(700_000) == 0.3 and a(750_000) == 0.3
    assert a(800_000) == pytest.approx(0.27) and a(850_000) == pytest.approx(0.243)
    assert a(2_000_000) == pytest.approx(0.3 * 0.9 ** 25)


@pytest.mark.parametrize("reset", [True, False])
def test_perturbation_is_exact_mix_of_start_and_fresh(reset):
    cfg = PolicyConfig()
    model = RatatouillePolicy(cfg, torch.Generator().manual_seed(1))
    best = RatatouillePolicy(cfg, torch.Generator().manual_seed(2)).state_dict()
    start = {k: v.clone() for k, v in (best if reset else model.state_dict()).items()}
    step, seed = 800_000, 5
    a = periodic_perturbation(model, best, step, alpha=0.3, decay=0.9, decay_start=750_000,
                              period=50_000, reset_to_best=reset, seed=seed)
    assert a == pytest.approx(0.27)
    fresh = fresh_network(cfg, seed * 1_000_003 + step).state_dict()
    for name, p in model.named_parameters():
        assert torch.equal(p.detach(), (1.0 - a) * start[name] + a * fresh[name]), name
    # Not vacuous: the fresh network differs from the start.
    assert not torch.equal(fresh["head.net.0.weight"], start["head.net.0.weight"])


def test_reset_to_best_restores_best_weights():
    cfg = PolicyConfig(horizon=1)
    model = RatatouillePolicy(cfg, torch.Generator().manual_seed(1))
    best = RatatouillePolicy(cfg, torch.Generator().manual_seed(2)).state_dict()
    periodic_perturbation(model, best, 10, alpha=0.0, decay=0.9, decay_start=100, period=10,
                          reset_to_best=True, seed=0)
    for k, v in model.state_dict().items():
        assert torch.equal(v, best[k]), k


def test_training_run_writes_everything_and_reduces_loss(dataset, tmp_path):
    cfg = make_config("ratatouille", "smoke", batch_size=32, steps=60, lr=1e-3)
    summary = train(cfg, dataset, tmp_path, progress=False)
    assert summary["finished"] and summary["steps"] == 60
    for f in ("last.pt", "best.pt", "policy.pt", "train.csv", "eval.csv", "curves.png", "config.json"):
        assert (tmp_path / f).exists(), f
    rows = (tmp_path / "eval.csv").read_text().splitlines()[1:]
    assert len(rows) == 60 and "perturb(0.3, reset to step 1)" in rows[0]
    # The exported policy holds the best weights (highest score = lowest validation loss).
    ckpt = read_checkpoint(tmp_path / "last.pt")
    policy = load_policy(tmp_path / "policy.pt")
    for k, v in policy.state_dict().items():
        assert torch.equal(v, ckpt["best_state_dict"][k])
    scores = [float(r.split(",")[2]) for r in rows]
    assert summary["best_score"] == max(scores) and max(scores) > scores[0]
    # Both policy files' ONNX exports are theirs: the hash they carry and the outputs they give.
    for name in ("best", "policy"):
        assert_export_is_the_files(tmp_path / f"{name}.pt")


def assert_export_is_the_files(checkpoint):
    """The ONNX export beside ``checkpoint`` is bound to it (load_inference checks the hash it
    carries) and computes what the file's network computes."""
    import numpy as np
    from ratatouille.policy.inference import TorchInference, load_inference
    from synthetic import random_state

    session = load_inference(checkpoint, "onnxruntime")
    reference = TorchInference(load_policy(checkpoint))
    for seed in range(3):
        state = random_state(np.random.default_rng(seed), 3 + seed)
        np.testing.assert_allclose(session.infer(state)[1], reference.infer(state)[1], atol=1e-4)


def test_resume_continues_bit_identically(dataset, tmp_path):
    cfg = make_config("ratatouille", "smoke", batch_size=16, steps=24, checkpoint_every=5)
    train(cfg, dataset, tmp_path / "straight", progress=False)
    train(cfg, dataset, tmp_path / "resumed", progress=False, stop_at_step=13)
    assert not (tmp_path / "resumed" / "policy.pt").exists()
    assert read_checkpoint(tmp_path / "resumed" / "last.pt")["step"] == 13
    # As if the sitting had stopped between a new best and its export: the resumed one exports it.
    (tmp_path / "resumed" / "best.onnx").unlink()
    train(cfg, dataset, tmp_path / "resumed", progress=False)
    assert_export_is_the_files(tmp_path / "resumed" / "best.pt")
    a, b = (read_checkpoint(tmp_path / d / "last.pt") for d in ("straight", "resumed"))
    for k in a["state_dict"]:
        assert torch.equal(a["state_dict"][k], b["state_dict"][k]), k
    for k in a["best_state_dict"]:
        assert torch.equal(a["best_state_dict"][k], b["best_state_dict"][k]), k
    assert (tmp_path / "straight" / "eval.csv").read_text() == (tmp_path / "resumed" / "eval.csv").read_text()
    # A finished run started again trains no step, and still leaves best.pt's export current.
    (tmp_path / "straight" / "best.onnx").unlink()
    assert train(cfg, dataset, tmp_path / "straight", progress=False)["steps"] == 24
    assert_export_is_the_files(tmp_path / "straight" / "best.pt")


def test_a_resumed_sitting_exports_best_without_moving_the_global_rng(dataset, tmp_path):
    """Only step 1 is a best (a constant score), so the straight run exports best.pt once, at
    step 4; the resumed sitting exports it again at step 8 (it cannot know the export is current),
    and that must leave torch's global RNG, which the checkpoint carries, as the straight run's."""
    cfg = make_config("ratatouille", "smoke", batch_size=16, steps=12, checkpoint_every=4,
                      best_metric="closed_loop", val_scenarios="validation")
    constant = lambda policy: {"score": 0.0}     # noqa: E731
    train(cfg, dataset, tmp_path / "straight", progress=False, evaluator=constant)
    train(cfg, dataset, tmp_path / "resumed", progress=False, evaluator=constant, stop_at_step=6)
    (tmp_path / "resumed" / "best.onnx").unlink()
    train(cfg, dataset, tmp_path / "resumed", progress=False, evaluator=constant)
    assert_export_is_the_files(tmp_path / "resumed" / "best.pt")
    a, b = (read_checkpoint(tmp_path / d / "last.pt") for d in ("straight", "resumed"))
    assert a["best_step"] == b["best_step"] == 1
    assert torch.equal(a["torch_rng"], b["torch_rng"])


def test_resume_refuses_a_different_config(dataset, tmp_path):
    train(make_config("ratatouille", "smoke", batch_size=16, steps=4), dataset, tmp_path, progress=False)
    with pytest.raises(ValueError, match="different training config"):
        train(make_config("base", "smoke", batch_size=16, steps=4), dataset, tmp_path, progress=False)


@pytest.mark.parametrize("preset", preset_names())
def test_every_preset_trains_20_steps(preset, dataset, tmp_path):
    cfg = make_config(preset, "smoke", batch_size=16, steps=20)
    summary = train(cfg, dataset, tmp_path, progress=False)
    assert summary["steps"] == 20
    policy = load_policy(tmp_path / "policy.pt")
    assert policy.config == cfg.policy


def test_presets_keep_paper_ratios_and_ablate_one_thing():
    paper, cpu = make_config("ratatouille", "paper"), make_config("ratatouille", "cpu")
    assert (paper.steps, paper.perturb_period, paper.perturb_decay_start) == (2_000_000, 50_000, 750_000)
    assert cpu.steps / cpu.perturb_period == 40 and cpu.perturb_decay_start / cpu.steps == 0.375
    # cpu_p960: P long enough in absolute steps to recover from a perturbation (see presets.yaml)
    p960 = make_config("ratatouille", "cpu_p960")
    assert (p960.steps, p960.perturb_period, p960.lr) == (cpu.steps, 960, cpu.lr)
    assert cpu.lr == 1e-3 and cpu.best_metric == "closed_loop"   # see presets.yaml for why
    rat = make_config("ratatouille", "paper")
    assert rat.best_metric == "closed_loop" and rat.val_scenarios == "validation"
    assert (rat.policy.head, rat.policy.horizon, rat.policy.path_embed_dim) == ("hybrid", 3, 16)
    assert (rat.optimizer, rat.lr, rat.weight_decay, rat.flip, rat.perturb, rat.reset_to_best) == \
        ("adamw", 1e-4, 5e-3, True, True, True)
    base = make_config("base")
    assert (base.flip, base.perturb, base.optimizer, base.weight_decay, base.policy.head, base.policy.horizon) == \
        (False, False, "adam", 0.0, "continuous", 1)
    assert make_config("discrete").policy.head == "discrete"
    assert make_config("path_embedding_128").policy.path_embed_dim == 128
    # the paper's weight decay beats the schedule's, and nothing else changes
    long, paper_wd = make_config("ratatouille", "cpu_long"), make_config("paper_weight_decay", "cpu_long")
    assert (long.weight_decay, paper_wd.weight_decay) == (0.0833, 0.005)
    assert replace(paper_wd, preset="ratatouille", weight_decay=long.weight_decay) == long
    assert [make_config(f"h{h}").policy.horizon for h in range(1, 6)] == [1, 2, 3, 4, 5]


def test_global_batches_do_not_depend_on_world_size():
    s = GlobalBatchSampler(50, 16, seed=3)
    seen = torch.cat([s.next()[0] for _ in range(3)])[:48]
    assert len(set(seen[:48].tolist())) == 48   # one epoch without repeats (50 samples, 48 drawn)


def _free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def test_ddp_two_processes_agree_with_one(dataset, tmp_path):
    """gloo, 2 ranks x 16 = 1 process x 32: same global batches, weights within 1e-4 after 12 steps."""
    args = ["--data", dataset, "--preset", "ratatouille", "--schedule", "smoke", "--steps", "12",
            "--batch-size", "32", "--no-progress"]
    env = {**os.environ, "OMP_NUM_THREADS": "1", "GLOO_SOCKET_IFNAME": "lo",
           "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    single = subprocess.run([sys.executable, "-m", "ratatouille.cli", "train", "--out", str(tmp_path / "one"), *args],
                            env=env, capture_output=True, text=True, timeout=300)
    assert single.returncode == 0, single.stderr[-2000:]
    torchrun = [sys.executable, "-m", "torch.distributed.run", "--nnodes", "1", "--nproc-per-node", "2",
                "--master-addr", "127.0.0.1", "--master-port", str(_free_port())]
    ddp = subprocess.run([*torchrun, "-m", "ratatouille.cli", "train", "--out", str(tmp_path / "two"), *args],
                         env=env, capture_output=True, text=True, timeout=300)
    assert ddp.returncode == 0, ddp.stderr[-3000:]
    a = read_checkpoint(tmp_path / "one" / "last.pt")["state_dict"]
    b = read_checkpoint(tmp_path / "two" / "last.pt")["state_dict"]
    diff = max(float((a[k] - b[k]).abs().max()) for k in a)
    assert diff < 1e-4, diff
    assert json.loads((tmp_path / "two" / "summary.json").read_text())["steps"] == 12


def test_best_needs_a_margin_and_resets_log_the_restored_step(dataset, tmp_path):
    # A scorer with a fixed sequence: +0.03 at step 2 is within the margin (incumbent kept),
    # +0.2 at step 3 is not. Reset-to-best at step 2 must restore step 1's network.
    scores = iter([0.10, 0.13, 0.30, 0.31])
    cfg = make_config("ratatouille", "smoke", batch_size=16, steps=4, perturb_period=2, eval_every=1,
                      best_metric="closed_loop", val_scenarios="validation", best_margin=0.05)
    summary = train(cfg, dataset, tmp_path, progress=False, evaluator=lambda policy: {"score": next(scores)})
    import csv
    rows = list(csv.reader((tmp_path / "eval.csv").open()))[1:]
    assert [r[4].split(" ")[0] if r[4] else "" for r in rows] == ["best", "perturb(0.3,", "best", ""]
    assert "reset to step 1" in rows[1][4]
    assert summary["best_step"] == 3 and float(rows[3][3]) == pytest.approx(0.30)


def test_cpu_long_keeps_the_papers_total_weight_decay():
    from ratatouille.sim.scenarios import load_scenario_set

    long = make_config("ratatouille", "cpu_long")
    paper = make_config("ratatouille", "paper")
    assert long.lr * long.weight_decay * long.steps == pytest.approx(paper.lr * paper.weight_decay * paper.steps,
                                                                     rel=1e-3)
    assert long.perturb_decay_start / long.steps == 0.375 and long.perturb_period % long.eval_every == 0
    assert 1e-4 < long.lr < 1e-3 and long.best_margin > 0
    scenes = load_scenario_set(long.val_scenarios)
    assert sum(len(sc.seeds[: long.val_episodes]) for sc in scenes) >= 108


def test_flip_batch_mirrors_state_and_target_together():
    """The trainer's flip: a flipped sample's target is the flipped action (omega negated, v kept);
    unflipped samples are untouched. (Mirroring the states alone must fail here.)"""
    import numpy as np
    from ratatouille.core.state import collate_states
    from ratatouille.learn.train import flip_batch
    from synthetic import random_state

    rng = np.random.default_rng(5)
    states = collate_states([random_state(rng, 3), random_state(rng, 2)])
    target = torch.tensor([[[0.5, 0.3], [0.6, -0.2]], [[0.4, 0.7], [0.2, 0.1]]])
    which = torch.tensor([True, False])
    got_states, got_target = flip_batch(states, target, which)
    assert torch.equal(got_target[0], torch.tensor([[0.5, -0.3], [0.6, 0.2]]))
    assert torch.equal(got_target[1], target[1])
    mirrored = states.flipped()
    for name in ("path", "robot_history", "command_history", "humans"):
        assert torch.equal(getattr(got_states, name)[0], getattr(mirrored, name)[0]), name
        assert torch.equal(getattr(got_states, name)[1], getattr(states, name)[1]), name
    # Flipping twice is the identity, for the pair.
    back_states, back_target = flip_batch(got_states, got_target, which)
    assert torch.equal(back_target, target) and torch.equal(back_states.humans, states.humans)


def test_training_refuses_a_dataset_built_for_another_state(dataset, tmp_path):
    from ratatouille.core.state import StateConfig

    cfg = make_config("ratatouille", "smoke", state=StateConfig(history_steps=5), batch_size=8)
    with pytest.raises(ValueError, match="dataset state config .* differs from the policy's"):
        train(cfg, dataset, tmp_path, progress=False)


def test_no_best_before_best_after_and_no_reset_without_a_best(dataset, tmp_path):
    # Step 1 scores highest but comes before best_after = 3: it never becomes best, and the
    # perturbation at step 2 perturbs the current weights (nothing to restore yet).
    import csv
    scores = iter([0.9, 0.1, 0.2, 0.3])
    cfg = make_config("ratatouille", "smoke", batch_size=16, steps=4, perturb_period=2, eval_every=1,
                      best_metric="closed_loop", val_scenarios="validation", best_after=3)
    summary = train(cfg, dataset, tmp_path, progress=False, evaluator=lambda policy: {"score": next(scores)})
    events = [r[4] for r in list(csv.reader((tmp_path / "eval.csv").open()))[1:]]
    assert events == ["", "perturb(0.3, no best yet)", "best", "best"]
    assert summary["best_step"] == 4 and summary["best_score"] == pytest.approx(0.3)
