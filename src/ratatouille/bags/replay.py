"""Bag replay without ROS: which messages to play and when, and how the replay compares.

The ``bag_player`` node (``ratatouille_nodes/bag_player.py``) plays what :func:`play_schedule`
returns; ``ratatouille replay`` (:mod:`ratatouille.stack.replay_run`) launches it with the stack
and compares the stack's outputs with the recorded ones using :func:`compare_commands` and
:func:`compare_odometry`. See docs/bags.md.

Timing. A bag stamps every message with the recorder's receipt time, not with the time the
stack's nodes received it: under load the recorder lags the mux by a clock step or more (the CI
bag: joystick messages recorded up to 45 ms after their header stamp at the 99th percentile).
With ``timing="stamp"`` a stamped message is played at its header stamp (when that lies within
``max_stamp_lead`` before its receipt), which in a simulated session is the publisher's own
clock time and so the closest estimate of when the stack saw it; unstamped messages (VT&R3's
``/vtr/command``) always play at receipt. ``timing="receipt"`` plays everything at receipt, as
``ros2 bag play``.

Comparison. The mux is a deterministic function of its inputs and its clock, so replayed
commands carry exactly the recorded values (float64 through CDR, the same arithmetic): the value
tolerance is a rounding guard only. What is not reproducible to the tick is *when* an input
reached the recorded mux, so a recorded command counts as matched when the replay commanded the
same value within ``window`` seconds of its stamp (and conversely). Outputs before
:func:`comparison_start` depend on inputs older than the bag and are not compared.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ratatouille.core import topics
from ratatouille.core.geometry import relative_poses
from ratatouille.core.messages import header_seconds, pose_of_odometry

from .extract import BagError, _scan, bag_topics, read_bag  # noqa: F401 - bag_topics: re-exported
from .names import Resolved, TopicNames, resolve

#: Inputs of an override_mux + fake_jackal replay; the autonomous source is whichever of the
#: two command topics the bag holds (VT&R3's MPC while collecting, the policy when deployed).
MUX_INPUTS = topics.MUX_INPUTS
#: Inputs of a tracker + state replay (outputs: tracks, states).
STATE_INPUTS = (topics.DETECTIONS, topics.LOCALISED_POSE, topics.TAUGHT_PATH, topics.PLATFORM_COMMAND)
#: Mux outputs and platform odometry: what a mux replay compares.
COMMAND_TOPIC, STATUS_TOPIC, ODOM_TOPIC = topics.PLATFORM_COMMAND, topics.MUX_STATUS, topics.WHEEL_ODOMETRY
#: Autonomous-source topic -> whether it is stamped (the mux's ``autonomous_stamped``).
AUTONOMOUS_TOPICS = {topics.MPC_COMMAND: False, topics.POLICY_COMMAND: True}
#: The roles a mux replay reads (:data:`ratatouille.core.topics.BAG_ROLES` names them), by role.
REPLAY_ROLES = {r: topics.BAG_ROLES[r] for r in ("joy", "mpc_command", "policy_command", "estop", "command",
                                                 "status", "odom")}


def resolve_replay_topics(bag, names: TopicNames = TopicNames(), required=("command",)) -> Resolved:
    """The bag's topic of each replay role; by default the executed command is required (raises
    BagError naming the missing role and the bag's topics)."""
    return resolve(bag, bag_topics(bag), REPLAY_ROLES, names, required=required)


@dataclass(frozen=True)
class BagMessage:
    """One recorded message: receipt time (s), topic, type, raw CDR and the decoded message."""

    time: float
    topic: str
    msgtype: str
    raw: bytes
    msg: object


def stamp_of(msg) -> float | None:
    """Header stamp in seconds, or None for an unstamped message (or a zero stamp)."""
    s = header_seconds(msg)
    return s if s is not None and s > 0 else None


