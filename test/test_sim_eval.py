"""Evaluation: workers, learned policies (batched, NaN-safe), the CLI, collect, the closed-loop score."""

import json

import numpy as np
import pytest
import torch

from ratatouille.learn.dataset import DemoDataset
from ratatouille.sim.cli import main
from ratatouille.sim.evaluate import closed_loop_score, run_episodes, run_parallel
from ratatouille.sim.scenarios import Scenario, load_scenarios

SMALL = """scenarios:
  - {name: line, path: {type: straight, length: 4.0}, static: 1, regular: 1, aggressive: 1, seeds: [1, 2]}
  - {name: cw, path: {type: circle, diameter: 3.0, clockwise: true}, seeds: [3]}
  - {name: ccw, path: {type: circle, diameter: 3.0}, seeds: [4]}
sim: {static_margin_start: 1.5, static_margin_end: 1.0}
"""


@pytest.fixture
def small(tmp_path):
    f = tmp_path / "small.yaml"
    f.write_text(SMALL)
    return f


class ConstantPolicy:
    """A stand-in with the policy API: a fixed chunk for every state (counts its batch sizes)."""

    def __init__(self, action, horizon=3):
        self.action, self.horizon, self.batches = action, horizon, []

    def predict_action_chunk(self, batch):
        self.batches.append(batch.batch_size)
        return torch.tensor(self.action, dtype=torch.float32).expand(batch.batch_size, self.horizon, 2).clone()


def test_workers_do_not_change_results(small):
    items = [(sc, s) for sc in load_scenarios(small) for s in sc.seeds]
    one, _ = run_parallel("mpc", items, workers=1)
    two, _ = run_parallel("mpc", items, workers=2)
    assert [r.to_dict() for r in one] == [r.to_dict() for r in two]


def test_policy_is_batched_across_episodes(small):
    items = [(sc, s) for sc in load_scenarios(small) for s in sc.seeds]
    pol = ConstantPolicy([0.5, 0.0])
    res, _ = run_episodes(pol, items)
    assert pol.batches[0] == len(items)  # one network call for all running episodes
    assert len(pol.batches) == max(r.steps for r in res)


def test_nan_actions_stop_the_robot_safely(small):
    items = [(load_scenarios(small)[1], 3)]
    res, _ = run_episodes(ConstantPolicy([float("nan"), 0.0]), items)
    assert res[0].outcome == "stuck" and res[0].invalid_actions == res[0].steps and res[0].distance == 0.0


def test_fresh_learned_policy_runs():
    from ratatouille.policy import PolicyConfig, RatatouillePolicy

    policy = RatatouillePolicy(PolicyConfig(), generator=torch.Generator().manual_seed(0))
    sc = Scenario("p", {"type": "straight", "length": 4.0}, regular=2, seeds=[1, 2])
    res, logs = run_episodes(policy, [(sc, 1), (sc, 2)], keep_logs={0})
    assert all(r.steps > 0 and r.invalid_actions == 0 for r in res)
    assert logs[0]["log"].chunks[0].shape == (policy.config.horizon, 2)


def test_eval_cli_writes_json_and_plots(small, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path / "cache"))
    out = tmp_path / "m.json"
    rc = main(["eval", "--driver", "mpc", "--scenarios", str(small), "--workers", "2", "--json", str(out),
               "--plots", str(tmp_path / "plots"), "--png", "0", "--gif", "2", "--no-progress"])
    assert rc == 0
    doc = json.loads(out.read_text())
    for k in ("success_rate", "collisions_per_meter", "navigation_time", "reward", "normalized_reward"):
        assert k in doc and k in doc["per_scenario"]["line"]
    assert doc["per_scenario"]["cw"]["success_rate"] == 1.0  # no humans: the tracker succeeds
    assert doc["normalized_reward"] is not None  # against the (cached) expert reference
    assert (tmp_path / "cache" / "expert_reference.json").exists()
    for name in ("success_by_scenario.png", "episode_000.png", "episode_002.gif"):
        assert (tmp_path / "plots" / name).stat().st_size > 1000
    assert "overall" in capsys.readouterr().out


def test_eval_cli_rejects_bad_input(small, tmp_path, capsys):
    assert main(["eval", "--scenarios", str(small)]) == 2
    assert main(["eval", "--checkpoint", str(tmp_path / "none.pt"), "--scenarios", str(small)]) == 2
    bad = tmp_path / "bad.yaml"
    bad.write_text("scenarios: [")
    assert main(["eval", "--driver", "mpc", "--scenarios", str(bad)]) == 2
    assert "not valid YAML" in capsys.readouterr().err


def test_collect_writes_a_dataset(small, tmp_path, capsys):
    out = tmp_path / "d.npz"
    assert main(["collect", "--driver", "mix", "--scenarios", str(small), "--repeats", "1", "--no-cw",
                 "--out", str(out), "--no-progress"]) == 0
    stats = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert stats["scenarios"] == 2 and stats["episodes"] == 2  # the clockwise circle is dropped
    data = DemoDataset.load(out)
    assert len(data) == stats["samples"] > 0
    share = float((data.source == 1).float().mean())
    assert share == pytest.approx(stats["expert_share"])
    assert set(torch.unique(data.source).tolist()) <= {0, 1}
    # Targets are the executed actions, within the limits.
    a = data.actions[data.action_mask]
    assert torch.all(a[:, 0] >= 0) and torch.all(a[:, 0] <= 1) and torch.all(a[:, 1].abs() <= 1)


