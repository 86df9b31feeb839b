"""Planar geometry shared by the simulator, the nodes, the tracker and the bag tools.

Poses are ``(x, y, theta)`` with theta in radians, counter-clockwise from the parent
frame's x axis (REP 103). The one copy of each 2-D frame transform, of the quaternion <->
yaw conversion and of the unicycle model lives here.
"""

from __future__ import annotations

import math

import numpy as np


def wrap_angle(a):
    """Wrap angles to [-pi, pi)."""
    return (np.asarray(a) + np.pi) % (2.0 * np.pi) - np.pi


def unicycle_step(pose: np.ndarray, v, omega, dt: float) -> np.ndarray:
    """Exact constant-(v, omega) arc integration; ``pose`` (..., 3) broadcasts with v, omega."""
    x, y, th = pose[..., 0], pose[..., 1], pose[..., 2]
    th2 = th + omega * dt
    small = np.abs(omega) < 1e-6
    w = np.where(small, 1.0, omega)
    # Straight-line limit for tiny omega avoids dividing by ~0.
    dx = np.where(small, v * dt * np.cos(th + 0.5 * omega * dt), v / w * (np.sin(th2) - np.sin(th)))
    dy = np.where(small, v * dt * np.sin(th + 0.5 * omega * dt), -v / w * (np.cos(th2) - np.cos(th)))
    return np.stack([x + dx, y + dy, wrap_angle(th2)], axis=-1)


def world_to_robot(points: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """Express world-frame (..., 2) points in the frame of robot ``pose`` = (x, y, theta)."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    d = np.asarray(points, dtype=np.float64) - pose[:2]
    return np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], axis=-1)


def robot_to_world(points: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """World (..., 2) of points given in the frame of ``pose`` = (x, y, theta): the inverse of
    :func:`world_to_robot`."""
    c, s = math.cos(pose[2]), math.sin(pose[2])
    p = np.asarray(points, dtype=np.float64)
    return np.stack([pose[0] + c * p[..., 0] - s * p[..., 1], pose[1] + s * p[..., 0] + c * p[..., 1]], axis=-1)


def compose_pose(pose: np.ndarray, relative: np.ndarray) -> np.ndarray:
    """The world pose of ``relative`` (x, y, theta in the frame of ``pose``); theta not wrapped."""
    xy = robot_to_world(np.asarray(relative[:2], dtype=np.float64), pose)
    return np.array([xy[0], xy[1], pose[2] + relative[2]])


def relative_poses(poses: np.ndarray, origin: np.ndarray) -> np.ndarray:
    """Poses (N, 3) expressed in the frame of ``origin``: the motion since the origin (theta not wrapped)."""
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    xy = world_to_robot(poses[:, :2], np.asarray(origin, dtype=np.float64))
    return np.column_stack([xy, poses[:, 2] - origin[2]])


def yaw_from_quaternion(q) -> float:
    """Yaw of a quaternion (any object with x, y, z, w: a ROS message or a rosbags one)."""
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def set_yaw(q, yaw: float) -> None:
    """Write the rotation of ``yaw`` about z into quaternion ``q`` (x, y, z, w attributes)."""
    q.x, q.y, q.z, q.w = 0.0, 0.0, math.sin(yaw / 2.0), math.cos(yaw / 2.0)


def rotation_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """Rotation matrix R = Rz(yaw) Ry(pitch) Rx(roll) (ROS fixed-axis convention)."""
    cr, sr, cp, sp, cy, sy = (math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch),
                              math.cos(yaw), math.sin(yaw))
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])