def bag_offers(bag) -> dict[str, list]:
    """``{topic: offered QoS profiles}`` as the bag recorded them (``[]`` when it did not)."""
    from rosbags.rosbag2.metadata import parse_qos

    out: dict[str, list] = {}
    for f in _scan(bag).files:
        for c in f.channels.values():
            out.setdefault(c.topic, parse_qos(c.offered_qos_profiles) if c.offered_qos_profiles.strip() else [])
    return out


def read_messages(bag, topics, lost: list | None = None) -> list[BagMessage]:
    """Every message of ``topics`` in the bag, decoded with the project typestore, in bag order.

    ``topics``: names (matched with or without a leading slash, reported as asked), or a mapping
    ``{bag topic: name to report}`` (:meth:`ratatouille.bags.names.Resolved.rename`).
    A damaged bag gives the messages of its intact chunks; ``lost`` receives what was lost
    (:mod:`ratatouille.bags.mcap_scan`).

    Raises
    ------
    BagError
        Naming the bag and the problem: unreadable file, undecodable message.
    """
    msgs, scan = read_bag(bag, topics)
    if lost is not None:
        lost.extend(scan.report_lines())
    out = [BagMessage(t, topic, msgtype, bytes(raw), msg) for t, topic, msgtype, raw, msg in msgs]
    # The reader merges files and connections by time; keep that order, stable on ties.
    out.sort(key=lambda m: m.time)
    return out


def autonomous_source(topics: dict[str, tuple[str, int]], bag="bag") -> tuple[str, bool]:
    """The mux's autonomous topic for a recorded session: the command topic with messages.

    Raises
    ------
    BagError
        When the bag holds neither (nothing to replay into the mux) or both (ambiguous).
    """
    present = [t for t in AUTONOMOUS_TOPICS if topics.get(t, ("", 0))[1] > 0]
    if len(present) != 1:
        what = "neither" if not present else "both"
        raise BagError(f"{bag}: the bag has messages on {what} of the autonomous-source topics "
                       f"{', '.join(AUTONOMOUS_TOPICS)}: cannot tell which one the mux listened to")
    return present[0], AUTONOMOUS_TOPICS[present[0]]


def play_time(m: BagMessage, timing: str = "stamp", max_stamp_lead: float = 0.2) -> float:
    """When the player publishes ``m``: its receipt time, or its header stamp (see module doc)."""
    if timing == "receipt":
        return m.time
    if timing != "stamp":
        raise ValueError(f"timing must be 'stamp' or 'receipt', got {timing!r}")
    s = stamp_of(m.msg)
    # A stamp far before receipt (a latched path re-sent, another clock) is not a receipt estimate.
    return s if s is not None and m.time - max_stamp_lead <= s <= m.time else m.time


@dataclass
class ClockStep:
    """One /clock value and the messages to publish once the nodes have it."""

    time: float
    messages: list = field(default_factory=list)


def play_schedule(messages, step: float = 0.01, timing: str = "stamp", start: float | None = None,
                  end: float | None = None, lead_in: float = 0.0) -> list[ClockStep]:
    """The player's clock values: every ``step`` s plus every message's play time.

    Parameters
    ----------
    messages : list of BagMessage
        The inputs to play.
    step : float
        Clock grid (s); the nodes' timers fire on it (the simulator's clock ran at 10 ms).
    timing : str
        ``"stamp"`` or ``"receipt"`` (:func:`play_time`).
    start, end : float, optional
        Only messages played in [start, end] (default: all).
    lead_in : float
        Seconds of clock before the first message, so timers and the platform settle.

    Returns
    -------
    list of ClockStep
        Increasing times; messages keep bag order within a step. Times are rounded to 1 ns,
        the resolution of a ROS time.
    """
    if not step > 0:
        raise ValueError(f"clock step must be > 0, got {step}")
    timed = sorted(((round(play_time(m, timing), 9), i, m) for i, m in enumerate(messages)),
                   key=lambda x: (x[0], x[1]))
    timed = [x for x in timed if (start is None or x[0] >= start) and (end is None or x[0] <= end)]
    if not timed:
        return []
    t0, t1 = timed[0][0], timed[-1][0]
    first = max(step, math.floor((t0 - lead_in) / step + 1e-9) * step)     # ROS time 0 means "no clock"
    grid = [round(first + k * step, 9) for k in range(int(math.floor((t1 - first) / step + 1e-9)) + 2)]
    steps = {t: ClockStep(t) for t in grid}
    for t, _, m in timed:
        steps.setdefault(t, ClockStep(t)).messages.append(m)
    return [steps[t] for t in sorted(steps)]


