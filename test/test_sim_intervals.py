"""Bootstrap intervals over episodes and the paired comparison (``ratatouille compare``)."""

import itertools
import json
import warnings

import numpy as np
import pytest

from ratatouille.sim.cli import main
from ratatouille.sim.metrics import (CI_METRICS, EpisodeResult, _arrays, _resampled_metrics, bootstrap_intervals,
                                     check_same_episodes, fmt_interval, mean_of_runs_intervals, paired_difference,
                                     results_from_records, summarize)


def ep(i, outcome, dist=5.0, time=10.0, reward=1.0, scenario="s"):
    return EpisodeResult(scenario=scenario, group="g", seed=i, outcome=outcome, steps=int(time / 0.25), time=time,
                         distance=dist, reward=reward, min_clearance=0.3, mean_deviation=0.1)


def random_run(rng, n=60, p=0.7, shift=0.0):
    out = []
    for i in range(n):
        u = rng.random()
        outcome = "goal" if u < p else "collision" if u < p + 0.2 else "timeout"
        out.append(ep(i, outcome, dist=float(rng.uniform(1, 10)), time=float(rng.uniform(5, 30)),
                      reward=float(rng.normal(10 + shift, 5)), scenario=f"sc{i % 3}"))
    return out


def reference_of(results, rng):
    return {r.key: float(rng.uniform(5, 20)) for r in results}


def test_bernoulli_interval_covers_the_true_mean_at_about_the_stated_rate():
    rng = np.random.default_rng(12345)
    p, hits = 0.7, 0
    for k in range(200):
        sample = rng.random(100) < p
        iv = bootstrap_intervals([ep(i, "goal" if s else "collision") for i, s in enumerate(sample)],
                                 resamples=2000, seed=k)["success_rate"]
        assert iv["low"] <= iv["mean"] <= iv["high"]
        hits += iv["low"] <= p <= iv["high"]
    assert 0.90 <= hits / 200 <= 0.99


def test_interval_is_deterministic_for_a_seed_and_means_are_summarize():
    rng = np.random.default_rng(0)
    res = random_run(rng)
    ref = reference_of(res, rng)
    a, b = bootstrap_intervals(res, ref, seed=3), bootstrap_intervals(res, ref, seed=3)
    assert a == b
    assert bootstrap_intervals(res, ref, seed=4) != a
    s = summarize(res, ref)
    for k in CI_METRICS:
        assert a[k]["mean"] == s[k]
        assert a[k]["low"] <= a[k]["high"]
    # ~ +-0.12 for SR at n = 60, p = 0.7 (sqrt(p (1 - p) / n) = 0.059)
    assert 0.15 < a["success_rate"]["high"] - a["success_rate"]["low"] < 0.35


def test_ratio_metrics_are_recomputed_on_each_resample():
    rng = np.random.default_rng(1)
    res = random_run(rng, n=30)
    ref = reference_of(res, rng)
    ci = bootstrap_intervals(res, ref, resamples=500, seed=7)
    # The same resamples by hand (the documented draw: default_rng(seed).integers(0, n, (B, n))).
    idx = np.random.default_rng(7).integers(0, len(res), size=(500, len(res)))
    cpm, nt, norm = [], [], []
    for row in idx:
        rs = [res[i] for i in row]
        s = summarize(rs, ref)
        cpm.append(s["collisions_per_meter"])
        nt.append(s["navigation_time"] if s["navigation_time"] is not None else np.nan)
        norm.append(s["normalized_reward"])
    for key, vals in (("collisions_per_meter", cpm), ("navigation_time", nt), ("normalized_reward", norm)):
        v = np.asarray(vals, dtype=float)
        lo, hi = np.percentile(v[np.isfinite(v)], [2.5, 97.5])
        assert ci[key]["low"] == pytest.approx(lo, rel=1e-9) and ci[key]["high"] == pytest.approx(hi, rel=1e-9)


def test_navigation_time_uses_successful_episodes_only():
    res = [ep(0, "goal", time=10.0), ep(1, "goal", time=20.0), ep(2, "collision", time=1.0),
           ep(3, "timeout", time=99.0)]
    ci = bootstrap_intervals(res)["navigation_time"]
    assert ci["mean"] == 15.0 and 10.0 <= ci["low"] <= ci["high"] <= 20.0
    none = bootstrap_intervals([ep(0, "collision")])
    assert none["navigation_time"] == {"mean": None, "low": None, "high": None}
    assert none["normalized_reward"]["mean"] is None  # no reference


