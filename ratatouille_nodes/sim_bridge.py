"""sim_bridge: runs one simulator episode in (a multiple of) real time for the ROS stack.

It owns the clock (``/clock``; every other node runs with ``use_sim_time``), moves
the simulated robot with the fake Jackal's odometry (:class:`BridgeEpisode`),
and publishes what the robot's sensors and Teach & Repeat would: the localised
pose, the taught path, ground-truth humans and ground-truth person detections in
the sensor frame. Phases:

1. warm-up: the clock runs, the world waits at its start until the stack drives
   (the mux reports an active source other than "none" and, with
   ``wait_for_policy``, the policy has published an action chunk), or ``ready_timeout``;
2. episode: every ``dt`` of sim time the world steps with the odometry motion;
3. done: the result (outcome, time, distance, reward, ...) goes to
   ``/ratatouille/sim/episode`` (latched JSON) and ``result_file``, then the node
   exits (code 0, or 1 when the stack never became ready).

Parameters: :class:`SimBridgeParams`, and the expert's joystick mapping
:class:`ratatouille.runtime.mux.JoyMapping` (``enable_button``, ``axis_linear``, ...: it must be
the mux's); ``params/sim_bridge.yaml`` holds what differs.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import rclpy
from builtin_interfaces.msg import Time
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path as PathMsg
from ratatouille_msgs.msg import (ActionChunk, MuxStatus, PersonDetection, PersonDetectionArray,
                                  TrackedHuman, TrackedHumanArray)
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String

from ratatouille.core import topics
from ratatouille.core.geometry import compose_pose, set_yaw
from ratatouille.core.messages import pose_of_odometry, split_seconds
from ratatouille.runtime.mux import JoyMapping
from ratatouille.sim.bridge import BridgeEpisode
from ratatouille.sim.scenarios import load_scenarios

from .common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, ParameterError, declare_config, run_node


@dataclass(frozen=True)
class SimBridgeParams:
    """The sim bridge's own parameters (the expert's joystick mapping is :class:`JoyMapping`'s).

    Parameters
    ----------
    scenarios : str
        Scenario file or shipped suite name.
    scenario : str
        Scenario name in that file; "" = the first.
    seed : int
        Episode seed; negative = the scenario's first listed seed.
    real_time_factor : float
        Sim seconds per wall second.
    clock_period : float
        Sim seconds per ``/clock`` tick (at most the episode step).
    pose_rate_hz : float
        Localised-pose rate, sim time.
    detection_rate_hz : float
        Ground-truth humans and detections (and images), as the Ouster's 10 Hz.
    ready_timeout : float
        Wall seconds to wait for the stack to drive.
    result_file : str
        Where to write the episode result as JSON; "" = nowhere.
    world_frame, robot_frame, sensor_frame : str
    sensor_offset : tuple of float
        ``sensor_frame`` in ``robot_frame``: x, y, yaw.
    detection_range : float
        m: ground-truth detections this close to the sensor.
    publish_detections : bool
        Ground-truth person detections (off in perception mode, where the detector publishes them).
    wait_for_policy : bool
        Also wait for the policy's first action chunk (policy stacks).
    expert_joystick : bool
        Data collection (docs/bags.md): the simulator's expert (the mix driver's takeover rule)
        holds the joystick, publishing sensor_msgs/Joy on ``joy_topic``.
    min_warmup_s : float
        Sim seconds the world waits at its start at least (every recorder subscription matched).
    joy_rate_hz : float
        Joy messages per sim second, as a joy driver.
    joy_topic : str
    publish_images : bool
        Perception mode: synthetic Ouster images + metadata for the detector node.
    image_width : int
        Simulated OS0-128 columns (lidar_mode ``WIDTHx10``).
    sensor_height : float
        m: the LiDAR above the ground (rendering).
    env_seed : int
        Room / clutter / looks / noise seed; negative = the episode seed.
    """

    scenarios: str = "suite27"
    scenario: str = ""
    seed: int = -1
    real_time_factor: float = 1.0
    clock_period: float = 0.01
    pose_rate_hz: float = 20.0
    detection_rate_hz: float = 10.0
    ready_timeout: float = 60.0
    result_file: str = ""
    world_frame: str = "world"
    robot_frame: str = "base_link"
    sensor_frame: str = "os_sensor"
    sensor_offset: tuple = (0.0, 0.0, 0.0)
    detection_range: float = 30.0
    publish_detections: bool = True
    wait_for_policy: bool = False
    expert_joystick: bool = False
    min_warmup_s: float = 0.0
    joy_rate_hz: float = 20.0
    joy_topic: str = topics.JOY
    publish_images: bool = False
    image_width: int = 1024
    sensor_height: float = 0.55
    env_seed: int = -1

    def __post_init__(self) -> None:
        if not self.scenarios:
            raise ValueError("scenarios is empty: give a scenario file or a shipped suite name")
        for name in ("real_time_factor", "clock_period", "pose_rate_hz", "detection_rate_hz", "joy_rate_hz",
                     "ready_timeout", "detection_range", "sensor_height"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a finite number > 0, got {value}")
        if not (math.isfinite(self.min_warmup_s) and self.min_warmup_s >= 0):
            raise ValueError(f"min_warmup_s must be >= 0 s, got {self.min_warmup_s}")
        if len(self.sensor_offset) != 3 or not all(math.isfinite(x) for x in self.sensor_offset):
            raise ValueError(f"sensor_offset must be 3 finite numbers (x, y, yaw), got {list(self.sensor_offset)}")
        if self.image_width < 1:
            raise ValueError(f"image_width must be >= 1 column, got {self.image_width}")


def _time_msg(t: float) -> Time:
    sec, nanosec = split_seconds(t)
    return Time(sec=sec, nanosec=nanosec)


class SimBridge(Node):
    NAME = "sim_bridge"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, SimBridgeParams)
        joy_mapping = declare_config(self, JoyMapping)
        try:
            scenarios = load_scenarios(p.scenarios)
        except ValueError as exc:
            raise ParameterError("scenarios", str(exc)) from exc
        chosen = [sc for sc in scenarios if sc.name == p.scenario] if p.scenario else scenarios[:1]
        if not chosen:
            raise ParameterError("scenario", f"scenario {p.scenario!r} is not in {p.scenarios}")
        sc = chosen[0]
        seed = p.seed if p.seed >= 0 else int(sc.seeds[0])
        self.episode = BridgeEpisode(sc, seed)
        self.ticks_per_step = int(round(self.episode.dt / p.clock_period))
        if self.ticks_per_step < 1:
            raise ParameterError("clock_period", f"must be at most the episode step {self.episode.dt} s, "
                                                 f"got {p.clock_period}")
        self.get_logger().info(f"episode {sc.name} seed {seed}: path {self.episode.world.length:.1f} m, "
                               f"{len(self.episode.world.pos)} humans")
        self.exit_code = 0

        self.clock_pub = self.create_publisher(Clock, topics.CLOCK, 10)
        self.pose_pub = self.create_publisher(Odometry, topics.LOCALISED_POSE, RELIABLE_QOS)
        self.path_pub = self.create_publisher(PathMsg, topics.TAUGHT_PATH, LATCHED_QOS)
        self.gt_pub = self.create_publisher(TrackedHumanArray, topics.HUMANS_GT, RELIABLE_QOS)
        self.det_pub = self.create_publisher(PersonDetectionArray, topics.DETECTIONS, SENSOR_QOS)
        self.result_pub = self.create_publisher(String, topics.SIM_EPISODE, LATCHED_QOS)
        # Perception mode: a simulated Ouster (images + metadata) for the detector node.
        self.ouster = None
        if p.publish_images:
            from .ouster_sim import SimOuster
            self.ouster = SimOuster(self, self.episode.world, p.image_width, p.sensor_height,
                                    p.env_seed if p.env_seed >= 0 else seed, p.sensor_frame)
        self.create_subscription(Odometry, topics.WHEEL_ODOMETRY, self._on_odom, SENSOR_QOS)
        self.create_subscription(MuxStatus, topics.MUX_STATUS, self._on_status, RELIABLE_QOS)
        # With a policy in the loop, "driving" means it has acted on a state (published an
        # action chunk), not merely that its watchdog publishes zeros.
        self.have_policy = not p.wait_for_policy
        if p.wait_for_policy:
            self.create_subscription(ActionChunk, topics.POLICY_CHUNK, self._on_chunk, RELIABLE_QOS)

        self.odom_pose: np.ndarray | None = None
        self.ready = False
        self.tick = 0
        self.ticks_per_pose = max(1, int(round(1.0 / (p.pose_rate_hz * p.clock_period))))
        self.ticks_per_det = max(1, int(round(1.0 / (p.detection_rate_hz * p.clock_period))))
        self.start_tick: int | None = None
        # Data collection: the simulator's expert plays the person with the joystick (docs/bags.md).
        self.joystick = None
        if p.expert_joystick:
            from ratatouille.sim.expert_joy import ExpertJoystick
            from sensor_msgs.msg import Joy
            self._joy_type = Joy
            self.joystick = ExpertJoystick(self.episode.world, joy_mapping)
            self.joy_pub = self.create_publisher(Joy, p.joy_topic, SENSOR_QOS)
            self.ticks_per_joy = max(1, int(round(1.0 / (p.joy_rate_hz * p.clock_period))))
        self.wall_start = time.monotonic()
        self._publish_path()
        self.create_timer(p.clock_period / p.real_time_factor, self._on_tick)

    # ------------------------------------------------------------------ inputs
    def _on_odom(self, msg: Odometry) -> None:
        pose = pose_of_odometry(msg)
        if not np.all(np.isfinite(pose)):
            self.get_logger().error("non-finite fake Jackal odometry ignored", throttle_duration_sec=1.0)
            return
        self.odom_pose = pose

    def _on_chunk(self, msg: ActionChunk) -> None:
        self.have_policy = True

    def _on_status(self, msg: MuxStatus) -> None:
        if msg.active_source not in ("", "none"):
            self.ready = True

    # ------------------------------------------------------------------ loop
    @property
    def now_s(self) -> float:
        return self.tick * self.p.clock_period

    def _on_tick(self) -> None:
        if self.episode.done:
            return
        self.tick += 1
        self.clock_pub.publish(Clock(clock=_time_msg(self.now_s)))
        if self.start_tick is None:
            self._warm_up()
        elif (self.tick - self.start_tick) % self.ticks_per_step == 0:
            self.episode.step(self.odom_pose)
            if self.episode.done:
                self._finish()
                return
            if self.joystick is not None:
                self._expert_decides()
        if self.tick % self.ticks_per_pose == 0:
            self._publish_pose()
        if self.tick % self.ticks_per_det == 0:
            self._publish_humans()
        if self.joystick is not None and self.tick % self.ticks_per_joy == 0:
            self._publish_joy()

    def _expert_decides(self) -> None:
        before = self.joystick.current.override
        d = self.joystick.decide()
        if d.override != before:
            self.get_logger().info(f"expert {'takes' if d.override else 'hands back'} the joystick "
                                   f"at t={self.now_s:.2f} s")
        self._publish_joy()           # at once: the decision is for this step

    def _publish_joy(self) -> None:
        msg = self._joy_type()
        self._header(msg, "")
        msg.axes = [float(a) for a in self.joystick.current.axes]
        msg.buttons = [int(b) for b in self.joystick.current.buttons]
        self.joy_pub.publish(msg)

    def _warm_up(self) -> None:
        if self.ready and self.have_policy and self.odom_pose is not None and self.now_s >= self.p.min_warmup_s:
            self.start_tick = self.tick
            self.episode.start(self.odom_pose)
            self.get_logger().info(f"stack ready at t={self.now_s:.2f} s: episode starts")
            if self.joystick is not None:
                self._expert_decides()
        elif time.monotonic() - self.wall_start > self.p.ready_timeout:
            missing = ("fake Jackal odometry" if self.odom_pose is None else "an active mux source"
                       if not self.ready else "action chunk from the policy")
            self.get_logger().error(f"stack not ready after {self.p.ready_timeout:.0f} s (no {missing})")
            self._finish(outcome="stack_not_ready")

    # ------------------------------------------------------------------ outputs
    def _header(self, msg, frame: str) -> None:
        msg.header.stamp = _time_msg(self.now_s)
        msg.header.frame_id = frame

    def _publish_path(self) -> None:
        msg = PathMsg()
        self._header(msg, self.p.world_frame)
        world = self.episode.world
        for x, y, yaw in world.path.pose_at(np.linspace(0.0, world.length, len(world.path.points))):
            ps = PoseStamped()
            ps.header = msg.header
            ps.pose.position.x, ps.pose.position.y = float(x), float(y)
            set_yaw(ps.pose.orientation, float(yaw))
            msg.poses.append(ps)
        self.path_pub.publish(msg)

    def _current_pose(self) -> np.ndarray:
        started = self.start_tick is not None
        return self.episode.localised_pose(self.odom_pose if started else None)

    def _publish_pose(self) -> None:
        pose = self._current_pose()
        msg = Odometry()
        self._header(msg, self.p.world_frame)
        msg.child_frame_id = self.p.robot_frame
        msg.pose.pose.position.x, msg.pose.pose.position.y = float(pose[0]), float(pose[1])
        set_yaw(msg.pose.pose.orientation, float(pose[2]))
        self.pose_pub.publish(msg)

    def _publish_humans(self) -> None:
        pos, vel = self.episode.humans()
        gt = TrackedHumanArray()
        self._header(gt, self.p.world_frame)
        for i, (p, v) in enumerate(zip(pos, vel)):
            h = TrackedHuman(id=i)
            h.position.x, h.position.y = float(p[0]), float(p[1])
            h.velocity.x, h.velocity.y = float(v[0]), float(v[1])
            h.age = float(self.now_s)
            gt.humans.append(h)
        self.gt_pub.publish(gt)
        if self.ouster is not None:
            self.ouster.publish(_time_msg(self.now_s), self._sensor_pose(), pos, vel, self.now_s)
        if not self.p.publish_detections:
            return
        det = PersonDetectionArray()
        self._header(det, self.p.sensor_frame)
        offset = np.asarray(self.p.sensor_offset, dtype=np.float64)
        for x, y in self.episode.detections(self._current_pose(), offset, self.p.detection_range):
            d = PersonDetection(score=1.0)
            d.position.x, d.position.y = float(x), float(y)
            det.detections.append(d)
        self.det_pub.publish(det)

    def _sensor_pose(self) -> np.ndarray:
        """World pose (x, y, yaw) of the sensor: the robot pose and the sensor_offset mount."""
        pose, off = self._current_pose(), np.asarray(self.p.sensor_offset, dtype=np.float64)
        return compose_pose(pose, off)

    def _finish(self, outcome: str | None = None) -> None:
        result = asdict(self.episode.result())
        if outcome is not None:
            result["outcome"] = outcome
            self.exit_code = 1
        result["min_clearance"] = result["min_clearance"] if np.isfinite(result["min_clearance"]) else None
        text = json.dumps(result)
        self.result_pub.publish(String(data=text))
        if self.p.result_file:
            Path(self.p.result_file).write_text(text)
        self.get_logger().info(f"episode over: {result['outcome']} after {result['time']:.2f} s, "
                               f"{result['distance']:.2f} m, reward {result['reward']:.1f}")
        rclpy.try_shutdown()  # ends the spin; run_node exits with exit_code


def main() -> int:
    return run_node(SimBridge)


if __name__ == "__main__":
    raise SystemExit(main())