def comparison_start(messages, inputs, timeout: float = 0.5) -> float:
    """First time from which the mux's output depends only on inputs the bag holds.

    An output at ``T`` depends on the last message of each source within ``timeout`` before
    ``T``; once ``T`` is ``timeout`` past the first message of every input present, nothing
    older than the bag can matter (latched inputs are recorded whenever they were sent).
    """
    firsts = [min(m.time for m in messages if m.topic == t) for t in inputs
              if any(m.topic == t for m in messages)]
    if not firsts:
        raise ValueError("no input messages: nothing to compare")
    return max(firsts) + timeout


# ---------------------------------------------------------------- commands
def commands_of(messages, topic: str = COMMAND_TOPIC) -> np.ndarray:
    """``(stamp, v, omega)`` rows of a command topic, in arrival order (receipt time if unstamped)."""
    rows = []
    for m in messages:
        if m.topic != topic:
            continue
        tw = m.msg.twist if hasattr(m.msg, "twist") else m.msg
        s = stamp_of(m.msg)
        rows.append((m.time if s is None else s, float(tw.linear.x), float(tw.angular.z)))
    return np.asarray(rows, dtype=np.float64).reshape(-1, 3)


@dataclass
class CommandComparison:
    """How a replay's commands compare with the recorded ones (see :func:`compare_commands`)."""

    count: int                 # recorded commands compared (held at least min_duration)
    replayed: int              # replayed commands compared
    matched: int               # recorded commands the replay gave within the window
    replay_matched: int        # replayed commands the recording has within the window
    same_stamp: int            # recorded commands equal to the replay's command in force at their stamp
    max_dv: float              # over recorded commands: the closest replayed value within the window
    max_domega: float
    window: float
    t_from: float
    t_to: float

    @property
    def matched_share(self) -> float:
        return self.matched / self.count if self.count else 0.0

    @property
    def ok(self) -> bool:
        return self.count > 0 and self.matched == self.count and self.replay_matched == self.replayed


def _closest(ref: np.ndarray, rows: np.ndarray, window: float, tol: float) -> tuple[np.ndarray, np.ndarray]:
    """Per row of ``ref``: (|dv|, |domega|) of the closest-valued row of ``rows`` within the window,
    and whether one is within ``tol`` in both."""
    t = rows[:, 0]
    d = np.full((len(ref), 2), np.inf)
    ok = np.zeros(len(ref), dtype=bool)
    for k, (s, v, w) in enumerate(ref):
        lo, hi = np.searchsorted(t, s - window - 1e-9), np.searchsorted(t, s + window + 1e-9, side="right")
        if hi <= lo:
            continue
        diff = np.abs(rows[lo:hi, 1:] - (v, w))
        j = int(np.argmin(diff.max(axis=1)))
        d[k] = diff[j]
        ok[k] = bool(diff[j].max() <= tol)
    return d, ok


def held_commands(rows: np.ndarray, min_duration: float = 0.0) -> np.ndarray:
    """The commands that stayed in force at least ``min_duration`` s, in stamp order.

    Rows in publication order (the recorder receives one publisher's messages in order). With
    ``min_duration`` 0 this is the last command of each stamp: one superseded at its own clock
    instant lasted no time. Which of two inputs at (nearly) the same instant the mux takes first
    is its executor's choice, in the session and in the replay alike, and the loser's command
    lasts until the winner's is processed, a clock step (10 ms) or so under load. Compared over
    commands held for one platform step (20 ms at the fake Jackal's 50 Hz), those transients
    drop out, and nothing that moves the robot for more than one step does (the odometry
    comparison sees that).
    """
    rows = np.asarray(rows, np.float64).reshape(-1, 3)
    order = np.argsort(rows[:, 0], kind="stable")
    rows = rows[order]
    stamps = np.round(rows[:, 0], 9)
    keep = np.ones(len(rows), dtype=bool)
    keep[:-1] = stamps[1:] - stamps[:-1] >= max(min_duration, 1e-9) - 1e-9
    return rows[keep]


