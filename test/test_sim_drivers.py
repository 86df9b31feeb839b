"""Drivers: the MPC tracker on the three paths, the mix's takeover, the expert's success rate (slow),
and a policy's chunks executed as the policy node executes them (ChunkExecutor, clipping)."""

import pickle
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from ratatouille.core.chunk_execution import ChunkExecutionConfig, ChunkExecutor
from ratatouille.core.state import StateConfig
from ratatouille.sim.drivers import (ExpertDriver, MixConfig, MixDriver, MPCDriver, PolicyDriver, PolicySpec,
                                     make_driver)
from ratatouille.sim.evaluate import run_episodes, run_parallel
from ratatouille.sim.metrics import summarize
from ratatouille.sim.scenarios import Scenario, episodes, load_scenarios

PATHS = [{"type": "straight", "length": 8.0}, {"type": "circle", "diameter": 8.0, "clockwise": True},
         {"type": "circle", "diameter": 8.0, "clockwise": False}]


def test_mpc_follows_all_three_paths():
    items = [(Scenario(f"p{i}", spec, seeds=[1]), 1) for i, spec in enumerate(PATHS)]
    res, _ = run_episodes("mpc", items)
    assert [r.outcome for r in res] == ["goal"] * 3
    assert all(r.mean_deviation < 0.1 for r in res)
    # It follows at cruise speed: 8 m in about 8 s, a 25.1 m lap in about 25 s.
    assert res[0].time <= 9.0 and res[1].time <= 27.0 and res[2].time <= 27.0


def test_mpc_ignores_humans_the_expert_does_not():
    sc = Scenario("block", PATHS[0], static=1, static_positions=[[4.0, 0.0]], seeds=[3])
    mpc, _ = run_episodes(MPCDriver(), [(sc, 3)])
    exp, _ = run_episodes(ExpertDriver(), [(sc, 3)])
    assert mpc[0].outcome == "collision"
    assert exp[0].outcome == "goal" and exp[0].min_clearance > 0.1


def test_mix_hands_the_joystick_back_and_forth():
    sc = Scenario("block", PATHS[1], static=1, static_positions=[[4.0, -4.0]], seeds=[3])
    res, logs = run_episodes(MixDriver(), [(sc, 3)], keep_logs={0})
    r = res[0]
    assert r.outcome == "goal"
    src = np.array(logs[0]["log"].sources)
    assert 0.05 < r.expert_share < 0.6  # MPC most of the lap, the expert around the person
    assert src[0] == 0 and src[-1] == 0  # MPC at both ends, the expert in between
    assert np.any(src == 1)


def test_a_higher_take_cost_hands_the_expert_less_and_a_mix_config_travels_to_workers():
    """The takeover threshold is a knob of the expert share (study v2 tunes the mix to the paper's
    27 %), and a MixConfig is a picklable driver spec: worker processes run its thresholds (one
    never met leaves the human-blind MPC driving into the person)."""
    sc = Scenario("block", PATHS[0], static=1, static_positions=[[4.0, 0.0]], seeds=[3])
    outcomes = {}
    for take in (1.5, 1e9):
        cfg = MixConfig(take_cost=take)
        assert pickle.loads(pickle.dumps(cfg)) == cfg
        res, _ = run_parallel(cfg, [(sc, 3), (sc, 4)], workers=2)
        outcomes[take] = [(r.outcome, r.expert_share) for r in res]
    assert all(o == "goal" and share > 0.05 for o, share in outcomes[1.5])
    assert all(o == "collision" and share == 0.0 for o, share in outcomes[1e9])   # the MPC alone
    with pytest.raises(ValueError, match="take_cost >= release_cost"):
        MixConfig(take_cost=0.2, release_cost=0.5)


def test_an_expert_with_a_larger_margin_passes_with_more_room_in_collect_workers(tmp_path):
    """``collect`` runs an ExpertConfig's expert (study v2's expert100k_m16), also in worker
    processes: with a 0.2 m margin the expert passes the standing person with at least 0.1 m
    more clearance than the frozen expert's 0.04 m, and still reaches the goal."""
    from ratatouille.learn.dataset import DemoDataset
    from ratatouille.sim.collect import collect
    from ratatouille.sim.expert import ExpertConfig

    sc = Scenario("block", PATHS[0], static=1, static_positions=[[4.0, 0.0]], seeds=[3, 4])
    frozen, _ = run_parallel(ExpertDriver(), [(sc, 3), (sc, 4)], workers=2)
    roomy, _ = run_parallel(ExpertDriver(ExpertConfig(margin0=0.2)), [(sc, 3), (sc, 4)], workers=2)
    assert [r.outcome for r in frozen + roomy] == ["goal"] * 4
    for f, r in zip(frozen, roomy):
        assert r.min_clearance > f.min_clearance + 0.1
    stats = collect(ExpertConfig(margin0=0.2), [sc], tmp_path / "d.npz", repeats=2, workers=2, fresh=False)
    assert stats["kept"] == 2 and stats["expert_share"] == 1.0
    assert len(DemoDataset.load(tmp_path / "d.npz")) == stats["samples"]
    with pytest.raises(ValueError, match="ExpertConfig"):
        collect(ExpertDriver(), [sc], tmp_path / "e.npz")


