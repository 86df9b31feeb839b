"""Bags -> the demonstration dataset: the policy state rebuilt every 0.25 s, the executed chunk.

:func:`extract_bag` replays a bag's inputs through :class:`ratatouille.core.state_assembly.StateAssembler`
-- exactly what the state node runs, so the states come from the one builder,
:func:`ratatouille.core.state.build_state` -- and pairs each state with the executed command.

Rules (docs/bags.md):

* Inputs are taken in bag-time order (receipt time): localised pose and tracks timed by their
  header stamps, executed commands (mux output) by receipt, the taught path on arrival, as the
  state node does. A pose or tracks message whose header stamp is older than the previous one
  (out of order) is dropped and counted.
* Tracks are predicted to each tick with their velocities exactly as the state node does
  (``assembler.predict_tracks_to_tick``, on by default: the same ``StateAssembler`` code, fed
  through the same :func:`ratatouille.core.messages.tracks_of_msg`), so the states of a bag
  recorded with the state node's default equal the ones it published, and training states hold
  the humans at the tick as deployed ones do. A bag whose state node ran without prediction
  (every bag recorded before it existed) is reproduced with it off (``ratatouille extract
  --no-predict-tracks``).
* Ticks: when the bag holds the state node's output, its stamps are the ticks (the node's
  timer), with the ticks it skipped (inputs stale) filled in at the same period and extended
  before the first and after the last state; otherwise every ``dt`` from the first pose.
* Ties: a message received within ``tie_window`` of a tick may have reached the state node
  before or after the tick. By default it counts as before. When the bag holds the node's own
  state for that tick and the default differs from it, the other arrival orders of those few
  messages are tried and the one the node saw is kept (counted as ``disambiguated``): the
  rebuilt states then equal the published ones, built here from the recorded inputs.
* Action of the state at tick t: the executed command in force at the next tick (what the
  next state records as the last executed command), labelled by the mux status published with
  it: ``joystick`` -> expert (1), ``autonomous`` -> MPC (0). ``none`` or the e-stop is no
  sample.
* Leading samples of an episode whose robot history shows no motion (a parked robot, the
  simulator's warm-up) are dropped.
* Episodes split where a tick yields no state, no fresh executed command or no source, at a
  new taught path, and at gaps (more than 1.5 ``dt`` between ticks); episodes shorter than
  ``min_episode_samples`` are dropped.

Topics are found by role (:mod:`ratatouille.bags.names`): the ``ROLE_topic`` fields of
:class:`ExtractConfig` are the roles' names, matched in bags of any recorder (leading slash, robot
namespace, per-role overrides). A bag without pose, tracks, path, executed command or mux status
is an error naming the missing roles and the topics it has.
"""

from __future__ import annotations

import copy
import itertools
import math
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Iterable, Mapping

import numpy as np

from ratatouille.core.messages import (header_seconds, policy_state_from_msg, pose_of_odometry, stamp_seconds,
                                       tracks_of_msg, twist_values)
from ratatouille.core import topics
from ratatouille.core.paths import PathPolyline
from ratatouille.core.sources import SOURCE_EXPERT, SOURCE_MPC
from ratatouille.core.state import PolicyState
from ratatouille.core.state_assembly import AssemblerConfig, StateAssembler
from .names import BagError, Resolved, TopicNames, absolute, resolve
from .types import typestore


@dataclass(frozen=True)
class ExtractConfig:
    assembler: AssemblerConfig = AssemblerConfig()
    pose_topic: str = topics.LOCALISED_POSE
    tracks_topic: str = topics.TRACKS
    path_topic: str = topics.TAUGHT_PATH
    command_topic: str = topics.PLATFORM_COMMAND
    status_topic: str = topics.MUX_STATUS
    state_topic: str = topics.STATE
    world_frame: str = "world"
    tie_window: float = 0.02
    min_episode_samples: int = 4
    use_recorded_ticks: bool = True

    def roles(self) -> dict:
        """Role -> topic name: the ``ROLE_topic`` fields."""
        return {f.name[:-len("_topic")]: getattr(self, f.name) for f in fields(self) if f.name.endswith("_topic")}

    def required_roles(self) -> tuple:
        """The roles a bag must have messages on (tracks only when the assembler requires them)."""
        return ("pose", "path", "command", "status") + (("tracks",) if self.assembler.require_tracks else ())

    def with_topics(self, resolved: Resolved) -> "ExtractConfig":
        """This configuration reading the bag's own names for the roles it found."""
        return replace(self, **{f"{role}_topic": name for role, name in resolved.topics.items() if name})


