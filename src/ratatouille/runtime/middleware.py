"""DDS environment shared by every process of the stack: loopback only, and a Fast DDS
profile whose shared-memory segment holds LiDAR images (see ``params/fastdds.xml``).

Set before ``rclpy.init`` creates the process's participant; a user's own
``FASTRTPS_DEFAULT_PROFILES_FILE`` is kept.
"""

from __future__ import annotations

import os
from typing import MutableMapping

from ratatouille import REPO_ROOT

FASTDDS_PROFILE = REPO_ROOT / "params" / "fastdds.xml"


def dds_environment(env: MutableMapping[str, str] | None = None) -> MutableMapping[str, str]:
    """Put the stack's DDS settings into ``env`` (default: this process's ``os.environ``).

    Both are defaults: a value already set is kept, so a node started with another discovery
    range sees it and refuses to start (``ratatouille_nodes.common.run_node``).
    """
    env = os.environ if env is None else env
    env.setdefault("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    if FASTDDS_PROFILE.exists():
        env.setdefault("FASTRTPS_DEFAULT_PROFILES_FILE", str(FASTDDS_PROFILE))
    return env
