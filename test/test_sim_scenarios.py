"""The scenario files: the 27-scenario suite, validation seeds, the schema's error messages."""

from collections import Counter

import numpy as np

import pytest

from ratatouille.sim.scenarios import episodes, load_scenarios, suite_path
from ratatouille.sim.world import World


def test_suite27_is_the_papers_grid():
    scs = load_scenarios("suite27")
    assert len(scs) == 27 and len(episodes(scs)) == 108
    combos = Counter((sc.path_spec["type"], sc.clockwise, sc.static, sc.dynamic) for sc in scs)
    assert len(combos) == 27 and set(combos.values()) == {1}
    assert {(t, cw) for t, cw, _, _ in combos} == {("straight", False), ("circle", True), ("circle", False)}
    assert {s for _, _, s, _ in combos} == {1, 2, 3} and {d for _, _, _, d in combos} == {0, 3, 6}
    for sc in scs:
        assert sc.regular == 2 * sc.aggressive and len(sc.seeds) == 4
        if sc.path_spec["type"] == "circle":
            assert sc.path_spec["diameter"] == 8.0
        else:
            assert sc.path_spec["length"] == 8.0
    seeds = [s for _, s in episodes(scs)]
    assert len(set(seeds)) == 108


def test_validation_uses_other_seeds():
    val, suite = load_scenarios("validation"), load_scenarios("suite27")
    assert [s.name for s in val] == [s.name for s in suite]
    assert not {s for _, s in episodes(val)} & {s for _, s in episodes(suite)}


def test_food_court_has_fifteen_people():
    (sc,) = load_scenarios(suite_path("food_court"))
    w = World(sc, sc.seeds[0])
    assert len(w.pos) == 15 and w.n_static == 5 and int(w.aggressive.sum()) == 3
    assert w.path.length > 10.0


@pytest.mark.parametrize("text, match", [
    ("scenarios: [", "not valid YAML"),
    ("foo: 1", "non-empty 'scenarios'"),
    ("scenarios:\n  - {name: a, path: {type: straight}, seeds: [1], statik: 1}", "unknown key"),
    ("scenarios:\n  - {name: a, path: {type: straight}, seeds: [1], static: -1}", "non-negative"),
    ("scenarios:\n  - {name: a, path: {type: straight}, seeds: []}", "seeds"),
    ("scenarios:\n  - {name: a, path: {type: spiral}, seeds: [1]}", "path"),
    ("scenarios:\n  - {name: a, path: {type: polyline, points: [[0, 0]]}, seeds: [1]}", "bad path"),
    ("sim: {dtt: 1}\nscenarios:\n  - {name: a, path: {type: straight}, seeds: [1]}", "unknown simulator"),
    ("scenarios:\n  - {name: a, path: {type: straight}, seeds: [1]}\n  - {name: a, path: {type: straight}, seeds: [2]}",
     "duplicate"),
    ("scenarios:\n  - {name: a, path: {type: straight}, seeds: [1], static: 2, static_positions: [[1, 0]]}",
     "static_positions"),
])
def test_malformed_files_name_the_problem(tmp_path, text, match):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(ValueError, match=match):
        load_scenarios(f)


def test_polyline_and_file_paths(tmp_path):
    (tmp_path / "p.csv").write_text("0,0\n3,0\n3,3\n")
    f = tmp_path / "ok.yaml"
    f.write_text("scenarios:\n  - {name: a, path: {type: file, file: p.csv}, seeds: [1], regular: 1}\n"
                 "  - {name: b, path: {type: polyline, points: [[0, 0], [2, 1]]}, seeds: [1]}\n")
    a, b = load_scenarios(f)
    assert a.make_path().length == pytest.approx(6.0) and a.group == "file"
    assert b.make_path().length == pytest.approx(5 ** 0.5)


# ---------------------------------------------------------------- strict validation at load time
_OK = "{name: sc_x, path: {type: straight, length: 8.0}, seeds: [1]"


