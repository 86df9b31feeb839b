"""Metrics on hand-made episodes."""

import pytest

from ratatouille.sim.metrics import EpisodeResult, summarize, summarize_by


def ep(name, seed, outcome, dist, time, reward, group="g"):
    return EpisodeResult(scenario=name, group=group, seed=seed, outcome=outcome, steps=int(time / 0.25),
                         time=time, distance=dist, reward=reward, min_clearance=0.3, mean_deviation=0.1)


def test_summary_metrics():
    res = [ep("a", 1, "goal", 8.0, 10.0, 30.0), ep("a", 2, "collision", 4.0, 5.0, -10.0),
           ep("b", 1, "goal", 25.0, 30.0, 100.0, group="h"), ep("b", 2, "timeout", 3.0, 75.0, 0.0, group="h")]
    s = summarize(res)
    assert s["success_rate"] == 0.5
    assert s["collisions"] == 1 and s["collisions_per_meter"] == pytest.approx(1 / 40.0)
    assert s["navigation_time"] == pytest.approx(20.0)  # successes only
    assert s["reward"] == pytest.approx(30.0)
    assert s["normalized_reward"] is None
    ref = {"a|1": 40.0, "a|2": 40.0, "b|1": 100.0, "b|2": 100.0}
    assert summarize(res, ref)["normalized_reward"] == pytest.approx(30.0 / 70.0)
    by = summarize_by(res, "group", ref)
    assert list(by) == ["g", "h"]
    assert by["g"]["success_rate"] == 0.5 and by["g"]["normalized_reward"] == pytest.approx(10.0 / 40.0)
    assert by["h"]["collisions_per_meter"] == 0.0 and by["h"]["outcomes"] == {"goal": 1, "timeout": 1}


def test_no_success_and_no_distance():
    s = summarize([ep("a", 1, "stuck", 0.0, 1.5, -20.0)])
    assert s["navigation_time"] is None and s["success_rate"] == 0.0 and s["collisions_per_meter"] == 0.0
    with pytest.raises(ValueError):
        summarize([])


def test_summary_regression_every_key_by_hand():
    """The whole summary of four hand-made episodes, every key computed by hand."""
    res = [EpisodeResult("a", "g", 1, "goal", 40, 10.0, 8.0, 30.0, min_clearance=0.30, mean_deviation=0.1,
                         expert_share=1.0),
           EpisodeResult("a", "g", 2, "collision", 20, 5.0, 4.0, -10.0, min_clearance=0.0, mean_deviation=0.3,
                         expert_share=0.5),
           EpisodeResult("b", "h", 1, "goal", 120, 30.0, 25.0, 100.0, min_clearance=0.50, mean_deviation=0.2),
           EpisodeResult("b", "h", 2, "timeout", 300, 75.0, 3.0, 0.0, mean_deviation=0.2)]   # never near anyone
    ref = {"a|1": 40.0, "a|2": 40.0, "b|1": 100.0}      # b|2 has no reference: left out of the ratio
    s = summarize(res, ref)
    assert s == {
        "episodes": 4, "success_rate": 0.5, "collisions": 1, "collisions_per_meter": 1 / 40.0,
        "navigation_time": 20.0, "reward": 30.0,
        "normalized_reward": pytest.approx((30.0 - 10.0 + 100.0) / 3 / (180.0 / 3)),
        "min_clearance": 0.0, "mean_min_clearance": pytest.approx(0.8 / 3), "mean_deviation": pytest.approx(0.2),
        "distance": 40.0, "expert_share": pytest.approx(0.375), "outcomes": {"goal": 2, "collision": 1, "timeout": 1}}


def test_normalised_reward_is_undefined_for_a_non_positive_expert_return():
    res = [ep("a", 1, "goal", 8.0, 10.0, 30.0)]
    assert summarize(res, {"a|1": 0.0})["normalized_reward"] is None
    assert summarize(res, {"a|1": -5.0})["normalized_reward"] is None
    assert summarize(res, {"a|1": 1.0})["normalized_reward"] == pytest.approx(30.0)
