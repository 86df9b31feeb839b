"""Metrics on hand-made episodes."""

import math
from dataclasses import fields
from types import SimpleNamespace

import pytest

from ratatouille.sim.metrics import (EpisodeResult, ci_method, format_ci_table, format_table, result_from_world,
                                     results_from_records, summarize, summarize_by)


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


# ------------------------------------------------------- edge cases, each against a hand computation
def test_summarize_refuses_no_results_by_name():
    with pytest.raises(ValueError, match="^no episode results to summarise$"):
        summarize([])


def test_collisions_per_meter_below_one_metre_and_undefined_at_zero_distance():
    # 0.5 m driven in all, one collision: 2 collisions per metre (not the 0-distance rule).
    assert summarize([ep("a", 1, "collision", 0.5, 1.0, -5.0)])["collisions_per_meter"] == pytest.approx(2.0)
    # A collision without any distance driven: CPM is undefined (None), not 0 and not inf.
    s = summarize([ep("a", 1, "collision", 0.0, 0.25, -5.0), ep("a", 2, "stuck", 0.0, 9.0, -1.0)])
    assert s["collisions"] == 1 and s["collisions_per_meter"] is None
    # No distance and no collision: 0.
    assert summarize([ep("a", 1, "stuck", 0.0, 9.0, -1.0)])["collisions_per_meter"] == 0.0


def test_clearance_is_none_when_no_episode_came_near_anyone():
    far = [EpisodeResult("a", "g", i, "goal", 4, 1.0, 1.0, 1.0) for i in range(2)]   # min_clearance inf
    s = summarize(far)
    assert s["min_clearance"] is None and s["mean_min_clearance"] is None
    near = far + [EpisodeResult("a", "g", 9, "goal", 4, 1.0, 1.0, 1.0, min_clearance=0.25)]
    s = summarize(near)
    assert s["min_clearance"] == 0.25 and s["mean_min_clearance"] == 0.25   # the inf ones are left out


def test_shield_summary_shares_of_steps_by_action():
    res = [EpisodeResult("a", "g", 1, "goal", 8, 2.0, 1.0, 1.0, shield={"kept": 6, "slowed": 2}),
           EpisodeResult("a", "g", 2, "goal", 2, 0.5, 1.0, 1.0, shield={"kept": 1, "stopped": 1}),
           EpisodeResult("a", "g", 3, "goal", 4, 1.0, 1.0, 1.0)]          # not shielded: no steps
    s = summarize(res)
    # 10 shielded steps, 7 kept: the shield changed 3 of them.
    assert s["shield_intervention_rate"] == pytest.approx(0.3)
    assert s["shield_actions"] == pytest.approx({"kept": 0.7, "slowed": 0.2, "stopped": 0.1})
    assert list(s["shield_actions"]) == ["kept", "slowed", "stopped"]       # sorted by action
    # A run where the shield never kept a chunk: every step was an intervention.
    never = summarize([EpisodeResult("a", "g", 1, "goal", 4, 1.0, 1.0, 1.0, shield={"stopped": 4})])
    assert never["shield_intervention_rate"] == 1.0 and never["shield_actions"] == {"stopped": 1.0}
    # Unshielded runs have neither key.
    assert "shield_intervention_rate" not in summarize(res[2:]) and "shield_actions" not in summarize(res[2:])


def test_to_dict_writes_an_infinite_clearance_as_null():
    names = [f.name for f in fields(EpisodeResult)]
    far = EpisodeResult("a", "g", 1, "goal", 4, 1.0, 1.0, 1.0)
    near = EpisodeResult("a", "g", 1, "goal", 4, 1.0, 1.0, 1.0, min_clearance=0.25)
    assert list(far.to_dict()) == names and far.to_dict()["min_clearance"] is None
    assert list(near.to_dict()) == names and near.to_dict()["min_clearance"] == 0.25


def test_records_with_a_null_clearance_read_back_as_infinite():
    recs = [EpisodeResult("a", "g", 1, "goal", 4, 1.0, 1.0, 1.0).to_dict(),
            {"scenario": "b", "group": "g", "seed": 2, "outcome": "goal", "steps": 4, "time": 1.0, "distance": 1.0,
             "reward": 1.0}]                                                     # no clearance recorded at all
    back, ref = results_from_records(recs)
    assert ref is None
    assert [r.min_clearance for r in back] == [math.inf, math.inf]
    assert summarize(back)["min_clearance"] is None


