"""A brief Ratatouille training on a small committed dataset beats an untrained network closed loop.

The dataset (test/data/demos_suite27_r1.npz) was written by this project's own
collector: ``ratatouille collect --driver mix --scenarios suite27 --repeats 1
--seed 7 --success-only`` (fresh seeds, never an evaluation seed).
"""

from pathlib import Path

import pytest

torch = pytest.importorskip("torch")

DATA = Path(__file__).parent / "data" / "demos_suite27_r1.npz"
# Nine evaluation episodes: every path type with one static human, 0 and 3 dynamic ones, plus
# three with two static humans; the suite's own seeds, disjoint from the dataset's.
EVAL = ("straight_s1_d0", "straight_s1_d3", "straight_s2_d0", "circle_cw_s1_d0", "circle_cw_s1_d3",
        "circle_cw_s2_d0", "circle_ccw_s1_d0", "circle_ccw_s1_d3", "circle_ccw_s2_d0")


@pytest.mark.slow
def test_brief_ratatouille_training_beats_an_untrained_network(tmp_path):
    from ratatouille.policy import RatatouillePolicy
    from ratatouille.policy.checkpoint import save_policy
    from ratatouille.learn.presets import make_config
    from ratatouille.sim.evaluate import evaluate
    from ratatouille.sim.scenarios import load_scenarios
    from ratatouille.learn.train import train

    torch.manual_seed(0)
    # The study's schedule cut to one perturbation period; "best" by validation loss keeps the
    # test free of closed-loop validation runs.
    cfg = make_config("ratatouille", "cpu_p960", steps=960, best_metric="val_loss", eval_every=240, seed=0)
    train(cfg, DATA, tmp_path / "run", progress=False)
    untrained = save_policy(tmp_path / "untrained.pt", RatatouillePolicy(cfg.policy, torch.Generator().manual_seed(0)))

    suite = {sc.name: sc for sc in load_scenarios("suite27")}
    chosen = [suite[n].with_seeds(suite[n].seeds[:1]) for n in EVAL]
    trained_sr = evaluate(str(tmp_path / "run" / "policy.pt"), chosen)["overall"]["success_rate"]
    untrained_sr = evaluate(str(untrained), chosen)["overall"]["success_rate"]
    assert trained_sr > untrained_sr, (trained_sr, untrained_sr)
    assert trained_sr >= 3 / 9, trained_sr
