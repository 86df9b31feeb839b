"""What to look at while the stack runs: markers for tracks, the local path and action chunks (ROS-free).

The ``markers`` node (``ratatouille_nodes/markers.py``) turns these :class:`Marker` values into
``visualization_msgs/MarkerArray`` messages; everything it draws is decided here:

* **tracks** (world frame): a cylinder per tracked person, its id as text above it, and an arrow
  along its velocity (the distance it covers in ``arrow_s`` seconds; none when standing);
* **local path**: the state's path nodes (robot frame at the state's tick) as a line strip;
* **action chunks**: each chunk rolled out from the robot's pose with
  :func:`ratatouille.core.geometry.unicycle_step` (the same constant-(v, omega) arcs the platform
  drives), the executed chunk thick, every candidate mode thin with its probability as opacity
  and as text at its end.

Robot-frame things (path, chunks) are drawn in the world frame when the robot's pose at the
state's tick is known, otherwise in the robot frame. Every array starts with a DELETEALL of its
namespace, so a track or mode that is gone disappears.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ratatouille.core.geometry import robot_to_world, unicycle_step

#: Marker kinds (visualization_msgs/Marker types by name).
KINDS = ("arrow", "cylinder", "line_strip", "sphere_list", "text")
EXECUTED_COLOR = (0.1, 0.8, 0.2, 1.0)
CANDIDATE_COLOR = (0.2, 0.5, 1.0)
PATH_COLOR = (1.0, 0.6, 0.0, 1.0)
TRACK_COLOR = (0.9, 0.2, 0.2, 0.8)


@dataclass
class Marker:
    """One marker, as visualization_msgs/Marker carries it (``action`` "add" or "delete_all")."""

    ns: str
    id: int
    kind: str = "line_strip"
    frame: str = "world"
    action: str = "add"
    position: tuple = (0.0, 0.0, 0.0)
    yaw: float = 0.0
    scale: tuple = (0.05, 0.05, 0.05)
    color: tuple = (1.0, 1.0, 1.0, 1.0)
    points: list = field(default_factory=list)
    text: str = ""

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"marker kind {self.kind!r} is not one of {KINDS}")


def clear(ns: str, frame: str) -> Marker:
    return Marker(ns, 0, frame=frame, action="delete_all")


def rollout(pose, v, omega, dt: float) -> np.ndarray:
    """Poses (H + 1, 3) from ``pose`` after each step of the chunk ``(v, omega)`` held ``dt`` s."""
    out = [np.asarray(pose, dtype=np.float64)]
    for vi, wi in zip(np.asarray(v, np.float64), np.asarray(omega, np.float64)):
        out.append(unicycle_step(out[-1], vi, wi, dt))
    return np.stack(out)


def _frame_and_pose(pose, world_frame: str, robot_frame: str) -> tuple[str, np.ndarray]:
    return (world_frame, np.asarray(pose, np.float64)) if pose is not None else (robot_frame, np.zeros(3))


def track_markers(tracks, frame: str = "world", height: float = 1.7, radius: float = 0.25,
                  arrow_s: float = 1.0, min_speed: float = 0.05) -> list[Marker]:
    """Markers for tracks ``[(id, x, y, vx, vy), ...]`` (world frame)."""
    out = [clear("tracks", frame)]
    for tid, x, y, vx, vy in tracks:
        tid = int(tid)
        out.append(Marker("tracks", 3 * tid, "cylinder", frame, position=(x, y, height / 2),
                          scale=(2 * radius, 2 * radius, height), color=TRACK_COLOR))
        out.append(Marker("tracks", 3 * tid + 1, "text", frame, position=(x, y, height + 0.3),
                          scale=(0.3, 0.3, 0.3), color=(1.0, 1.0, 1.0, 1.0), text=f"id {tid}"))
        if np.hypot(vx, vy) >= min_speed:
            out.append(Marker("tracks", 3 * tid + 2, "arrow", frame, scale=(0.08, 0.16, 0.2),
                              color=(1.0, 0.9, 0.1, 1.0),
                              points=[(x, y, height / 2), (x + vx * arrow_s, y + vy * arrow_s, height / 2)]))
    return out


def path_markers(path: np.ndarray, pose=None, world_frame: str = "world", robot_frame: str = "base_link") -> list[Marker]:
    """The state's local path ``(P, 4)`` (x, y, cos, sin in the robot frame) as a line strip."""
    frame, origin = _frame_and_pose(pose, world_frame, robot_frame)
    xy = np.asarray(path, np.float64).reshape(-1, 4)[:, :2]
    pts = robot_to_world(xy, origin) if pose is not None else xy
    return [clear("path", frame),
            Marker("path", 0, "line_strip", frame, scale=(0.05, 0.05, 0.05), color=PATH_COLOR,
                   points=[(float(x), float(y), 0.0) for x, y in pts]),
            Marker("path", 1, "sphere_list", frame, scale=(0.1, 0.1, 0.1), color=PATH_COLOR,
                   points=[(float(x), float(y), 0.0) for x, y in pts])]


def _line(poses: np.ndarray, z: float) -> list:
    return [(float(x), float(y), z) for x, y, _ in poses]


def chunk_markers(v, omega, dt: float, pose=None, world_frame: str = "world",
                  robot_frame: str = "base_link") -> list[Marker]:
    """The executed chunk rolled out from the robot's pose (or the robot frame's origin)."""
    frame, origin = _frame_and_pose(pose, world_frame, robot_frame)
    return [clear("executed", frame),
            Marker("executed", 0, "line_strip", frame, scale=(0.08, 0.08, 0.08), color=EXECUTED_COLOR,
                   points=_line(rollout(origin, v, omega, dt), 0.05))]


def candidate_markers(v, omega, probabilities, selected: int, dt: float, pose=None, world_frame: str = "world",
                      robot_frame: str = "base_link") -> list[Marker]:
    """Every candidate mode (``v``, ``omega`` of K x H, row-major) rolled out, opacity = probability."""
    frame, origin = _frame_and_pose(pose, world_frame, robot_frame)
    probs = np.asarray(probabilities, np.float64).ravel()
    k = len(probs)
    if k == 0:
        return [clear("candidates", frame)]
    v = np.asarray(v, np.float64).reshape(k, -1)
    omega = np.asarray(omega, np.float64).reshape(k, -1)
    out = [clear("candidates", frame)]
    for i in range(k):
        poses = rollout(origin, v[i], omega[i], dt)
        alpha = float(np.clip(0.15 + 0.85 * probs[i] / max(probs.max(), 1e-9), 0.15, 1.0))
        width = 0.05 if i == selected else 0.025
        out.append(Marker("candidates", 2 * i, "line_strip", frame, scale=(width, width, width),
                          color=(*CANDIDATE_COLOR, alpha), points=_line(poses, 0.02)))
        end = poses[-1]
        out.append(Marker("candidates", 2 * i + 1, "text", frame, position=(float(end[0]), float(end[1]), 0.3),
                          scale=(0.15, 0.15, 0.15), color=(*CANDIDATE_COLOR, 1.0),
                          text=f"{probs[i]:.2f}" + (" *" if i == selected else "")))
    return out
