"""The scene generator: determinism, family parameters, seed ranges, the new World keys, the CLI,
and the shipped generated files."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ratatouille.sim.generator import (FAMILIES, LAYOUTS, SEED_RANGES, GeneratorConfig, SceneGenerator,
                                       _Placer, generate, seed_split, split_seeds)
from ratatouille.cli import main
from ratatouille.sim.mpc import PathTrackingMPC
from ratatouille.sim.rollout import LocalPath, rollout
from ratatouille.sim.scenarios import Scenario, dump_scenarios, episodes, load_scenarios, suite_path
from ratatouille.sim.world import World
from ratatouille.core.paths import PathPolyline

STRAIGHT = {"type": "straight", "length": 10.0}


@pytest.fixture(scope="module")
def train_scenes():
    return SceneGenerator().scenes("train", 300)


def _headings(points) -> np.ndarray:
    d = np.diff(np.asarray(points, dtype=float), axis=0)
    return np.arctan2(d[:, 1], d[:, 0])


def _turns_deg(points) -> np.ndarray:
    h = _headings(points)
    return np.degrees(np.angle(np.exp(1j * np.diff(h))))


# ---------------------------------------------------------------- determinism and seeds
def test_same_seed_same_scene_and_scenes_do_not_depend_on_each_other():
    gen = SceneGenerator()
    a = gen.scenes("test", 12, first=40)
    b = SceneGenerator().scenes("test", 12, first=40)
    assert [s.scenario.to_dict() for s in a] == [s.scenario.to_dict() for s in b]
    # The k-th scene is the scene of its seed, whatever else is generated with it.
    single = gen.scene(split_seeds("test", 1, first=45)[0])
    assert single.scenario.to_dict() | {"name": ""} == a[5].scenario.to_dict() | {"name": ""}
    assert a[5].scenario.seeds == [SEED_RANGES["test"][0] + 45]
    assert len({str(s.scenario.to_dict() | {"name": "", "seeds": []}) for s in a}) == 12


def test_seed_ranges_never_overlap_and_avoid_every_other_seed():
    ranges = sorted(SEED_RANGES.values())
    for (lo1, hi1), (lo2, hi2) in zip(ranges, ranges[1:]):
        assert lo1 < hi1 <= lo2 < hi2
    # Above 2**32: no 32-bit seed (collect's fresh seeds, collect-bags' 100 000 + offsets, tests) can be one.
    assert ranges[0][0] >= 2 ** 32
    for name in ("suite27", "validation", "food_court"):
        assert all(seed_split(s) is None for _, s in episodes(load_scenarios(name)))
    for split in ("train", "validation", "test"):
        seeds = split_seeds(split, 1000, first=5)
        assert {seed_split(s) for s in seeds} == {split} and len(set(seeds)) == 1000
    with pytest.raises(ValueError, match="do not fit"):
        split_seeds("test", 10, first=SEED_RANGES["test"][1] - SEED_RANGES["test"][0] - 5)
    with pytest.raises(ValueError, match="unknown split"):
        split_seeds("dev", 1)


def test_collect_fresh_seeds_are_32_bit():
    from ratatouille.sim.collect import fresh_seeds

    sc = load_scenarios("suite27")[:3]
    assert all(0 <= s < 2 ** 32 for x in fresh_seeds(sc, 50, seed=123) for s in x.seeds)


# ---------------------------------------------------------------- families
def test_families_respect_their_parameters(train_scenes):
    cfg = GeneratorConfig()
    seen = {s.family for s in train_scenes}
    assert seen == set(FAMILIES) - {"route"}  # no routes given
    circles = set()
    for s in train_scenes:
        spec = s.scenario.path_spec
        if s.family == "straight":
            assert cfg.straight_length[0] <= spec["length"] <= cfg.straight_length[1]
        elif s.family == "circle":
            assert cfg.circle_diameter[0] <= spec["diameter"] <= cfg.circle_diameter[1]
            circles.add(spec["clockwise"])
        elif s.family == "polyline":
            turns = _turns_deg(spec["points"])
            assert cfg.corners[0] <= len(turns) <= cfg.corners[1]
            assert np.all(np.abs(turns) >= cfg.corner_angle[0] - 0.1)
            assert np.all(np.abs(turns) <= cfg.corner_angle[1] + 0.1)
            assert np.allclose(np.abs(turns), np.abs(s.params["corners"]), atol=0.1)
            legs = np.linalg.norm(np.diff(np.array(spec["points"]), axis=0), axis=1)
            assert np.all(legs >= cfg.leg_length[0] - 0.01)
            for k, t in enumerate(turns):
                if abs(t) > 90:
                    assert legs[k] >= cfg.sharp_leg - 0.01 and legs[k + 1] >= cfg.sharp_leg - 0.01
            assert SceneGenerator._self_gap(np.array(spec["points"])) >= cfg.min_self_gap
        elif s.family == "scurve":
            r1, r2 = s.params["radii"]
            assert cfg.scurve_radius[0] <= min(r1, r2) and max(r1, r2) <= cfg.scurve_radius[1]
            assert cfg.scurve_angle[0] <= abs(s.params["turn"]) <= cfg.scurve_angle[1]
            h = _headings(spec["points"])
            total = np.degrees(np.angle(np.exp(1j * (h - h[0]))))
            assert abs(total[-1]) < 1.0                                 # out as it came in
            assert np.max(np.abs(total)) == pytest.approx(abs(s.params["turn"]), abs=12.0)  # one bend each way
            assert h[0] == 0.0
    assert circles == {True, False}


def test_a_config_narrows_what_is_drawn():
    cfg = GeneratorConfig.from_dict({"families": {"straight": 1, "polyline": 0, "scurve": 0, "circle": 0},
                                     "straight_length": [7.0, 7.5], "humans": [0, 5], "start_offset_share": 1.0,
                                     "start_lateral": 0.2, "start_heading": 0.1})
    scenes = SceneGenerator(cfg).scenes("validation", 40)
    assert {s.family for s in scenes} == {"straight"}
    for s in scenes:
        assert 7.0 <= s.scenario.path_spec["length"] <= 7.5 and s.humans <= 5
        lat, head = s.scenario.start_offset
        assert abs(lat) <= 0.2 and abs(head) <= 0.1


def test_layouts_densities_and_solvable_placement(train_scenes):
    cfg = GeneratorConfig()
    assert {s.layout for s in train_scenes} == set(LAYOUTS)
    humans = [s.humans for s in train_scenes]
    assert min(humans) == 0 and max(humans) <= cfg.humans[1] and max(humans) >= 15
    aggressive = sum(w["aggressive"] for s in train_scenes for w in s.scenario.walkers or [])
    walkers = sum(len(s.scenario.walkers or []) for s in train_scenes)
    assert 0.15 < aggressive / walkers < 0.45
    for s in train_scenes:
        sc = s.scenario
        path = sc.make_path()
        start, goal = sc.start_pose(path)[:2], path.pose_at(path.length)[0, :2]
        statics = [np.array(p) for p in sc.static_positions or []]
        for p in statics:
            assert np.linalg.norm(p - start) >= cfg.clear_start and np.linalg.norm(p - goal) >= cfg.clear_goal
        for w in sc.walkers or []:
            assert np.linalg.norm(np.array(w["start"]) - start) >= 1.5 - 1e-9
        assert _Placer(path, sc.start_pose(path), cfg, None).passable(statics)
        if s.layout == "corridor":
            assert sc.static >= 4 and "corridor" in s.params
        if s.layout == "head_on_group":
            assert len(sc.walkers) >= 2
        if s.layout == "crowd":
            assert sc.regular + sc.aggressive >= 2 and sc.crowd_center is not None


def test_head_on_walkers_come_along_the_path_towards_the_robot(train_scenes):
    s = next(s for s in train_scenes if s.layout == "head_on" and s.family == "straight")
    w = World(s.scenario, s.scenario.seeds[0])
    i = w.n_crowd
    d0 = np.linalg.norm(w.pos[i] - w.pose[:2])
    for _ in range(8):
        w.step([0.02, 0.0])
    assert np.linalg.norm(w.pos[i] - w.pose[:2]) < d0 - 1.0
    assert abs(w.pos[i, 1]) < 0.6  # still on the (straight, y = 0) path


def test_the_route_family_reads_a_taught_csv(tmp_path):
    csv = tmp_path / "taught.csv"
    t = np.linspace(0, 1, 40)
    csv.write_text("\n".join(f"{10 * x:.3f},{2 * math.sin(3 * x):.3f}" for x in t))
    cfg = GeneratorConfig(families={"straight": 0, "polyline": 0, "scurve": 0, "circle": 0, "route": 1},
                          routes=(str(csv),))
    scenes = SceneGenerator(cfg).scenes("train", 5)
    assert {s.family for s in scenes} == {"route"}
    out = dump_scenarios([s.scenario for s in scenes], tmp_path / "sub" / "r.yaml")
    back = load_scenarios(out)
    assert back[0].path_spec == {"type": "file", "file": "../taught.csv"}
    assert back[0].make_path().length == pytest.approx(scenes[0].scenario.make_path().length)


def test_config_is_validated(tmp_path):
    with pytest.raises(ValueError, match="unknown option"):
        GeneratorConfig.from_dict({"straigth_length": [5, 6]})
    with pytest.raises(ValueError, match="straight_length"):
        GeneratorConfig.from_dict({"straight_length": [9, 6]})
    with pytest.raises(ValueError, match="corners"):
        GeneratorConfig.from_dict({"corners": [1.5, 3]})
    with pytest.raises(ValueError, match="no family"):
        GeneratorConfig.from_dict({"families": {"straight": 0, "polyline": 0, "scurve": 0, "circle": 0}})
    with pytest.raises(ValueError, match="layouts"):
        GeneratorConfig.from_dict({"layouts": {"dance": 1}})
    f = tmp_path / "gen.yaml"
    f.write_text("generator:\n  routes: [taught.csv]\n  circle_diameter: [5, 6]\n")
    cfg = GeneratorConfig.from_file(f)
    assert cfg.routes == (str(tmp_path / "taught.csv"),) and cfg.circle_diameter == (5, 6)
    f.write_text("generator: {}\nextra: 1\n")
    with pytest.raises(ValueError, match="one key"):
        GeneratorConfig.from_file(f)


# ---------------------------------------------------------------- the World's new keys
def test_start_offset_moves_the_robots_initial_pose():
    base = World(Scenario("a", STRAIGHT, seeds=[1]), 1)
    moved = World(Scenario("b", STRAIGHT, seeds=[1], start_offset=[0.5, 0.3]), 1)
    right = World(Scenario("c", STRAIGHT, seeds=[1], start_offset=[-0.4, -0.2]), 1)
    assert np.allclose(base.pose, [0, 0, 0])
    assert np.allclose(moved.pose, [0.0, 0.5, 0.3]) and np.allclose(right.pose, [0.0, -0.4, -0.2])
    # On a clockwise circle: left of (and turned from) the first path pose, its first chord's heading.
    cw = World(Scenario("d", {"type": "circle", "diameter": 6.0, "clockwise": True}, seeds=[1],
                        start_offset=[0.3, 0.1]), 1)
    x0, y0, th0 = cw.path.pose_at(0.0)[0]
    assert th0 < 0 and np.allclose(cw.pose, [x0 - 0.3 * np.sin(th0), y0 + 0.3 * np.cos(th0), th0 + 0.1])
    assert np.array_equal(cw.log.poses[0], cw.pose) and moved.log.deviations == []
    # The episode rules still work from there: the tracker reaches the goal.
    mpc = PathTrackingMPC(moved.cfg)
    while not moved.done:
        moved.step(mpc.act(moved))
    assert moved.outcome == "goal"
    assert moved.log.deviations[0] == pytest.approx(0.5, abs=0.3)


def test_walkers_walk_their_route_back_and_forth():
    # Far from the robot (which creeps), a walker goes start -> via -> goal, then back.
    route = {"start": [0.0, 20.0], "via": [[3.0, 20.0]], "goal": [3.0, 23.0], "aggressive": True, "speed": 0.5}
    w = World(Scenario("w", STRAIGHT, seeds=[1], walkers=[route]), 1)
    assert w.n_dyn == 1 and w.n_crowd == 0 and bool(w.aggressive[0]) and bool(w.dynamic[0])
    track = [w.pos[0].copy()]
    targets = [w.route_target[0]]
    for _ in range(80):
        w.step([0.02, 0.0])
        track.append(w.pos[0].copy())
        targets.append(w.route_target[0])
    track = np.array(track)
    # 0.5 m/s: 1 m in the first 8 steps (2 s).
    assert np.linalg.norm(track[8] - track[0]) == pytest.approx(1.0, abs=0.05)
    assert np.linalg.norm(track - [3.0, 23.0], axis=1).min() < 0.31     # reached the goal
    first_goal = int(np.argmax(np.linalg.norm(track - [3.0, 23.0], axis=1) < 0.31))
    assert np.linalg.norm(track[:first_goal] - [3.0, 20.0], axis=1).min() < 0.5  # by way of the via point
    assert targets[:3] == [1, 1, 1] and 2 in targets and targets[-1] in (0, 1)   # and turned back
    assert np.linalg.norm(track[-1] - [3.0, 23.0]) > 1.0


def test_a_head_on_walker_meets_the_robot_on_the_path():
    sc = Scenario("h", STRAIGHT, seeds=[1], walkers=[{"start": [8.0, 0.1], "goal": [-2.0, 0.1]}])
    w = World(sc, 1)
    dist = []
    for _ in range(12):
        w.step([0.5, 0.0])
        dist.append(np.linalg.norm(w.pos[0] - w.pose[:2]))
    assert np.all(np.diff(dist[:6]) < -0.3)          # closing at over 1.2 m/s (0.5 m/s + the walker)
    assert w.pos[0, 0] < 6.0 and w.outcome in ("running", "collision")


def test_new_keys_draw_no_random_numbers():
    sc = Scenario("c", STRAIGHT, static=2, regular=3, aggressive=1, seeds=[9])
    far = Scenario("c", STRAIGHT, static=2, regular=3, aggressive=1, seeds=[9], start_offset=[0.0, 0.0],
                   walkers=[{"start": [50.0, 50.0], "goal": [55.0, 50.0]}])
    a, b = World(sc, 9), World(far, 9)
    assert np.array_equal(a.pos, b.pos[[0, 1, 2, 3, 5, 6]]) and np.array_equal(a.goals, b.goals[:4])
    assert a.rng.bit_generator.state == b.rng.bit_generator.state
    for _ in range(5):
        a.step([0.5, 0.0])
        b.step([0.5, 0.0])
    assert a.rng.bit_generator.state == b.rng.bit_generator.state


# ---------------------------------------------------------------- acute corners (expert projection)
def test_progress_is_continuous_as_the_worlds_on_an_acute_corner():
    # A V: out 5 m along +x, back 5 m at 150 degrees. A rollout that cuts across the V lies near the
    # second leg, but the World would keep it on the first (2 m projection window).
    path = PathPolyline(np.array([[0.0, 0.0], [5.0, 0.0], [5.0 - 5 * math.cos(math.radians(30)),
                                                           5 * math.sin(math.radians(30))]])).resampled(0.2)
    lp = LocalPath(path, 1.0, 1.0, 9.0)
    xy = np.array([[[1.0 + 0.1 * k, 0.2 * k] for k in range(1, 9)]])   # up from the first leg, towards the second
    th = np.zeros(xy.shape[:2])
    s_free, dev_free, _ = lp.errors(xy, th)
    s, dev, _ = lp.errors_continuous(xy, th, 1.0)
    assert s_free[0, -1] > 8.0 and dev_free[0, -1] < 0.3           # "on the second leg"
    assert s[0, -1] < 2.0 and dev[0, -1] == pytest.approx(1.6)       # the World: 1.6 m off the first
    assert np.all(np.abs(np.diff(np.concatenate([[1.0], s[0]]))) <= 2.0)
    assert np.array_equal(s[0, :2], s_free[0, :2])                   # the same until the jump
    # On a straight path nothing changes, bit for bit.
    line = PathPolyline(np.array([[0.0, 0.0], [10.0, 0.0]])).resampled(0.2)
    lp = LocalPath(line, 1.0, 1.0, 5.5)
    acts = np.random.default_rng(0).uniform([0.0, -1.0], [1.0, 1.0], (64, 16, 2))
    poses = rollout(np.array([1.0, 0.3, 0.2]), acts, 0.25)
    for a, b in zip(lp.errors(poses[..., :2], poses[..., 2]),
                    lp.errors_continuous(poses[..., :2], poses[..., 2], 1.0)):
        assert np.array_equal(a, b)


# ---------------------------------------------------------------- command line and shipped files
def test_scenes_cli_writes_previews_and_reseeds(tmp_path, capsys):
    out = tmp_path / "v.yaml"
    assert main(["scenes", "--split", "validation", "--count", "6", "--first", "3", "--out", str(out)]) == 0
    text = out.read_text()
    assert "ratatouille scenes --split validation --count 6 --first 3 --out" in text.splitlines()[1]
    scs = load_scenarios(out)
    assert [s.seeds[0] for s in scs] == split_seeds("validation", 6, first=3)
    assert [s.to_dict() for s in scs] == [s.to_dict() for s in generate("validation", 6, first=3)]
    capsys.readouterr()
    assert main(["scenes", "--split", "train", "--count", "30", "--preview"]) == 0
    printed = capsys.readouterr().out
    assert printed.startswith("30 scenes") and "family:" in printed and "layout:" in printed
    rs = tmp_path / "x2.yaml"
    assert main(["scenes", "--reseed", "suite27", "--per-scenario", "2", "--out", str(rs)]) == 0
    again, suite = load_scenarios(rs), load_scenarios("suite27")
    assert [s.name for s in again] == [s.name for s in suite]
    assert all(seed_split(x) == "reseed" for _, x in episodes(again)) and len(episodes(again)) == 54
    assert main(["scenes", "--split", "test", "--count", "5", "--first", "999999999"]) == 2


def _shipped(name):
    path = suite_path(name)
    return path, load_scenarios(path)


def test_shipped_generated_test_set_is_the_generators_output():
    path, scs = _shipped("generated_test")
    assert len(episodes(scs)) >= 500
    assert {seed_split(s) for _, s in episodes(scs)} == {"test"}
    assert {s.group for s in scs} == set(FAMILIES) - {"route"}
    header = path.read_text().splitlines()[1]
    assert header.lstrip("# ").startswith("ratatouille scenes --split test --count")
    # Regenerating gives the file (checked on its first 100 scenes and its last): after changing the
    # generator, regenerate it with the header's command.
    fresh = generate("test", 100)
    assert [s.to_dict() for s in scs[:100]] == [s.to_dict() for s in fresh]
    assert scs[-1].to_dict() == generate("test", 1, first=len(scs) - 1)[0].to_dict()


def test_shipped_generated_validation_and_suite27_x10():
    path, val = _shipped("generated_validation")
    assert {seed_split(s) for _, s in episodes(val)} == {"validation"}
    assert val[0].to_dict() == generate("validation", 1)[0].to_dict()
    _, x10 = _shipped("suite27_x10")
    suite = load_scenarios("suite27")
    assert len(x10) == 27 and len(episodes(x10)) == 270
    for a, b in zip(x10, suite):
        assert a.to_dict() | {"seeds": []} == b.to_dict() | {"seeds": []} and len(a.seeds) == 10
    assert {seed_split(s) for _, s in episodes(x10)} == {"reseed"}


@pytest.mark.slow
def test_expert_solves_a_sample_of_generated_scenes():
    from ratatouille.sim.evaluate import run_episodes

    scs = generate("validation", 24, first=500)
    res, _ = run_episodes("expert", [(sc, sc.seeds[0]) for sc in scs])
    assert sum(r.success for r in res) >= 22
