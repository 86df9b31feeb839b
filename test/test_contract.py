"""The state contract beside a policy checkpoint: written on save, checked against the bytes."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from ratatouille.core.contract import (ContractError, contract_path, read_contract, state_mismatches,
                                       write_contract)
from ratatouille.core.state import CONTROL_PERIOD, StateConfig
from ratatouille.policy import PolicyConfig, RatatouillePolicy, save_policy


def _save(path, **state):
    config = PolicyConfig(state=StateConfig(**state))
    return save_policy(path, RatatouillePolicy(config))


def test_save_policy_writes_the_contract_it_was_trained_with(tmp_path):
    ckpt = _save(tmp_path / "p.pt", dt=0.5, history_steps=6, path_spacing=0.3)
    assert contract_path(ckpt) == tmp_path / "p.state.json"
    c = read_contract(ckpt)
    assert c.state == StateConfig(dt=0.5, history_steps=6, path_spacing=0.3)
    assert (c.v_max, c.omega_max) == (PolicyConfig().v_max, PolicyConfig().omega_max)


def test_a_replaced_checkpoint_makes_its_old_contract_stale(tmp_path):
    ckpt = _save(tmp_path / "p.pt")
    doc = contract_path(ckpt).read_text()
    _save(tmp_path / "p.pt", history_steps=4)          # new weights, new contract
    contract_path(ckpt).write_text(doc)                  # ... but someone put back the old contract
    with pytest.raises(ContractError, match="SHA-256 differs"):
        read_contract(ckpt)


@pytest.mark.parametrize("damage, message", [
    (lambda p: p.unlink(), "is missing"),
    (lambda p: p.write_text("{not json"), "not readable JSON"),
    (lambda p: p.write_text(json.dumps({"format": "other", "version": 1})), "not a version-1 state contract"),
    (lambda p: p.write_text(p.read_text().replace('"dt"', '"period"')), "'state' must map"),
])
def test_bad_contract_files_are_refused_by_name(tmp_path, damage, message):
    ckpt = _save(tmp_path / "p.pt")
    damage(contract_path(ckpt))
    with pytest.raises(ContractError, match=message):
        read_contract(ckpt)


def test_mismatches_name_every_differing_field():
    a = StateConfig()
    b = replace(a, dt=2 * CONTROL_PERIOD, history_steps=4)
    assert state_mismatches(a, a) == []
    assert state_mismatches(a, b) == [("history_steps", 10, 4), ("dt", CONTROL_PERIOD, 2 * CONTROL_PERIOD)]


def test_write_contract_is_a_pure_function_of_the_checkpoint(tmp_path):
    f = tmp_path / "x.pt"
    f.write_bytes(b"weights")
    write_contract(f, StateConfig(), 1.0, 1.0)
    first = contract_path(f).read_text()
    write_contract(f, StateConfig(), 1.0, 1.0)
    assert contract_path(f).read_text() == first


def test_shipped_models_carry_valid_contracts():
    from pathlib import Path
    models = Path(__file__).resolve().parents[1] / "models"
    for ckpt in sorted(models.glob("*.pt")):
        assert read_contract(ckpt).state == StateConfig(), ckpt.name


def test_every_period_default_is_the_one_control_period():
    from ratatouille.core.chunk_execution import ChunkExecutionConfig
    from ratatouille.core.state_assembly import AssemblerConfig
    from ratatouille.sim.config import SimConfig
    assert (StateConfig().dt == SimConfig().dt == ChunkExecutionConfig().dt == AssemblerConfig().state.dt
            == CONTROL_PERIOD)


def test_the_simulator_builds_states_at_the_state_period(tmp_path):
    """A state config with twice the simulator step samples every second step; others are refused."""
    import numpy as np
    from ratatouille.sim.scenarios import load_scenarios
    from ratatouille.sim.world import World

    sc = load_scenarios("suite27")[0]
    w = World(sc, sc.seeds[0])
    for k in range(12):
        w.step(np.array([0.5, 0.1 * (k % 3)]))
    same = w.state(StateConfig())
    double = w.state(StateConfig(dt=2 * w.cfg.dt, history_steps=5))
    # The newest positions agree; the doubled state's previous row is the same-period state's
    # row from two steps back.
    assert np.allclose(double.robot_history[double.robot_len - 1], 0.0)
    np.testing.assert_allclose(double.robot_history[double.robot_len - 2], same.robot_history[same.robot_len - 3],
                               atol=1e-6)
    with pytest.raises(ValueError, match="not a multiple of the simulator step"):
        w.state(StateConfig(dt=1.5 * w.cfg.dt))
