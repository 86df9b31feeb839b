"""The trainer's loop, step by step, on runs of a few steps (fast: no ONNX export, no plot).

What test_train.py checks end to end (files, presets, DDP, bit-identical resume), here each rule of
train.py against a hand computation: the batch sampler's draws, the optimiser, the validation loss,
the CSV rows and events of every step, what "best" is and what each file holds, resuming after a
crash between checkpoints, and each refusal. ``save_policy`` is called without its ONNX export and
the curves are not plotted (both are tested where they live), so a run of six steps takes ~0.2 s.
"""

import csv
import json
import logging
import shutil
from functools import partial

import pytest
import torch

import ratatouille.learn.train as train_mod
from ratatouille.learn.config import TrainConfig
from ratatouille.learn.dataset import BevImages, DemoDataset
from ratatouille.learn.presets import make_config
from ratatouille.learn.train import (EVAL_HEADER, TRAIN_HEADER, DistInfo, GlobalBatchSampler, LossModule,
                                     _write_csv, make_optimizer, setup_distributed, train, validation_loss)
from ratatouille.policy import RatatouillePolicy, load_policy
from ratatouille.policy.checkpoint import read_checkpoint, save_policy
from synthetic import write_random_dataset


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    # 4 episodes of 8 steps: validation takes 1 episode (round(0.1 * 4) = 0, at least 1).
    return write_random_dataset(tmp_path_factory.mktemp("data") / "demo.npz", n_episodes=4, steps=8, seed=1)


@pytest.fixture(autouse=True)
def light_files(monkeypatch):
    """Policy files without their ONNX export, and no plot (both tested where they live)."""
    monkeypatch.setattr(train_mod, "save_policy", partial(save_policy, onnx=False))
    monkeypatch.setattr(train_mod, "write_export", lambda checkpoint, policy: None)
    monkeypatch.setattr("ratatouille.learn.curves.plot_training_curves", lambda run_dir: None)


def cfg_of(**kw):
    return make_config("ratatouille", "smoke", **{"batch_size": 8, "steps": 6, **kw})


def rows_of(path):
    with path.open() as f:
        return list(csv.reader(f))


def split(dataset, cfg):
    return DemoDataset.load(dataset).split_by_episode(cfg.val_fraction, cfg.seed)


def policy_with(cfg, state_dict):
    p = RatatouillePolicy(cfg.policy)
    p.load_state_dict(state_dict)
    return p


# ---------------------------------------------------------------- the pieces
def test_dist_info_and_a_single_process_set_up(monkeypatch):
    assert DistInfo().main and DistInfo(rank=0, world=2).main and not DistInfo(rank=1, world=2).main
    for world in (None, "1", "0"):
        if world is None:
            monkeypatch.delenv("WORLD_SIZE", raising=False)
        else:
            monkeypatch.setenv("WORLD_SIZE", world)
        d = setup_distributed()              # no process group: nothing to join
        assert (d.rank, d.world, d.device) == (0, 1, torch.device("cpu")), world


def test_global_batch_sampler_draws_epochs_from_its_generator():
    """Batches are slices of one seeded permutation per epoch (a batch may span two); the flips
    are drawn after the indices, from the same generator."""
    s = GlobalBatchSampler(10, 4, seed=3)
    g = torch.Generator().manual_seed(3)
    p1 = torch.randperm(10, generator=g)
    want = []
    for take in (p1[0:4], p1[4:8]):
        want.append((take, torch.rand(4, generator=g) < 0.5))
    p2 = torch.randperm(10, generator=g)
    want.append((torch.cat([p1[8:10], p2[0:2]]), torch.rand(4, generator=g) < 0.5))
    for k, (idx, flips) in enumerate(want):
        got_idx, got_flips = s.next()
        assert torch.equal(got_idx, idx) and torch.equal(got_flips, flips), k
    assert sorted(want[0][0].tolist() + want[1][0].tolist() + want[2][0][:2].tolist()) == list(range(10))


def test_a_batch_larger_than_the_data_spans_several_epochs():
    s = GlobalBatchSampler(3, 7, seed=0)
    idx, flips = s.next()
    assert idx.shape == (7,) and flips.shape == (7,) and flips.dtype == torch.bool
    assert sorted(idx[:3].tolist()) == sorted(idx[3:6].tolist()) == [0, 1, 2]     # two whole epochs, then one
    assert s.pos == 1


def test_batch_sampler_state_round_trip():
    a = GlobalBatchSampler(10, 4, seed=3)
    a.next()
    a.next()
    state = a.state_dict()
    b = GlobalBatchSampler(10, 4, seed=99)
    b.load_state_dict(state)
    state["perm"][:] = 0                       # the loaded state is a copy
    for _ in range(4):                         # across the epoch boundary
        (ia, fa), (ib, fb) = a.next(), b.next()
        assert torch.equal(ia, ib) and torch.equal(fa, fb)
    assert b.state_dict()["pos"] == a.pos and isinstance(b.pos, int)


def test_make_optimizer_per_config():
    params = [torch.nn.Parameter(torch.zeros(3))]
    opt = make_optimizer(cfg_of(lr=2e-3, weight_decay=0.1), params)
    assert type(opt) is torch.optim.AdamW
    g = opt.param_groups[0]
    assert (g["lr"], g["weight_decay"], g["fused"]) == (2e-3, 0.1, True)
    opt = make_optimizer(cfg_of(optimizer="adam", lr=3e-3, weight_decay=0.2, fused_optimizer=False), params)
    assert type(opt) is torch.optim.Adam
    g = opt.param_groups[0]
    assert (g["lr"], g["weight_decay"], g["fused"]) == (3e-3, 0.2, None)


