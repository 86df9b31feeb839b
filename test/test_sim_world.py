"""Simulator world: unicycle kinematics and limits, ORCA humans, static humans, determinism."""

import numpy as np
import pytest

from ratatouille.sim.mpc import PathTrackingMPC
from ratatouille.sim.scenarios import Scenario
from ratatouille.core.geometry import unicycle_step
from ratatouille.sim.world import World

STRAIGHT = {"type": "straight", "length": 8.0}


def test_unicycle_straight_turn_and_arc():
    p = np.zeros(3)
    for _ in range(4):
        p = unicycle_step(p, 1.0, 0.0, 0.25)
    assert np.allclose(p, [1.0, 0.0, 0.0])
    q = unicycle_step(np.zeros(3), 0.0, 1.0, 0.25)
    assert np.allclose(q, [0.0, 0.0, 0.25])
    # Constant (v, omega) stays on the circle of radius v/omega centred at (0, v/omega).
    p, r = np.zeros(3), 0.5 / 0.8
    for _ in range(20):
        p = unicycle_step(p, 0.5, 0.8, 0.25)
        assert abs(np.hypot(p[0], p[1] - r) - r) < 1e-9
    assert abs(p[2] - np.angle(np.exp(1j * 0.8 * 5.0))) < 1e-9


def test_world_clips_commands_and_stops_on_nan():
    w = World(Scenario("t", STRAIGHT, seeds=[1]), 1)
    r = w.step([5.0, 3.0])  # clipped to v = 1, omega = 1
    assert np.allclose(w.log.actions[-1], [1.0, 1.0]) and not r.invalid_action
    assert np.isclose(w.distance, 2 * np.sin(0.125) / 1.0, atol=1e-9)  # chord of the 0.25 rad arc
    before = w.pose.copy()
    r = w.step([-1.0, 0.0])  # no reverse
    assert np.allclose(w.pose, before)
    r = w.step([np.nan, 0.3])
    assert r.invalid_action and np.allclose(w.pose, before) and np.allclose(w.log.actions[-1], 0.0)


def test_orca_humans_keep_two_radii_apart():
    # A crowd of 9 (3 aggressive) crossing a circle far from the robot: only human-human interaction.
    sc = Scenario("crowd", STRAIGHT, regular=6, aggressive=3, seeds=[3], crowd_center=[30.0, 30.0],
                  crowd_radius=3.0)
    w = World(sc, 3)
    mpc = PathTrackingMPC(w.cfg)
    worst = np.inf
    for _ in range(30):
        w.step(mpc.act(w))
        d = np.linalg.norm(w.pos[:, None] - w.pos[None], axis=-1) + np.eye(len(w.pos)) * 1e9
        worst = min(worst, d.min())
    moved = np.linalg.norm(np.array(w.log.humans[-1]) - np.array(w.log.humans[0]), axis=1)
    assert np.all(moved > 1.0), "humans should be walking"
    assert worst >= 2 * w.cfg.human_radius, worst


def test_static_humans_stay_on_the_path():
    sc = Scenario("s", STRAIGHT, static=3, regular=2, aggressive=1, seeds=[5])
    w = World(sc, 5)
    start = w.pos[w.n_dyn:].copy()
    for _ in range(20):
        if w.done:
            break
        w.step([0.3, 0.0])
    assert np.array_equal(w.pos[w.n_dyn:], start)
    assert np.all(np.abs(start[:, 1]) < 0.25)  # on the straight path (y = 0), small noise only
    assert np.all((start[:, 0] > 1.9) & (start[:, 0] < 6.6))
    assert np.any(np.linalg.norm(w.pos[: w.n_dyn] - w.log.humans[0][: w.n_dyn], axis=1) > 0.5)


def test_humans_react_to_the_robot():
    # A regular human walks along a line through the (nearly still) robot, or along a line 6 m away.
    def lateral_excursion(line_y):
        sc = Scenario("r", STRAIGHT, regular=1, seeds=[0], crowd_center=[2.5, 0.0], crowd_radius=2.5)
        w = World(sc, 0)
        w.pos[0], w.goals[0] = [5.0, line_y], [-3.0, line_y]
        w.sim.set_agent_position(0, (5.0, line_y))
        dev = 0.0
        for _ in range(16):
            w.step([0.01, 0.0])
            dev = max(dev, abs(w.pos[0, 1] - line_y))
        return dev, w.outcome
    # 5 cm off-centre: an exactly head-on ORCA encounter is symmetric and only slows down.
    near, far = lateral_excursion(0.05), lateral_excursion(6.0)
    assert near[1] == far[1] == "running"
    assert near[0] > 0.2 and far[0] < 1e-3


def test_same_seed_same_episode():
    sc = Scenario("d", {"type": "circle", "diameter": 8.0, "clockwise": True}, static=1, regular=2,
                  aggressive=1, seeds=[7])

    def episode(seed):
        w = World(sc, seed)
        mpc = PathTrackingMPC(w.cfg)
        while not w.done and w.steps < 40:
            w.step(mpc.act(w))
        return np.array(w.log.poses), np.array(w.log.humans), w.log.rewards

    a, b, c = episode(7), episode(7), episode(8)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1]) and a[2] == b[2]
    assert not np.array_equal(a[1][0], c[1][0])


def test_state_comes_from_build_state():
    sc = Scenario("st", STRAIGHT, static=1, regular=2, seeds=[2])
    w = World(sc, 2)
    for _ in range(12):
        w.step([0.5, 0.0])
    s = w.state()
    assert s.num_humans == 3 and s.robot_len == 10 and s.command_len == 10
    assert np.allclose(s.robot_history[-1], 0.0) and np.allclose(s.command_history[-1], [0.5, 0.0])
    # Static human: constant world position; in the robot frame it is 6 m ahead minus the progress.
    st = s.humans[2, : s.human_len[2]]
    assert np.isclose(st[-1, 0], w.pos[2, 0] - w.pose[0], atol=1e-5)


def test_episode_rules_goal_corridor_stuck_timeout():
    w = World(Scenario("g", STRAIGHT, seeds=[1]), 1)
    while not w.done:
        w.step([1.0, 0.0])
    assert w.outcome == "goal" and w.steps == 31  # 7.75 m is inside the 0.3 m goal disc
    w = World(Scenario("c", STRAIGHT, seeds=[1]), 1)
    while not w.done:
        w.step([1.0, 1.0] if w.steps < 2 else [1.0, 0.0])
    assert w.outcome == "corridor"
    w = World(Scenario("s", STRAIGHT, seeds=[1]), 1)
    while not w.done:
        w.step([0.0, 0.0])
    assert w.outcome == "stuck" and w.steps == 6
    sc = Scenario("t", STRAIGHT, seeds=[1])
    sc.sim = sc.sim.from_dict({"min_time_limit": 2.0, "time_per_metre": 0.1})
    w = World(sc, 1)
    while not w.done:
        w.step([0.05, 0.0])
    assert w.outcome == "timeout" and w.steps == 8


def test_bad_scenario_counts_raise():
    with pytest.raises(ValueError, match="too short"):
        World(Scenario("x", {"type": "straight", "length": 3.0}, static=3, seeds=[1]), 1)
