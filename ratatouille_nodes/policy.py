"""policy: the policy state -> the model -> a command and the predicted action chunk.

Subscribes to `/ratatouille/state` (ratatouille_msgs/PolicyState); for each fresh, well-formed
state it runs the model loaded from `checkpoint` (a policy file, see
:func:`ratatouille.policy.load_policy`) on the inference `backend` (:mod:`ratatouille.policy.inference`:
`onnxruntime` by default, from the `.onnx` exported beside the checkpoint or exported at start-up;
`torch`, the training code, as the reference), lets the safety shield
(:class:`ratatouille.core.shield.SafetyShield`, parameters `shield.*`, on by default) pick the
most probable candidate chunk that keeps `shield.margin` from the state's humans (slowed down, or
a stop, when none does), turns it into this step's command with
:class:`ratatouille.core.chunk_execution.ChunkExecutor` (receding horizon by default,
`execution_mode: ensemble` for temporal ensembling) and publishes `/ratatouille/policy/cmd_vel`
(TwistStamped, frame `base_link`), `/ratatouille/policy/action_chunk` (ActionChunk, the executed
chunk, stamped with the state's stamp), `/ratatouille/policy/shield` (ShieldStatus: the chosen
mode, its probability rank, its predicted clearance, whether the shield intervened) and
`/ratatouille/policy/candidates` (ActionChunk holding every mode the model predicted: `v`, `omega`
of K x H row-major, the K probabilities, `selected` the executed mode or K when the shield stopped;
what the markers node draws; `candidates_topic: ""` turns it off).

A SCAND checkpoint (``encoder: bev``, docs/scand.md) sees the crowd as the LiDAR's bird's-eye
view instead of the state's tracked people: the node then also subscribes to `/ouster/metadata`
and `/ouster/range_image` and builds the view from the newest scan
(:func:`ratatouille.perception.bev.bev_from_scan`; the sensor's mount `sensor_xyz`,
`sensor_rpy` and the ground's height `ground_z` in `base_link`). A state with no scan within
`scan_timeout` of its stamp gives a zero command, as a stale state does. The stack runs either
kind of model by changing `checkpoint`.

Threads: inference and the watchdog sit in separate callback groups, with one lock ordering
what they share (the plan, the last good stamp, the command publisher). `callback_threads: 2`
runs them on a two-thread executor, so inference never waits behind a watchdog tick; the default
`callback_threads: 1` runs them in turn on one thread, because rclpy's multi-threaded executor
measured about 10 ms slower from state to command (bench/pipeline_latency.py, docs/inference.md)
while a watchdog tick it could wait behind takes microseconds.

Safety: a watchdog (`watchdog_rate_hz`) publishes a zero command whenever the latest good
state is older than `state_timeout` (0.5 s, its header stamp against the node clock) or none
has arrived; a malformed state, a model output with NaN/inf, or a checkpoint that cannot be
loaded (missing file, wrong shapes) is logged clearly (rate-limited) and gives zero commands.
The node never exits on bad input.
"""

from __future__ import annotations

from dataclasses import dataclass

import threading

import numpy as np
from geometry_msgs.msg import TwistStamped
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup
from rclpy.node import Node
from ratatouille_msgs.msg import ActionChunk, PolicyState as PolicyStateMsg, ShieldStatus
from sensor_msgs.msg import Image
from std_msgs.msg import String

from ratatouille.core import topics
from ratatouille.core.chunk_execution import MODES, ChunkExecutionConfig, ChunkExecutor
from ratatouille.core.contract import SHIPPED_POLICY
from ratatouille.core.messages import image_array, policy_state_from_msg, stamp_seconds
from ratatouille.core.shield import SafetyShield, ShieldConfig
from ratatouille.core.state import empty_state
from ratatouille.policy.inference import BACKENDS, load_inference

from .common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, declare_config, node_now, run_node