def test_validation_loss_is_the_sample_weighted_mean_and_keeps_the_mode(dataset):
    cfg = cfg_of()
    data = DemoDataset.load(dataset)
    policy = RatatouillePolicy(cfg.policy, torch.Generator().manual_seed(0))
    h = cfg.policy.horizon
    with torch.no_grad():
        whole = float(policy.loss(*data.batch(torch.arange(len(data)), h)))
        chunks = [torch.arange(s, min(s + 12, len(data))) for s in range(0, len(data), 12)]   # 12, 12, 8
        weighted = sum(float(policy.loss(*data.batch(i, h))) * len(i) for i in chunks) / len(data)
    policy.train()
    assert validation_loss(policy, data) == pytest.approx(whole, rel=1e-6)
    assert policy.training
    policy.eval()
    assert validation_loss(policy, data, batch_size=12) == pytest.approx(weighted, rel=1e-6)
    assert not policy.training
    assert validation_loss(policy, data.subset(torch.arange(0))) == 0.0        # no samples: 0, not an error


def test_validation_loss_feeds_a_bev_policy_its_images(dataset):
    cfg = make_config("scand", "smoke")
    data = DemoDataset.load(dataset)
    bev = BevImages(data, cfg.policy.bev)
    policy = RatatouillePolicy(cfg.policy, torch.Generator().manual_seed(0))
    states, target, mask = data.batch(torch.arange(len(data)), cfg.policy.horizon)
    states.bev = bev.batch(torch.arange(len(data)))
    with torch.no_grad():
        want = float(policy.loss(states, target, mask))
    assert validation_loss(policy, data, bev=bev) == pytest.approx(want, rel=1e-6)


def test_loss_module_is_the_policy_loss(dataset):
    cfg = cfg_of()
    data = DemoDataset.load(dataset)
    policy = RatatouillePolicy(cfg.policy, torch.Generator().manual_seed(0))
    states, target, mask = data.batch(torch.arange(8), cfg.policy.horizon)
    with torch.no_grad():
        got = LossModule(policy)(*(getattr(states, f) for f in states.__dataclass_fields__), target, mask)
        assert float(got) == float(policy.loss(states, target, mask))


def test_write_csv_appends_under_one_header_and_truncates_for_a_resume(tmp_path):
    p = tmp_path / "x.csv"
    _write_csv(p, ["step", "v"], [], keep_upto=0)                 # a fresh run: the header only
    assert rows_of(p) == [["step", "v"]]
    _write_csv(p, ["step", "v"], [[1, "a"], [2, "b"]])
    _write_csv(p, ["step", "v"], [[3, "c"]])
    assert rows_of(p) == [["step", "v"], ["1", "a"], ["2", "b"], ["3", "c"]]
    _write_csv(p, ["step", "v"], [], keep_upto=2)                 # resumed at step 2: later rows go
    assert rows_of(p) == [["step", "v"], ["1", "a"], ["2", "b"]]
    _write_csv(p, ["step", "v"], [[3, "d"]], keep_upto=2)
    assert rows_of(p) == [["step", "v"], ["1", "a"], ["2", "b"], ["3", "d"]]
    q = tmp_path / "y.csv"
    _write_csv(q, ["step"], [[5]])
    assert rows_of(q) == [["step"], ["5"]]


# ---------------------------------------------------------------- a run, row by row
def expected_events(scores, steps, period=1, margin=0.0, after=0, reset=True, perturb=True, alpha="0.3"):
    """The eval.csv events and best column of a run whose evaluations score ``scores``, by hand."""
    best, best_step, events, bests = float("-inf"), 0, [], []
    for step, score in enumerate(scores, start=1):
        ev = ""
        if step >= after and score > best + margin:
            best, best_step, ev = score, step, "best"
        if perturb and step % period == 0 and step < steps:
            note = f", reset to step {best_step}" if reset and best_step > 0 else (", no best yet" if reset else "")
            ev += f" perturb({alpha}{note})"
        events.append(ev.strip())
        bests.append(best)
    return events, bests, best, best_step


def test_a_validation_loss_run_row_by_row(dataset, tmp_path):
    cfg = cfg_of(log_every=4)
    summary = train(cfg, dataset, tmp_path, progress=False)
    assert json.loads((tmp_path / "config.json").read_text()) == cfg.to_dict()
    assert TrainConfig.from_dict(json.loads((tmp_path / "config.json").read_text())) == cfg

    ev = rows_of(tmp_path / "eval.csv")
    assert ev[0] == EVAL_HEADER and [r[0] for r in ev[1:]] == ["1", "2", "3", "4", "5", "6"]
    val = [float(r[1]) for r in ev[1:]]
    scores = [float(r[2]) for r in ev[1:]]
    assert scores == [-v for v in val]                            # "best" = the lowest validation loss
    events, bests, best, best_step = expected_events(scores, steps=6)
    assert [r[4] for r in ev[1:]] == events
    assert [float(r[3]) for r in ev[1:]] == bests

    tr = rows_of(tmp_path / "train.csv")
    assert tr[0] == TRAIN_HEADER and [r[0] for r in tr[1:]] == ["4", "6"]       # every log_every, and the last
    for r in tr[1:]:
        loss, data_ms, step_ms = float(r[1]), float(r[2]), float(r[3])
        assert loss > 0 and 0 <= data_ms <= step_ms
    assert float(tr[1][4]) <= float(tr[2][4])

    assert summary["elapsed_s"] > 0
    assert {k: v for k, v in summary.items() if k != "elapsed_s"} == {
        "preset": "ratatouille", "schedule": "smoke", "steps": 6, "best_score": best, "best_step": best_step,
        "finished": True}
    assert json.loads((tmp_path / "summary.json").read_text()) == summary

    # The last evaluation is of the final weights, on the held-out episode.
    last = read_checkpoint(tmp_path / "last.pt")
    _, val_data = split(dataset, cfg)
    assert len(val_data) == 8
    assert val[-1] == pytest.approx(validation_loss(policy_with(cfg, last["state_dict"]), val_data), rel=1e-5)
    assert (last["step"], last["best_step"], last["best_score"]) == (6, best_step, best)
    assert last["train_config"] == cfg.to_json()
    # policy.pt holds the best weights, and says where they came from.
    final = read_checkpoint(tmp_path / "policy.pt")
    for k, v in final["state_dict"].items():
        assert torch.equal(v, last["best_state_dict"][k]), k
    assert json.loads(final["meta"]) == {"preset": "ratatouille", "step": 6, "best_score": best,
                                         "best_step": best_step, "train_config": json.loads(cfg.to_json())}
    best_meta = json.loads(read_checkpoint(tmp_path / "best.pt")["meta"])
    assert best_meta == {"preset": "ratatouille", "step": best_step, "val_loss": val[best_step - 1]}
    assert load_policy(tmp_path / "best.pt").config == cfg.policy


