"""The rosbags typestore of the project: ROS 2 Jazzy's messages plus ``msg_defs/``.

rosbags serialises and embeds message definitions from a typestore; the custom
``ratatouille_msgs`` are registered from their ``.msg`` text, read from the repository's
``msg_defs/`` (the same files rosidl builds), so a bag carries exactly their definitions.
"""

from __future__ import annotations

from functools import lru_cache

from rosbags.typesys import Stores, get_types_from_msg, get_typestore

from ratatouille import REPO_ROOT

MSG_DIR = REPO_ROOT / "msg_defs" / "ratatouille_msgs" / "msg"
PACKAGE = "ratatouille_msgs"


@lru_cache(maxsize=1)
def typestore():
    """Jazzy's standard types plus every ``ratatouille_msgs/msg/*`` of ``msg_defs/``.

    Raises
    ------
    FileNotFoundError
        When ``msg_defs/`` is missing (an installed package without the repository).
    """
    files = sorted(MSG_DIR.glob("*.msg"))
    if not files:
        raise FileNotFoundError(f"no message definitions in {MSG_DIR}")
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for f in files:
        types.update(get_types_from_msg(f.read_text(), f"{PACKAGE}/msg/{f.stem}"))
    store.register(types)
    return store


def msgdef_and_hash(msgtype: str) -> tuple[str, str]:
    """The embedded definition text (ros2msg, with dependencies) and RIHS01 hash of a type."""
    store = typestore()
    text, _ = store.generate_msgdef(msgtype, ros_version=2)
    return text, store.hash_rihs01(msgtype)
