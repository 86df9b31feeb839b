"""The expert reference: bit-identical returns per machine, a cache keyed by what changes them."""

from __future__ import annotations

import json
import multiprocessing as mp
import os

import pytest

from ratatouille.sim import evaluate as ev
from ratatouille.sim.evaluate import expert_reference, reference_fingerprint, run_parallel
from ratatouille.sim.config import SimConfig
from ratatouille.sim.scenarios import Scenario

_SHORT = SimConfig(static_margin_start=1.5, static_margin_end=1.0)   # a 4 m path holds a static human
SCENES = [Scenario("line", {"type": "straight", "length": 4.0}, static=1, regular=1, aggressive=1, seeds=[7, 8],
                   sim=_SHORT),
          Scenario("ring", {"type": "circle", "diameter": 3.0}, regular=2, seeds=[9], sim=_SHORT)]


@pytest.fixture(scope="module")
def items():
    return [(sc, s) for sc in SCENES for s in sc.seeds]


@pytest.fixture(scope="module")
def first_run(items):
    res, _ = run_parallel("expert", items, workers=1)
    return [r.to_dict() for r in res]


def test_the_expert_gives_identical_episodes_twice_in_a_row(items, first_run):
    again, _ = run_parallel("expert", items, workers=1)
    assert [r.to_dict() for r in again] == first_run


def test_the_expert_gives_identical_episodes_with_two_workers(items, first_run):
    two, _ = run_parallel("expert", items, workers=2)
    assert [r.to_dict() for r in two] == first_run


def test_the_cache_is_used_under_its_own_fingerprint(items, first_run, tmp_path, monkeypatch):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path))
    ref = expert_reference(SCENES)
    assert list(ref.values()) == [e["reward"] for e in first_run]
    doc = json.loads((tmp_path / "expert_reference.json").read_text())
    assert [sec["fingerprint"] for sec in doc["caches"]] == [reference_fingerprint()]
    # Poison the cached returns: a fresh call under the same fingerprint must return them unchanged.
    doc["caches"][0]["returns"] = {k: 123.0 for k in doc["caches"][0]["returns"]}
    (tmp_path / "expert_reference.json").write_text(json.dumps(doc))
    assert set(expert_reference(SCENES).values()) == {123.0}


@pytest.mark.parametrize("stale, old_section_kept", [
    (lambda mp: mp.setattr(ev, "_cpu_model", lambda: "another CPU"), True),
    (lambda mp: mp.setattr(ev, "_cpu_features", lambda: "SSE SSE2"), True),   # same model name, other SIMD
    (lambda mp: mp.setattr(ev, "SIM_VERSION", "sim-0"), False),
    (lambda mp: mp.setattr(ev.np, "__version__", "0.0.1"), False),
])
def test_a_cache_made_elsewhere_is_rebuilt_not_trusted(items, first_run, tmp_path, monkeypatch, stale,
                                                       old_section_kept):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path))
    expert_reference(SCENES)
    path = tmp_path / "expert_reference.json"
    doc = json.loads(path.read_text())
    before = doc["caches"][0]["fingerprint"]
    doc["caches"][0]["returns"] = {k: 123.0 for k in doc["caches"][0]["returns"]}
    path.write_text(json.dumps(doc))
    stale(monkeypatch)
    assert list(expert_reference(SCENES).values()) == [e["reward"] for e in first_run]
    prints = [sec["fingerprint"] for sec in json.loads(path.read_text())["caches"]]
    # another machine's section stays (a study moving back finds it); other code's is dropped
    expected = [before, reference_fingerprint()] if old_section_kept else [reference_fingerprint()]
    assert sorted(prints, key=json.dumps) == sorted(expected, key=json.dumps)


def test_another_cpus_section_is_kept_and_other_codes_dropped(items, first_run, tmp_path, monkeypatch):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path))
    path = tmp_path / "expert_reference.json"
    here = reference_fingerprint()
    elsewhere = {**here, "cpu": "another CPU"}
    old_code = {**here, "code_sha256": "0" * 64}
    # The format before sections (one fingerprint, made on another CPU) reads as one section.
    # Its returns are poisoned under the scenes' real keys: they must never be read here.
    keys = [ev._episode_key(sc, seed) for sc, seed in items]
    path.write_text(json.dumps({"fingerprint": elsewhere, "returns": {"k": 1.0, **{k: 123.0 for k in keys}}}))
    assert list(expert_reference(SCENES).values()) == [e["reward"] for e in first_run]
    sections = {sec["fingerprint"]["cpu"]: sec for sec in json.loads(path.read_text())["caches"]}
    assert set(sections) == {here["cpu"], "another CPU"} and sections["another CPU"]["returns"]["k"] == 1.0
    # Returns made by other code are stale on every machine: the next write drops them.
    doc = json.loads(path.read_text())
    doc["caches"].append({"fingerprint": old_code, "returns": {"k": 2.0}})
    path.write_text(json.dumps(doc))
    ev.store_reference(items[:1], [type("R", (), {"reward": 5.0})()])
    prints = [sec["fingerprint"] for sec in json.loads(path.read_text())["caches"]]
    assert old_code not in prints and here in prints and elsewhere in prints


