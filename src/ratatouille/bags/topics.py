"""What the recorder records and the player plays: topic, type, QoS kind, role.

One table, so the recorder's subscriptions, the player's publishers, extraction and the docs
agree. ``qos`` names a profile of ``ratatouille_nodes.common``: ``sensor`` (best effort),
``reliable`` or ``latched`` (reliable, transient local). The recorder subscribes to
``reliable`` topics reliably and to ``sensor`` topics best effort (compatible with both kinds
of publisher). Names are the stack's defaults (docs/ros.md).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TopicSpec:
    name: str
    msgtype: str          # rosbags / ROS 2 name, e.g. "geometry_msgs/msg/Twist"
    qos: str              # "sensor", "reliable" or "latched"
    what: str


TOPICS = (
    TopicSpec("/ratatouille/detections", "ratatouille_msgs/msg/PersonDetectionArray", "sensor",
              "person detections, sensor frame"),
    TopicSpec("/ratatouille/tracks", "ratatouille_msgs/msg/TrackedHumanArray", "reliable", "tracks, world frame"),
    TopicSpec("/vtr/odometry", "nav_msgs/msg/Odometry", "sensor", "localised pose (T&R frame)"),
    TopicSpec("/vtr/loc_path", "nav_msgs/msg/Path", "latched", "taught path"),
    TopicSpec("joy", "sensor_msgs/msg/Joy", "sensor", "the expert's joystick"),
    TopicSpec("/vtr/command", "geometry_msgs/msg/Twist", "reliable", "MPC command (autonomous source)"),
    TopicSpec("/ratatouille/policy/cmd_vel", "geometry_msgs/msg/TwistStamped", "reliable",
              "policy command (autonomous source when deployed)"),
    TopicSpec("/ratatouille/estop", "std_msgs/msg/Bool", "latched", "e-stop lock"),
    TopicSpec("platform/cmd_vel", "geometry_msgs/msg/TwistStamped", "reliable", "mux output: executed command"),
    TopicSpec("/ratatouille/mux/status", "ratatouille_msgs/msg/MuxStatus", "reliable", "mux status: source"),
    TopicSpec("platform/odom", "nav_msgs/msg/Odometry", "sensor", "wheel odometry (fake Jackal)"),
    TopicSpec("/ratatouille/state", "ratatouille_msgs/msg/PolicyState", "reliable", "state node output"),
    TopicSpec("/ratatouille/humans_gt", "ratatouille_msgs/msg/TrackedHumanArray", "reliable",
              "ground-truth humans (simulation only)"),
)

#: Images, recorded only when asked (decimated): large.
IMAGE_TOPICS = (
    TopicSpec("/ouster/reflec_image", "sensor_msgs/msg/Image", "sensor", "Ouster reflectivity image"),
    TopicSpec("/ouster/range_image", "sensor_msgs/msg/Image", "sensor", "Ouster range image"),
)

BY_NAME = {t.name: t for t in TOPICS + IMAGE_TOPICS}


def topic_spec(name: str, msgtype: str | None = None, qos: str | None = None) -> TopicSpec:
    """The spec of a known topic, or a new one when ``msgtype`` is given (ValueError otherwise)."""
    known = BY_NAME.get(name)
    if known is not None and msgtype in (None, known.msgtype):
        return TopicSpec(known.name, known.msgtype, qos or known.qos, known.what)
    if msgtype is None:
        raise ValueError(f"topic {name!r} is not in the recorder's table: give its type as NAME:TYPE")
    return TopicSpec(name, msgtype, qos or "reliable", "")