@dataclass
class Episode:
    states: list
    actions: np.ndarray
    sources: np.ndarray
    times: np.ndarray


@dataclass
class BagExtraction:
    bag: str
    episodes: list = field(default_factory=list)
    duration: float = 0.0
    ticks: int = 0
    states: int = 0
    recorded_states: int = 0        # the state node's states the bag determines (compared)
    unverifiable_states: int = 0    # its earlier states, built from messages before the bag
    matched_states: int = 0
    disambiguated: int = 0
    out_of_order: int = 0
    skipped: dict = field(default_factory=dict)
    damage: list = field(default_factory=list)   # what the bag lost (bad chunks, truncation)
    error: str = ""

    @property
    def samples(self) -> int:
        return sum(len(e.states) for e in self.episodes)

    @property
    def expert_samples(self) -> int:
        return int(sum(int(np.sum(e.sources == SOURCE_EXPERT)) for e in self.episodes))


# ---------------------------------------------------------------- reading
def _same(x, y) -> bool:
    x, y = np.asarray(x, np.float32), np.asarray(y, np.float32)
    return x.shape == y.shape and np.array_equal(x, y)


def agreement(a: PolicyState | None, b: PolicyState) -> int:
    """How many of the state's four parts (path, robot, commands, humans) are equal (float32)."""
    if a is None:
        return 0
    return (int(_same(a.path, b.path))
            + int(a.robot_len == b.robot_len and _same(a.robot_history, b.robot_history))
            + int(a.command_len == b.command_len and _same(a.command_history, b.command_history))
            + int(np.array_equal(a.human_len, b.human_len) and _same(a.humans, b.humans)))


def states_equal(a: PolicyState | None, b: PolicyState) -> bool:
    """Equal as the state message carries them (float32)."""
    return agreement(a, b) == 4


def _scan(bag, want=None, sink=None):
    """:func:`ratatouille.bags.mcap_scan.scan_bag`, its failures as :class:`BagError` naming the bag.

    A bag none of whose chunks is intact is an error naming what was lost; a partly damaged one
    is read (every intact chunk) and its losses are in the returned scan's ``report_lines()``.
    """
    from .mcap_scan import ScanError, scan_bag

    try:
        scan = scan_bag(Path(bag), want, sink)
    except ScanError as exc:
        raise BagError(f"{bag}: cannot read the bag: {exc}") from exc
    except OSError as exc:
        raise BagError(f"{bag}: cannot read the bag: {type(exc).__name__}: {exc}") from exc
    if not any(c.usable for c in scan.chunks):
        lost = "; ".join(scan.report_lines()) or "no chunks"
        raise BagError(f"{bag}: cannot read the bag: no intact chunk ({lost})")
    return scan


def bag_topics(bag) -> dict[str, tuple[str, int]]:
    """``{topic: (msgtype, message count)}`` of a bag's intact chunks, names as stored (raises
    :class:`BagError`)."""
    counts: dict[str, int] = {}
    types: dict[str, str] = {}

    def count(c, t, raw):
        counts[c.topic] = counts.get(c.topic, 0) + 1

    scan = _scan(bag, sink=count)
    for f in scan.files:
        for c in f.channels.values():
            types.setdefault(c.topic, c.msgtype)
    return {t: (types[t], counts.get(t, 0)) for t in types}


def read_bag(bag, topics: Iterable[str] | Mapping[str, str]):
    """``([(bag_time_s, topic, msgtype, raw, msg), ...] in bag order, BagScan)``; see
    :func:`decoded_messages`."""
    store = typestore()
    as_name = ({absolute(k): v for k, v in topics.items()} if isinstance(topics, Mapping)
               else {absolute(t): t for t in topics})
    raw_msgs = []
    scan = _scan(bag, want=lambda c: absolute(c.topic) in as_name,
                 sink=lambda c, t, raw: raw_msgs.append((t, c, raw)))
    raw_msgs.sort(key=lambda m: m[0])         # bag (log time) order across chunks and files, stable
    out = []
    for t, conn, raw in raw_msgs:
        try:
            msg = store.deserialize_cdr(raw, conn.msgtype)
        except Exception as exc:  # noqa: BLE001 - any decoding failure is this bag's error
            raise BagError(f"{bag}: message on {conn.topic} at {t * 1e-9:.3f} s does not decode as "
                           f"{conn.msgtype} ({type(exc).__name__}: {exc})") from exc
        out.append((t * 1e-9, as_name[absolute(conn.topic)], conn.msgtype, raw, msg))
    return out, scan


