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
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import asdict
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

from ratatouille.sim.bridge import BridgeEpisode
from ratatouille.sim.scenarios import load_scenarios

from .common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, declare, pose_of_odometry, run_node, set_yaw


def _time_msg(t: float) -> Time:
    sec = int(math.floor(t))
    return Time(sec=sec, nanosec=int(round((t - sec) * 1e9)) % 1_000_000_000)


class SimBridge(Node):
    def __init__(self):
        super().__init__("sim_bridge")
        p = declare(self, scenarios="suite27", scenario="", seed=-1, real_time_factor=1.0,
                    clock_period=0.01, pose_rate_hz=20.0, detection_rate_hz=10.0, ready_timeout=60.0,
                    result_file="", world_frame="world", robot_frame="base_link", sensor_frame="os_sensor",
                    sensor_offset=[0.0, 0.0, 0.0], detection_range=30.0, publish_detections=True,
                    wait_for_policy=False, expert_joystick=False, min_warmup_s=0.0, joy_rate_hz=20.0, joy_topic="joy",
                    enable_button=4, enable_turbo_button=5, axis_linear=1, axis_angular=0, scale_linear=0.5,
                    scale_linear_turbo=1.0, scale_angular=1.0, scale_angular_turbo=1.0,
                    publish_images=False, image_width=1024, sensor_height=0.55, env_seed=-1)
        self.p = p
        scenarios = load_scenarios(p["scenarios"])
        chosen = [sc for sc in scenarios if sc.name == p["scenario"]] if p["scenario"] else scenarios[:1]
        if not chosen:
            raise ValueError(f"scenario {p['scenario']!r} is not in {p['scenarios']}")
        sc = chosen[0]
        seed = int(p["seed"]) if int(p["seed"]) >= 0 else int(sc.seeds[0])
        self.episode = BridgeEpisode(sc, seed)
        self.get_logger().info(f"episode {sc.name} seed {seed}: path {self.episode.world.length:.1f} m, "
                               f"{len(self.episode.world.pos)} humans")
        self.exit_code = 0

        self.clock_pub = self.create_publisher(Clock, "/clock", 10)
        self.pose_pub = self.create_publisher(Odometry, "/vtr/odometry", RELIABLE_QOS)
        self.path_pub = self.create_publisher(PathMsg, "/vtr/loc_path", LATCHED_QOS)
        self.gt_pub = self.create_publisher(TrackedHumanArray, "/ratatouille/humans_gt", RELIABLE_QOS)
        self.det_pub = self.create_publisher(PersonDetectionArray, "/ratatouille/detections", SENSOR_QOS)
        self.result_pub = self.create_publisher(String, "/ratatouille/sim/episode", LATCHED_QOS)
        # Perception mode: a simulated Ouster (images + metadata) for the detector node.
        self.ouster = None
        if p["publish_images"]:
            from .ouster_sim import SimOuster
            self.ouster = SimOuster(self, self.episode.world, p["image_width"], p["sensor_height"],
                                    int(p["env_seed"]) if int(p["env_seed"]) >= 0 else seed, p["sensor_frame"])
        self.create_subscription(Odometry, "platform/odom", self._on_odom, SENSOR_QOS)
        self.create_subscription(MuxStatus, "/ratatouille/mux/status", self._on_status, RELIABLE_QOS)
        # With a policy in the loop, "driving" means it has acted on a state (published an
        # action chunk), not merely that its watchdog publishes zeros.
        self.have_policy = not p["wait_for_policy"]
        if p["wait_for_policy"]:
            self.create_subscription(ActionChunk, "/ratatouille/policy/action_chunk", self._on_chunk, RELIABLE_QOS)

        self.odom_pose: np.ndarray | None = None
        self.ready = False
        self.tick = 0
        self.ticks_per_step = int(round(self.episode.dt / p["clock_period"]))
        self.ticks_per_pose = max(1, int(round(1.0 / (p["pose_rate_hz"] * p["clock_period"]))))
        self.ticks_per_det = max(1, int(round(1.0 / (p["detection_rate_hz"] * p["clock_period"]))))
        self.start_tick: int | None = None
        # Data collection: the simulator's expert plays the person with the joystick (docs/bags.md).
        self.joystick = None
        if p["expert_joystick"]:
            from ratatouille.bags.expert_joy import ExpertJoystick
            from ratatouille.mux import JoyMapping
            from sensor_msgs.msg import Joy
            self._joy_type = Joy
            self.joystick = ExpertJoystick(self.episode.world, JoyMapping(**{
                k: p[k] for k in ("enable_button", "enable_turbo_button", "axis_linear", "axis_angular",
                                  "scale_linear", "scale_linear_turbo", "scale_angular", "scale_angular_turbo")}))
            self.joy_pub = self.create_publisher(Joy, p["joy_topic"], SENSOR_QOS)
            self.ticks_per_joy = max(1, int(round(1.0 / (p["joy_rate_hz"] * p["clock_period"]))))
        self.wall_start = time.monotonic()
        self._publish_path()
        self.create_timer(p["clock_period"] / p["real_time_factor"], self._on_tick)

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
        return self.tick * self.p["clock_period"]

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
        if self.ready and self.have_policy and self.odom_pose is not None and self.now_s >= self.p["min_warmup_s"]:
            self.start_tick = self.tick
            self.episode.start(self.odom_pose)
            self.get_logger().info(f"stack ready at t={self.now_s:.2f} s: episode starts")
            if self.joystick is not None:
                self._expert_decides()
        elif time.monotonic() - self.wall_start > self.p["ready_timeout"]:
            missing = ("fake Jackal odometry" if self.odom_pose is None else "an active mux source"
                       if not self.ready else "action chunk from the policy")
            self.get_logger().error(f"stack not ready after {self.p['ready_timeout']:.0f} s (no {missing})")
            self._finish(outcome="stack_not_ready")

    # ------------------------------------------------------------------ outputs
    def _header(self, msg, frame: str) -> None:
        msg.header.stamp = _time_msg(self.now_s)
        msg.header.frame_id = frame

    def _publish_path(self) -> None:
        msg = PathMsg()
        self._header(msg, self.p["world_frame"])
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
        self._header(msg, self.p["world_frame"])
        msg.child_frame_id = self.p["robot_frame"]
        msg.pose.pose.position.x, msg.pose.pose.position.y = float(pose[0]), float(pose[1])
        set_yaw(msg.pose.pose.orientation, float(pose[2]))
        self.pose_pub.publish(msg)

    def _publish_humans(self) -> None:
        pos, vel = self.episode.humans()
        gt = TrackedHumanArray()
        self._header(gt, self.p["world_frame"])
        for i, (p, v) in enumerate(zip(pos, vel)):
            h = TrackedHuman(id=i)
            h.position.x, h.position.y = float(p[0]), float(p[1])
            h.velocity.x, h.velocity.y = float(v[0]), float(v[1])
            h.age = float(self.now_s)
            gt.humans.append(h)
        self.gt_pub.publish(gt)
        if self.ouster is not None:
            self.ouster.publish(_time_msg(self.now_s), self._sensor_pose(), pos, vel, self.now_s)
        if not self.p["publish_detections"]:
            return
        det = PersonDetectionArray()
        self._header(det, self.p["sensor_frame"])
        offset = np.asarray(self.p["sensor_offset"], dtype=np.float64)
        for x, y in self.episode.detections(self._current_pose(), offset, self.p["detection_range"]):
            d = PersonDetection(score=1.0)
            d.position.x, d.position.y = float(x), float(y)
            det.detections.append(d)
        self.det_pub.publish(det)

    def _sensor_pose(self) -> np.ndarray:
        """World pose (x, y, yaw) of the sensor: the robot pose and the sensor_offset mount."""
        pose, off = self._current_pose(), np.asarray(self.p["sensor_offset"], dtype=np.float64)
        c, s = math.cos(pose[2]), math.sin(pose[2])
        return np.array([pose[0] + c * off[0] - s * off[1], pose[1] + s * off[0] + c * off[1], pose[2] + off[2]])

    def _finish(self, outcome: str | None = None) -> None:
        result = asdict(self.episode.result())
        if outcome is not None:
            result["outcome"] = outcome
            self.exit_code = 1
        result["min_clearance"] = result["min_clearance"] if np.isfinite(result["min_clearance"]) else None
        text = json.dumps(result)
        self.result_pub.publish(String(data=text))
        if self.p["result_file"]:
            Path(self.p["result_file"]).write_text(text)
        self.get_logger().info(f"episode over: {result['outcome']} after {result['time']:.2f} s, "
                               f"{result['distance']:.2f} m, reward {result['reward']:.1f}")
        rclpy.try_shutdown()  # ends the spin; run_node exits with exit_code


def main() -> int:
    return run_node(SimBridge)


if __name__ == "__main__":
    raise SystemExit(main())
