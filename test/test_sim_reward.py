"""Each DR-MPC reward term on hand-made steps, and the terms as collected by real episodes."""

import numpy as np
import pytest

from ratatouille.sim.reward import RewardConfig, StepInfo, step_reward
from ratatouille.sim.scenarios import Scenario
from ratatouille.sim.world import World

STRAIGHT = {"type": "straight", "length": 8.0}


def info(**kw):
    base = dict(min_clearance=5.0, collided=False, dyn_clearance=np.zeros(0), dyn_speed_before=np.zeros(0),
                dyn_speed_after=np.zeros(0), dyn_heading_change=np.zeros(0), ds=0.0, xy_dev=0.0, th_dev=0.0,
                left_corridor=False, passed_end=False, stuck=False)
    base.update(kw)
    return StepInfo(**base)


def test_quiet_step_is_zero():
    assert all(v == 0.0 for v in step_reward(info()).values())


@pytest.mark.parametrize("kw, term, value", [
    (dict(collided=True, min_clearance=-0.1), "collision", -15.0),
    (dict(min_clearance=0.1), "too_close", -15.0),
    (dict(min_clearance=0.25), "too_close", 0.0),
    (dict(stuck=True), "stuck", -20.0),
    (dict(ds=0.2), "progress", 1.0),            # 0.5 * 2 per 0.2 m node
    (dict(ds=-0.1), "progress", -0.5),
    (dict(xy_dev=0.4, th_dev=-1.0), "deviation", -0.5 * 0.9 * (0.4 + 0.05)),
    (dict(left_corridor=True), "corridor", -10.0),
    (dict(passed_end=True), "end", -5.0),
])
def test_single_terms(kw, term, value):
    terms = step_reward(info(**kw))
    assert terms[term] == pytest.approx(value)
    assert all(v == 0.0 for k, v in terms.items() if k != term)


def test_collision_is_not_also_too_close():
    terms = step_reward(info(collided=True, min_clearance=-0.05))
    assert terms["too_close"] == 0.0 and terms["collision"] == -15.0


def test_disturbance_term():
    # Human A 0.75 m away slows 1.0 -> 0.5 and turns 0.2 rad; B is 2 m away (ignored); C speeds up (no penalty).
    i = info(dyn_clearance=np.array([0.75, 2.0, 0.0]), dyn_speed_before=np.array([1.0, 1.0, 0.5]),
             dyn_speed_after=np.array([0.5, 0.2, 1.0]), dyn_heading_change=np.array([0.2, 1.0, 0.0]))
    expected = (1 - 0.75 / 1.5) * (5.6 * -0.5 - 3.5 * 0.2)
    assert step_reward(info=i)["disturbance"] == pytest.approx(expected)


def test_custom_weights():
    cfg = RewardConfig.from_dict({"collision": -100.0, "path_scale": 1.0})
    t = step_reward(info(collided=True, ds=0.2), cfg)
    assert t["collision"] == -100.0 and t["progress"] == pytest.approx(2.0)
    with pytest.raises(ValueError, match="unknown reward"):
        RewardConfig.from_dict({"colision": 1.0})


def test_episode_terms_add_up():
    # Straight drive to the goal: progress 0.5 * 2 * 7.75 / 0.2 (the goal disc is entered at 7.75 m).
    w = World(Scenario("p", STRAIGHT, seeds=[1]), 1)
    while not w.done:
        w.step([1.0, 0.0])
    assert w.log.terms["progress"] == pytest.approx(0.5 * 2 * 7.75 / 0.2)
    assert w.log.terms["deviation"] == pytest.approx(0.0, abs=1e-9)
    assert sum(w.log.rewards) == pytest.approx(sum(w.log.terms.values()))
    # Driving into a static human: too close first, then the collision ends the episode.
    sc = Scenario("c", STRAIGHT, static=1, static_positions=[[3.0, 0.0]], seeds=[1])
    w = World(sc, 1)
    while not w.done:
        r = w.step([1.0, 0.0])
    assert w.outcome == "collision" and r.terms["collision"] == -15.0
    assert w.log.terms["too_close"] <= -15.0
    # Standing still: the stuck penalty at the 6th step.
    w = World(Scenario("s", STRAIGHT, seeds=[1]), 1)
    while not w.done:
        r = w.step([0.0, 0.0])
    assert r.terms["stuck"] == -20.0 and w.log.terms["stuck"] == -20.0


def test_disturbance_from_a_real_encounter():
    # A human walking at the robot must slow or turn: the term is negative, never positive.
    sc = Scenario("d", STRAIGHT, regular=1, seeds=[0], crowd_center=[2.5, 0.0], crowd_radius=2.5)
    w = World(sc, 0)
    w.pos[0], w.goals[0], w.vel[0] = [2.5, 0.05], [-3.0, 0.05], [-1.0, 0.0]
    w.sim.set_agent_position(0, (2.5, 0.05))
    w.sim.set_agent_velocity(0, (-1.0, 0.0))
    total = 0.0
    for _ in range(12):
        r = w.step([0.2, 0.0])
        assert r.terms["disturbance"] <= 0.0
        total += r.terms["disturbance"]
    assert total < -1.0