def decoded_messages(bag, topics: Iterable[str] | Mapping[str, str]):
    """Yield ``(bag_time_s, topic, msgtype, raw, msg)`` for ``topics`` in bag order.

    ``topics`` names the wanted topics, matched with or without a leading slash and reported
    under the name asked for; a mapping ``{bag topic: name}`` reports each under its value.
    Read chunk by chunk (:mod:`ratatouille.bags.mcap_scan`): chunks failing their CRC and the
    part of a truncated file after its last intact chunk are skipped. Every failure (no intact
    chunk, undecodable message) is a :class:`BagError` naming the bag.
    """
    yield from read_bag(bag, topics)[0]


def read_inputs(bag: Path, cfg: ExtractConfig, lost: list | None = None) -> dict:
    """Decode the topics extraction needs: ``{topic: [(bag_time_s, msg), ...]}`` in bag order.
    ``lost`` receives the scan's report of damaged or missing parts."""
    wanted = {cfg.pose_topic, cfg.tracks_topic, cfg.path_topic, cfg.command_topic, cfg.status_topic,
              cfg.state_topic}
    out: dict = {t: [] for t in wanted}
    msgs, scan = read_bag(bag, wanted)
    for t, topic, _, _, msg in msgs:
        out[topic].append((t, msg))
    if lost is not None:
        lost.extend(scan.report_lines())
    return out


# ---------------------------------------------------------------- events
def _events(data: dict, cfg: ExtractConfig, result: BagExtraction) -> list:
    """Input events ``(bag_time, kind, payload)`` sorted by bag time (stable)."""
    ev = []
    for t, m in data[cfg.path_topic]:
        if m.header.frame_id and m.header.frame_id != cfg.world_frame:
            result.skipped["path_frame"] = result.skipped.get("path_frame", 0) + 1
            continue
        pts = np.array([[p.pose.position.x, p.pose.position.y] for p in m.poses], dtype=np.float64)
        ev.append((t, 0, "path", pts.reshape(-1, 2)))
    for topic, kind in ((cfg.pose_topic, "pose"), (cfg.tracks_topic, "tracks")):
        last = -math.inf
        for t, m in data[topic]:
            if m.header.frame_id and m.header.frame_id != cfg.world_frame:
                result.skipped[f"{kind}_frame"] = result.skipped.get(f"{kind}_frame", 0) + 1
                continue
            s = stamp_seconds(m.header.stamp) or t
            if s < last:
                result.out_of_order += 1
                continue
            last = s
            if kind == "pose":
                ev.append((t, 1, kind, (s, tuple(pose_of_odometry(m)))))
            else:
                ev.append((t, 1, kind, (s, *tracks_of_msg(m))))     # positions, velocities
    for i, (t, m) in enumerate(data[cfg.command_topic]):
        stamp = header_seconds(m)
        ev.append((t, 1, "command", (t, *twist_values(m), t if stamp is None else stamp)))
    ev.sort(key=lambda e: (e[0], e[1]))
    return ev


class _Replay:
    """The state node's view: the assembler, plus which command and path it last received."""

    def __init__(self, cfg: AssemblerConfig):
        self.asm = StateAssembler(cfg)
        self.cmd = None            # (receipt, v, omega, header stamp) of the last executed command
        self.path_id = 0

    def clone(self) -> "_Replay":
        """A copy for trying an arrival order; the taught path is immutable and shared."""
        path = self.asm._path
        return copy.deepcopy(self, memo={} if path is None else {id(path): path})

    def apply(self, kind: str, payload) -> None:
        asm = self.asm
        try:
            if kind == "path":
                self.path_id += 1
                try:
                    asm.set_path(PathPolyline(payload))
                except ValueError:
                    asm.set_path(None)
            elif kind == "pose":
                asm.update_pose(payload[0], payload[1])
            elif kind == "tracks":                 # (stamp, positions[, velocities])
                asm.update_tracks(*payload)
            elif kind == "command":
                asm.update_command(payload[0], payload[1], payload[2])
                self.cmd = payload
        except ValueError:
            pass                   # non-finite input: the node logs and ignores it too


