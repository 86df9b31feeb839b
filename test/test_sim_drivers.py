"""Drivers: the MPC tracker on the three paths, the mix's takeover, the expert's success rate (slow)."""

import numpy as np
import pytest

from ratatouille.sim.drivers import ExpertDriver, MixDriver, MPCDriver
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


@pytest.mark.slow
def test_expert_meets_the_quality_bar_on_suite27():
    res, _ = run_parallel("expert", episodes(load_scenarios("suite27")), workers=2)
    s = summarize(res)
    assert s["success_rate"] >= 0.95
    assert s["collisions_per_meter"] <= 0.005