@pytest.mark.parametrize("entry, field", [
    # unknown keys inside path, per type
    ("{name: sc_x, path: {type: circle, diam: 6.0}, seeds: [1]}", "diam"),
    ("{name: sc_x, path: {type: straight, lenght: 6.0}, seeds: [1]}", "lenght"),
    ("{name: sc_x, path: {type: straight, length: 6.0, clockwise: true}, seeds: [1]}", "clockwise"),
    ("{name: sc_x, path: {type: polyline, point: [[0, 0], [1, 0]]}, seeds: [1]}", "point"),
    ("{name: sc_x, path: {type: file, files: p.csv}, seeds: [1]}", "files"),
    # impossible path values
    ("{name: sc_x, path: {type: straight, length: -8.0}, seeds: [1]}", "path.length"),
    ("{name: sc_x, path: {type: straight, length: 0}, seeds: [1]}", "path.length"),
    ("{name: sc_x, path: {type: circle, diameter: 0.0}, seeds: [1]}", "path.diameter"),
    ("{name: sc_x, path: {type: circle, diameter: 8.0, clockwise: 1}, seeds: [1]}", "path.clockwise"),
    ("{name: sc_x, path: {type: polyline, points: [[1, 1], [1, 1]]}, seeds: [1]}", "path.points"),
    ("{name: sc_x, path: {type: polyline, points: [[0, 0], [a, 1]]}, seeds: [1]}", "path.points[1]"),
    ("{name: sc_x, path: {type: polyline}, seeds: [1]}", "path.points"),
    ("{name: sc_x, path: {type: file, file: missing.csv}, seeds: [1]}", "path.file"),
    ("{name: sc_x, path: {type: file, file: bad.csv}, seeds: [1]}", "path.file"),
    # seeds
    (_OK[:-3] + "[-1, 2]}", "seeds"),
    (_OK[:-3] + "[3, 4, 3]}", "seeds"),
    # counts and places that cannot work
    (_OK + ", static: 3, path: {type: straight, length: 4.0}}", "static"),
    (_OK + ", static: 5}", "static"),
    (_OK + ", crowd_radius: -1.0, regular: 1}", "crowd_radius"),
    (_OK + ", crowd_radius: 1.0, regular: 12}", "crowd_radius"),
    (_OK + ", crowd_center: [1, 2, 3], regular: 1}", "crowd_center"),
    (_OK + ", static: 2, static_positions: [[3, 0], [3.2, 0]]}", "static_positions[1]"),
    (_OK + ", static: 1, static_positions: [[0.2, 0]]}", "static_positions[0]"),
    (_OK + ", group: 7}", "group"),
    # the start offset
    (_OK + ", start_offset: [2.0, 0.0]}", "start_offset"),
    (_OK + ", start_offset: [0.0, 2.0]}", "start_offset"),
    (_OK + ", start_offset: [0.5]}", "start_offset"),
    # walkers
    (_OK + ", walkers: [{start: [5, 0], goal: [1, 0], speeed: 1.0}]}", "walkers[0]"),
    (_OK + ", walkers: [{start: [5, 0]}]}", "walkers[0].goal"),
    (_OK + ", walkers: [{start: [5, 0], goal: [5.2, 0]}]}", "walkers[0]"),
    (_OK + ", walkers: [{start: [5, 0], goal: [1, 0], speed: 1.5}]}", "walkers[0].speed"),
    (_OK + ", walkers: [{start: [5, 0], goal: [1, 0], speed: -0.5}]}", "walkers[0].speed"),
    (_OK + ", walkers: [{start: [5, 0], goal: [1, 0], aggressive: 'yes'}]}", "walkers[0].aggressive"),
    (_OK + ", walkers: [{start: [0.3, 0], goal: [5, 0]}]}", "walkers[0].start"),
    (_OK + ", walkers: [{start: [5, 0], goal: [1, 0]}, {start: [5.1, 0.1], goal: [1, 0]}]}", "walkers[1].start"),
    (_OK + ", static: 1, static_positions: [[3, 0]], walkers: [{start: [5, 0], goal: [3.1, 0]}]}",
     "walkers[0].goal"),
    (_OK + ", walkers: {start: [5, 0], goal: [1, 0]}}", "walkers"),
    # simulator values
    (_OK + ", sim: {dt: -0.25}}", "sim.dt"),
    (_OK + ", sim: {max_neighbors: 2.5}}", "sim.max_neighbors"),
    (_OK + ", sim: {crowd_noise: -1.0}}", "sim.crowd_noise"),
    (_OK + ", sim: [1]}", "sim"),
])
def test_bad_values_name_the_file_the_scenario_and_the_field(tmp_path, entry, field):
    (tmp_path / "bad.csv").write_text("0,0\n1,x\n")
    f = tmp_path / "bad_file.yaml"
    f.write_text(f"scenarios:\n  - {entry}\n")
    with pytest.raises(ValueError) as err:
        load_scenarios(f)
    msg = str(err.value)
    assert str(f) in msg and "(sc_x)" in msg and field in msg, msg
    assert "Traceback" not in msg and "numpy" not in msg