def test_the_mix_runs_its_expert_with_a_larger_margin_in_collect_workers(tmp_path):
    """``collect("mix", expert=...)`` (a study mix dataset with an ``expert:`` mapping) puts that
    expert inside the mix, also in worker processes: the roomier expert passes the standing person
    with at least 0.1 m more clearance than the frozen expert's mix at the same thresholds. Its shards
    record the expert, so a resume with the frozen expert's mix is refused, and one with the same
    roomy mix reuses them."""
    from ratatouille.sim.collect import _label, collect, collection_driver
    from ratatouille.sim.expert import ExpertConfig

    sc = Scenario("block", PATHS[0], static=1, static_positions=[[4.0, 0.0]], seeds=[3, 4])
    roomy = ExpertConfig(margin0=0.2)
    kw = dict(repeats=1, fresh=False, workers=2, shard_dir=tmp_path / "shards", shard_episodes=1)
    frozen = collect("mix", [sc], tmp_path / "f.npz", repeats=1, fresh=False, workers=2)
    stats = collect("mix", [sc], tmp_path / "r.npz", expert=roomy, **kw)
    assert frozen["kept"] == stats["kept"] == 2 and 0.0 < stats["expert_share"] < 1.0
    f_runs, _ = run_parallel(MixDriver(), [(sc, 3), (sc, 4)], workers=2)
    r_runs, _ = run_parallel(collection_driver("mix", roomy), [(sc, 3), (sc, 4)], workers=2)
    for f, r in zip(f_runs, r_runs):
        assert r.outcome == f.outcome == "goal" and r.min_clearance > f.min_clearance + 0.1
    written = {f: f.stat().st_mtime_ns for f in (tmp_path / "shards").iterdir()}
    again = collect(MixConfig(), [sc], tmp_path / "r2.npz", expert=roomy, **kw)   # every shard on disk
    assert again["samples"] == stats["samples"]
    assert {f: f.stat().st_mtime_ns for f in (tmp_path / "shards").iterdir()} == written   # reused, not rerun
    with pytest.raises(ValueError, match=r"collected with .*with expert\(margin0=0.2\)"):
        collect(MixConfig(), [sc], tmp_path / "c.npz", **kw)      # same thresholds, the frozen expert
    # The frozen expert, given explicitly, is the plain mix: its spec, not a new driver. The labels
    # of the datasets collected before the option are unchanged (their resumes still match).
    assert collection_driver("mix", ExpertConfig()) == "mix"
    assert _label(collection_driver(MixConfig(60.0, 20.0, 1))) == "mix(take 60, release 20 for 1 steps)"
    assert _label(collection_driver("expert", ExpertConfig(margin0=0.16))) == "expert(margin0=0.16)"
    assert _label(collection_driver(MixConfig(65.0, 22.0, 1), ExpertConfig(margin0=0.16))) == \
        "mix(take 65, release 22 for 1 steps) with expert(margin0=0.16)"             # mix100k_m16's
    for bad in (dict(margin0=True), dict(margin_rate=float("nan")), dict(comfort=-1.0), dict(samples=0)):
        with pytest.raises(ValueError, match="the expert's"):
            collection_driver("mix", ExpertConfig(**bad))
    with pytest.raises(ValueError, match="two experts"):
        collection_driver(ExpertConfig(margin0=0.1), roomy)


