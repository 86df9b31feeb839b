"""The safety shield in the simulator: the policy node's rule, episode by episode."""

from __future__ import annotations

import json

from ratatouille.core.shield import ShieldConfig
from ratatouille.sim.cli import main
from ratatouille.sim.config import SimConfig
from ratatouille.sim.drivers import PolicySpec
from ratatouille.sim.evaluate import run_episodes
from ratatouille.sim.scenarios import Scenario

MODEL = "models/ratatouille_cpu.pt"
SHORT = SimConfig(static_margin_start=1.5, static_margin_end=1.0)


def test_with_nobody_around_the_shielded_policy_drives_exactly_as_the_policy():
    empty = [Scenario("line", {"type": "straight", "length": 5.0}, seeds=[1], sim=SHORT),
             Scenario("ring", {"type": "circle", "diameter": 4.0, "clockwise": True}, seeds=[2], sim=SHORT)]
    items = [(sc, s) for sc in empty for s in sc.seeds]
    plain, _ = run_episodes(PolicySpec(MODEL), items)
    shielded, _ = run_episodes(PolicySpec(MODEL, shield=ShieldConfig()), items)
    for a, b in zip(plain, shielded):
        assert b.shield == {"kept": b.steps}
        da, db = a.to_dict(), b.to_dict()
        da.pop("shield"), db.pop("shield")
        assert da == db


def test_the_shield_acts_among_people_and_reports_what_it_did():
    # Eight episodes, not two: whether a policy comes near enough for the shield to act depends on
    # the episode (the policy shipped in stop 17 passes seeds 3-6 untouched; on 1, 2, 7 and 8 the
    # shield acts).
    crowd = [Scenario("crowd", {"type": "straight", "length": 6.0}, static=2, regular=3, aggressive=2,
                      seeds=list(range(1, 9)), sim=SHORT)]
    items = [(sc, s) for sc in crowd for s in sc.seeds]
    res, _ = run_episodes(PolicySpec(MODEL, shield=ShieldConfig()), items)
    total = sum(sum(r.shield.values()) for r in res)
    assert total == sum(r.steps for r in res)
    assert any(r.shield.get("kept", 0) < r.steps for r in res)     # it changed something among 7 people


def test_eval_cli_reports_the_shield(tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path / "cache"))
    f = tmp_path / "s.yaml"
    f.write_text("scenarios:\n  - {name: s, path: {type: straight, length: 5.0}, static: 1, regular: 2, seeds: [5]}\n"
                 "sim: {static_margin_start: 1.5, static_margin_end: 1.0}\n")
    out = tmp_path / "m.json"
    assert main(["eval", "--checkpoint", MODEL, "--scenarios", str(f), "--shield", "--shield-margin", "0.3",
                 "--no-reference", "--no-progress", "--json", str(out)]) == 0
    doc = json.loads(out.read_text())
    assert doc["shield"]["margin"] == 0.3 and "shield_intervention_rate" in doc
    assert "safety shield: changed the chunk" in capsys.readouterr().out
    assert main(["eval", "--driver", "mpc", "--scenarios", str(f), "--shield", "--no-reference"]) == 2
