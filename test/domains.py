"""ROS domain ids for one test run: a block leased for the run, not derived from a process id.

Two test runs on one machine (two checkouts, a rerun while another runs) must not hear each
other's nodes. Each run takes an exclusive ``flock`` on one of ten block files under the
temporary directory and keeps it until it exits (the kernel releases it even on a crash);
its tests then rotate through the block's ten ids. With ``ROS_DOMAIN_ID`` set by the caller,
the run stays inside that id's decade instead (``83`` -> 80..89), as a CI runner that hands
out ids expects.
"""

from __future__ import annotations

import fcntl
import itertools
import os
import tempfile
from pathlib import Path

BLOCK = 10
_LOCK_DIR = Path(tempfile.gettempdir()) / "ratatouille-test-domains"
_held = None                     # the open lock file: the lease lasts as long as this process
_block: list[int] | None = None
_counter = itertools.count()


def lease_block() -> list[int]:
    """This run's ids (leased once per process; the same list on every call)."""
    global _held, _block
    if _block is not None:
        return _block
    given = os.environ.get("ROS_DOMAIN_ID", "")
    if given.isdigit():
        decade = int(given) // BLOCK * BLOCK
        _block = [d for d in range(decade, decade + BLOCK) if d != 0]
        return _block
    _LOCK_DIR.mkdir(parents=True, exist_ok=True)
    for start in range(1, 101, BLOCK):
        f = open(_LOCK_DIR / f"block_{start:03d}.lock", "w")
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            f.close()
            continue
        f.write(str(os.getpid()))
        f.flush()
        _held, _block = f, list(range(start, start + BLOCK))
        return _block
    raise RuntimeError(f"all ten ROS domain blocks under {_LOCK_DIR} are leased by other test runs")


def unique_domain() -> int:
    """The next id of this run's block (consecutive tests get different ids)."""
    block = lease_block()
    return block[next(_counter) % len(block)]