def test_a_resume_tells_experts_apart_that_the_label_rounds_together(tmp_path):
    """A shard's record holds the expert's changed fields exactly: a resume with margin0 0.1600001
    (labelled "margin0=0.16", as 0.16 is) is refused, one with the YAML integer 1 for 1.0 is not."""
    from ratatouille.sim.collect import _label, collect, collection_driver
    from ratatouille.sim.expert import ExpertConfig

    sc = Scenario("block", PATHS[0], static=1, static_positions=[[4.0, 0.0]], seeds=[3])
    kw = dict(repeats=1, fresh=False, workers=1, shard_dir=tmp_path / "shards", shard_episodes=1)
    near = ExpertConfig(margin0=0.1600001)
    assert _label(collection_driver("expert", near)) == _label(collection_driver("expert", ExpertConfig(margin0=0.16)))
    first = collect("expert", [sc], tmp_path / "a.npz", expert=ExpertConfig(margin0=0.16, comfort=1.0), **kw)
    with pytest.raises(ValueError, match="collected with"):
        collect("expert", [sc], tmp_path / "b.npz", expert=replace(near, comfort=1.0), **kw)
    again = collect("expert", [sc], tmp_path / "c.npz", expert=ExpertConfig(margin0=0.16, comfort=1), **kw)
    assert again["samples"] == first["samples"] > 0
    # A shard written before the exact record (no collector_spec) is still resumed on its label.
    import json
    (stats_file,) = (tmp_path / "shards").glob("shard_*.json")
    record = json.loads(stats_file.read_text())
    del record["collector_spec"]
    stats_file.write_text(json.dumps(record))
    written = stats_file.stat().st_mtime_ns
    old = collect("expert", [sc], tmp_path / "d.npz", expert=ExpertConfig(margin0=0.16, comfort=1.0), **kw)
    assert old["samples"] == first["samples"] and stats_file.stat().st_mtime_ns == written


def test_a_study_expert_mapping_is_checked_field_by_field():
    """``expert_from_spec`` (a study dataset's ``expert:``) and ``checked_expert`` refuse with a
    ValueError naming each bad field: unknown keys, a non-mapping, and values the planner would
    run with but misuse (a floor above the top speed, a discount above 1, more elites than samples,
    more knots than steps); a YAML list is the std's tuple."""
    from ratatouille.sim.collect import expert_from_spec
    from ratatouille.sim.expert import ExpertConfig

    assert expert_from_spec({"margin0": 0.16, "std": [0.3, 0.5]}) == ExpertConfig(margin0=0.16, std=(0.3, 0.5))
    for spec, match in (({"margin": 0.16}, r"\['margin'\] are not ExpertConfig's fields"),
                        (0.16, "must be a mapping"), (["margin0"], "must be a mapping"),
                        ({"v_min": 5.0}, r"v_min=5.0 \(below the robot's top speed 1 m/s\)"),
                        ({"gamma": 7.0}, r"gamma=7.0 \(a discount in \(0, 1\]\)"),
                        ({"elites": 500}, r"elites=500 \(at most samples=128\)"),
                        ({"knots": 20}, r"knots=20 \(at most horizon=16\)"),
                        ({"margin0": -1, "comfort": float("nan")},
                         r"margin0=-1 \(a finite number of metres >= 0\); comfort=nan \(a finite number >= 0\)")):
        with pytest.raises(ValueError, match=match):
            expert_from_spec(spec)


@pytest.mark.slow
def test_expert_meets_the_quality_bar_on_suite27():
    res, _ = run_parallel("expert", episodes(load_scenarios("suite27")), workers=2)
    s = summarize(res)
    assert s["success_rate"] >= 0.95
    assert s["collisions_per_meter"] <= 0.005


class WavyPolicy:
    """A stub with the policy API: a different chunk for every call and every batch row.

    Its speeds go above ``v_max`` (0.8) and its turn rates beyond ``omega_max`` (0.7), so
    clipping to the checkpoint's limits matters.
    """

    def __init__(self, horizon=3):
        self.config = SimpleNamespace(state=StateConfig(), v_max=0.8, omega_max=0.7, horizon=horizon)
        self.calls = 0

    def predict_action_chunk(self, batch):
        b, h = batch.batch_size, self.config.horizon
        k = self.calls + np.arange(b)[:, None] * 0.37 + np.arange(h)[None, :] * 0.5
        self.calls += 1
        chunk = np.stack([0.5 + 0.45 * np.sin(k), 0.9 * np.cos(1.3 * k)], axis=-1)
        return torch.tensor(chunk, dtype=torch.float32)


def _by_hand(chunks, execution, v_max=0.8, omega_max=0.7):
    ex = ChunkExecutor(execution)
    out = []
    for c in chunks:
        a = ex.step(c)
        out.append([np.clip(a[0], 0.0, v_max), np.clip(a[1], -omega_max, omega_max)])
    return np.array(out)


SC = Scenario("line", PATHS[0], regular=2, seeds=[5, 6])


@pytest.mark.parametrize("execution", [ChunkExecutionConfig(), ChunkExecutionConfig(mode="ensemble", ensemble_m=0.3),
                                       ChunkExecutionConfig(mode="ensemble", ensemble_m=0.0)])