def test_mean_of_runs_interval():
    rng = np.random.default_rng(2)
    a, b = random_run(rng), random_run(rng)
    ci = mean_of_runs_intervals([(a, None), (b, None)])
    sa, sb = summarize(a), summarize(b)
    assert ci["success_rate"]["mean"] == pytest.approx((sa["success_rate"] + sb["success_rate"]) / 2)
    assert ci["success_rate"]["low"] < ci["success_rate"]["mean"] < ci["success_rate"]["high"]
    with pytest.raises(ValueError, match="not on the same episodes"):
        mean_of_runs_intervals([(a, None), (b[:-1], None)])


def test_paired_difference():
    rng = np.random.default_rng(3)
    a = random_run(rng, p=0.5)
    b = random_run(rng, p=0.9, shift=5.0)
    ref = reference_of(a, rng)
    same = paired_difference(a, a, ref, ref)
    for k in CI_METRICS:
        assert same[k]["diff"] == 0.0 and same[k]["low"] == 0.0 and same[k]["high"] == 0.0
        assert same[k]["excludes_zero"] is False
    d = paired_difference(a, list(reversed(b)), ref, ref)  # matched by key, not by position
    sa, sb = summarize(a, ref), summarize(b, ref)
    for k in CI_METRICS:
        assert d[k]["diff"] == pytest.approx(sb[k] - sa[k])
        assert d[k]["a"] == sa[k] and d[k]["b"] == sb[k]
    assert d["success_rate"]["excludes_zero"] is True and d["success_rate"]["low"] > 0
    with pytest.raises(ValueError, match="not on the same episodes"):
        paired_difference(a, b[:-1])
    with pytest.raises(ValueError, match="more than once"):
        paired_difference(a + a[:1], b + b[:1])


def test_records_round_trip():
    rng = np.random.default_rng(4)
    res = random_run(rng, n=5)
    ref = reference_of(res, rng)
    recs = [{**r.to_dict(), "expert_reward": ref[r.key], "extra": 1} for r in res]
    back, ref2 = results_from_records(json.loads(json.dumps(recs)))
    assert [r.to_dict() for r in back] == [r.to_dict() for r in res] and ref2 == ref
    assert results_from_records([r.to_dict() for r in res])[1] is None


def test_interval_format():
    assert fmt_interval({"mean": 0.7314, "low": 0.6481, "high": 0.8148}) == "0.731 [0.648, 0.815]"
    assert fmt_interval({"mean": 0.011, "low": 0.004, "high": 0.019}) == "0.0110 [0.0040, 0.0190]"
    assert fmt_interval({"mean": None, "low": None, "high": None}) == "-"


def _write_run(path, results, ref):
    doc = {"driver": "x", "episodes": [{**r.to_dict(), "expert_reward": ref[r.key]} for r in results]}
    path.write_text(json.dumps(doc))
    return path


def test_compare_cli(tmp_path, capsys):
    rng = np.random.default_rng(5)
    a, b = random_run(rng, p=0.5), random_run(rng, p=0.8)
    ref = reference_of(a, rng)
    fa, fb = _write_run(tmp_path / "a.json", a, ref), _write_run(tmp_path / "b.json", b, ref)

    assert main(["compare", str(fa), str(fa), "--json", str(tmp_path / "same.json")]) == 0
    same = json.loads((tmp_path / "same.json").read_text())
    assert same["episodes"] == len(a) and same["ci_method"]["resamples"] == 2000
    for k in CI_METRICS:
        m = same["metrics"][k]
        assert m["diff"] == 0.0 and m["low"] == m["high"] == 0.0 and m["excludes_zero"] is False

    capsys.readouterr()
    assert main(["compare", str(fa), str(fb), "--json", str(tmp_path / "ab.json")]) == 0
    text = capsys.readouterr().out
    assert "B - A" in text and "SR" in text
    ab = json.loads((tmp_path / "ab.json").read_text())
    sa, sb = summarize(a, ref), summarize(b, ref)
    for k in CI_METRICS:
        assert ab["metrics"][k]["diff"] == pytest.approx(sb[k] - sa[k])

    # Different episode sets are refused with a clear message.
    fc = _write_run(tmp_path / "c.json", b[:-2], ref)
    assert main(["compare", str(fa), str(fc)]) == 2
    err = capsys.readouterr().err
    assert "not on the same episodes" in err and "2 only in A" in err
    (tmp_path / "none.json").write_text(json.dumps({"success_rate": 0.5}))
    assert main(["compare", str(fa), str(tmp_path / "none.json")]) == 2
    assert "no per-episode records" in capsys.readouterr().err