def test_flips_are_the_samplers_and_only_when_configured(dataset, tmp_path, monkeypatch):
    seen = []
    real = train_mod.flip_batch
    monkeypatch.setattr(train_mod, "flip_batch", lambda s, t, which: (seen.append(which.clone()), real(s, t, which))[1])
    cfg = cfg_of(steps=3, perturb=False)
    train(cfg, dataset, tmp_path / "on", progress=False)
    train_data, _ = split(dataset, cfg)
    replay = GlobalBatchSampler(len(train_data), cfg.batch_size, cfg.seed + 1)
    assert len(seen) == 3
    for which in seen:
        assert torch.equal(which, replay.next()[1])
    seen.clear()
    train(cfg_of(steps=3, perturb=False, flip=False), dataset, tmp_path / "off", progress=False)
    assert seen == []


def scored_run(dataset, tmp_path, scores, **kw):
    """A closed-loop run whose evaluator returns ``scores`` in turn (and a second metric)."""
    it = iter(scores)
    cfg = cfg_of(steps=len(scores), best_metric="closed_loop", val_scenarios="validation", **kw)
    summary = train(cfg, dataset, tmp_path, progress=False,
                    evaluator=lambda policy: {"score": next(it), "success_rate": 0.5})
    return cfg, summary, rows_of(tmp_path / "eval.csv")[1:]


@pytest.mark.parametrize("kw", [
    {},                                                      # every step a perturbation, reset to the best
    {"perturb_period": 2, "eval_every": 1, "best_margin": 0.05},
    {"perturb_period": 2, "eval_every": 1, "best_after": 3},
    {"perturb_period": 2, "eval_every": 1, "reset_to_best": False},
    {"perturb": False},
])
def test_closed_loop_best_and_perturbation_events_by_hand(dataset, tmp_path, kw):
    scores = [0.10, 0.13, 0.30, 0.31, 0.2, 0.5]
    cfg, summary, rows = scored_run(dataset, tmp_path, scores, **kw)
    events, bests, best, best_step = expected_events(
        scores, steps=6, period=cfg.perturb_period, margin=cfg.best_margin, after=cfg.best_after,
        reset=cfg.reset_to_best, perturb=cfg.perturb)
    assert [float(r[2]) for r in rows] == scores
    assert [r[4] for r in rows] == events
    assert [float(r[3]) for r in rows] == bests
    assert (summary["best_score"], summary["best_step"]) == (best, best_step)
    meta = json.loads(read_checkpoint(tmp_path / "best.pt")["meta"])
    assert meta["step"] == best_step and meta["score"] == best and meta["success_rate"] == 0.5
    assert meta["val_loss"] == pytest.approx(float(rows[best_step - 1][1]))


def test_the_perturbation_weight_decays_after_its_start(dataset, tmp_path):
    _, _, rows = scored_run(dataset, tmp_path, [0.1] * 5, perturb_decay_start=2, perturb_period=1,
                            perturb_decay=0.5)
    # alpha = 0.3 * 0.5 ** max(0, (step - 2) // 1) at steps 1..4 (none at the last step)
    assert [r[4] for r in rows] == ["best perturb(0.3, reset to step 1)", "perturb(0.3, reset to step 1)",
                                    "perturb(0.15, reset to step 1)", "perturb(0.075, reset to step 1)", ""]


def test_the_best_kept_is_the_network_best_pt_holds(dataset, tmp_path):
    # Score 0.9 at step 1, then worse: the best stays step 1's network through the resets.
    scored_run(dataset, tmp_path, [0.9, 0.1, 0.1], perturb_alpha=0.0)
    last = read_checkpoint(tmp_path / "last.pt")
    assert last["best_step"] == 1
    best = read_checkpoint(tmp_path / "best.pt")["state_dict"]
    for k, v in last["best_state_dict"].items():
        assert torch.equal(v, best[k]), k