def recorder_lag(messages, t_from: float = -math.inf) -> float:
    """Longest receipt-minus-stamp of the bag's stamped messages after ``t_from``, s.

    The recorder's receipt is the only time a bag gives an unstamped input (``/vtr/command``),
    so this bounds how far from the mux's receipt the bag may place one.
    """
    lags = [m.time - s for m in messages if m.time >= t_from and (s := stamp_of(m.msg)) is not None
            and s <= m.time]
    return max(lags, default=0.0)


def compare_commands(recorded: np.ndarray, replayed: np.ndarray, t_from: float, t_to: float | None = None,
                     window: float = 0.05, tol: float = 1e-9, min_duration: float = 0.02) -> CommandComparison:
    """Compare command rows ``(stamp, v, omega)`` of the recording and the replay in [t_from, t_to].

    Both sides are first reduced to the commands held at least ``min_duration``
    (:func:`held_commands`). A recorded command is
    *matched* when the replay commanded the same (v, omega), within ``tol``, at a stamp within
    ``window`` of its own; a replayed command likewise against the recording, so that a replay
    which adds commands the session never gave fails too. ``same_stamp`` counts recorded
    commands equal to the replay's command in force at their stamp (no window needed).
    """
    recorded, replayed = held_commands(recorded, min_duration), held_commands(replayed, min_duration)
    recorded = recorded[np.argsort(recorded[:, 0], kind="stable")]
    replayed = replayed[np.argsort(replayed[:, 0], kind="stable")]
    if t_to is None:
        t_to = float(recorded[-1, 0]) if len(recorded) else t_from
    # The replay ends with the bag: compare the recording only where the replay could answer.
    if len(replayed):
        t_to = min(t_to, float(replayed[-1, 0]))
    rec = recorded[(recorded[:, 0] >= t_from) & (recorded[:, 0] <= t_to)]
    rep = replayed[(replayed[:, 0] >= t_from) & (replayed[:, 0] <= t_to)]
    d, ok = _closest(rec, replayed, window, tol) if len(replayed) else (np.full((len(rec), 2), np.inf),
                                                                       np.zeros(len(rec), bool))
    _, back = _closest(rep, recorded, window, tol) if len(recorded) else (None, np.zeros(len(rep), bool))
    same = 0
    if len(replayed) and len(rec):
        j = np.searchsorted(replayed[:, 0], rec[:, 0] + 1e-9, side="right") - 1
        have = j >= 0
        in_force = replayed[np.maximum(j, 0), 1:]
        same = int(np.sum(have & (np.abs(in_force - rec[:, 1:]).max(axis=1) <= tol)))
    finite = np.isfinite(d)
    return CommandComparison(
        count=len(rec), replayed=len(rep), matched=int(ok.sum()), replay_matched=int(back.sum()),
        same_stamp=int(same),
        max_dv=float(d[:, 0].max()) if len(rec) and finite[:, 0].all() else (math.inf if len(rec) else 0.0),
        max_domega=float(d[:, 1].max()) if len(rec) and finite[:, 1].all() else (math.inf if len(rec) else 0.0),
        window=window, t_from=t_from, t_to=t_to)


# ---------------------------------------------------------------- odometry
def poses_of(messages, topic: str = ODOM_TOPIC) -> np.ndarray:
    """``(stamp, x, y, yaw)`` rows of an odometry topic, sorted by stamp."""
    rows = []
    for m in messages:
        if m.topic == topic:
            s = stamp_of(m.msg)
            rows.append((m.time if s is None else s, *pose_of_odometry(m.msg)))
    rows = np.asarray(rows, dtype=np.float64).reshape(-1, 4)
    return rows[np.argsort(rows[:, 0], kind="stable")]