def _world(clearances, deviations, rewards, sources, terms):
    log = SimpleNamespace(clearances=clearances, deviations=deviations, rewards=rewards, sources=sources,
                          terms=terms)
    return SimpleNamespace(scenario=SimpleNamespace(name="corridor", group="crowd"), seed=7, outcome="goal",
                           steps=12, t=3.0, distance=2.5, log=log)


def test_result_from_world_summarises_the_log_by_hand():
    shield = {"kept": 10, "stopped": 2}
    w = _world([0.8, math.inf, 0.4, math.nan, 0.6], [0.1, 0.3, 0.2], [1.0, -0.5, 2.0], [1, 0, 1, 1],
               {"progress": 2.5})
    r = result_from_world(w, invalid_actions=2, shield=shield)
    assert r == EpisodeResult(scenario="corridor", group="crowd", seed=7, outcome="goal", steps=12, time=3.0,
                              distance=2.5, reward=2.5, terms={"progress": 2.5}, min_clearance=0.4,
                              mean_deviation=pytest.approx(0.2), max_deviation=0.3, expert_share=0.75,
                              invalid_actions=2, shield={"kept": 10, "stopped": 2})
    # Copies, not the world's own (still mutable) containers.
    w.log.terms["progress"] = 99.0
    shield["kept"] = 0
    assert r.terms == {"progress": 2.5} and r.shield == {"kept": 10, "stopped": 2}


def test_result_from_world_of_an_empty_log():
    r = result_from_world(_world([math.inf], [], [], [], {}))
    assert r.min_clearance == math.inf and r.mean_deviation == 0.0 and r.max_deviation == 0.0
    assert r.expert_share == 0.0 and r.reward == 0.0 and r.terms == {}
    assert r.invalid_actions == 0 and r.shield == {}


def test_format_table_by_hand():
    rows = {"corridor": {"episodes": 4, "success_rate": 0.5, "collisions_per_meter": 0.025, "navigation_time": 20.0,
                         "reward": -12.34, "normalized_reward": None, "mean_min_clearance": 0.1,
                         "mean_deviation": 0.0},
            "x": {"episodes": 1, "success_rate": 1.0, "collisions_per_meter": 0.0, "navigation_time": 9.5,
                  "reward": 10.0, "normalized_reward": 0.05, "mean_min_clearance": 0.09, "mean_deviation": 2.0}}
    assert format_table(rows, "group").split("\n") == [
        "group             n       SR      CPM       NT   reward     norm    clear      dev",
        "corridor          4    0.500   0.0250     20.0    -12.3        -    0.100    0.000",
        "x                 1    1.000    0.000    9.500     10.0   0.0500   0.0900    2.000"]
    # The title sets the width when it is the longest name.
    assert format_table({"x": rows["x"]}, "scenario_name").split("\n")[1].startswith("x" + " " * 14 + " " * 8 + "1 ")


def test_format_ci_table_by_hand():
    rows = {"g": {"success_rate": {"mean": 0.5, "low": 0.25, "high": 0.75},
                  "collisions_per_meter": {"mean": 0.025, "low": 0.0, "high": 0.05},
                  "navigation_time": {"mean": None, "low": None, "high": None},
                  "reward": {"mean": 30.0, "low": 12.5, "high": 47.5}},       # no normalised reward at all
            "overall": {"success_rate": {"mean": 1.0, "low": None, "high": None}}}
    # columns: the widest cell ("0.0250 [0.0000, 0.0500]", 23) + 2; names: "overall" (7) + 2
    assert format_ci_table(rows, "").split("\n") == [
        " " * 9 + " " * 23 + "SR" + " " * 22 + "CPM" + " " * 23 + "NT" + " " * 19 + "reward" + " " * 21 + "norm",
        "g" + " " * 8 + " " * 5 + "0.500 [0.250, 0.750]" + "  0.0250 [0.0000, 0.0500]" + " " * 24 + "-"
        + " " * 8 + "30.0 [12.5, 47.5]" + " " * 24 + "-",
        "overall  " + " " * 20 + "1.000" + (" " * 24 + "-") * 4]
    # A title longer than every name sets the name column, and is written left-aligned in it.
    table = format_ci_table({"g": rows["g"]}, "scenario").split("\n")
    assert table[0].startswith("scenario  " + " " * 23 + "SR")
    assert table[1].startswith("g" + " " * 9 + " " * 5 + "0.500")


def test_ci_method_records_how_the_intervals_were_made():
    assert ci_method() == {"kind": "percentile bootstrap over episodes", "level": 0.95, "resamples": 2000, "seed": 0}
    assert ci_method(resamples=50.0, seed=3.0, level=0.9) == {"kind": "percentile bootstrap over episodes",
                                                              "level": 0.9, "resamples": 50, "seed": 3}