def _ticks(data: dict, events: list, cfg: ExtractConfig) -> tuple[np.ndarray, dict]:
    """Tick times and ``{tick index: recorded state}``."""
    dt = cfg.assembler.state.dt
    first_t = next((e[0] for e in events if e[2] == "pose"), None)
    if first_t is None:
        return np.zeros(0), {}
    last_t = events[-1][0]
    recorded = sorted((stamp_seconds(m.header.stamp), m) for _, m in data[cfg.state_topic]) if cfg.use_recorded_ticks else []
    if not recorded:
        n = int(math.floor((last_t - first_t) / dt)) + 1
        return first_t + dt * np.arange(n), {}
    stamps = [s for s, _ in recorded]
    ticks = []
    t = stamps[0]
    while t - dt >= first_t - dt:          # the node ticked before its first state, too
        t -= dt
        ticks.insert(0, t)
    for a, b in zip(stamps, stamps[1:] + [None]):
        ticks.append(a)
        if b is None:
            break
        k = int(round((b - a) / dt))
        for j in range(1, k):               # skipped ticks: the timer runs at a fixed period
            ticks.append(a + (b - a) * j / k)
    t = stamps[-1]
    while t + dt <= last_t:
        t += dt
        ticks.append(t)
    ticks = np.asarray(ticks)
    index = {round(s, 6): m for s, m in recorded}
    rec = {i: index[round(float(t), 6)] for i, t in enumerate(ticks) if round(float(t), 6) in index}
    return ticks, rec


# ---------------------------------------------------------------- extraction
def resolve_topics(bag, cfg: ExtractConfig = ExtractConfig(), names: TopicNames = TopicNames()) -> Resolved:
    """The bag's topic of each extraction role (raises :class:`BagError` naming the missing ones)."""
    return resolve(bag, bag_topics(bag), cfg.roles(), names, cfg.required_roles())


def extract_bag(bag, cfg: ExtractConfig = ExtractConfig(), names: TopicNames = TopicNames()) -> BagExtraction:
    """Rebuild states and executed actions of one bag (raises :class:`BagError`).

    ``names`` says how the bag names the roles (:mod:`ratatouille.bags.names`; by default the
    namespace is found from the bag).
    """
    bag = Path(bag)
    result = BagExtraction(str(bag))
    cfg = cfg.with_topics(resolve_topics(bag, cfg, names))
    data = read_inputs(bag, cfg, result.damage)
    events = _events(data, cfg, result)
    if not events:
        raise BagError(f"{bag}: no localised pose, tracks, path or executed command in the bag "
                       f"(topics {cfg.pose_topic}, {cfg.tracks_topic}, {cfg.path_topic}, {cfg.command_topic})")
    result.duration = events[-1][0] - events[0][0]
    ticks, recorded = _ticks(data, events, cfg)
    status = {}
    for _, m in data[cfg.status_topic]:
        status[round(stamp_seconds(m.header.stamp), 6)] = m
    node = _Replay(cfg.assembler)
    verifiable_from = _verifiable_from(data, cfg)
    w = cfg.tie_window
    i = 0                                   # next event
    built: list = []                        # per tick: (state or None, fresh command or None, path id)
    for k, t in enumerate(ticks):
        while i < len(events) and events[i][0] <= t - w:
            node.apply(events[i][2], events[i][3])
            i += 1
        j = i
        while j < len(events) and events[j][0] <= t + w:
            j += 1
        amb = events[i:j]                   # may have reached the node before or after the tick
        rec = recorded.get(k)
        node, state, before = _tick(node, amb, t, rec)
        if rec is not None and t < verifiable_from:
            result.unverifiable_states += 1
        elif rec is not None:
            result.recorded_states += 1
            if state is not None and states_equal(state, policy_state_from_msg(rec)):
                result.matched_states += 1
                result.disambiguated += before != [e for e in amb if e[0] < t - 1e-6]
        cmd = node.cmd
        fresh = cmd if cmd is not None and t - cmd[0] <= cfg.assembler.command_timeout else None
        built.append((state, fresh, node.path_id))
        for e in amb:                       # the rest arrive right after the tick
            if not any(e is b for b in before):
                node.apply(e[2], e[3])
        i = j
    result.ticks = len(ticks)
    result.states = sum(b[0] is not None for b in built)
    result.episodes = _episodes(ticks, built, status, cfg)
    return result