# ------------------------------------------ the resampled metrics against summarize, resample by resample
def _nan(v):
    return np.nan if v is None else v


def _edge_episodes():
    """Four episodes whose resamples reach every edge of the definitions.

    Distances 0 (stuck), 0.25 (a collision after a quarter metre), 0 (a collision at the start) and 2
    (a goal): resamples with no distance and no collision (CPM 0), no distance and a collision
    (undefined), under a metre, and one success or none. Integer times. Expert returns are kept for
    three of the four (the collision at the start has none), 0.5 and -0.5 (summing to exactly 0 on some
    resamples) and 0.25 (a positive sum under 1 on others). Every value is exact in binary.
    """
    res = [EpisodeResult("s", "g", 0, "timeout", 4, 30, 0.0, -2.0),
           EpisodeResult("s", "g", 1, "collision", 4, 1, 0.25, -8.0),
           EpisodeResult("s", "g", 2, "collision", 1, 0, 0.0, -10.0),
           EpisodeResult("s", "g", 3, "goal", 8, 12, 2.0, 6.0)]
    return res, {"s|0": 0.5, "s|1": -0.5, "s|3": 0.25}


def test_resampled_metrics_are_summarize_on_every_possible_resample():
    res, ref = _edge_episodes()
    idx = np.array(list(itertools.product(range(len(res)), repeat=len(res))))      # all 256 resamples
    with warnings.catch_warnings():
        warnings.simplefilter("error")         # 0/0 and x/0 are expected here, and must stay silent
        boot = _resampled_metrics(_arrays(res, ref), idx)
    for k in CI_METRICS:
        want = [_nan(summarize([res[i] for i in row], ref)[k]) for row in idx]
        got = boot[k]
        assert got.shape == (len(idx),)
        assert np.array_equal(np.isnan(got), np.isnan(want)), k
        assert got[~np.isnan(got)] == pytest.approx(np.asarray(want)[~np.isnan(want)], rel=1e-12, abs=1e-12), k
    # The rows where each edge is met, by hand:
    row = {tuple(r): i for i, r in enumerate(idx.tolist())}
    assert boot["collisions_per_meter"][row[0, 0, 0, 0]] == 0.0          # stuck only, nowhere driven
    assert np.isnan(boot["collisions_per_meter"][row[2, 2, 0, 0]])       # crashed at 0 m
    assert boot["collisions_per_meter"][row[1, 0, 0, 0]] == 4.0          # 1 collision in 0.25 m
    assert np.isnan(boot["navigation_time"][row[0, 0, 0, 0]]) and boot["navigation_time"][row[3, 3, 3, 3]] == 12.0
    assert boot["normalized_reward"][row[3, 2, 2, 2]] == 24.0            # 6 / 0.25: one paired episode
    assert boot["normalized_reward"][row[0, 1, 3, 3]] == 4.0             # (-2 - 8 + 6 + 6) / (0.5 - 0.5 + 0.5)
    assert np.isnan(boot["normalized_reward"][row[0, 1, 2, 2]])          # 0.5 - 0.5 = 0: undefined


def test_ci_of_a_metric_undefined_on_the_whole_run_is_none_even_where_resamples_define_it():
    # All episodes at 0 m, one collision: CPM is undefined overall; resamples without the
    # collision would give 0, but the interval of an undefined metric is undefined too.
    res = [EpisodeResult("s", "g", 0, "collision", 1, 0.25, 0.0, -10.0),
           EpisodeResult("s", "g", 1, "timeout", 4, 30.0, 0.0, -2.0),
           EpisodeResult("s", "g", 2, "goal", 4, 10.0, 0.0, 5.0)]
    ref = {"s|0": 1.0, "s|1": -3.0, "s|2": -1.0}              # mean -1: the normalised reward is undefined
    ci = bootstrap_intervals(res, ref, resamples=200)
    for k in ("collisions_per_meter", "normalized_reward"):
        assert ci[k] == {"mean": None, "low": None, "high": None}, k
    assert ci["success_rate"]["mean"] == pytest.approx(1 / 3)