# ---------------------------------------------------------------- stopping, resuming, refusing
def test_a_paused_run_writes_its_checkpoint_and_no_final_files(dataset, tmp_path):
    cfg = cfg_of(checkpoint_every=2)
    summary = train(cfg, dataset, tmp_path, progress=False, stop_at_step=3)
    assert summary["steps"] == 3 and summary["finished"] is False
    assert read_checkpoint(tmp_path / "last.pt")["step"] == 3           # the pause is a checkpoint too
    assert not (tmp_path / "policy.pt").exists() and not (tmp_path / "summary.json").exists()
    assert [r[0] for r in rows_of(tmp_path / "eval.csv")[1:]] == ["1", "2", "3"]
    summary = train(cfg, dataset, tmp_path, progress=False, stop_at_step=100)   # past the end: the end
    assert summary["steps"] == 6 and summary["finished"] is True and (tmp_path / "policy.pt").exists()


def test_elapsed_time_adds_up_over_sittings_and_says_when_it_cannot(dataset, tmp_path):
    import time
    cfg = cfg_of(checkpoint_every=2, log_every=1)
    train(cfg, dataset, tmp_path, progress=False, stop_at_step=3)
    ckpt = torch.load(tmp_path / "last.pt", weights_only=False)
    ckpt["elapsed_s"] = 1000.0                      # as if the first sitting had taken 1000 s
    torch.save(ckpt, tmp_path / "last.pt")
    t0 = time.perf_counter()
    summary = train(cfg, dataset, tmp_path, progress=False)
    wall = time.perf_counter() - t0
    assert 1000.0 < summary["elapsed_s"] <= 1000.0 + wall and "elapsed_partial" not in summary
    rows = rows_of(tmp_path / "train.csv")[1:]
    assert all(float(r[4]) > 1000.0 for r in rows if int(r[0]) > 3)
    assert all(float(r[4]) < 1000.0 for r in rows if int(r[0]) <= 3)
    # a checkpoint from before elapsed times were recorded: the total is this sitting's, and says so
    run = tmp_path / "old"
    train(cfg, dataset, run, progress=False, stop_at_step=3)
    ckpt = torch.load(run / "last.pt", weights_only=False)
    del ckpt["elapsed_s"]
    torch.save(ckpt, run / "last.pt")
    assert train(cfg, dataset, run, progress=False)["elapsed_partial"] is True


def test_rows_logged_after_the_last_evaluation_survive_a_pause(dataset, tmp_path):
    cfg = cfg_of(eval_every=3, perturb_period=3, log_every=1, checkpoint_every=100)
    train(cfg, dataset, tmp_path, progress=False, stop_at_step=2)        # no evaluation yet
    train(cfg, dataset, tmp_path, progress=False)
    assert [r[0] for r in rows_of(tmp_path / "train.csv")[1:]] == ["1", "2", "3", "4", "5", "6"]


def test_a_second_trainer_on_the_same_run_directory_is_refused(dataset, tmp_path):
    import fcntl
    with (tmp_path / ".train.lock").open("w") as held:
        fcntl.flock(held, fcntl.LOCK_EX | fcntl.LOCK_NB)          # a trainer of this directory runs
        with pytest.raises(RuntimeError, match="another training process"):
            train(cfg_of(), dataset, tmp_path, progress=False)
    assert train(cfg_of(), dataset, tmp_path, progress=False)["finished"]   # released: it trains


def test_resume_after_a_crash_between_checkpoints_matches_a_straight_run(dataset, tmp_path):
    cfg = cfg_of(checkpoint_every=2)
    train(cfg, dataset, tmp_path / "straight", progress=False)
    run = tmp_path / "crashed"
    train(cfg, dataset, run, progress=False, stop_at_step=4)
    shutil.copy(run / "last.pt", tmp_path / "at4.pt")
    train(cfg, dataset, run, progress=False, stop_at_step=5)          # rows of step 5 written ...
    shutil.copy(tmp_path / "at4.pt", run / "last.pt")                 # ... then a crash loses its checkpoint
    summary = train(cfg, dataset, run, progress=False)
    assert summary["finished"] and summary["steps"] == 6
    for name in ("eval.csv", "train.csv"):
        got, want = rows_of(run / name), rows_of(tmp_path / "straight" / name)
        assert [r[0] for r in got] == [r[0] for r in want], name      # step 5's rows once, not twice
    ev_got, ev_want = rows_of(run / "eval.csv"), rows_of(tmp_path / "straight" / "eval.csv")
    assert ev_got == ev_want
    a, b = (read_checkpoint(tmp_path / d / "last.pt") for d in ("straight", "crashed"))
    for k in a["state_dict"]:
        assert torch.equal(a["state_dict"][k], b["state_dict"][k]), k
    assert (a["best_step"], a["best_score"]) == (b["best_step"], b["best_score"])


def test_resume_false_starts_over(dataset, tmp_path):
    cfg = cfg_of(steps=3)
    train(cfg, dataset, tmp_path, progress=False)
    first = rows_of(tmp_path / "eval.csv")
    train(cfg, dataset, tmp_path, progress=False, resume=False)
    assert rows_of(tmp_path / "eval.csv") == first                     # the same three steps, not six rows


def test_a_finished_run_resumed_does_nothing_more(dataset, tmp_path):
    cfg = cfg_of(steps=3)
    train(cfg, dataset, tmp_path, progress=False)
    first = rows_of(tmp_path / "eval.csv")
    summary = train(cfg, dataset, tmp_path, progress=False)
    assert summary["steps"] == 3 and rows_of(tmp_path / "eval.csv") == first


def test_refusals(dataset, tmp_path, monkeypatch):
    with pytest.raises(ValueError, match="^best_metric closed_loop needs an evaluator$"):
        train(cfg_of(best_metric="closed_loop", val_scenarios="validation"), dataset, tmp_path / "a", progress=False)
    train(cfg_of(steps=2), dataset, tmp_path / "b", progress=False)
    with pytest.raises(ValueError, match=r"last.pt: was written by a different training config; use a new --out"):
        train(cfg_of(steps=3), dataset, tmp_path / "b", progress=False)
    monkeypatch.setattr(train_mod, "setup_distributed", lambda: DistInfo(rank=0, world=3))
    with pytest.raises(ValueError, match="^batch_size 8 is not divisible by 3 ranks$"):
        train(cfg_of(), dataset, tmp_path / "c", progress=False)