def _interp_pose(rows: np.ndarray, t: np.ndarray) -> np.ndarray:
    yaw = np.unwrap(rows[:, 3])
    return np.stack([np.interp(t, rows[:, 0], rows[:, 1]), np.interp(t, rows[:, 0], rows[:, 2]),
                     np.interp(t, rows[:, 0], yaw)], axis=1)


@dataclass
class OdometryComparison:
    """The replayed platform's motion beside the recorded one, both from their pose at ``t_from``."""

    count: int                     # recorded odometry messages compared
    distance: float                # recorded path length over the window, m
    max_position_error: float      # m
    final_position_error: float    # m
    max_yaw_error: float           # rad
    max_segment_error: float       # m: worst difference of the motion over any ``segment`` s
    segment: float
    t_from: float
    t_to: float


def compare_odometry(recorded: np.ndarray, replayed: np.ndarray, t_from: float,
                     t_to: float | None = None, segment: float = 1.0) -> OdometryComparison:
    """Compare odometry rows ``(stamp, x, y, yaw)`` as motion since ``t_from``, and per segment.

    Both trajectories are expressed relative to their own pose at ``t_from`` (interpolated), so
    the odometry frames' origins and the replayed platform's start-up do not count; the
    replayed pose is interpolated at every recorded stamp in [t_from, t_to]. A heading
    difference grows into position along the path, so the whole-run error measures drift;
    ``max_segment_error`` compares the motion over every ``segment`` seconds (each recorded
    stamp against the pose ``segment`` earlier, in that pose's frame), which does not accumulate.
    """
    recorded, replayed = np.asarray(recorded, np.float64), np.asarray(replayed, np.float64)
    if len(recorded) < 2 or len(replayed) < 2:
        raise ValueError("need at least two recorded and two replayed odometry messages")
    t_to = min(float(recorded[-1, 0]) if t_to is None else t_to, float(replayed[-1, 0]))
    t_from = max(t_from, float(replayed[0, 0]), float(recorded[0, 0]))
    sel = recorded[(recorded[:, 0] >= t_from) & (recorded[:, 0] <= t_to)]
    if len(sel) < 2:
        raise ValueError(f"fewer than two recorded odometry messages in [{t_from:.2f}, {t_to:.2f}] s")
    a = relative_poses(_interp_pose(recorded, sel[:, 0]), _interp_pose(recorded, np.array([t_from]))[0])
    b = relative_poses(_interp_pose(replayed, sel[:, 0]), _interp_pose(replayed, np.array([t_from]))[0])
    err = np.hypot(a[:, 0] - b[:, 0], a[:, 1] - b[:, 1])
    dyaw = np.abs((a[:, 2] - b[:, 2] + math.pi) % (2 * math.pi) - math.pi)
    seg = 0.0
    later = sel[sel[:, 0] >= t_from + segment, 0]
    if len(later):
        ra, rb = _interp_pose(recorded, later), _interp_pose(replayed, later)
        oa, ob = _interp_pose(recorded, later - segment), _interp_pose(replayed, later - segment)
        da = np.stack([relative_poses(ra[i:i + 1], oa[i])[0] for i in range(len(later))])
        db = np.stack([relative_poses(rb[i:i + 1], ob[i])[0] for i in range(len(later))])
        seg = float(np.hypot(da[:, 0] - db[:, 0], da[:, 1] - db[:, 1]).max())
    return OdometryComparison(count=len(sel), distance=float(np.hypot(*np.diff(sel[:, 1:3], axis=0).T).sum()),
                              max_position_error=float(err.max()), final_position_error=float(err[-1]),
                              max_yaw_error=float(dyaw.max()), max_segment_error=seg, segment=segment,
                              t_from=t_from, t_to=t_to)
