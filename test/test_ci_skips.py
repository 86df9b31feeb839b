"""Under CI=true a skipped test fails the run (conftest.py); ``external_data`` tests may skip."""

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
    pytest.skip("no real scans beside the repository")

def test_fine():
    pass
'''


def _run(tmp_path, ci):
    shutil.copyfile(Path(__file__).with_name("conftest.py"), tmp_path / "conftest.py")
    (tmp_path / "test_probe.py").write_text(PROBE)
    env = {k: v for k, v in os.environ.items() if k != "CI"}
    if ci:
        env["CI"] = "true"
    out = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-W", "ignore",
                          "--rootdir", str(tmp_path), str(tmp_path)], capture_output=True, text=True, env=env,
                         cwd=tmp_path, timeout=120)
    return out.returncode, out.stdout.strip().splitlines()[-1]


def test_a_skip_fails_under_ci_and_only_external_data_may_skip(tmp_path):
    code, summary = _run(tmp_path, ci=True)
    assert code == 1 and "1 failed, 1 passed, 1 skipped" in summary, summary


def test_without_ci_skips_stay_skips(tmp_path):
    code, summary = _run(tmp_path, ci=False)
    assert code == 0 and "1 passed, 2 skipped" in summary, summary
