"""The scenario files: the 27-scenario suite, validation seeds, the schema's error messages."""

from collections import Counter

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