def test_the_old_flat_cache_format_is_stale(items, first_run, tmp_path, monkeypatch):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path))
    (tmp_path / "expert_reference.json").write_text(json.dumps({"abc": 1.0}))
    assert list(expert_reference(SCENES).values()) == [e["reward"] for e in first_run]


def test_the_fingerprint_names_code_libraries_and_cpu():
    fp = reference_fingerprint()
    assert {"sim_version", "code_sha256", "numpy", "pyrvo", "python", "cpu", "cpu_features", "machine"} <= set(fp)
    assert len(fp["code_sha256"]) == 64 and fp["cpu"] and fp["cpu_features"] not in ("", "unknown")


def _write_keys(cache: str, prefix: str, n: int) -> None:
    os.environ["RATATOUILLE_CACHE"] = cache
    for i in range(n):
        ev._write_cache({f"{prefix}{i}": float(i)})


def test_two_writers_at_once_lose_no_returns(tmp_path, monkeypatch):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path))
    ctx = mp.get_context("spawn")
    procs = [ctx.Process(target=_write_keys, args=(str(tmp_path), p, 40)) for p in ("a", "b")]
    for proc in procs:
        proc.start()
    for proc in procs:
        proc.join(60)
    assert [proc.exitcode for proc in procs] == [0, 0]
    assert set(ev._read_cache()) == {f"{p}{i}" for p in ("a", "b") for i in range(40)}


def _unfeatured_section(returns: dict) -> dict:
    """A section as written before fingerprints named the CPU's features."""
    return {"fingerprint": {k: v for k, v in reference_fingerprint().items() if k != "cpu_features"},
            "returns": returns}


def test_a_section_from_before_cpu_features_is_adopted_once_it_reproduces(items, first_run, tmp_path, monkeypatch):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path))
    path = tmp_path / "expert_reference.json"
    keys = [ev._episode_key(sc, seed) for sc, seed in items]
    true = dict(zip(keys, (e["reward"] for e in first_run)))
    simulated = []
    real_run = ev.run_parallel
    monkeypatch.setattr(ev, "run_parallel", lambda d, its, *a, **kw: (simulated.extend(its), real_run(d, its, *a, **kw))[1])
    path.write_text(json.dumps({"caches": [_unfeatured_section(true)]}))
    assert list(expert_reference(SCENES).values()) == list(true.values())
    assert len(simulated) == ev._ADOPTION_CHECKS < len(items)          # a check, not a rebuild
    prints = [sec["fingerprint"] for sec in json.loads(path.read_text())["caches"]]
    assert reference_fingerprint() in prints and ev._read_cache() == true


def test_a_section_from_before_cpu_features_that_does_not_reproduce_is_not_adopted(items, first_run, tmp_path,
                                                                                   monkeypatch):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path))
    keys = [ev._episode_key(sc, seed) for sc, seed in items]
    wrong = {k: e["reward"] + 1e-9 for k, e in zip(keys, first_run)}     # another CPU's last bits
    (tmp_path / "expert_reference.json").write_text(json.dumps({"caches": [_unfeatured_section(wrong)]}))
    assert list(expert_reference(SCENES).values()) == [e["reward"] for e in first_run]
    other_model = {**_unfeatured_section({k: e["reward"] for k, e in zip(keys, first_run)})}
    other_model["fingerprint"]["cpu"] = "another CPU"
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path / "b"))
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "expert_reference.json").write_text(json.dumps({"caches": [other_model]}))
    calls = []
    real_run = ev.run_parallel
    monkeypatch.setattr(ev, "run_parallel", lambda d, its, *a, **kw: (calls.append(len(its)), real_run(d, its, *a, **kw))[1])
    expert_reference(SCENES)
    assert calls == [len(items)]                    # another model name is never even checked