def test_no_validation_episodes_validates_on_the_training_samples(dataset, tmp_path, caplog):
    cfg = cfg_of(steps=2, val_fraction=0.0)
    with caplog.at_level(logging.WARNING, logger="ratatouille.learn.train"):
        train(cfg, dataset, tmp_path, progress=False)
    assert [r.getMessage() for r in caplog.records] == [
        "no validation episodes; validation loss is computed on training samples"]
    val = float(rows_of(tmp_path / "eval.csv")[-1][1])
    last = read_checkpoint(tmp_path / "last.pt")
    assert val == pytest.approx(validation_loss(policy_with(cfg, last["state_dict"]), DemoDataset.load(dataset)),
                                rel=1e-5)


def test_validation_uses_an_evenly_spread_subset_at_most_val_max_samples(dataset, tmp_path):
    cfg = cfg_of(steps=2, val_max_samples=5)
    train(cfg, dataset, tmp_path, progress=False)
    _, val_data = split(dataset, cfg)                                   # 8 samples: linspace(0, 7, 5) -> 0 1 3 5 7
    val = float(rows_of(tmp_path / "eval.csv")[-1][1])
    last = read_checkpoint(tmp_path / "last.pt")
    want = validation_loss(policy_with(cfg, last["state_dict"]), val_data.subset(torch.tensor([0, 1, 3, 5, 7])))
    assert val == pytest.approx(want, rel=1e-5)
    full = validation_loss(policy_with(cfg, last["state_dict"]), val_data)
    assert val != pytest.approx(full, rel=1e-5)                         # not vacuous: the subset differs
    train(cfg_of(steps=2, val_max_samples=8), dataset, tmp_path / "all", progress=False)
    last = read_checkpoint(tmp_path / "all" / "last.pt")
    assert float(rows_of(tmp_path / "all" / "eval.csv")[-1][1]) == pytest.approx(
        validation_loss(policy_with(cfg, last["state_dict"]), val_data), rel=1e-5)


def test_a_failing_plot_never_loses_a_finished_run(dataset, tmp_path, monkeypatch, caplog):
    def broken(run_dir):
        raise RuntimeError("no display")

    monkeypatch.setattr("ratatouille.learn.curves.plot_training_curves", broken)
    with caplog.at_level(logging.WARNING, logger="ratatouille.learn.train"):
        summary = train(cfg_of(steps=2), dataset, tmp_path, progress=False)
    assert [r.getMessage() for r in caplog.records] == ["could not plot the training curves: no display"]
    assert json.loads((tmp_path / "summary.json").read_text()) == summary and (tmp_path / "policy.pt").exists()


# ---------------------------------------------------------------- set-up details
def test_the_first_network_is_the_seeds(dataset, tmp_path):
    # lr 0 and no perturbation: no step moves the weights, so the run ends with the network it
    # started from, which must be the one the seed's own generator makes.
    cfg = cfg_of(steps=2, lr=0.0, weight_decay=0.0, perturb=False, seed=4)
    train(cfg, dataset, tmp_path, progress=False)
    want = RatatouillePolicy(cfg.policy, torch.Generator().manual_seed(4)).state_dict()
    got = read_checkpoint(tmp_path / "last.pt")["state_dict"]
    for k, v in want.items():
        assert torch.equal(got[k], v), k


def test_the_policy_goes_to_the_ranks_device(dataset, tmp_path, monkeypatch):
    moved = []

    class Spy(RatatouillePolicy):
        def to(self, *args, **kwargs):
            moved.append(args[0] if args else kwargs.get("device"))
            return super().to(*args, **kwargs)

    monkeypatch.setattr(train_mod, "RatatouillePolicy", Spy)
    device = torch.device("cpu", 0)                  # a device object of its own, to tell it from a default
    monkeypatch.setattr(train_mod, "setup_distributed", lambda: DistInfo(rank=0, world=1, device=device))
    train(cfg_of(steps=1, perturb=False), dataset, tmp_path, progress=False)
    assert moved[0] == device


def test_run_directory_config_and_progress(dataset, tmp_path, capsys):
    out = tmp_path / "runs" / "nested" / "a"          # parents made as needed
    cfg = cfg_of(steps=1, perturb=False)
    train(cfg, dataset, out)                          # the progress bar is on by default
    assert "train ratatouille" in capsys.readouterr().err
    text = (out / "config.json").read_text()
    lines = text.splitlines()
    keys = [ln.split('"')[1] for ln in lines if ln.startswith('  "')]   # top level: indented by two
    assert keys == sorted(cfg.to_dict()) and lines[0] == "{" and lines[-1] == "}"   # one key a line, sorted
    train(cfg_of(steps=1, perturb=False), dataset, tmp_path / "quiet", progress=False)
    assert "train ratatouille" not in capsys.readouterr().err