def test_a_single_resample_gives_a_point_interval_and_none_is_refused():
    res = [ep(0, "goal", time=10.0, reward=2.0), ep(1, "collision", reward=-1.0), ep(2, "goal", time=20.0)]
    ci = bootstrap_intervals(res, resamples=1, seed=5)
    row = [res[i] for i in np.random.default_rng(5).integers(0, 3, size=(1, 3))[0]]
    s = summarize(row)
    for k in ("success_rate", "reward"):
        assert ci[k]["low"] == ci[k]["high"] == pytest.approx(s[k]), k
    for bad in (0, -3):
        with pytest.raises(ValueError, match=r"^resamples must be >= 1$"):
            bootstrap_intervals(res, resamples=bad)
    with pytest.raises(ValueError, match="^no episode results to summarise$"):
        bootstrap_intervals([])


def _percentiles(values, level=0.95):
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    return tuple(np.percentile(v, [50 * (1 - level), 50 * (1 + level)])) if len(v) else (None, None)


def test_mean_of_runs_interval_by_hand():
    rng = np.random.default_rng(11)
    a, b = random_run(rng, n=25), random_run(rng, n=25, p=0.4)
    ref_a, ref_b = reference_of(a, rng), reference_of(a, rng)
    B, seed = 300, 9
    ci = mean_of_runs_intervals([(a, ref_a), (list(reversed(b)), ref_b)], resamples=B, seed=seed)
    idx = np.random.default_rng(seed).integers(0, len(a), size=(B, len(a)))
    for k in CI_METRICS:
        per_row = [np.mean([_nan(summarize([rs[i] for i in row], rf)[k]) for rs, rf in ((a, ref_a), (b, ref_b))])
                   for row in idx]
        lo, hi = _percentiles(per_row)
        assert ci[k]["mean"] == pytest.approx((summarize(a, ref_a)[k] + summarize(b, ref_b)[k]) / 2), k
        assert ci[k]["low"] == pytest.approx(lo, rel=1e-9) and ci[k]["high"] == pytest.approx(hi, rel=1e-9), k
    assert mean_of_runs_intervals([(a, ref_a), (b, ref_b)], resamples=B, seed=seed) == ci   # same seed, same answer
    with pytest.raises(ValueError, match="^no runs$"):
        mean_of_runs_intervals([])


def test_mean_of_runs_with_a_run_where_a_metric_is_undefined():
    a = [ep(0, "goal", time=10.0), ep(1, "collision")]
    b = [ep(0, "collision"), ep(1, "timeout")]            # never reached the goal: no NT
    ci = mean_of_runs_intervals([(a, None), (b, None)], resamples=50)
    assert ci["navigation_time"] == {"mean": None, "low": None, "high": None}
    assert ci["normalized_reward"] == {"mean": None, "low": None, "high": None}       # no reference
    assert ci["reward"]["mean"] == 1.0 and ci["reward"]["low"] == ci["reward"]["high"] == 1.0   # after the None


def _seed_drawing_one_episode_twice():
    """A seed whose single resample of two episodes is (0, 0) or (1, 1)."""
    return next(s for s in range(100) if len(set(np.random.default_rng(s).integers(0, 2, size=(1, 2))[0])) == 1)


def test_a_defined_mean_without_any_defined_resample_has_no_interval():
    # A reaches the goal only on episode 0, B only on episode 1: both have an NT, but a resample
    # drawing one episode twice leaves one of them without a success.
    a = [ep(0, "goal", time=10.0), ep(1, "collision")]
    b = [ep(0, "collision"), ep(1, "goal", time=20.0)]
    seed = _seed_drawing_one_episode_twice()
    m = mean_of_runs_intervals([(a, None), (b, None)], resamples=1, seed=seed)["navigation_time"]
    assert m == {"mean": 15.0, "low": None, "high": None}
    d = paired_difference(a, b, resamples=1, seed=seed)["navigation_time"]
    assert d == {"a": 10.0, "b": 20.0, "diff": 10.0, "low": None, "high": None, "excludes_zero": None}


def test_paired_difference_interval_by_hand():
    rng = np.random.default_rng(21)
    a = random_run(rng, n=30, p=0.6)
    b = random_run(rng, n=30, p=0.65, shift=0.3)          # close to A: some intervals straddle zero
    ref = reference_of(a, rng)
    B, seed = 400, 13
    d = paired_difference(a, b, ref, ref, resamples=B, seed=seed)
    idx = np.random.default_rng(seed).integers(0, len(a), size=(B, len(a)))
    straddles = 0
    for k in CI_METRICS:
        diffs = [_nan(summarize([b[i] for i in row], ref)[k]) - _nan(summarize([a[i] for i in row], ref)[k])
                 for row in idx]
        lo, hi = _percentiles(diffs)
        assert d[k]["low"] == pytest.approx(lo, rel=1e-9, abs=1e-12), k
        assert d[k]["high"] == pytest.approx(hi, rel=1e-9, abs=1e-12), k
        assert d[k]["low"] < d[k]["high"], k
        assert d[k]["excludes_zero"] is bool(lo > 0 or hi < 0), k
        straddles += lo < 0 < hi
    assert straddles >= 2
    assert paired_difference(a, b, ref, ref, resamples=B, seed=seed) == d


