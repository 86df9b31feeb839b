"""The policy state: one ROS-free representation for simulator, ROS nodes and bags.

Conventions (all positions in metres, in the robot's *current* frame: x forward,
y left, origin at the robot):

* ``path`` (P, 4): P path nodes ``(x, y, cos dtheta, sin dtheta)``, sampled every
  ``path_spacing`` metres from ``path_nodes_behind`` nodes behind the robot's
  closest point on the path to ``path_nodes_ahead - 1`` nodes ahead of it (the
  closest point is node ``path_nodes_behind``). ``dtheta`` is the path heading
  minus the robot heading.
* ``robot_history`` (T, 2): the robot's past positions, oldest first, left
  aligned; the first ``robot_len`` rows are valid and the last valid row is the
  current position (0, 0).
* ``command_history`` (T, 2): the last ``command_len`` executed (v, omega)
  commands, oldest first, left aligned.
* ``humans`` (N, T, 2) with ``human_len`` (N,): each human's past positions at
  the state period, oldest first, left aligned; the last valid row is its
  current position. A human with ``human_len == 0`` is padding.

Left alignment lets a recurrent encoder read each history in time order and
take its output at index ``len - 1``.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import TYPE_CHECKING, Sequence

import numpy as np

from .geometry import world_to_robot
from .paths import PathPolyline

#: The control period (s): the state's history spacing, the simulator step and the policy's
#: action step. The one place it is written; every config takes its default from here.
CONTROL_PERIOD = 0.25

#: The documented range of every number in a state (what :func:`check_state_range` enforces, and
#: what the state node publishes): world-frame inputs (poses, track points, path points) within
#: WORLD_LIMIT m of the world origin -- beyond it float64 keeps too little precision for
#: centimetres and float32 overflows; robot-frame positions (path nodes, robot and human
#: histories) within POSITION_LIMIT m of the robot (far beyond any sensor's range or a sane
#: localisation error); path headings as (cos, sin) in [-1, 1]; executed commands within
#: COMMAND_LIMIT (m/s, rad/s); all finite.
WORLD_LIMIT = 1.0e6
POSITION_LIMIT = 1.0e3
COMMAND_LIMIT = 100.0

if TYPE_CHECKING:  # torch is imported where batches are built, so ROS nodes start without it
    import torch


@dataclass(frozen=True)
class StateConfig:
    """Shape of the policy state (defaults: docs/background.md, sections 1 and 2)."""

    path_nodes_behind: int = 5
    path_nodes_ahead: int = 20
    path_spacing: float = 0.2
    history_steps: int = 10
    dt: float = CONTROL_PERIOD

    def __post_init__(self) -> None:
        if self.path_nodes_behind < 0 or self.path_nodes_ahead < 1:
            raise ValueError("need path_nodes_behind >= 0 and path_nodes_ahead >= 1")
        if self.path_spacing <= 0 or self.dt <= 0:
            raise ValueError("path_spacing and dt must be positive")
        if self.history_steps < 1:
            raise ValueError("history_steps must be >= 1")

    @property
    def path_nodes(self) -> int:
        return self.path_nodes_behind + self.path_nodes_ahead

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass
class PolicyState:
    """One state, as numpy arrays (see the module docstring for conventions)."""

    path: np.ndarray
    robot_history: np.ndarray
    robot_len: int
    command_history: np.ndarray
    command_len: int
    humans: np.ndarray
    human_len: np.ndarray

    @property
    def num_humans(self) -> int:
        return int(self.humans.shape[0])

    def validate(self, config: StateConfig) -> None:
        """Raise ``ValueError`` naming the first field whose shape or values are wrong."""
        t, p = config.history_steps, config.path_nodes
        checks = [
            ("path", self.path, (p, 4)),
            ("robot_history", self.robot_history, (t, 2)),
            ("command_history", self.command_history, (t, 2)),
        ]
        for name, arr, shape in checks:
            if arr.shape != shape:
                raise ValueError(f"state.{name} has shape {arr.shape}, expected {shape}")
        if self.humans.ndim != 3 or self.humans.shape[1:] != (t, 2):
            raise ValueError(f"state.humans has shape {self.humans.shape}, expected (N, {t}, 2)")
        if self.human_len.shape != (self.humans.shape[0],):
            raise ValueError("state.human_len must have one entry per human")
        for name, arr in (("path", self.path), ("robot_history", self.robot_history),
                          ("command_history", self.command_history), ("humans", self.humans)):
            if not np.all(np.isfinite(arr)):
                raise ValueError(f"state.{name} contains NaN or inf")
        if not (1 <= self.robot_len <= t) or not (0 <= self.command_len <= t):
            raise ValueError("state.robot_len must be in [1, T] and command_len in [0, T]")
        if np.any(self.human_len < 0) or np.any(self.human_len > t):
            raise ValueError("state.human_len entries must be in [0, T]")

    def equals(self, other: "PolicyState", atol: float = 0.0) -> bool:
        """Field-by-field equality (``atol`` for the float arrays)."""
        if (self.robot_len, self.command_len) != (other.robot_len, other.command_len):
            return False
        if self.humans.shape != other.humans.shape or not np.array_equal(self.human_len, other.human_len):
            return False
        pairs = [(self.path, other.path), (self.robot_history, other.robot_history),
                 (self.command_history, other.command_history), (self.humans, other.humans)]
        return all(np.allclose(a, b, atol=atol, rtol=0.0) for a, b in pairs)


def empty_state(config: StateConfig = StateConfig()) -> PolicyState:
    """A valid state with no history, no humans and all path nodes at the robot (for warm-up)."""
    t, p = config.history_steps, config.path_nodes
    path = np.zeros((p, 4), dtype=np.float32)
    path[:, 2] = 1.0
    return PolicyState(path, np.zeros((t, 2), np.float32), 1, np.zeros((t, 2), np.float32), 0,
                       np.zeros((0, t, 2), np.float32), np.zeros(0, np.int64))


def _left_aligned(rows: np.ndarray, t: int) -> tuple[np.ndarray, int]:
    out = np.zeros((t, 2), dtype=np.float32)
    rows = rows[-t:]
    out[: len(rows)] = rows
    return out, len(rows)


def path_segment(path: PathPolyline, pose: np.ndarray, config: StateConfig,
                 s_hint: float | None = None) -> tuple[np.ndarray, float]:
    """Path nodes around the robot in its frame, and the robot's arc length on the path.

    Returns
    -------
    nodes : numpy.ndarray, shape (P, 4)
        ``(x, y, cos dtheta, sin dtheta)`` per node.
    s : float
        Arc length of the closest point (pass it back as ``s_hint`` next step).
    """
    s = path.project(pose[:2], s_hint=s_hint)
    k = np.arange(-config.path_nodes_behind, config.path_nodes_ahead)
    poses = path.pose_at(s + k * config.path_spacing)
    xy = world_to_robot(poses[:, :2], pose)
    dtheta = poses[:, 2] - pose[2]
    nodes = np.column_stack([xy, np.cos(dtheta), np.sin(dtheta)]).astype(np.float32)
    return nodes, s


def _largest(arr: np.ndarray) -> float:
    a = np.abs(np.asarray(arr, dtype=np.float64))
    return float(a.max()) if a.size else 0.0


def _in_range(state: PolicyState) -> bool:
    """True when :func:`check_state_range` would pass: every check at once, in a few whole-array
    operations instead of two per field and per human (the state node's tick). False means
    "look closer", not "out of range": the field-by-field checks then name the culprit."""
    t = state.robot_history.shape[0]
    path, robot, cmds, humans = state.path, state.robot_history, state.command_history, state.humans
    if humans.ndim != 3 or humans.shape[1] != t:
        return False
    if not (np.isfinite(path).all() and np.isfinite(robot).all() and np.isfinite(cmds).all()
            and np.isfinite(humans).all()):
        return False
    pos_limit = POSITION_LIMIT * (1 + 1e-6)
    if (_largest(path[:, :2]) > pos_limit or _largest(path[:, 2:]) > 1.0 * (1 + 1e-6)
            or _largest(robot[: state.robot_len]) > pos_limit
            or _largest(cmds[: state.command_len]) > COMMAND_LIMIT * (1 + 1e-6)):
        return False
    lens = np.asarray(state.human_len)[: humans.shape[0]]
    # The rows each human's check reads: humans[i, :int(n)] for 0 < n <= t (none for other n).
    checked = (lens > 0) & (lens <= t)
    rows = (np.arange(t) < lens.astype(np.int64)[:, None]) & checked[:, None]
    return not _largest(humans[: len(lens)][rows]) > pos_limit


def check_state_range(state: PolicyState) -> None:
    """Raise ``ValueError`` naming the first field of ``state`` outside the documented range
    (:data:`POSITION_LIMIT`, :data:`COMMAND_LIMIT`, unit headings, finite everywhere)."""
    if not _in_range(state):
        _check_field_by_field(state)


def _check_field_by_field(state: PolicyState) -> None:
    """:func:`check_state_range`'s rule, one field (and one human) at a time, in the order the
    error names them."""
    t = state.robot_history.shape[0]
    checks = [("path positions", state.path[:, :2], POSITION_LIMIT, "m from the robot"),
              ("path headings", state.path[:, 2:], 1.0, "(cos, sin)"),
              ("robot_history", state.robot_history[: state.robot_len], POSITION_LIMIT, "m from the robot"),
              ("command_history", state.command_history[: state.command_len], COMMAND_LIMIT, "m/s or rad/s")]
    checks += [(f"humans[{i}]", state.humans[i, : int(n)], POSITION_LIMIT, "m from the robot")
               for i, n in enumerate(np.asarray(state.human_len)[: state.humans.shape[0]]) if 0 < n <= t]
    for name, arr, limit, unit in checks:
        arr = np.asarray(arr)
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"state {name} contain NaN or inf")
        if _largest(arr) > limit * (1 + 1e-6):
            raise ValueError(f"state {name} reach {_largest(arr):.3g}, beyond the documented {limit:g} {unit}")
    for name, arr in (("path", state.path), ("robot_history", state.robot_history),
                      ("command_history", state.command_history), ("humans", state.humans)):
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"state {name} contain NaN or inf")


def _check_world(name: str, xy: np.ndarray) -> None:
    big = _largest(xy)
    if big > WORLD_LIMIT:
        raise ValueError(f"{name} reach {big:.3g} m from the world origin, beyond the documented "
                         f"{WORLD_LIMIT:g} m")


def _humans_one_by_one(tracks: Sequence[np.ndarray], pose: np.ndarray, t: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`_humans_in_robot_frame`, track by track; raises naming the first bad track."""
    rows, lens = [], []
    for track in tracks:
        track = np.asarray(track, dtype=np.float64).reshape(-1, 2)
        if len(track) == 0:
            continue
        if not np.all(np.isfinite(track)):
            raise ValueError("a human track contains NaN or inf")
        _check_world("a human track's points", track)
        h, n = _left_aligned(world_to_robot(track, pose), t)
        rows.append(h)
        lens.append(n)
    humans = np.stack(rows) if rows else np.zeros((0, t, 2), dtype=np.float32)
    return humans.astype(np.float32), np.asarray(lens, dtype=np.int64)


def _humans_in_robot_frame(human_tracks: Sequence[np.ndarray], pose: np.ndarray,
                           t: int) -> tuple[np.ndarray, np.ndarray]:
    """``humans`` (N, t, 2) float32 and ``human_len`` (N,) int64 of the non-empty tracks, each in
    the frame of ``pose`` and left aligned; ValueError for a non-finite track or one beyond
    :data:`WORLD_LIMIT`.

    Every track is checked and transformed in one whole-array pass (the transform is
    element-wise, so each point gets exactly the value it gets alone); a check that fails hands
    over to :func:`_humans_one_by_one`, which names the first bad track as it always has.
    """
    try:
        tracks = [np.asarray(track, dtype=np.float64).reshape(-1, 2) for track in human_tracks]
    except ValueError:                  # a malformed track: raised where the loop meets it
        return _humans_one_by_one(human_tracks, pose, t)
    tracks = [track for track in tracks if len(track)]
    if not tracks:
        return np.zeros((0, t, 2), dtype=np.float32), np.zeros(0, dtype=np.int64)
    points = np.concatenate(tracks) if len(tracks) > 1 else tracks[0]
    if not np.isfinite(points).all() or _largest(points) > WORLD_LIMIT:
        return _humans_one_by_one(tracks, pose, t)
    robot_frame = world_to_robot(points, pose)
    humans = np.zeros((len(tracks), t, 2), dtype=np.float32)
    lens = np.zeros(len(tracks), dtype=np.int64)
    end = 0
    for i, track in enumerate(tracks):
        end += len(track)
        n = min(len(track), t)
        humans[i, :n] = robot_frame[end - n:end]       # the newest t points, oldest first
        lens[i] = n
    return humans, lens


def build_state(
    robot_poses: np.ndarray,
    human_tracks: Sequence[np.ndarray],
    path: PathPolyline,
    commands: np.ndarray,
    config: StateConfig = StateConfig(),
    s_hint: float | None = None,
) -> tuple[PolicyState, float]:
    """Assemble a :class:`PolicyState` from world-frame inputs.

    Parameters
    ----------
    robot_poses : array_like, shape (L, 3)
        World (x, y, theta) of the robot at the state period, oldest first; the
        last row is the current pose. Only the last ``history_steps`` are used.
    human_tracks : sequence of array_like, each (L_i, 2)
        Each tracked human's world positions at the state period, oldest first,
        the last row being now. Empty tracks are skipped.
    path : PathPolyline
        The taught path in the world frame.
    commands : array_like, shape (L_c, 2)
        Executed (v, omega) commands, oldest first (the most recent last).
    config : StateConfig
    s_hint : float, optional
        The previous arc length on the path (see :meth:`PathPolyline.project`).

    Returns
    -------
    state : PolicyState
    s : float
        The robot's arc length on the path.

    Raises
    ------
    ValueError
        If an input has the wrong shape, contains NaN/inf or lies beyond :data:`WORLD_LIMIT`, or
        the state would leave the documented range (:func:`check_state_range`).
    """
    t = config.history_steps
    poses = np.asarray(robot_poses, dtype=np.float64).reshape(-1, 3)
    if len(poses) == 0 or not np.all(np.isfinite(poses)):
        raise ValueError("robot_poses must be a non-empty (L, 3) array of finite values")
    _check_world("robot_poses", poses[:, :2])
    _check_world("path points", path.points)
    pose = poses[-1]
    nodes, s = path_segment(path, pose, config, s_hint)
    robot_hist, robot_len = _left_aligned(world_to_robot(poses[:, :2], pose), t)

    cmds = np.asarray(commands, dtype=np.float64).reshape(-1, 2)
    if not np.all(np.isfinite(cmds)):
        raise ValueError("commands contain NaN or inf")
    if _largest(cmds) > COMMAND_LIMIT:
        raise ValueError(f"command_history reach {_largest(cmds):.3g}, beyond the documented "
                         f"{COMMAND_LIMIT:g} m/s or rad/s")
    cmd_hist, cmd_len = _left_aligned(cmds, t)

    humans, lens = _humans_in_robot_frame(human_tracks, pose, t)
    state = PolicyState(nodes, robot_hist, robot_len, cmd_hist, cmd_len, humans, lens)
    check_state_range(state)
    return state, s


def flip_state(state: PolicyState) -> PolicyState:
    """Mirror a state about the robot's x axis: negate every y, every sin and omega."""
    path = state.path.copy()
    path[:, 1] *= -1.0
    path[:, 3] *= -1.0
    robot = state.robot_history.copy()
    robot[:, 1] *= -1.0
    cmds = state.command_history.copy()
    cmds[:, 1] *= -1.0
    humans = state.humans.copy()
    humans[..., 1] *= -1.0
    return PolicyState(path, robot, state.robot_len, cmds, state.command_len, humans,
                       state.human_len.copy())


def flip_action(action: np.ndarray) -> np.ndarray:
    """Mirror an action or chunk (..., 2) of (v, omega): negate omega."""
    out = np.array(action, copy=True)
    out[..., 1] *= -1.0
    return out


@dataclass
class StateBatch:
    """A batch of states as padded tensors (B = batch, N = max humans, at least 1).

    ``human_len == 0`` marks padded humans; :attr:`human_mask` is its boolean view.
    Fields mirror :class:`PolicyState`. ``bev`` (B, 1, rows, columns), optional: the LiDAR's
    bird's-eye view (:mod:`ratatouille.core.bev`) for policies that see the crowd that way.
    """

    path: torch.Tensor            # (B, P, 4) float32
    robot_history: torch.Tensor   # (B, T, 2)
    robot_len: torch.Tensor       # (B,) int64
    command_history: torch.Tensor  # (B, T, 2)
    command_len: torch.Tensor     # (B,) int64
    humans: torch.Tensor          # (B, N, T, 2)
    human_len: torch.Tensor       # (B, N) int64
    bev: torch.Tensor | None = None   # (B, 1, rows, columns) float32, or None

    @property
    def human_mask(self) -> torch.Tensor:
        return self.human_len > 0

    @property
    def batch_size(self) -> int:
        return int(self.path.shape[0])

    def to(self, device: torch.device | str) -> "StateBatch":
        return StateBatch(*(getattr(self, f).to(device) for f in _BATCH_FIELDS),
                          bev=None if self.bev is None else self.bev.to(device))

    def flipped(self, which: torch.Tensor | None = None) -> "StateBatch":
        """Mirror the states selected by boolean ``which`` (B,) (all when None)."""
        import torch

        b = self.batch_size
        sign = torch.ones(b, dtype=self.path.dtype, device=self.path.device)
        sign = -sign if which is None else torch.where(which, -sign, sign)
        path = self.path.clone()
        path[..., 1] *= sign[:, None]
        path[..., 3] *= sign[:, None]
        robot = self.robot_history.clone()
        robot[..., 1] *= sign[:, None]
        cmds = self.command_history.clone()
        cmds[..., 1] *= sign[:, None]
        humans = self.humans.clone()
        humans[..., 1] *= sign[:, None, None]
        bev = self.bev
        if bev is not None:
            # y -> -y is the image mirrored left-right: the grid is symmetric about the x axis
            mirror = (sign < 0).view(-1, 1, 1, 1)
            bev = torch.where(mirror, bev.flip(-1), bev)
        return StateBatch(path, robot, self.robot_len, cmds, self.command_len, humans, self.human_len, bev)


_BATCH_FIELDS = ("path", "robot_history", "robot_len", "command_history", "command_len",
                 "humans", "human_len")


def collate_arrays(states: Sequence[PolicyState]) -> dict[str, np.ndarray]:
    """The padded batch of ``states`` as numpy arrays named by :class:`StateBatch`'s fields
    (float32 and int64, humans padded to the batch maximum and to at least one row): what
    :func:`collate_states` wraps in tensors and what an ONNX session is fed."""
    if len(states) == 0:
        raise ValueError("cannot collate an empty list of states")
    b = len(states)
    t = states[0].robot_history.shape[0]
    n = max(1, max(s.num_humans for s in states))
    humans = np.zeros((b, n, t, 2), dtype=np.float32)
    human_len = np.zeros((b, n), dtype=np.int64)
    for i, s in enumerate(states):
        humans[i, : s.num_humans] = s.humans
        human_len[i, : s.num_humans] = s.human_len
    return {
        "path": np.stack([s.path for s in states]).astype(np.float32),
        "robot_history": np.stack([s.robot_history for s in states]).astype(np.float32),
        "robot_len": np.array([s.robot_len for s in states], dtype=np.int64),
        "command_history": np.stack([s.command_history for s in states]).astype(np.float32),
        "command_len": np.array([s.command_len for s in states], dtype=np.int64),
        "humans": humans,
        "human_len": human_len,
    }


def collate_one(state: PolicyState) -> dict[str, np.ndarray]:
    """``collate_arrays([state])``, the same arrays (values, dtypes, shapes, C order), in about a
    third of the NumPy calls: what the policy node feeds its ONNX session for every state.
    A state whose humans and lengths do not fit together goes to :func:`collate_arrays`."""
    t = state.robot_history.shape[0]
    n = state.num_humans
    human_len = np.asarray(state.human_len)
    if state.humans.shape[1:] != (t, 2) or human_len.shape != (n,):
        return collate_arrays([state])
    if n:
        humans = np.array(state.humans, dtype=np.float32, order="C")[None]
        lens = np.array(human_len, dtype=np.int64, order="C")[None]
    else:
        humans = np.zeros((1, 1, t, 2), dtype=np.float32)
        lens = np.zeros((1, 1), dtype=np.int64)
    return {
        "path": np.array(state.path, dtype=np.float32, order="C")[None],
        "robot_history": np.array(state.robot_history, dtype=np.float32, order="C")[None],
        "robot_len": np.array([state.robot_len], dtype=np.int64),
        "command_history": np.array(state.command_history, dtype=np.float32, order="C")[None],
        "command_len": np.array([state.command_len], dtype=np.int64),
        "humans": humans,
        "human_len": lens,
    }


def collate_states(states: Sequence[PolicyState]) -> StateBatch:
    """Stack states into a :class:`StateBatch`, padding humans to the batch maximum."""
    import torch

    arrays = collate_arrays(states)
    return StateBatch(*(torch.from_numpy(arrays[f]) for f in _BATCH_FIELDS))
