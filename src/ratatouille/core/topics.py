"""The stack's topics: one table for the nodes' defaults, the recorder, the player, extraction.

Every topic name of the stack is written here once, as a constant; nodes take their default
topic parameters from these, the recorder records :data:`TOPICS`, bag extraction and replay
look their inputs up here, and docs/ros.md lists the same table. ``qos`` names a profile of
``ratatouille_nodes.common``: ``sensor`` (best effort), ``reliable`` or ``latched`` (reliable,
transient local). The recorder subscribes to ``reliable`` topics reliably and to ``sensor``
topics best effort (compatible with both kinds of publisher).

Names without a leading slash (``joy``, ``platform/cmd_vel``) resolve in the node's namespace,
as a Clearpath robot's platform topics do.
"""

from __future__ import annotations

from dataclasses import dataclass

# Perception (Ouster driver topics as ouster-ros names them; ours under /ratatouille).
REFLEC_IMAGE = "/ouster/reflec_image"
RANGE_IMAGE = "/ouster/range_image"
OUSTER_METADATA = "/ouster/metadata"
DETECTIONS = "/ratatouille/detections"
TRACKS = "/ratatouille/tracks"
# Teach & Repeat (VT&R3): localised pose, taught path, its path-tracking command.
LOCALISED_POSE = "/vtr/odometry"
TAUGHT_PATH = "/vtr/loc_path"
MPC_COMMAND = "/vtr/command"
# The policy.
STATE = "/ratatouille/state"
POLICY_COMMAND = "/ratatouille/policy/cmd_vel"
POLICY_CHUNK = "/ratatouille/policy/action_chunk"
POLICY_SHIELD = "/ratatouille/policy/shield"
#: Every mode's chunk (ActionChunk with v, omega of K x H row-major, K probabilities, the executed mode).
POLICY_CANDIDATES = "/ratatouille/policy/candidates"
# Override mux and platform.
JOY = "joy"
ESTOP = "/ratatouille/estop"
PLATFORM_COMMAND = "platform/cmd_vel"
MUX_STATUS = "/ratatouille/mux/status"
WHEEL_ODOMETRY = "platform/odom"
# What to look at (visualization_msgs/MarkerArray, the markers node).
MARKERS_TRACKS = "/ratatouille/markers/tracks"
MARKERS_PATH = "/ratatouille/markers/path"
MARKERS_CHUNK = "/ratatouille/markers/chunk"
MARKERS_CANDIDATES = "/ratatouille/markers/candidates"
# Simulation only.
HUMANS_GT = "/ratatouille/humans_gt"
SIM_EPISODE = "/ratatouille/sim/episode"
CLOCK = "/clock"


@dataclass(frozen=True)
class TopicSpec:
    name: str
    msgtype: str          # rosbags / ROS 2 name, e.g. "geometry_msgs/msg/Twist"
    qos: str              # "sensor", "reliable" or "latched"
    what: str


#: What the recorder records by default.
TOPICS = (
    TopicSpec(DETECTIONS, "ratatouille_msgs/msg/PersonDetectionArray", "sensor", "person detections, sensor frame"),
    TopicSpec(TRACKS, "ratatouille_msgs/msg/TrackedHumanArray", "reliable", "tracks, world frame"),
    TopicSpec(LOCALISED_POSE, "nav_msgs/msg/Odometry", "sensor", "localised pose (T&R frame)"),
    TopicSpec(TAUGHT_PATH, "nav_msgs/msg/Path", "latched", "taught path"),
    TopicSpec(JOY, "sensor_msgs/msg/Joy", "sensor", "the expert's joystick"),
    TopicSpec(MPC_COMMAND, "geometry_msgs/msg/Twist", "reliable", "MPC command (autonomous source)"),
    TopicSpec(POLICY_COMMAND, "geometry_msgs/msg/TwistStamped", "reliable",
              "policy command (autonomous source when deployed)"),
    TopicSpec(ESTOP, "std_msgs/msg/Bool", "latched", "e-stop lock"),
    TopicSpec(PLATFORM_COMMAND, "geometry_msgs/msg/TwistStamped", "reliable", "mux output: executed command"),
    TopicSpec(MUX_STATUS, "ratatouille_msgs/msg/MuxStatus", "reliable", "mux status: source"),
    TopicSpec(WHEEL_ODOMETRY, "nav_msgs/msg/Odometry", "sensor", "wheel odometry (fake Jackal)"),
    TopicSpec(STATE, "ratatouille_msgs/msg/PolicyState", "reliable", "state node output"),
    TopicSpec(HUMANS_GT, "ratatouille_msgs/msg/TrackedHumanArray", "reliable", "ground-truth humans (simulation only)"),
)

#: Images, recorded only when asked (decimated): large.
IMAGE_TOPICS = (
    TopicSpec(REFLEC_IMAGE, "sensor_msgs/msg/Image", "sensor", "Ouster reflectivity image"),
    TopicSpec(RANGE_IMAGE, "sensor_msgs/msg/Image", "sensor", "Ouster range image"),
)

#: The override mux's inputs: what a bag replay plays back into the mux.
MUX_INPUTS = (JOY, MPC_COMMAND, POLICY_COMMAND, ESTOP)

BY_NAME = {t.name: t for t in TOPICS + IMAGE_TOPICS}

#: Bag roles: the topic each role of bag extraction (``ExtractConfig``'s ``ROLE_topic`` fields) and
#: bag replay is looked up by, in a bag of any recorder (``ratatouille.bags.names``: a leading
#: slash and a robot namespace are normalised; ``--topic ROLE=NAME`` names another topic).
BAG_ROLES = {
    "pose": LOCALISED_POSE,
    "tracks": TRACKS,
    "path": TAUGHT_PATH,
    "command": PLATFORM_COMMAND,
    "status": MUX_STATUS,
    "state": STATE,
    "joy": JOY,
    "mpc_command": MPC_COMMAND,
    "policy_command": POLICY_COMMAND,
    "estop": ESTOP,
    "odom": WHEEL_ODOMETRY,
}


def topic_spec(name: str, msgtype: str | None = None, qos: str | None = None) -> TopicSpec:
    """The spec of a known topic, or a new one when ``msgtype`` is given (ValueError otherwise)."""
    known = BY_NAME.get(name)
    if known is not None and msgtype in (None, known.msgtype):
        return TopicSpec(known.name, known.msgtype, qos or known.qos, known.what)
    if msgtype is None:
        raise ValueError(f"topic {name!r} is not in the recorder's table: give its type as NAME:TYPE")
    return TopicSpec(name, msgtype, qos or "reliable", "")