def test_a_bev_policy_trains_on_its_images(dataset, tmp_path, caplog):
    cfg = make_config("scand", "smoke", batch_size=8, steps=2)
    with caplog.at_level(logging.INFO, logger="ratatouille.learn.train"):
        train(cfg, dataset, tmp_path, progress=False)
    train_data, val_data = split(dataset, cfg)
    (msg,) = [r.getMessage() for r in caplog.records if r.getMessage().startswith("BEV images")]
    head, seconds = msg.rsplit(" cast in ", 1)
    assert head == f"BEV images of {len(train_data) + len(val_data)} samples"
    assert seconds.endswith(" s") and 0.0 <= float(seconds[:-2]) < 60.0
    last = read_checkpoint(tmp_path / "last.pt")
    policy = policy_with(cfg, last["state_dict"])
    val = float(rows_of(tmp_path / "eval.csv")[-1][1])
    assert val == pytest.approx(validation_loss(policy, val_data, bev=BevImages(val_data, cfg.policy.bev)),
                                rel=1e-5)


def test_validation_batches_go_to_the_policys_device(dataset):
    """Regression: validation fed CPU batches to the network wherever it was, so a GPU rank under
    torchrun failed at its first evaluation. Here the network sits on the "meta" device (no data, so
    its loss is replaced by a recorder): every batch must arrive there, its BEV images included."""
    cfg = make_config("scand", "smoke")
    data = DemoDataset.load(dataset)
    policy = RatatouillePolicy(cfg.policy).to("meta")
    seen = []

    def loss(states, target, mask):
        seen.append({t.device.type for t in (states.path, states.humans, states.bev, target, mask)})
        return torch.tensor(1.0)

    policy.loss = loss
    assert validation_loss(policy, data, batch_size=12, bev=BevImages(data, cfg.policy.bev)) == 1.0
    assert seen == [{"meta"}] * 3


# ---------------------------------------------------------------- what a resume restores, and the rest
def test_a_run_without_any_best_exports_the_network_it_started_from(dataset, tmp_path):
    # best_after beyond the run: no evaluation qualifies, so the kept "best" is the initial network
    # (a copy, not the live weights, which trained on).
    cfg = cfg_of(steps=3, best_after=10, perturb=False, seed=2)
    summary = train(cfg, dataset, tmp_path, progress=False)
    assert summary["best_step"] == 0 and summary["best_score"] == float("-inf")
    start = RatatouillePolicy(cfg.policy, torch.Generator().manual_seed(2)).state_dict()
    final = read_checkpoint(tmp_path / "policy.pt")["state_dict"]
    trained = read_checkpoint(tmp_path / "last.pt")["state_dict"]
    assert all(torch.equal(final[k], v) for k, v in start.items())
    assert not all(torch.equal(trained[k], v) for k, v in start.items())
    assert not (tmp_path / "best.pt").exists()


def test_resume_restores_the_best_and_says_where_it_resumed(dataset, tmp_path, caplog):
    scores = iter([0.5, 0.9, 0.1, 0.1, 0.2, 0.3])   # the best (step 2) is before the pause at step 3
    cfg = cfg_of(best_metric="closed_loop", val_scenarios="validation")

    def run(**kw):
        return train(cfg, dataset, tmp_path, progress=False, evaluator=lambda policy: {"score": next(scores)}, **kw)

    run(stop_at_step=3)
    paused = read_checkpoint(tmp_path / "last.pt")
    assert json.loads(paused["meta"]) == {"preset": "ratatouille", "step": 3}
    with caplog.at_level(logging.INFO, logger="ratatouille.learn.train"):
        summary = run()
    assert f"resumed from {tmp_path / 'last.pt'} at step 3" in [r.getMessage() for r in caplog.records]
    assert (summary["best_step"], summary["best_score"]) == (2, 0.9)
    events = [r[4] for r in rows_of(tmp_path / "eval.csv")[1:]]
    assert events == ["best perturb(0.3, reset to step 1)", "best perturb(0.3, reset to step 2)",
                      "perturb(0.3, reset to step 2)", "perturb(0.3, reset to step 2)",
                      "perturb(0.3, reset to step 2)", ""]
    best = read_checkpoint(tmp_path / "best.pt")["state_dict"]
    final = read_checkpoint(tmp_path / "policy.pt")["state_dict"]
    assert all(torch.equal(final[k], v) for k, v in best.items())


def test_a_checkpoint_from_before_best_step_was_kept_resumes_without_a_best(dataset, tmp_path):
    cfg = cfg_of()
    train(cfg, dataset, tmp_path, progress=False, stop_at_step=2)
    ckpt = read_checkpoint(tmp_path / "last.pt")
    del ckpt["best_step"]
    torch.save(ckpt, tmp_path / "last.pt")
    train(cfg, dataset, tmp_path, progress=False, stop_at_step=3)
    # Step 3 scores above or below the restored best_score; either way no step is known to restore.
    event = rows_of(tmp_path / "eval.csv")[3][4]
    assert event in ("best perturb(0.3, reset to step 3)", "perturb(0.3, no best yet)")


def test_a_damaged_checkpoint_is_refused_naming_it(dataset, tmp_path):
    cfg = cfg_of()
    train(cfg, dataset, tmp_path, progress=False, stop_at_step=2)
    ckpt = read_checkpoint(tmp_path / "last.pt")
    name = next(iter(ckpt["state_dict"]))
    del ckpt["state_dict"][name]
    torch.save(ckpt, tmp_path / "last.pt")
    with pytest.raises(ValueError, match=rf"^{tmp_path / 'last.pt'}: weights do not fit the network: missing {name}"):
        train(cfg, dataset, tmp_path, progress=False)


def test_the_evaluator_scores_the_network_being_trained(dataset, tmp_path):
    cfg = cfg_of(steps=3, best_metric="closed_loop", val_scenarios="validation", perturb=False)
    _, val_data = split(dataset, cfg)
    train(cfg, dataset, tmp_path, progress=False,
          evaluator=lambda policy: {"score": -validation_loss(policy, val_data)})
    rows = rows_of(tmp_path / "eval.csv")[1:]
    assert [float(r[2]) for r in rows] == pytest.approx([-float(r[1]) for r in rows], rel=1e-6)


