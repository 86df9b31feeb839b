"""The studies' configuration files load, and every run in them could start.

A study runs for many hours across sittings; a run naming a preset, schedule, dataset or mix
threshold that does not exist would fail only when its turn comes. Each run's training config
and each dataset's driver are built here, as ``run_study.py`` builds them.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "experiments"))

# run_study points the expert-reference cache at the study's committed one; the other tests of
# this process must keep theirs, so the environment is put back.
_cache = os.environ.get("RATATOUILLE_CACHE")
import run_study  # noqa: E402
if _cache is None:
    os.environ.pop("RATATOUILLE_CACHE", None)
else:
    os.environ["RATATOUILLE_CACHE"] = _cache

from ratatouille.learn.presets import make_config  # noqa: E402
from ratatouille.sim.drivers import MixConfig  # noqa: E402


@pytest.mark.parametrize("name", ["v1", "v2"])
def test_every_run_of_the_study_has_a_training_config_and_a_dataset(name):
    study = run_study.load_study(run_study.study_path(name))
    for run in study["runs"]:
        cfg = make_config(run["preset"], run.get("schedule", study["schedule"]), seed=run["seed"])
        assert cfg.preset == run["preset"]
        spec = study["datasets"][run["data"]]
        if "subset_of" in spec:
            assert spec["subset_of"] in study["datasets"] and spec["samples"] > 0
        else:
            assert spec["driver"] in ("expert", "mix")
            MixConfig(**spec.get("mix", {}))          # the mix's thresholds, when it has its own


def test_a_study_with_a_run_on_an_unknown_dataset_is_refused(tmp_path):
    bad = tmp_path / "study.yaml"
    bad.write_text("datasets: {a: {driver: expert, scenarios: suite27, repeats: 1, seed: 0}}\n"
                   "schedule: cpu\nruns:\n  - {name: r, preset: ratatouille, data: b, seed: 0}\n")
    with pytest.raises(ValueError, match="unknown dataset 'b'"):
        run_study.load_study(bad)
