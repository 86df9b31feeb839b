"""Under CI=true a skipped test fails the run (conftest.py); ``external_data`` tests run where the
data beside the repository is, and are deselected (never skipped) where it is not."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

PROBE = '''
import pytest

def test_needs_a_model():
    pytest.skip("the shipped model is not in models/")

@pytest.mark.external_data
def test_reads_data_beside_the_repository():
    assert True

def test_fine():
    pass
'''


def _run(tmp_path, ci, external=False):
    shutil.copyfile(Path(__file__).with_name("conftest.py"), tmp_path / "conftest.py")
    (tmp_path / "test_probe.py").write_text(PROBE)
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    if ci:
        env["CI"] = "true"
    (tmp_path / "shared").mkdir(exist_ok=True)
    env["RATATOUILLE_EXTERNAL_DATA"] = str(tmp_path / ("shared" if external else "absent"))
    out = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-W", "ignore",
                          "--rootdir", str(tmp_path), str(tmp_path)], capture_output=True, text=True, env=env,
                         cwd=tmp_path, timeout=120)
    return out.returncode, out.stdout.strip().splitlines()[-1]


def test_a_skip_fails_under_ci_and_absent_external_data_deselects(tmp_path):
    code, summary = _run(tmp_path, ci=True)
    assert code == 1 and "1 failed, 1 passed, 1 deselected" in summary, summary
    assert "skipped" not in summary


def test_external_data_tests_run_where_the_data_is(tmp_path):
    code, summary = _run(tmp_path, ci=True, external=True)
    assert code == 1 and summary.startswith("1 failed, 2 passed") and "deselected" not in summary, summary


def test_without_ci_skips_stay_skips(tmp_path):
    code, summary = _run(tmp_path, ci=False)
    assert code == 0 and "1 passed, 1 skipped, 1 deselected" in summary, summary
