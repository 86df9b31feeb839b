"""policy: the policy state -> the model -> a command and the predicted action chunk.

Subscribes to `/ratatouille/state` (ratatouille_msgs/PolicyState); for each fresh, well-formed
state it runs the model loaded from `checkpoint` (a policy file, see
:func:`ratatouille.policy.load_policy`), picks the most probable candidate chunk, turns it into
this step's command with :class:`ratatouille.chunk_execution.ChunkExecutor` (receding horizon
by default, `execution_mode: ensemble` for temporal ensembling) and publishes
`/ratatouille/policy/cmd_vel` (TwistStamped, frame `base_link`) and
`/ratatouille/policy/action_chunk` (ActionChunk, stamped with the state's stamp).

Safety: a watchdog (`watchdog_rate_hz`) publishes a zero command whenever the latest good
state is older than `state_timeout` (0.5 s, its header stamp against the node clock) or none
has arrived; a malformed state, a model output with NaN/inf, or a checkpoint that cannot be
loaded (missing file, wrong shapes) is logged clearly (rate-limited) and gives zero commands.
The node never exits on bad input.
"""

from __future__ import annotations

import numpy as np
import torch
from geometry_msgs.msg import TwistStamped
from rclpy.node import Node
from ratatouille_msgs.msg import ActionChunk, PolicyState as PolicyStateMsg

from ratatouille.chunk_execution import ChunkExecutionConfig, ChunkExecutor
from ratatouille.policy import load_policy
from ratatouille.state import empty_state
from ratatouille.state import collate_states

from .common import RELIABLE_QOS, declare, policy_state_from_msg, run_node, stamp_seconds


class PolicyNode(Node):
    def __init__(self):
        super().__init__("policy")
        p = declare(self, checkpoint="models/ratatouille_cpu.pt", execution_mode="receding", ensemble_m=0.1,
                    state_timeout=0.5, watchdog_rate_hz=20.0, frame_id="base_link", torch_threads=1,
                    state_topic="/ratatouille/state", cmd_topic="/ratatouille/policy/cmd_vel",
                    chunk_topic="/ratatouille/policy/action_chunk")
        self.p = p
        torch.set_num_threads(max(1, int(p["torch_threads"])))
        self.policy = None
        self.load_error = ""
        try:
            self.policy = load_policy(p["checkpoint"])
        except Exception as exc:   # CheckpointError and anything else: stay up, publish zeros
            self.load_error = f"{exc.__class__.__name__}: {exc}"
            self.get_logger().error(f"policy not loaded, publishing only zero commands: {self.load_error}")
        else:
            c = self.policy.config
            # The first forward passes are slow (allocations, kernel selection): pay for them now,
            # not on the first state while the robot waits.
            for _ in range(3):
                self.policy.predict_action_chunk(empty_state(c.state))
            self.get_logger().info(f"policy loaded from {p['checkpoint']}: head {c.head}, H = {c.horizon}, "
                                   f"execution {p['execution_mode']}")
        dt = self.policy.config.state.dt if self.policy is not None else 0.25
        try:
            exec_cfg = ChunkExecutionConfig(mode=p["execution_mode"], ensemble_m=p["ensemble_m"], dt=dt)
        except ValueError as exc:
            self.get_logger().error(f"bad execution parameters ({exc}): using receding horizon")
            exec_cfg = ChunkExecutionConfig(dt=dt)
        self.executor_ = ChunkExecutor(exec_cfg)
        self.last_good_stamp: float | None = None   # header stamp of the last state acted on
        self.stopped = True
        self.cmd_pub = self.create_publisher(TwistStamped, p["cmd_topic"], RELIABLE_QOS)
        self.chunk_pub = self.create_publisher(ActionChunk, p["chunk_topic"], RELIABLE_QOS)
        self.create_subscription(PolicyStateMsg, p["state_topic"], self._on_state, RELIABLE_QOS)
        self.create_timer(1.0 / p["watchdog_rate_hz"], self._on_watchdog)

    # ------------------------------------------------------------------ helpers
    def _now(self) -> float:
        return self.get_clock().now().nanoseconds * 1e-9

    def _publish(self, v: float, omega: float) -> None:
        msg = TwistStamped()
        msg.header.stamp = self.get_clock().now().to_msg()
        msg.header.frame_id = self.p["frame_id"]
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
        elif kind == "malformed":
            log.error(f"zero command: {why}", throttle_duration_sec=2.0)
        else:
            log.error(f"zero command: {why}", throttle_duration_sec=2.0)

    # ------------------------------------------------------------------ callbacks
    def _on_state(self, msg: PolicyStateMsg) -> None:
        if self.policy is None:
            self._publish(0.0, 0.0)
            self.get_logger().error(f"no policy loaded ({self.load_error}): zero command",
                                    throttle_duration_sec=2.0)
            return
        stamp = stamp_seconds(msg.header.stamp)
        age = self._now() - stamp
        if age > self.p["state_timeout"]:
            self._stop("stale", f"state is stale ({age:.2f} s old > {self.p['state_timeout']} s)")
            return
        try:
            state = policy_state_from_msg(msg)
            state.validate(self.policy.config.state)
        except ValueError as exc:
            self._stop("malformed", f"malformed state: {exc}")
            return
        with torch.inference_mode():
            out = self.policy(collate_states([state]))
            probs = out.probs[0].cpu().numpy()
            sel = int(np.argmax(out.logits[0].cpu().numpy()))
            chunk = out.chunks[0, sel].cpu().numpy().astype(np.float64)
        if not (np.all(np.isfinite(chunk)) and np.all(np.isfinite(probs))):
            self._stop("nan", "model output contains NaN or inf")
            return
        v, omega = self.executor_.step(chunk, stamp=stamp)
        c = self.policy.config
        v = float(np.clip(v, 0.0, c.v_max))
        omega = float(np.clip(omega, -c.omega_max, c.omega_max))
        self._publish(v, omega)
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
        chunk_msg.selected = sel
        self.chunk_pub.publish(chunk_msg)

    def _on_watchdog(self) -> None:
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
        age = self._now() - self.last_good_stamp
        if age > self.p["state_timeout"]:
            self._stop("timeout", f"no fresh state for {age:.2f} s (> {self.p['state_timeout']} s)")


def main() -> int:
    return run_node(PolicyNode)


if __name__ == "__main__":
    raise SystemExit(main())