def test_policy_execution_equals_chunk_executor_by_hand(execution):
    items = [(SC, 5), (SC, 6)]
    res, logs = run_episodes(PolicySpec(WavyPolicy(), execution), items, keep_logs={0, 1})
    for i in (0, 1):
        lg = logs[i]["log"]
        chunks = np.array(lg.chunks)
        assert len(chunks) == res[i].steps and chunks.shape[1:] == (3, 2)
        np.testing.assert_array_equal(np.array(lg.actions), _by_hand(chunks, execution))
        if execution.mode == "receding":  # receding = the chunk's first action (then the limits)
            np.testing.assert_array_equal(np.array(lg.actions),
                                          np.clip(chunks[:, 0], [0.0, -0.7], [0.8, 0.7]))
    if execution.mode == "ensemble":
        assert not np.array_equal(np.array(logs[0]["log"].actions),
                                  _by_hand(np.array(logs[0]["log"].chunks), ChunkExecutionConfig()))


def test_policy_executors_are_per_world_and_fresh_per_episode():
    ens = ChunkExecutionConfig(mode="ensemble", ensemble_m=0.1)
    drv = make_driver(PolicySpec(WavyPolicy(), ens))
    assert isinstance(drv, PolicyDriver) and drv.execution.mode == "ensemble"
    one, _ = run_episodes(PolicySpec(WavyPolicy(), ens), [(SC, 5)], keep_logs={0})
    again, _ = run_episodes(drv, [(SC, 5)])   # a second episode on the same driver starts afresh
    assert one[0].to_dict() == again[0].to_dict()


class ConstantChunk:
    """A stub whose chunk depends on nothing (picklable, the same in every worker)."""

    config = SimpleNamespace(state=StateConfig(), v_max=1.0, omega_max=1.0)

    def predict_action_chunk(self, batch):
        return torch.tensor([[0.6, 0.1], [0.3, -0.2], [0.9, 0.0]]).expand(batch.batch_size, 3, 2).clone()


def test_policy_spec_pickles_and_workers_agree():
    spec = PolicySpec(ConstantChunk(), ChunkExecutionConfig(mode="ensemble", ensemble_m=0.2))
    assert pickle.loads(pickle.dumps(spec)).execution == spec.execution
    items = [(SC, 5), (SC, 6), (SC, 7)]
    one, _ = run_parallel(spec, items, workers=1)
    two, _ = run_parallel(spec, items, workers=2)
    assert [r.to_dict() for r in one] == [r.to_dict() for r in two]


def test_non_finite_chunk_stops_and_resets_the_executor():
    class Flaky(WavyPolicy):
        def predict_action_chunk(self, batch):
            out = super().predict_action_chunk(batch)
            if self.calls % 4 == 2:
                out[:, 2, 0] = float("nan")   # only a later step is bad: the node still stops
            return out

    ens = ChunkExecutionConfig(mode="ensemble", ensemble_m=0.0)
    res, logs = run_episodes(PolicySpec(Flaky(), ens), [(SC, 5)], keep_logs={0})
    lg = logs[0]["log"]
    chunks, actions = np.array(lg.chunks), np.array(lg.actions)
    bad = ~np.all(np.isfinite(chunks), axis=(1, 2))
    assert bad.any() and res[0].invalid_actions == int(bad.sum())
    np.testing.assert_array_equal(actions[bad], 0.0)
    # By hand: reset at every bad chunk.
    ex, want = ChunkExecutor(ens), []
    for c, b in zip(chunks, bad):
        if b:
            ex.reset()
            want.append([0.0, 0.0])
        else:
            a = ex.step(c)
            want.append([np.clip(a[0], 0, 0.8), np.clip(a[1], -0.7, 0.7)])
    np.testing.assert_array_equal(actions, np.array(want))


def test_a_resumed_collection_refuses_shards_of_another_expert(tmp_path):
    """Shards record who collected them: resuming into the same directory with another expert
    (a study dataset whose margin was edited) is refused, never merged; the same expert resumes."""
    from ratatouille.sim.collect import collect
    from ratatouille.sim.expert import ExpertConfig

    sc = Scenario("line", PATHS[0], seeds=[5])
    kw = dict(repeats=1, fresh=False, shard_dir=tmp_path / "shards", shard_episodes=1)
    first = collect(ExpertConfig(margin0=0.1), [sc], tmp_path / "a.npz", **kw)
    again = collect(ExpertConfig(margin0=0.1), [sc], tmp_path / "b.npz", **kw)   # every shard on disk
    assert again["samples"] == first["samples"] > 0
    with pytest.raises(ValueError, match=r"collected with .*expert\(margin0=0.1\)"):
        collect("expert", [sc], tmp_path / "c.npz", **kw)
    with pytest.raises(ValueError, match="finite number of metres"):
        collect(ExpertConfig(margin0=float("nan")), [sc], tmp_path / "d.npz")