@dataclass(frozen=True)
class PolicyNodeParams:
    """The node's parameters; the period comes from the checkpoint (its state contract)."""

    checkpoint: str = SHIPPED_POLICY
    backend: str = "onnxruntime"        # or "torch" (ratatouille.policy.inference)
    onnx_file: str = ""                 # "" = the .onnx beside the checkpoint (checked by hash)
    execution_mode: str = "receding"    # or "ensemble" (ratatouille.core.chunk_execution)
    ensemble_m: float = 0.1
    state_timeout: float = 0.5
    watchdog_rate_hz: float = 20.0
    frame_id: str = "base_link"
    threads: int = 1                    # inference threads (the node shares two cores with the stack)
    callback_threads: int = 1           # 1: inference and watchdog in turn (measured faster); 2: apart
    state_topic: str = topics.STATE
    cmd_topic: str = topics.POLICY_COMMAND
    chunk_topic: str = topics.POLICY_CHUNK
    shield_topic: str = topics.POLICY_SHIELD
    candidates_topic: str = topics.POLICY_CANDIDATES
    # BEV (SCAND) checkpoints only: the LiDAR scan and where the sensor sits.
    range_topic: str = topics.RANGE_IMAGE
    metadata_topic: str = topics.OUSTER_METADATA
    scan_timeout: float = 0.5           # s between a state's stamp and the newest scan's
    sensor_xyz: tuple = (0.0, 0.0, 0.0)   # os_sensor in base_link (m), as the tracker's
    sensor_rpy: tuple = (0.0, 0.0, 0.0)   # (rad)
    ground_z: float = -0.55             # the ground's z in base_link (m): the simulated OS0-128's

    def __post_init__(self) -> None:
        if self.execution_mode not in MODES:
            raise ValueError(f"execution_mode must be one of {MODES}, got {self.execution_mode!r}")
        if not self.ensemble_m >= 0:
            raise ValueError(f"ensemble_m must be >= 0, got {self.ensemble_m}")
        if not self.state_timeout > 0:
            raise ValueError(f"state_timeout must be > 0, got {self.state_timeout}")
        if not self.watchdog_rate_hz > 0:
            raise ValueError(f"watchdog_rate_hz must be > 0, got {self.watchdog_rate_hz}")
        if self.backend not in BACKENDS:
            raise ValueError(f"backend must be one of {BACKENDS}, got {self.backend!r}")
        if self.threads < 1:
            raise ValueError(f"threads must be >= 1, got {self.threads}")
        if not self.scan_timeout > 0:
            raise ValueError(f"scan_timeout must be > 0, got {self.scan_timeout}")
        if len(self.sensor_xyz) != 3 or len(self.sensor_rpy) != 3:
            raise ValueError("sensor_xyz and sensor_rpy need 3 values each")
        if self.callback_threads not in (1, 2):
            raise ValueError(f"callback_threads must be 1 or 2, got {self.callback_threads}")