def test_collect_cli_expert_margin(small, tmp_path, capsys):
    """``--expert-margin`` collects with the expert alone or inside the mix; a negative margin is
    refused with a message (exit status 2), never silently ignored."""
    out = tmp_path / "d.npz"
    args = ["collect", "--scenarios", str(small), "--repeats", "1", "--no-cw", "--out", str(out), "--no-progress"]
    assert main([*args, "--driver", "expert", "--expert-margin", "0.12"]) == 0
    stats = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert stats["expert_share"] == 1.0 and stats["samples"] == len(DemoDataset.load(out)) > 0
    # In the mix the margin reaches the expert: the shards record it, and the actions differ.
    assert main([*args, "--driver", "mix"]) == 0
    frozen_mix = DemoDataset.load(out).actions.clone()
    capsys.readouterr()
    assert main([*args, "--driver", "mix", "--expert-margin", "0.12", "--shards", str(tmp_path / "s")]) == 0
    stats = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert 0.0 < stats["expert_share"] <= 1.0 and stats["samples"] == len(DemoDataset.load(out)) > 0
    records = [json.loads(f.read_text()) for f in sorted((tmp_path / "s").glob("shard_*.json"))]
    assert records and all(r["collector"].endswith("with expert(margin0=0.12)") for r in records)
    roomy_mix = DemoDataset.load(out).actions
    assert roomy_mix.shape != frozen_mix.shape or not torch.equal(roomy_mix, frozen_mix)
    assert main([*args, "--driver", "mix", "--expert-margin", "nan"]) == 2
    assert "finite number of metres" in capsys.readouterr().err
    assert main([*args, "--driver", "expert", "--expert-margin", "-0.1"]) == 2
    assert "finite number of metres" in capsys.readouterr().err
    # Without --driver the margin is refused, not quietly put into the default driver (the mix).
    assert main([*args, "--expert-margin", "0.12"]) == 2
    assert "--expert-margin needs --driver" in capsys.readouterr().err


def test_closed_loop_score_keys(small):
    scs = load_scenarios(small)
    ref = {f"{sc.name}|{s}": 10.0 for sc in scs for s in sc.seeds}
    m = closed_loop_score(ConstantPolicy([0.6, 0.0]), scs, episodes_per_scenario=1, reference=ref)
    for k in ("success_rate", "collisions_per_meter", "navigation_time", "reward", "normalized_reward"):
        assert k in m
    assert m["episodes"] == 3 and np.isfinite(m["normalized_reward"])


def test_eval_cli_reports_intervals(small, tmp_path, capsys, monkeypatch):
    monkeypatch.setenv("RATATOUILLE_CACHE", str(tmp_path / "cache"))
    ref = {f"{sc.name}|{s}": 10.0 for sc in load_scenarios(small) for s in sc.seeds}
    monkeypatch.setattr("ratatouille.sim.evaluate.expert_reference", lambda *a, **k: ref)
    out = tmp_path / "m.json"
    assert main(["eval", "--driver", "mpc", "--scenarios", str(small), "--json", str(out), "--no-progress"]) == 0
    text = capsys.readouterr().out
    assert "bootstrap interval" in text and "[" in text.splitlines()[-2]
    doc = json.loads(out.read_text())
    assert doc["ci_method"] == {"kind": "percentile bootstrap over episodes", "level": 0.95, "resamples": 2000,
                                "seed": 0}
    for k in ("success_rate", "collisions_per_meter", "navigation_time", "reward", "normalized_reward"):
        assert doc["ci"][k]["mean"] == doc[k]
        assert set(doc["ci"][k]) == {"mean", "low", "high"}
        assert "ci" in doc["per_group"]["straight"] and doc["per_scenario"]["line"]["ci"][k]["mean"] == \
            doc["per_scenario"]["line"][k]
    assert all(e["expert_reward"] == 10.0 for e in doc["episodes"])
    assert "execution" not in doc  # drivers have no chunk execution


def test_eval_cli_execution_modes(small, tmp_path, capsys):
    from ratatouille.policy import PolicyConfig, RatatouillePolicy, save_policy

    ckpt = save_policy(tmp_path / "p.pt", RatatouillePolicy(PolicyConfig(), generator=torch.Generator().manual_seed(0)))
    docs = {}
    for mode in ("receding", "ensemble"):
        out = tmp_path / f"{mode}.json"
        extra = ["--ensemble-m", "0.0"] if mode == "ensemble" else []
        # (a learned policy's last bits depend on its batch, so the receding run uses one worker like
        # the by-hand run below; the ensemble run goes through the worker pool: the spec pickles)
        workers = "1" if mode == "receding" else "2"
        assert main(["eval", "--checkpoint", str(ckpt), "--scenarios", str(small), "--no-reference", "--json",
                     str(out), "--execution", mode, *extra, "--no-progress", "--workers", workers]) == 0
        docs[mode] = json.loads(out.read_text())
    assert docs["receding"]["execution"] == {"mode": "receding", "ensemble_m": 0.1}
    assert docs["ensemble"]["execution"] == {"mode": "ensemble", "ensemble_m": 0.0}
    # Receding through the executor is the plain first action of each chunk.
    items = [(sc, s) for sc in load_scenarios(small) for s in sc.seeds]
    plain, _ = run_episodes(str(ckpt), items)
    assert [r.to_dict() for r in plain] == [{k: v for k, v in e.items() if k != "expert_reward"}
                                            for e in docs["receding"]["episodes"]]
    capsys.readouterr()
    assert main(["eval", "--driver", "mpc", "--scenarios", str(small), "--execution", "ensemble"]) == 2
    assert "--checkpoint runs only" in capsys.readouterr().err
    assert main(["eval", "--checkpoint", str(ckpt), "--scenarios", str(small), "--execution", "ensemble",
                 "--ensemble-m", "-1", "--no-reference"]) == 2
