"""Offered QoS profiles in bags, as rosbag2 (Jazzy, metadata version 9) records and replays them.

``ros2 bag record`` stores, per topic, the QoS profiles its publishers offered (as the ROS graph
reports them: history ``unknown`` and depth 0, infinite durations as ``9223372036 s 854775807 ns``)
in ``metadata.yaml`` and in each MCAP channel's ``offered_qos_profiles``. ``ros2 bag play``
publishes a topic with the recorded reliability and durability when every recorded offer agrees
on both, and otherwise (or with no offer recorded) reliable + volatile, keep-last 10: so a bag
whose latched topics (taught path, e-stop) carry their transient-local offers is replayed latched,
and a late transient-local subscriber gets the message.

ROS-free: the recorder converts rclpy's profiles with :func:`offer`, the bag player turns the
recorded offers into its publishers' QoS with :func:`playback_qos`.
"""

from __future__ import annotations

from dataclasses import dataclass
from io import StringIO
from typing import Sequence

from rosbags.interfaces import Qos, QosDurability, QosHistory, QosLiveliness, QosReliability, QosTime
from rosbags.rosbag2.metadata import dump_qos_v9

#: ``RMW_DURATION_INFINITE`` (INT64_MAX nanoseconds), as the graph reports an unset duration.
INFINITE_NS = 2**63 - 1
#: rosbag2's default history depth for the topics it plays.
PLAY_DEPTH = 10


def _time(ns: int) -> QosTime:
    sec, nsec = divmod(int(ns), 10**9)
    return QosTime(sec, nsec)


def offer(history: int = 3, depth: int = 0, reliability: int = 1, durability: int = 2,
          deadline_ns: int = INFINITE_NS, lifespan_ns: int = INFINITE_NS, liveliness: int = 1,
          liveliness_lease_ns: int = INFINITE_NS, avoid_ros_namespace_conventions: bool = False) -> Qos:
    """One offered profile from rmw's enum values (rclpy's policy ``.value`` / ints) and durations.

    The defaults are what the graph reports for a reliable, volatile publisher.
    """
    return Qos(QosHistory(int(history)), int(depth), QosReliability(int(reliability)),
               QosDurability(int(durability)), _time(deadline_ns), _time(lifespan_ns),
               QosLiveliness(int(liveliness)), _time(liveliness_lease_ns), bool(avoid_ros_namespace_conventions))


#: The offers of the project's own publishers per profile name of the topic table
#: (``ratatouille.core.topics``), as the graph reports them.
TABLE_OFFERS = {
    "sensor": offer(reliability=QosReliability.BEST_EFFORT.value),
    "reliable": offer(),
    "latched": offer(durability=QosDurability.TRANSIENT_LOCAL.value),
}


def offers_yaml(offers: Sequence[Qos]) -> str:
    """The MCAP channel's ``offered_qos_profiles`` string (a YAML list, as rosbag2 writes it)."""
    if not offers:
        return ""
    from ruamel.yaml import YAML

    stream = StringIO()
    yaml = YAML(typ="safe")
    yaml.default_flow_style = False
    yaml.dump(dump_qos_v9(list(offers)), stream)
    return stream.getvalue().strip()


def offers_metadata(offers: Sequence[Qos]) -> list[dict]:
    """The ``offered_qos_profiles`` list of ``metadata.yaml`` (version 9)."""
    return [dict(d) for d in dump_qos_v9(list(offers))]


@dataclass(frozen=True)
class PlaybackQos:
    """What a player publishes a topic with: ``reliable`` / ``best_effort``, ``volatile`` /
    ``transient_local``, keep-last ``depth``."""

    reliability: str = "reliable"
    durability: str = "volatile"
    depth: int = PLAY_DEPTH

    @property
    def latched(self) -> bool:
        return self.durability == "transient_local"


def playback_qos(offers: Sequence[Qos]) -> PlaybackQos | None:
    """``ros2 bag play``'s publisher QoS for a topic recorded with ``offers``.

    None when nothing was recorded (the caller picks its fallback: rosbag2's is
    ``PlaybackQos()``). When the offers disagree on reliability or durability, rosbag2 warns and
    plays with its default, reliable + volatile.
    """
    if not offers:
        return None
    rel = {o.reliability for o in offers}
    dur = {o.durability for o in offers}
    if len(rel) != 1 or len(dur) != 1:
        return PlaybackQos()
    r, d = rel.pop(), dur.pop()
    return PlaybackQos(
        reliability="best_effort" if r == QosReliability.BEST_EFFORT else "reliable",
        durability="transient_local" if d == QosDurability.TRANSIENT_LOCAL else "volatile")