class PolicyNode(Node):
    NAME = "policy"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, PolicyNodeParams)
        self.executor_threads = p.callback_threads     # run_node's executor (inference, watchdog)
        shield_config = declare_config(self, ShieldConfig, prefix="shield.")
        self.policy = None
        self.load_error = ""
        try:
            self.policy = load_inference(p.checkpoint, p.backend, p.threads, p.onnx_file or None)
        except Exception as exc:   # CheckpointError and anything else: stay up, publish zeros
            self.load_error = f"{exc.__class__.__name__}: {exc}"
            self.get_logger().error(f"policy not loaded, publishing only zero commands: {self.load_error}")
        else:
            c = self.policy.config
            # The first forward passes are slow (allocations, kernel selection): pay for them now,
            # not on the first state while the robot waits.
            for _ in range(3):
                self.policy.infer(empty_state(c.state))
            s = c.state
            self.get_logger().info(f"policy loaded from {p.checkpoint} on {self.policy.name}: head {c.head}, "
                                   f"H = {c.horizon}, "
                                   f"execution {p.execution_mode}; expects states every {s.dt} s with "
                                   f"{s.history_steps} history steps and {s.path_nodes_behind} + "
                                   f"{s.path_nodes_ahead} path nodes every {s.path_spacing} m")
        period = {"dt": self.policy.config.state.dt} if self.policy is not None else {}
        self.executor_ = ChunkExecutor(ChunkExecutionConfig(mode=p.execution_mode, ensemble_m=p.ensemble_m,
                                                            **period))
        # The shield checks every predicted mode against the tracked humans before the executor
        # turns the chosen chunk into this step's command (ratatouille.core.shield).
        self.shield = SafetyShield(shield_config, **period)
        self.get_logger().info(f"safety shield {'on' if shield_config.enabled else 'OFF'}: margin "
                               f"{shield_config.margin} m between surfaces")
        self.last_good_stamp: float | None = None   # header stamp of the last state acted on
        self.stopped = True
        self.cmd_pub = self.create_publisher(TwistStamped, p.cmd_topic, RELIABLE_QOS)
        self.chunk_pub = self.create_publisher(ActionChunk, p.chunk_topic, RELIABLE_QOS)
        self.shield_pub = self.create_publisher(ShieldStatus, p.shield_topic, RELIABLE_QOS)
        self.candidates_pub = (self.create_publisher(ActionChunk, p.candidates_topic, RELIABLE_QOS)
                               if p.candidates_topic else None)
        self.lock = threading.Lock()
        self.create_subscription(PolicyStateMsg, p.state_topic, self._on_state, RELIABLE_QOS,
                                 callback_group=MutuallyExclusiveCallbackGroup())
        self.create_timer(1.0 / p.watchdog_rate_hz, self._on_watchdog,
                          callback_group=MutuallyExclusiveCallbackGroup())
        self.projection = None
        self.scan: tuple[float, np.ndarray] | None = None    # (stamp, BEV) of the newest scan
        if self.policy is not None and self.policy.config.encoder == "bev":
            scans = MutuallyExclusiveCallbackGroup()
            self.create_subscription(String, p.metadata_topic, self._on_metadata, LATCHED_QOS, callback_group=scans)
            self.create_subscription(Image, p.range_topic, self._on_scan, SENSOR_QOS, callback_group=scans)
            self.get_logger().info(f"BEV policy: sees the crowd in {p.range_topic} (needs {p.metadata_topic})")

    # ------------------------------------------------------------------ helpers
    def _publish(self, v: float, omega: float) -> None:
        msg = TwistStamped()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.header.frame_id = self.p.frame_id
        msg.twist.linear.x, msg.twist.angular.z = float(v), float(omega)
        self.cmd_pub.publish(msg)

    def _stop(self, kind: str, why: str) -> None:
        """Publish zero, forget the plan, and say why (rate-limited per kind of cause)."""
        self._publish(0.0, 0.0)
        self.executor_.reset()
        self.last_good_stamp = None
        if not self.stopped:
            self.get_logger().warn(f"stopping the robot: {why}")
        self.stopped = True
        # One logging call site per cause, so one cause's throttle never hides another.
        log = self.get_logger()
        if kind == "timeout":
            log.warn(f"zero command: {why}", throttle_duration_sec=2.0)
        elif kind == "stale":
            log.warn(f"zero command: {why}", throttle_duration_sec=2.0)
        elif kind == "scan":
            log.warn(f"zero command: {why}", throttle_duration_sec=2.0)
        elif kind == "malformed":
            log.error(f"zero command: {why}", throttle_duration_sec=2.0)
        else:
            log.error(f"zero command: {why}", throttle_duration_sec=2.0)

    # ------------------------------------------------------------------ callbacks
    def _on_state(self, msg: PolicyStateMsg) -> None:
        if self.policy is None:
            with self.lock:
                self._publish(0.0, 0.0)
            self.get_logger().error(f"no policy loaded ({self.load_error}): zero command",
                                    throttle_duration_sec=2.0)
            return
        stamp = stamp_seconds(msg.header.stamp)
        age = node_now(self) - stamp
        if age > self.p.state_timeout:
            with self.lock:
                self._stop("stale", f"state is stale ({age:.2f} s old > {self.p.state_timeout} s)")
            return
        try:
            state = policy_state_from_msg(msg)
            state.validate(self.policy.config.state)
        except ValueError as exc:
            with self.lock:
                self._stop("malformed", f"malformed state: {exc}")
            return
        bev = None
        if self.policy.config.encoder == "bev":
            scan = self.scan
            if scan is None or abs(stamp - scan[0]) > self.p.scan_timeout:
                with self.lock:
                    self._stop("scan", "no LiDAR scan" + ("" if scan is None else
                               f" within {self.p.scan_timeout} s of the state ({stamp - scan[0]:+.2f} s)"))
                return
            bev = scan[1]
        # Inference runs outside the lock: the watchdog may check the clock meanwhile.
        probs, modes = self.policy.infer(state, bev)     # every candidate (K,), (K, H, 2)
        with self.lock:
            self._act(msg, stamp, state, probs, modes)

    def _act(self, msg: PolicyStateMsg, stamp: float, state, probs: np.ndarray, modes: np.ndarray) -> None:
        """The shield, the executor and the publications of one state's model output (under the lock)."""
        sel = int(np.argmax(probs))
        if not (np.all(np.isfinite(modes)) and np.all(np.isfinite(probs))):
            self._stop("nan", "model output contains NaN or inf")
            return
        decision = self.shield.decide(probs, modes, state)
        chunk = decision.chunk
        v, omega = self.executor_.step(chunk, stamp=stamp)
        c = self.policy.config
        v = float(np.clip(v, 0.0, c.v_max))
        omega = float(np.clip(omega, -c.omega_max, c.omega_max))
        self._publish(v, omega)              # the command first: the rest is for observers
        self._publish_shield(msg.header, decision)
        self.last_good_stamp = stamp
        if self.stopped:
            self.get_logger().info("fresh state: driving")
            self.stopped = False
        chunk_msg = ActionChunk()
        chunk_msg.header = msg.header
        chunk_msg.dt = float(c.state.dt)
        chunk_msg.v = chunk[:, 0].astype(np.float32).tolist()
        chunk_msg.omega = chunk[:, 1].astype(np.float32).tolist()
        chunk_msg.probabilities = probs.astype(np.float32).tolist()
        chunk_msg.selected = decision.mode if decision.mode >= 0 else sel
        self.chunk_pub.publish(chunk_msg)
        if self.candidates_pub is not None:
            cand = ActionChunk()
            cand.header, cand.dt = msg.header, chunk_msg.dt
            cand.v = modes[..., 0].astype(np.float32).ravel().tolist()          # K x H, row-major
            cand.omega = modes[..., 1].astype(np.float32).ravel().tolist()
            cand.probabilities = chunk_msg.probabilities
            # the executed mode; K (none of them) when the shield stopped the robot
            cand.selected = int(decision.mode) if decision.mode >= 0 else len(probs)
            self.candidates_pub.publish(cand)

    def _on_metadata(self, msg: String) -> None:
        from ratatouille.perception.ouster import MetadataError, OusterMetadata, Projection

        try:
            self.projection = Projection(OusterMetadata.from_json(msg.data))
        except (MetadataError, TypeError, ValueError, OverflowError) as exc:
            self.projection = self.scan = None
            self.get_logger().error(f"bad sensor metadata on {self.p.metadata_topic}: {exc}; no BEV, zero commands",
                                    throttle_duration_sec=2.0)

    def _on_scan(self, msg: Image) -> None:
        from ratatouille.perception.bev import bev_from_scan

        if self.projection is None:
            self.get_logger().warn(f"range image before any valid {self.p.metadata_topic}: dropped",
                                   throttle_duration_sec=2.0)
            return
        try:
            counts = image_array(msg, self.projection.origin.shape[:2])
        except ValueError as exc:
            self.get_logger().error(f"range image on {self.p.range_topic} rejected: {exc}", throttle_duration_sec=2.0)
            return
        bev = bev_from_scan(counts, self.projection, self.policy.config.bev, self.p.sensor_xyz,
                            self.p.sensor_rpy, self.p.ground_z)
        self.scan = (stamp_seconds(msg.header.stamp), bev)

    def _publish_shield(self, header, d) -> None:
        if d.intervened:
            self.get_logger().info(f"shield {d.action}: mode {d.mode} (rank {d.rank}), predicted clearance "
                                   f"{d.clearance:.2f} m{'; ' + d.reason if d.reason else ''}",
                                   throttle_duration_sec=1.0)
        s = ShieldStatus()
        s.header = header
        s.enabled = bool(self.shield.config.enabled)
        s.intervened = bool(d.intervened)
        s.action, s.mode, s.rank = d.action, int(d.mode), int(d.rank)
        s.probability, s.clearance, s.scale = float(d.probability), float(d.clearance), float(d.scale)
        s.reason = d.reason
        self.shield_pub.publish(s)

    def _on_watchdog(self) -> None:
        with self.lock:
            self._check_freshness()

    def _check_freshness(self) -> None:
        if self.policy is None:
            self._publish(0.0, 0.0)
            self.get_logger().error(f"no policy loaded ({self.load_error}): zero command",
                                    throttle_duration_sec=2.0)
            return
        if self.last_good_stamp is None:
            if self.stopped:
                self._publish(0.0, 0.0)
                self.get_logger().warn("waiting for a fresh state: zero command", throttle_duration_sec=5.0)
            return
        age = node_now(self) - self.last_good_stamp
        if age > self.p.state_timeout:
            self._stop("timeout", f"no fresh state for {age:.2f} s (> {self.p.state_timeout} s)")


def main() -> int:
    return run_node(PolicyNode)


if __name__ == "__main__":
    raise SystemExit(main())
