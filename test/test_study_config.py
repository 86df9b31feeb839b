"""The studies' configuration files load, and every run in them could start.

A study runs for many hours across sittings; a run naming a preset, schedule, dataset or mix
threshold that does not exist would fail only when its turn comes. Each run's training config
and each dataset's driver are built here, as ``run_study.py`` builds them.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "experiments"))

# run_study points the expert-reference cache at the study's committed one; the other tests of
# this process must keep theirs, so the environment is put back.
_cache = os.environ.get("RATATOUILLE_CACHE")
import run_study  # noqa: E402
if _cache is None:
    os.environ.pop("RATATOUILLE_CACHE", None)
else:
    os.environ["RATATOUILLE_CACHE"] = _cache

from ratatouille.learn.presets import make_config  # noqa: E402
from ratatouille.sim.drivers import MixConfig  # noqa: E402


@pytest.mark.parametrize("name", ["v1", "v2"])
def test_every_run_of_the_study_has_a_training_config_and_a_dataset(name):
    study = run_study.load_study(run_study.study_path(name))
    for run in study["runs"]:
        cfg = make_config(run["preset"], run.get("schedule", study["schedule"]), seed=run["seed"])
        assert cfg.preset == run["preset"]
        spec = study["datasets"][run["data"]]
        if "subset_of" in spec:
            assert spec["subset_of"] in study["datasets"] and spec["samples"] > 0
        else:
            # as the study reads it (its generator scenes cut to two: their count changes no check)
            args = run_study.collection_args({**spec, "generated_train": min(spec.get("generated_train", 0), 2)})
            assert args["driver"] in ("expert", "mix") or isinstance(args["driver"], MixConfig)
            assert isinstance(args["driver"], MixConfig) == bool(spec["driver"] == "mix" and spec.get("mix"))
            assert (args["expert"] is None) == (not spec.get("expert")) and args["scenarios"]


@pytest.mark.parametrize("mix, match", [({"take": 60}, r"\['take'\] are not MixConfig's fields"),
                                        ({"take_cost": "60"}, "finite numbers"),
                                        ({"release_steps": 1.5}, "release_steps a whole number"),
                                        ({"take_cost": float("nan")}, "finite numbers"),
                                        ({"take_cost": 10.0, "release_cost": 20.0}, "take_cost >= release_cost"),
                                        ([60, 20, 1], "must be a mapping")])
def test_a_dataset_mix_mapping_is_refused_with_what_is_wrong(mix, match):
    spec = {"driver": "mix", "mix": mix, "scenarios": "suite27", "repeats": 1, "seed": 0}
    with pytest.raises(ValueError, match=match):
        run_study.collection_args(spec)


def test_mix_thresholds_on_an_expert_dataset_are_refused():
    spec = {"driver": "expert", "mix": {"take_cost": 60.0}, "scenarios": "suite27", "repeats": 1, "seed": 0}
    with pytest.raises(ValueError, match="'mix:' thresholds are for driver: mix"):
        run_study.collection_args(spec)


def test_mix_share_refuses_bad_settings_before_any_pilot(capsys):
    """An unknown dataset, a non-mix dataset and a bad --grid entry (even after a good one) stop
    mix_share.py with a usage error before minutes of piloting, never with a traceback."""
    import mix_share

    for argv, match in ((["--dataset", "nope"], "is not one of the study's"),
                        (["--dataset", "expert100k"], "is not collected by the mix"),
                        (["--dataset", "mix100k_m16", "--grid", "60,20,1", "20,60,1"], "take_cost >= release_cost"),
                        (["--dataset", "mix100k_m16", "--grid", "60,20"], "not enough values"),
                        (["--every", "0"], "--every and --workers must be >= 1")):
        with pytest.raises(SystemExit) as exit_:
            mix_share.main(argv)
        assert exit_.value.code == 2 and match in capsys.readouterr().err


def test_the_shipping_card_pairs_base_on_seed_data_and_schedule():
    """ship_v2's Base for a recipe run: the same seed, data and schedule; without Base on that data,
    every Base at the seed and schedule. Its collector line names the mix's own expert."""
    import ship_v2

    study = {"schedule": "cpu_long", "runs": [
        {"name": "r", "preset": "paper_weight_decay", "data": "d", "seed": 0},
        {"name": "b_other", "preset": "base", "data": "e", "seed": 0},
        {"name": "b_long", "preset": "base", "data": "d", "seed": 0, "schedule": "cpu"},
        {"name": "b", "preset": "base", "data": "d", "seed": 0},
        {"name": "b1", "preset": "base", "data": "d", "seed": 1}]}
    done = {n: {} for n in ("r", "b_other", "b_long", "b", "b1")}
    assert ship_v2.bases_of(study, done, study["runs"][0]) == [("b", "d")]
    del done["b"]
    assert ship_v2.bases_of(study, done, study["runs"][0]) == [("b_other", "e")]
    # the report's paired tables: the same pairing, each run with a Base on its data, seed and schedule
    import report_v2
    assert report_v2.base_pairs(study, "paper_weight_decay") == [("b", "r")]
    assert report_v2.base_pairs({**study, "runs": study["runs"][:3]}, "paper_weight_decay") == []
    # the ablation and data-regime tables: each variant against Ratatouille of its data, seed and
    # schedule; Ratatouille on other data against Ratatouille on the study's first dataset
    study2 = {"schedule": "cpu_long", "datasets": {"big": {}, "small": {}, "cut": {"subset_of": "big"}}, "runs": [
        {"name": "rat0", "preset": "ratatouille", "data": "big", "seed": 0},
        {"name": "rat1", "preset": "ratatouille", "data": "big", "seed": 1},
        {"name": "base0", "preset": "base", "data": "big", "seed": 0},
        {"name": "noflip1", "preset": "no_flip", "data": "big", "seed": 1},
        {"name": "noflip_short", "preset": "no_flip", "data": "big", "seed": 0, "schedule": "cpu"},
        {"name": "adam_small", "preset": "adam", "data": "small", "seed": 0},
        {"name": "rat_small", "preset": "ratatouille", "data": "small", "seed": 0},
        {"name": "rat_small2", "preset": "ratatouille", "data": "small", "seed": 2},
        {"name": "rat_cut1", "preset": "ratatouille", "data": "cut", "seed": 1}]}
    ablations, regimes = report_v2.ratatouille_pairs(study2)
    assert ablations == [("rat1", "noflip1"), ("rat_small", "adam_small")]
    assert regimes == [("rat0", "rat_small"), ("rat1", "rat_cut1")]
    same = lambda results, a, b: report_v2.one_collection(results, study2, (a, b))  # noqa: E731
    assert same({"rat1": {"data_sha256": "a"}, "noflip1": {"data_sha256": "a"}}, "rat1", "noflip1") == "yes"
    assert same({"rat1": {"data_sha256": "a"}, "noflip1": {"data_sha256": "b"}}, "rat1", "noflip1") == "**no**"
    assert same({"rat1": {"data_sha256": "a"}, "noflip1": {}}, "rat1", "noflip1").startswith("unknown")
    assert same({"rat0": {"data_sha256": "a"}, "rat_small": {"data_sha256": "b"}}, "rat0", "rat_small") == "n/a (other data)"
    # a subset is the collection it was cut from, as its data record says (when the run used that record's file)
    cut = {"data_cut": {"data_sha256": "c", "subset_of_sha256": "a"}}
    assert same({**cut, "rat1": {"data_sha256": "a"}, "rat_cut1": {"data_sha256": "c"}}, "rat1", "rat_cut1") == "yes"
    assert same({**cut, "rat1": {"data_sha256": "z"}, "rat_cut1": {"data_sha256": "c"}}, "rat1", "rat_cut1") == "**no**"
    assert same({**cut, "rat1": {"data_sha256": "a"}, "rat_cut1": {"data_sha256": "d"}},
                "rat1", "rat_cut1").startswith("unknown")
    # the subset cut again from a source collected again: its recollection entry names that source
    again = {"data_cut": {**cut["data_cut"], "recollections": [{"data_sha256": "d", "subset_of_sha256": "b"}]}}
    assert same({**again, "rat1": {"data_sha256": "a"}, "rat_cut1": {"data_sha256": "d"}}, "rat1", "rat_cut1") == "**no**"
    assert same({**again, "rat1": {"data_sha256": "b"}, "rat_cut1": {"data_sha256": "d"}}, "rat1", "rat_cut1") == "yes"
    assert same({**again, "rat1": {"data_sha256": "a"}, "rat_cut1": {"data_sha256": "c"}}, "rat1", "rat_cut1") == "yes"
    line = ship_v2.collector({"driver": "mix", "expert": {"margin0": 0.16},
                              "mix": {"take_cost": 65.0, "release_cost": 22.0, "release_steps": 1}})
    assert "`margin0` 0.16 changed" in line and "exceeds 65, handing back after 1 step(s) below 22" in line