@pytest.mark.parametrize("text, match", [
    ("scenaros: []\nscenarios:\n  - {name: a, path: {type: straight}, seeds: [1]}", "unknown top-level"),
    ("reward: {collision: x}\nscenarios:\n  - {name: a, path: {type: straight}, seeds: [1]}", "reward.collision"),
    ("reward: [1]\nscenarios:\n  - {name: a, path: {type: straight}, seeds: [1]}", "'reward' must be a mapping"),
    ("sim: {time_horizon: 0}\nscenarios:\n  - {name: a, path: {type: straight}, seeds: [1]}", "sim.time_horizon"),
])
def test_bad_file_level_values(tmp_path, text, match):
    f = tmp_path / "bad_top.yaml"
    f.write_text(text)
    with pytest.raises(ValueError, match=match) as err:
        load_scenarios(f)
    assert str(f) in str(err.value)


def test_too_short_for_its_static_humans_fails_at_load_not_at_the_episode(tmp_path):
    f = tmp_path / "short.yaml"
    f.write_text("scenarios:\n  - {name: short, path: {type: straight, length: 3.0}, static: 3, seeds: [1]}\n")
    with pytest.raises(ValueError, match=r"short\.yaml scenario #0 \(short\): 'static' is 3: path too short"):
        load_scenarios(f)


def test_every_shipped_file_loads_and_keeps_its_seeds_apart():
    seen: dict[int, str] = {}
    for f in sorted(suite_path("x").parent.glob("*.yaml")):
        for _, seed in episodes(load_scenarios(f)):
            assert seed not in seen, f"seed {seed} in {f.name} and {seen[seed]}"
            seen[seed] = f.name


def test_new_keys_round_trip_and_default_to_the_old_behaviour(tmp_path):
    from ratatouille.sim.scenarios import dump_scenarios

    f = tmp_path / "new.yaml"
    f.write_text("sim: {crowd_noise: 0.8}\nreward: {too_close: -10.0}\nscenarios:\n"
                 "  - {name: a, path: {type: circle, diameter: 6.0, clockwise: true}, regular: 2, seeds: [5, 6],\n"
                 "     start_offset: [0.2, -0.1], walkers: [{start: [3, 1], goal: [-2, 0], via: [[1, 1]],"
                 " speed: 0.7, aggressive: true}]}\n"
                 "  - {name: b, path: {type: straight, length: 6}, static: 1, static_positions: [[3, 0.1]],"
                 " seeds: [7]}\n")
    a, b = load_scenarios(f)
    assert a.walkers == [{"start": [3.0, 1.0], "goal": [-2.0, 0.0], "via": [[1.0, 1.0]], "aggressive": True,
                          "speed": 0.7}]
    assert a.start_offset == [0.2, -0.1] and a.dynamic == 3 and b.walkers is None and b.start_offset is None
    out = dump_scenarios([a, b], tmp_path / "copy" / "again.yaml", name="again", header="a header\nof two lines")
    a2, b2 = load_scenarios(out)
    assert out.read_text().startswith("# a header\n# of two lines\n")
    assert a2.to_dict() == a.to_dict() and b2.to_dict() == b.to_dict()
    assert a2.sim == a.sim and a2.reward == a.reward
    w1, w2 = World(a, 5), World(a2, 5)
    assert np.array_equal(w1.pos, w2.pos) and np.array_equal(w1.pose, w2.pose)


def test_scenario_sets_join_files_and_cut_counts():
    from ratatouille.sim.scenarios import load_scenario_set

    both = load_scenario_set("validation, generated_validation:5")
    assert len(both) == len(load_scenarios("validation")) + 5
    assert [s.name for s in both[-5:]] == [s.name for s in load_scenarios("generated_validation")[:5]]
    with pytest.raises(ValueError, match="repeat"):
        load_scenario_set("validation,validation")
    with pytest.raises(ValueError, match=">= 1"):
        load_scenario_set("validation:0")
    with pytest.raises(ValueError):
        load_scenario_set(" , ")
