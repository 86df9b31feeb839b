"""Test runs lease disjoint ROS domain blocks (no ROS needed)."""

import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).parent
LEASE = ("import sys, time; sys.path.insert(0, %r); import domains; "
         "print(domains.lease_block()[0], domains.unique_domain(), domains.unique_domain(), flush=True); "
         "sys.stdin.readline()") % str(HERE)


def _start(env):
    return subprocess.Popen([sys.executable, "-c", LEASE], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            text=True, env=env)


def test_two_runs_at_once_get_disjoint_blocks_and_ids_rotate():
    env = {k: v for k, v in os.environ.items() if k != "ROS_DOMAIN_ID"}
    a = _start(env)
    first_a = a.stdout.readline().split()
    b = _start(env)                       # starts while a still holds its lease
    first_b = b.stdout.readline().split()
    for p in (a, b):
        p.communicate("\n", timeout=30)
    start_a, start_b = int(first_a[0]), int(first_b[0])
    assert start_a != start_b and abs(start_a - start_b) >= 10
    assert [int(x) for x in first_a[1:]] == [start_a, start_a + 1]
    assert all(1 <= int(x) <= 100 for x in first_a + first_b)


def test_a_given_domain_id_keeps_the_run_in_its_decade():
    out = subprocess.run([sys.executable, "-c", LEASE], input="\n", capture_output=True, text=True,
                         env={**os.environ, "ROS_DOMAIN_ID": "83"}, timeout=30).stdout.split()
    assert out == ["80", "80", "81"]