def test_the_progress_bar_counts_from_where_a_run_resumes(dataset, tmp_path, capsys):
    cfg = cfg_of()
    train(cfg, dataset, tmp_path, stop_at_step=3)
    capsys.readouterr()
    train(cfg, dataset, tmp_path)
    err = capsys.readouterr().err
    assert "train ratatouille" in err and "3/6" in err and "6/6" in err and "7/6" not in err


def test_step_times_fit_in_the_elapsed_time(dataset, tmp_path):
    train(cfg_of(log_every=3), dataset, tmp_path, progress=False)
    elapsed = 0.0
    for r in rows_of(tmp_path / "train.csv")[1:]:
        data_ms, step_ms, now = float(r[2]), float(r[3]), float(r[4])
        assert data_ms <= step_ms and 3 * step_ms / 1e3 <= now - elapsed + 1e-3   # 3 steps per row
        elapsed = now


def test_a_second_rank_trains_on_its_half_of_each_batch_and_writes_nothing(dataset, tmp_path, monkeypatch):
    """DDP's wiring without a process group: rank 1 of 2 (no files: rank 0 writes them)."""
    seen = []
    real = train_mod.flip_batch
    monkeypatch.setattr(train_mod, "flip_batch", lambda s, t, which: (seen.append(which.clone()), real(s, t, which))[1])
    monkeypatch.setattr(train_mod, "setup_distributed", lambda: DistInfo(rank=1, world=2))
    monkeypatch.setattr(train_mod.nn.parallel, "DistributedDataParallel", lambda module, device_ids=None: module)
    monkeypatch.setattr(train_mod.dist, "barrier", lambda: None)
    monkeypatch.setattr(train_mod.dist, "destroy_process_group", lambda: None)
    cfg = cfg_of(steps=3, perturb=False)
    summary = train(cfg, dataset, tmp_path / "rank1", progress=False)
    assert summary["steps"] == 3 and not (tmp_path / "rank1").exists()
    train_data, _ = split(dataset, cfg)
    replay = GlobalBatchSampler(len(train_data), cfg.batch_size, cfg.seed + 1)
    assert len(seen) == 3
    for which in seen:
        assert torch.equal(which, replay.next()[1][4:8])              # the second 4 of the global 8


# ---------------------------------------------------------------- distributed wiring, clocks, checkpoints
def test_setup_distributed_under_torchrun(monkeypatch):
    calls = {}
    monkeypatch.setenv("WORLD_SIZE", "2")
    monkeypatch.setattr(train_mod.dist, "init_process_group", lambda backend: calls.setdefault("backend", backend))
    monkeypatch.setattr(train_mod.dist, "get_rank", lambda: 1)
    monkeypatch.setattr(train_mod.torch.cuda, "is_available", lambda: False)
    assert setup_distributed() == DistInfo(rank=1, world=2, device=torch.device("cpu"))
    assert calls == {"backend": "gloo"}
    calls.clear()
    monkeypatch.setattr(train_mod.torch.cuda, "is_available", lambda: True)
    monkeypatch.setattr(train_mod.torch.cuda, "set_device", lambda device: calls.setdefault("set", device))
    monkeypatch.setenv("LOCAL_RANK", "1")
    assert setup_distributed() == DistInfo(rank=1, world=2, device=torch.device("cuda:1"))
    assert calls == {"backend": "nccl", "set": torch.device("cuda:1")}
    calls.clear()
    monkeypatch.delenv("LOCAL_RANK")
    assert setup_distributed().device == torch.device("cuda:0") and calls["set"] == torch.device("cuda:0")


def test_train_csv_by_hand_with_a_fixed_clock_and_a_frozen_network(dataset, tmp_path, monkeypatch):
    """lr 0 keeps the starting network, so each step's loss can be recomputed from the replayed batch;
    a clock that advances 1 s per reading makes the timing columns exact."""
    ticks = iter(range(10_000))

    class Clock:
        @staticmethod
        def perf_counter():
            return float(next(ticks))

    monkeypatch.setattr(train_mod, "time", Clock)
    cfg = cfg_of(steps=6, log_every=4, lr=0.0, weight_decay=0.0, perturb=False, checkpoint_every=100)
    summary = train(cfg, dataset, tmp_path, progress=False)
    train_data, _ = split(dataset, cfg)
    policy = RatatouillePolicy(cfg.policy, torch.Generator().manual_seed(cfg.seed))
    replay = GlobalBatchSampler(len(train_data), cfg.batch_size, cfg.seed + 1)
    losses = []
    with torch.no_grad():
        for _ in range(6):
            idx, flips = replay.next()
            states, target, mask = train_data.batch(idx, cfg.policy.horizon)
            states, target = train_mod.flip_batch(states, target, flips)
            losses.append(float(policy.loss(states, target, mask)))
    rows = [[float(x) for x in r] for r in rows_of(tmp_path / "train.csv")[1:]]
    # Clock readings: t_start = 0; each step reads t0, t1, t2 (data 1 s, step 2 s); a logged row reads
    # the clock once more (elapsed). Steps 1-4: readings 1..12, row at 13; steps 5-6: 14..19, row at 20;
    # the final checkpoint records its elapsed time at 21, the summary at 22.
    assert [r[0] for r in rows] == [4, 6]
    assert rows[0][1] == pytest.approx(sum(losses[:4]) / 4, rel=1e-5)
    assert rows[1][1] == pytest.approx(sum(losses[4:]) / 2, rel=1e-5)
    assert [r[2:] for r in rows] == [[1000.0, 2000.0, 13.0], [1000.0, 2000.0, 20.0]]
    assert summary["elapsed_s"] == 22.0


