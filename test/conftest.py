import os
import sys
import threading
from pathlib import Path

import pytest
import torch
import tqdm

from ratatouille.perception.real_data import external_data_dir

# tqdm's default class lock includes a multiprocessing lock, a semaphore shared by every process
# forked after it exists. Mutation testing forks one process per mutant from one server: a mutant
# killed at its time limit while drawing a progress bar left that semaphore held, and every later
# mutant that drew a bar hung on it until its own limit (scripts/mutation.py's train run). Tests
# draw bars in one process only, so a per-process thread lock is all they need.
tqdm.tqdm.set_lock(threading.RLock())

sys.path.insert(0, str(Path(__file__).parent))  # test helpers (synthetic.py)


@pytest.fixture(autouse=True)
def _seed_everything():
    torch.manual_seed(0)
    # One torch thread for every test, whatever an earlier test's code set (a command run
    # in-process may set its own count): two OpenMP threads on a loaded 2-core machine wait for
    # each other at every op, and the rest of the run crawls.
    torch.set_num_threads(1)
    yield


# Under CI=true a skip is a failure: a missing ROS install, model or bag must not leave the run
# green with fewer tests. Tests marked ``external_data`` read data kept beside the repository
# (``../shared``, or RATATOUILLE_EXTERNAL_DATA), which a clone alone does not have: where it is
# absent they are deselected at collection, said in the run's header and counted in its summary
# as "deselected", never skipped.
CI = os.environ.get("CI", "").strip().lower() in ("1", "true", "yes")
EXTERNAL_DATA = external_data_dir()


def pytest_report_header(config):
    state = "present" if EXTERNAL_DATA.is_dir() else "absent: tests marked external_data are deselected"
    return f"external data {EXTERNAL_DATA}: {state}"


def pytest_collection_modifyitems(config, items):
    if EXTERNAL_DATA.is_dir():
        return
    external = [item for item in items if "external_data" in item.keywords]
    if external:
        config.hook.pytest_deselected(items=external)
        items[:] = [item for item in items if "external_data" not in item.keywords]


def _skip_reason(report) -> str:
    longrepr = report.longrepr
    return longrepr[2] if isinstance(longrepr, tuple) and len(longrepr) == 3 else str(longrepr)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if CI and report.skipped and not hasattr(report, "wasxfail"):
        report.outcome = "failed"
        report.longrepr = f"skipped under CI=true, which counts as a failure: {_skip_reason(report)}"


@pytest.hookimpl(hookwrapper=True)
def pytest_make_collect_report(collector):
    outcome = yield
    report = outcome.get_result()
    if CI and report.skipped:
        report.outcome = "failed"
        report.longrepr = f"module skipped under CI=true, which counts as a failure: {_skip_reason(report)}"