def test_a_study_with_a_run_on_an_unknown_dataset_is_refused(tmp_path):
    bad = tmp_path / "study.yaml"
    bad.write_text("datasets: {a: {driver: expert, scenarios: suite27, repeats: 1, seed: 0}}\n"
                   "schedule: cpu\nruns:\n  - {name: r, preset: ratatouille, data: b, seed: 0}\n")
    with pytest.raises(ValueError, match="unknown dataset 'b'"):
        run_study.load_study(bad)


def test_a_recollection_keeps_the_first_record_and_says_whether_it_matches():
    first = {"spec": {"driver": "expert"}, "kept": 10, "samples": 700, "collect_s": 5.0}
    again = run_study.recollection_record(first, {"kept": 10, "samples": 702, "collect_s": 9.0, "spec": {}})
    assert {k: again[k] for k in first} == first
    assert again["recollections"][0]["samples"] == 702 and again["recollections"][0]["same_samples_as_first"] is False
    # equal counts without digests cannot show the same samples: unknown, not True
    twice = run_study.recollection_record(again, {"kept": 10, "samples": 700, "collect_s": 8.0})
    assert [r["same_samples_as_first"] for r in twice["recollections"]] == [False, None]
    hashed = {**first, "data_sha256": "a" * 64}
    same = run_study.recollection_record(hashed, {"samples": 700, "data_sha256": "a" * 64, "outcomes": {"goal": 10}})
    other = run_study.recollection_record(hashed, {"samples": 700, "data_sha256": "b" * 64})
    assert same["recollections"][0]["same_samples_as_first"] is True
    assert same["recollections"][0]["outcomes"] == {"goal": 10}
    assert other["recollections"][0]["same_samples_as_first"] is False
    # a subset cut again keeps which collection it was cut from
    cut = run_study.recollection_record(hashed, {"samples": 700, "data_sha256": "c" * 64, "subset_of_sha256": "d" * 64})
    assert cut["recollections"][0]["subset_of_sha256"] == "d" * 64