def _verifiable_from(data: dict, cfg: ExtractConfig) -> float:
    """First tick whose state the bag fully determines.

    A state at t holds ``history_steps`` ticks of history, each from inputs up to a timeout
    older: a state whose history reaches before the bag's first message of an input (the
    recorder joined after the state node) was built from messages the bag lacks.
    """
    a = cfg.assembler
    firsts = [msgs[0][0] for topic, msgs in data.items()
              if msgs and topic in (cfg.pose_topic, cfg.tracks_topic, cfg.command_topic, cfg.path_topic)]
    if not firsts:
        return math.inf
    reach = (a.state.history_steps - 1) * a.state.dt + max(a.pose_timeout, a.tracks_timeout, a.command_timeout)
    return max(firsts) + reach


def _tick(node: _Replay, amb: list, t: float, rec) -> tuple[_Replay, PolicyState | None, list]:
    """Assemble tick ``t``; with a recorded state, find which ambiguous arrivals the node saw.

    Returns the replay after the tick, the state (or None) and the messages taken as arrived
    before the tick.
    """
    default = [e for e in amb if e[0] < t - 1e-6]     # received at the tick's clock value: after it
    if rec is None or not amb:
        for e in default:
            node.apply(e[2], e[3])
        return node, node.asm.assemble(t).state, default
    target = policy_state_from_msg(rec)
    kinds = sorted({e[2] for e in amb})
    per = {kd: [e for e in amb if e[2] == kd] for kd in kinds}
    base = [sum(1 for e in default if e[2] == kd) for kd in kinds]
    # Per kind, how many of its ambiguous messages (in order) arrived before the tick; the
    # default first, then the nearest alternatives.
    options = sorted(itertools.product(*[range(len(per[kd]) + 1) for kd in kinds]),
                     key=lambda c: sum(abs(x - y) for x, y in zip(c, base)))
    best, best_score = None, -1
    for counts in options[:64]:
        chosen = {id(e) for kd, c in zip(kinds, counts) for e in per[kd][:c]}
        before = [e for e in amb if id(e) in chosen]
        trial = node.clone()
        for e in before:
            trial.apply(e[2], e[3])
        state = trial.asm.assemble(t).state
        score = agreement(state, target)
        if score == 4:
            return trial, state, before
        if score > best_score:          # the closest (most parts equal) order, default first
            best, best_score = (trial, state, before), score
    return best


def _episodes(ticks: np.ndarray, built: list, status: dict, cfg: ExtractConfig) -> list:
    """Cut the ticks into episodes of (state, executed action, source)."""
    dt = cfg.assembler.state.dt
    episodes, cur = [], []

    def close():
        # A bag starts with the robot parked (a simulator warm-up, a robot waiting): leading
        # samples whose whole robot history lies within 1 mm of its current pose are no demonstration.
        while cur and np.abs(cur[0][0].robot_history[:cur[0][0].robot_len]).max(initial=0.0) < 1e-3:
            cur.pop(0)
        if len(cur) >= cfg.min_episode_samples:
            episodes.append(Episode(states=[c[0] for c in cur], actions=np.array([c[1] for c in cur]),
                                    sources=np.array([c[2] for c in cur], dtype=np.uint8),
                                    times=np.array([c[3] for c in cur])))
        cur.clear()

    for k in range(len(ticks) - 1):
        state, _, path_id = built[k]
        _, nxt_cmd, nxt_path = built[k + 1]
        src = None
        if nxt_cmd is not None:
            st = status.get(round(nxt_cmd[3], 6))
            if st is not None and not st.estop:
                src = {"joystick": SOURCE_EXPERT, "autonomous": SOURCE_MPC}.get(st.active_source)
        ok = (state is not None and src is not None and nxt_path == path_id
              and ticks[k + 1] - ticks[k] <= cfg.assembler.max_tick_gap_factor * dt)
        if not ok:
            close()
            continue
        cur.append((state, (nxt_cmd[1], nxt_cmd[2]), src, float(ticks[k])))
    close()
    return episodes
