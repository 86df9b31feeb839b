"""Bootstrap intervals over episodes and the paired comparison (``ratatouille compare``)."""

import json

import numpy as np
import pytest

from ratatouille.sim.cli import main
from ratatouille.sim.metrics import (CI_METRICS, EpisodeResult, bootstrap_intervals, fmt_interval,
                                     mean_of_runs_intervals, paired_difference, results_from_records, summarize)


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