def test_the_dataset_digest_follows_the_arrays_not_the_file(tmp_path):
    import numpy as np

    arrays = {"obs": np.arange(12, dtype=np.float32).reshape(3, 4), "episode": np.array([0, 0, 1])}
    np.savez(tmp_path / "a.npz", **arrays)
    np.savez_compressed(tmp_path / "b.npz", **dict(reversed(arrays.items())))  # other bytes, same arrays
    changed = {**arrays, "obs": arrays["obs"].copy()}
    changed["obs"][2, 3] = 11.5
    np.savez(tmp_path / "c.npz", **changed)
    digest = run_study.dataset_sha256
    assert digest(tmp_path / "a.npz") == digest(tmp_path / "b.npz")
    assert digest(tmp_path / "a.npz") != digest(tmp_path / "c.npz")


def test_a_changed_or_unreadable_data_record_is_refused_before_any_collection(tmp_path, monkeypatch):
    monkeypatch.setattr(run_study, "RESULTS", tmp_path / "results")
    monkeypatch.setattr(run_study, "WORK", tmp_path / "runs")  # no dataset on disk: it would be collected
    spec = {"driver": "expert", "scenarios": "suite27", "repeats": 1, "seed": 0}
    record = tmp_path / "results" / "data_d.json"
    run_study.write_result(record, {"spec": {**spec, "seed": 1}, "samples": 5}, False, "")
    assert [p.name for p in record.parent.iterdir()] == ["data_d.json"]  # no temporary file left
    with pytest.raises(ValueError, match="collected with"):
        run_study.ensure_dataset("d", spec, workers=1, commit=False)
    record.write_text('{"spec": ')  # cut off mid-write
    with pytest.raises(ValueError, match="unreadable"):
        run_study.ensure_dataset("d", spec, workers=1, commit=False)
    assert not (tmp_path / "runs").exists()  # refused before anything was collected