def test_paired_difference_when_one_side_is_undefined():
    a = [ep(0, "collision", reward=-4.0), ep(1, "timeout", reward=2.0)]       # A never reached the goal
    b = [ep(0, "goal", time=12.0, reward=6.0), ep(1, "collision", reward=-1.0)]
    ref_a = {"s|0": 1.0, "s|1": -3.0}       # A's expert mean is -1: A's normalised reward is undefined ...
    ref_b = {"s|0": 1.0, "s|1": 1.0}        # ... although resamples drawing episode 0 twice would define it
    d = paired_difference(a, b, ref_a, ref_b, resamples=100)
    undefined = {"diff": None, "low": None, "high": None, "excludes_zero": None}
    assert d["navigation_time"] == {"a": None, "b": 12.0, **undefined}
    assert d["normalized_reward"] == {"a": None, "b": pytest.approx(2.5), **undefined}
    assert paired_difference(b, a, ref_b, ref_a, resamples=100)["navigation_time"] == {"a": 12.0, "b": None,
                                                                                       **undefined}


def test_check_same_episodes_messages():
    one = [ep(0, "goal")]
    with pytest.raises(ValueError, match="^A has no episodes$"):
        check_same_episodes([], one)
    with pytest.raises(ValueError, match="^B has no episodes$"):
        check_same_episodes(one, [])
    dup = [ep(i, "goal") for i in range(7)] * 2
    with pytest.raises(ValueError) as e:
        check_same_episodes(dup, dup)
    assert str(e.value) == "A holds episode(s) more than once: s|0, s|1, s|2, s|3, s|4"     # the first five
    with pytest.raises(ValueError) as e:
        check_same_episodes(one, one * 2)
    assert str(e.value) == "B holds episode(s) more than once: s|0"
    tail = "; a paired comparison needs the same scenario|seed keys in both"
    cases = [  # (A's seeds, B's seeds, the two lists in the message): three are listed, a fourth is "..."
        (range(0, 4), range(1, 4), "1 only in A (s|0), 0 only in B ()"),
        (range(0, 7), range(4, 7), "4 only in A (s|0, s|1, s|2, ...), 0 only in B ()"),
        (range(0, 3), range(3, 6), "3 only in A (s|0, s|1, s|2), 3 only in B (s|3, s|4, s|5)"),
        (range(0, 1), range(1, 5), "1 only in A (s|0), 4 only in B (s|1, s|2, s|3, ...)"),
    ]
    for sa, sb, lists in cases:
        with pytest.raises(ValueError) as e:
            check_same_episodes([ep(i, "goal") for i in sa], [ep(i, "goal") for i in sb])
        assert str(e.value) == "the two runs are not on the same episodes: " + lists + tail


def test_interval_format_boundaries():
    assert fmt_interval(None) == "-"
    assert fmt_interval({"mean": 0.0}) == "0.000"                       # zero is not "small"
    assert fmt_interval({"mean": 0.1}) == "0.100" and fmt_interval({"mean": 0.0999}) == "0.0999"
    assert fmt_interval({"mean": 9.5}) == "9.500" and fmt_interval({"mean": 10.0}) == "10.0"
    assert fmt_interval({"mean": 10.5}) == "10.5" and fmt_interval({"mean": -0.05}) == "-0.0500"
    assert fmt_interval({"mean": 12.34, "low": 10.5, "high": 14.0}) == "12.3 [10.5, 14.0]"
    assert fmt_interval({"mean": 0.05, "low": 0.01, "high": 0.2}) == "0.050 [0.010, 0.200]"   # the largest sets it
    assert fmt_interval({"mean": 1.23456, "low": 1.0, "high": 2.0}, "{:.2f}") == "1.23 [1.00, 2.00]"
    assert fmt_interval({"mean": float("inf")}) == "inf"
    assert fmt_interval({"mean": 0.05, "low": float("nan"), "high": 0.02}) == "0.0500 [nan, 0.0200]"
    assert fmt_interval({"mean": 0.5, "low": float("nan"), "high": 0.7}) == "0.500 [nan, 0.700]"