def test_elapsed_times_are_within_the_wall_time(dataset, tmp_path):
    import time
    t0 = time.perf_counter()
    summary = train(cfg_of(log_every=3), dataset, tmp_path, progress=False)
    wall = time.perf_counter() - t0
    assert 0 < summary["elapsed_s"] <= wall
    assert all(0 < float(r[4]) <= wall for r in rows_of(tmp_path / "train.csv")[1:])
    text = (tmp_path / "summary.json").read_text()
    assert text.splitlines()[1].startswith('  "preset": ')                # indented, one key a line


def test_evaluations_every_eval_every_steps_and_at_the_end(dataset, tmp_path):
    train(cfg_of(steps=5, eval_every=2, perturb_period=2), dataset, tmp_path, progress=False)
    rows = rows_of(tmp_path / "eval.csv")[1:]
    assert [r[0] for r in rows] == ["2", "4", "5"]
    assert rows[0][4] == "best perturb(0.3, reset to step 2)" and rows[2][4] in ("", "best")


def test_a_reset_puts_the_best_network_back_before_perturbing(dataset, tmp_path):
    # alpha 0: the perturbation after the step-3 evaluation is the reset alone, and the pause at step 3
    # checkpoints the network it leaves: step 1's, the best.
    it = iter([0.9, 0.1, 0.1])
    cfg = cfg_of(best_metric="closed_loop", val_scenarios="validation", perturb_alpha=0.0)
    train(cfg, dataset, tmp_path, progress=False, stop_at_step=3, evaluator=lambda policy: {"score": next(it)})
    now = read_checkpoint(tmp_path / "last.pt")["state_dict"]
    best = read_checkpoint(tmp_path / "best.pt")["state_dict"]
    assert all(torch.equal(now[k], v) for k, v in best.items())


def test_training_checkpoints_every_checkpoint_every_steps_and_at_the_end(dataset, tmp_path, monkeypatch):
    saved = []
    real = torch.save

    def spy(obj, path, *args, **kwargs):
        if str(path).endswith("last.pt.tmp"):
            saved.append(obj["step"])
        return real(obj, path, *args, **kwargs)

    monkeypatch.setattr(train_mod.torch, "save", spy)
    train(cfg_of(steps=7, checkpoint_every=3), dataset, tmp_path, progress=False)
    assert saved == [3, 6, 7]
    assert not (tmp_path / "last.pt.tmp").exists()


def test_the_progress_bar_shows_the_last_loss_and_the_best(dataset, tmp_path, capsys):
    train(cfg_of(steps=4, log_every=2), dataset, tmp_path)
    err = capsys.readouterr().err
    last = rows_of(tmp_path / "train.csv")[-1]
    # the postfix is set when a row is logged, before that step's evaluation: the best of step 3
    best = float(rows_of(tmp_path / "eval.csv")[-2][3])
    assert f"loss={float(last[1]):.4f}" in err and f"best={best:.4f}" in err


def test_ddp_wraps_the_loss_and_closes_the_group(dataset, tmp_path, monkeypatch):
    wrapped, closed = [], []
    monkeypatch.setattr(train_mod, "setup_distributed", lambda: DistInfo(rank=0, world=2))

    def ddp(module, device_ids="unset"):
        wrapped.append((type(module).__name__, device_ids))
        return module

    monkeypatch.setattr(train_mod.nn.parallel, "DistributedDataParallel", ddp)
    monkeypatch.setattr(train_mod.dist, "barrier", lambda: closed.append("barrier"))
    monkeypatch.setattr(train_mod.dist, "destroy_process_group", lambda: closed.append("destroy"))
    summary = train(cfg_of(steps=2, perturb=False), dataset, tmp_path, progress=False)
    assert summary["finished"] and (tmp_path / "policy.pt").exists()          # rank 0 writes the files
    assert wrapped == [("LossModule", None)]                                   # CPU: no device ids
    assert closed == ["barrier", "destroy"]


def test_every_training_batch_goes_to_the_ranks_device(dataset, tmp_path, monkeypatch):
    """The batches are moved to ``DistInfo.device`` (here ``cpu:0``, an object of its own: a tensor on
    it reports plain ``cpu``, so only the calls tell). A GPU rank would otherwise get CPU batches."""
    device = torch.device("cpu", 0)
    moved = []

    class Rec(torch.Tensor):
        def to(self, *args, **kwargs):
            moved.append(args[0] if args else kwargs.get("device"))
            return super().to(*args, **kwargs).as_subclass(torch.Tensor)

    real_batch = DemoDataset.batch

    def batch(self, index, horizon):
        states, target, mask = real_batch(self, index, horizon)
        for f in ("path", "robot_history", "robot_len", "command_history", "command_len", "humans", "human_len"):
            setattr(states, f, getattr(states, f).as_subclass(Rec))
        return states, target.as_subclass(Rec), mask.as_subclass(Rec)

    monkeypatch.setattr(DemoDataset, "batch", batch)
    monkeypatch.setattr(train_mod, "setup_distributed", lambda: DistInfo(rank=0, world=1, device=device))
    moved.clear()
    train(cfg_of(steps=2, perturb=False, flip=False), dataset, tmp_path, progress=False)
    # 7 state fields, the target and the mask at each of the 2 steps (validation batches go to the
    # parameters' device, which a tensor reports as plain "cpu": see the meta-device test)
    assert moved.count(device) == 9 * 2