def _episodes(seed: int, n: int = 40):
    import numpy as np

    from ratatouille.sim.metrics import EpisodeResult

    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        outcome = rng.choice(["goal", "goal", "goal", "collision", "timeout"])
        out.append(EpisodeResult(scenario=f"s{i % 4}", group="g", seed=i, outcome=str(outcome), steps=40,
                                 time=float(rng.uniform(8, 20)), distance=float(rng.uniform(3, 9)),
                                 reward=float(rng.normal(5, 3))))
    reference = {r.key: float(r.reward + abs(rng.normal(2, 1))) for r in out}
    return out, reference


def test_pooling_one_pair_over_seeds_is_that_pairs_paired_difference():
    import report_v2
    from ratatouille.sim.metrics import paired_difference

    (a, ref_a), (b, ref_b) = _episodes(1), _episodes(2)
    one = paired_difference(a, b, ref_a, ref_b)
    pooled = report_v2.pooled_paired_difference([(a, ref_a, list(reversed(b)), ref_b)])  # order must not matter
    for k in ("success_rate", "collisions_per_meter", "normalized_reward"):
        assert pooled[k]["diff"] == pytest.approx(one[k]["diff"]) and pooled[k]["per_seed"] == [pooled[k]["diff"]]
        assert (pooled[k]["low"], pooled[k]["high"]) == pytest.approx((one[k]["low"], one[k]["high"]))


def test_pooling_is_the_mean_of_the_seeds_and_its_interval_the_bootstrap_of_that_mean():
    import numpy as np
    import report_v2
    from ratatouille.sim.metrics import paired_difference, summarize

    pairs = [(*_episodes(10 + s), *_episodes(20 + s)) for s in range(3)]
    pooled = report_v2.pooled_paired_difference(pairs, resamples=500, seed=3)
    each = [paired_difference(a, b, ra, rb)["normalized_reward"]["diff"] for a, ra, b, rb in pairs]
    assert pooled["normalized_reward"]["per_seed"] == pytest.approx(each)
    assert pooled["normalized_reward"]["diff"] == pytest.approx(sum(each) / 3)
    # the reference computation: one episode draw shared by every run, summarize() on each resample
    rng = np.random.default_rng(3)
    means = []
    for row in rng.integers(0, 40, size=(500, 40)):
        d = [summarize([b[i] for i in row], rb)["normalized_reward"] - summarize([a[i] for i in row], ra)["normalized_reward"]
             for a, ra, b, rb in pairs]
        means.append(np.mean(d))
    assert (pooled["normalized_reward"]["low"], pooled["normalized_reward"]["high"]) == \
        pytest.approx(tuple(np.percentile(means, [2.5, 97.5])))
    other = _episodes(3, n=39)
    with pytest.raises(ValueError, match="same episodes"):
        report_v2.pooled_paired_difference([pairs[0], (*other, *other)])


def test_a_metric_undefined_for_one_seed_is_undefined_pooled():
    import report_v2

    a, ref = _episodes(5)
    never = [type(r)(**{**r.__dict__, "outcome": "timeout"}) for r in a]     # no goal: NT undefined
    pooled = report_v2.pooled_paired_difference([(a, ref, a, ref), (a, ref, never, ref)])
    assert pooled["navigation_time"]["diff"] is None and pooled["navigation_time"]["per_seed"][0] == 0.0
    assert pooled["success_rate"]["diff"] < 0
