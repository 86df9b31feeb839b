"""bag_player: plays a bag's input topics into the stack, owning ``/clock`` (docs/bags.md).

The ROS-free part is :mod:`ratatouille.bags.replay`: it reads the bag with the project
typestore and gives the clock schedule (every ``clock_step`` plus every message's play time).
This node waits until the stack is in the graph (``wait_for``: ``topic:subscriber count``),
then, paced at ``real_time_factor``, for each step publishes ``/clock``, waits ``settle_s`` wall
seconds so the nodes (all on ``use_sim_time``) take the new time first, and publishes the
messages of that time in bag order, again ``settle_s`` apart where the topic changes (a node
serves its ready subscriptions in its own order). Messages go out as the recorded CDR bytes, so stamps and payloads are
bit-identical to the session's; QoS per topic as the recorder's table
(:mod:`ratatouille.bags.topics`). It exits 0 after ``tail_s`` of clock past the last message
(``ends_stack`` in a stack file), 1 when the bag cannot be played or the stack never appears.

Parameters: ``params/bag_player.yaml``.
"""

from __future__ import annotations

import os
import sys
import time

from ratatouille.middleware import dds_environment

dds_environment()   # loopback only, large-image Fast DDS profile: before rclpy's participant

import rclpy  # noqa: E402
from rclpy.exceptions import ParameterException  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402

from ratatouille.bags.extract import BagError  # noqa: E402
from ratatouille.bags.replay import MUX_INPUTS, play_schedule, read_messages  # noqa: E402
from ratatouille.bags.topics import topic_spec  # noqa: E402

from .common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, declare  # noqa: E402
from .recorder import message_class  # noqa: E402

QOS = {"sensor": SENSOR_QOS, "reliable": RELIABLE_QOS, "latched": LATCHED_QOS}


def _time_msg(t: float):
    msg = Clock()
    ns = int(round(t * 1e9))
    msg.clock.sec, msg.clock.nanosec = ns // 1_000_000_000, ns % 1_000_000_000
    return msg


class BagPlayer(Node):
    def __init__(self):
        super().__init__("bag_player")
        p = declare(self, bag="", topics=list(MUX_INPUTS), timing="stamp", clock_step=0.01, real_time_factor=1.0,
                    settle_s=0.003, lead_in_s=0.5, tail_s=1.0, start_s=0.0, duration_s=0.0,
                    wait_for=["/clock:1"], ready_timeout_s=60.0, match_wait_s=1.0)
        if not p["bag"]:
            raise ValueError("parameter 'bag' is empty: give the bag directory to play")
        if not p["real_time_factor"] > 0:
            raise ValueError(f"real_time_factor must be > 0, got {p['real_time_factor']}")
        self.p = p
        topics = [t for t in p["topics"] if t]
        messages = read_messages(p["bag"], topics)
        if not messages:
            raise BagError(f"{p['bag']}: no messages on any of the input topics {topics}")
        t0 = messages[0].time
        start = t0 + p["start_s"]
        end = start + p["duration_s"] if p["duration_s"] > 0 else None
        self.steps = play_schedule(messages, p["clock_step"], p["timing"], start, end, p["lead_in_s"])
        if not self.steps:
            raise BagError(f"{p['bag']}: no input messages between {start:.2f} s and {end} s")
        # Clock after the last message, so the stack's last answers are published and recorded.
        last = self.steps[-1].time
        k = 1
        while k * p["clock_step"] <= p["tail_s"] + 1e-9:
            self.steps.append(type(self.steps[0])(round(last + k * p["clock_step"], 9)))
            k += 1
        self.clock_pub = self.create_publisher(Clock, "/clock", 10)
        self.pubs = {}
        for m in messages:
            if m.topic not in self.pubs:
                spec = topic_spec(m.topic, m.msgtype)
                self.pubs[m.topic] = self.create_publisher(message_class(m.msgtype), m.topic, QOS[spec.qos])
        self.count = sum(len(s.messages) for s in self.steps)
        self.get_logger().info(
            f"{p['bag']}: {self.count} messages on {sorted(self.pubs)} from {self.steps[0].time:.2f} to "
            f"{self.steps[-1].time:.2f} s (timing {p['timing']}, clock step {p['clock_step']} s, "
            f"x{p['real_time_factor']} real time)")

    def wait_for_stack(self) -> bool:
        """Until every ``topic:count`` of ``wait_for`` has that many subscribers (False on timeout)."""
        wanted = []
        for item in self.p["wait_for"]:
            if item:
                topic, _, n = item.rpartition(":")
                wanted.append((topic, int(n)))
        deadline = time.monotonic() + self.p["ready_timeout_s"]
        while True:
            missing = [(t, n, self.count_subscribers(t)) for t, n in wanted if self.count_subscribers(t) < n]
            if not missing:
                break
            if time.monotonic() > deadline:
                self.get_logger().error("stack not ready after {:.0f} s: {}".format(
                    self.p["ready_timeout_s"], ", ".join(f"{t} has {have}/{n} subscribers" for t, n, have in missing)))
                return False
            time.sleep(0.05)
        # The graph shows the nodes; give DDS time to match every pair before time starts.
        time.sleep(self.p["match_wait_s"])
        return True

    def play(self) -> None:
        rtf, settle = self.p["real_time_factor"], self.p["settle_s"]
        t_first = self.steps[0].time
        wall0 = time.monotonic()
        due, previous_t, late = wall0, t_first, 0.0
        for step in self.steps:
            due += (step.time - previous_t) / rtf
            previous_t = step.time
            delay = due - time.monotonic()
            if delay > 0:
                time.sleep(delay)
            else:
                # Behind (a loaded machine): go on at the normal pace from now rather than
                # burst the missed steps, which would hand the nodes clock jumps.
                late += -delay
                due = time.monotonic()
            self.clock_pub.publish(_time_msg(step.time))
            previous = "/clock"
            for m in step.messages:
                if m.topic != previous:
                    # A node takes ready subscriptions in its own order, not in bag order: give
                    # it time to take the clock, and each topic, before the next topic arrives.
                    time.sleep(settle)
                    previous = m.topic
                self.pubs[m.topic].publish(m.raw)
        self.get_logger().info(f"played {self.count} messages, bag time {t_first:.2f}-{self.steps[-1].time:.2f} s "
                               f"in {time.monotonic() - wall0:.1f} s wall ({late:.2f} s of it behind schedule)")


def main(argv=None) -> int:
    if os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE") != "LOCALHOST":
        print("refusing to start: ROS_AUTOMATIC_DISCOVERY_RANGE must be LOCALHOST", file=sys.stderr)
        return 2
    rclpy.init(args=argv if argv is not None else sys.argv)
    node = None
    try:
        node = BagPlayer()
        if not node.wait_for_stack():
            return 1
        node.play()
        return 0
    except (BagError, ValueError, ParameterException) as exc:
        print(f"bag_player: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130
    finally:
        if node is not None:
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()


if __name__ == "__main__":
    raise SystemExit(main())
