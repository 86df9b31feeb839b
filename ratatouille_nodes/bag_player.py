"""bag_player: plays a bag's input topics into the stack, owning ``/clock`` (docs/bags.md).

The ROS-free part is :mod:`ratatouille.bags.replay`: it reads the bag with the project
typestore and gives the clock schedule (every ``clock_step`` plus every message's play time).
This node waits until the stack is in the graph (``wait_for``: ``topic:subscriber count``),
then, paced at ``real_time_factor``, for each step publishes ``/clock``, waits ``settle_s`` wall
seconds so the nodes (all on ``use_sim_time``) take the new time first, and publishes the
messages of that time in bag order, again ``settle_s`` apart where the topic changes (a node
serves its ready subscriptions in its own order). Messages go out as the recorded CDR bytes, so stamps and payloads are
bit-identical to the session's. QoS per topic as ``ros2 bag play`` chooses it from the offers
the bag recorded (:func:`ratatouille.bags.qos.playback_qos`: a latched topic is played transient
local), and for a bag without offers as the recorder's table (:mod:`ratatouille.core.topics`).
A ``topics`` entry ``BAG_TOPIC:=TOPIC`` plays a bag topic under another name (a robot bag's
``/j100_0000/joy`` as the stack's ``joy``). It exits 0 after ``tail_s`` of clock past the last message
(``ends_stack`` in a stack file), 1 when the bag cannot be played (a line ``bag_player: ...`` on
stderr) or the stack never appears, 2 when it refuses its parameters (an empty ``bag`` among them),
130 on Ctrl-C. The bag is read once the parameters are accepted, before waiting for the stack.

Parameters: :class:`BagPlayerParams` (``params/bag_player.yaml`` holds what differs).
"""

from __future__ import annotations

import math
import sys
import time
from dataclasses import dataclass

from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rosgraph_msgs.msg import Clock

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from ratatouille.bags.extract import BagError
from ratatouille.bags.names import absolute
from ratatouille.bags.qos import playback_qos
from ratatouille.bags.replay import bag_offers, play_schedule, read_messages
from ratatouille.core.messages import split_seconds
from ratatouille.core.topics import BY_NAME, CLOCK, MUX_INPUTS

from .common import QOS_BY_NAME, RELIABLE_QOS, declare_config, run_node
from .recorder import message_class

#: Values of ``timing`` (:func:`ratatouille.bags.replay.play_time`).
TIMINGS = ("stamp", "receipt")


@dataclass(frozen=True)
class BagPlayerParams:
    """The bag player's parameters.

    Parameters
    ----------
    bag : str
        Bag directory (required).
    topics : tuple of str
        Input topics to play, each ``NAME`` (matched with or without a leading slash) or
        ``BAG_TOPIC:=TOPIC`` (played as ``TOPIC``); types from the bag, QoS from its recorded
        offers (else :mod:`ratatouille.core.topics`); default: the override mux's inputs,
        :data:`~ratatouille.core.topics.MUX_INPUTS`.
    timing : str
        ``stamp``: stamped messages at their header stamp (<= receipt); ``receipt``: as
        ``ros2 bag play``.
    clock_step : float
        s of sim time between ``/clock`` messages (the simulator's clock period).
    real_time_factor : float
        Sim seconds per wall second.
    settle_s : float
        Wall s between a ``/clock`` and the messages of that time, and between topics.
    lead_in_s : float
        s of clock before the first message.
    tail_s : float
        s of clock after the last message, then exit 0 (ends the stack).
    start_s : float
        Play from this far into the bag (s after its first input message).
    duration_s : float
        And this long; 0 = to the end.
    wait_for : tuple of str
        ``topic:N``: start once each topic has N subscribers in the graph.
    ready_timeout_s : float
        Wall s to wait for them, then exit 1 naming what is missing.
    match_wait_s : float
        Wall s after that, for DDS to match every publisher/subscriber pair.
    """

    bag: str = ""
    topics: tuple[str, ...] = tuple(MUX_INPUTS)
    timing: str = "stamp"
    clock_step: float = 0.01
    real_time_factor: float = 1.0
    settle_s: float = 0.003
    lead_in_s: float = 0.5
    tail_s: float = 1.0
    start_s: float = 0.0
    duration_s: float = 0.0
    wait_for: tuple[str, ...] = (f"{CLOCK}:1",)
    ready_timeout_s: float = 60.0
    match_wait_s: float = 1.0

    def __post_init__(self) -> None:
        if not self.bag:
            raise ValueError("bag is empty: give the bag directory to play")
        if self.timing not in TIMINGS:
            raise ValueError(f"timing must be one of {TIMINGS}, got {self.timing!r}")
        for name in ("clock_step", "real_time_factor", "ready_timeout_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be a finite number > 0, got {value}")
        for name in ("settle_s", "lead_in_s", "tail_s", "start_s", "duration_s", "match_wait_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be a finite number >= 0, got {value}")
        self.wanted()           # raises on a malformed wait_for entry
        self.played()           # raises on a malformed topics entry

    def played(self) -> dict[str, str]:
        """``topics`` as {bag topic: the name it is played as}."""
        out = {}
        for item in self.topics:
            if item:
                src, sep, dst = item.partition(":=")
                if sep and not (src and dst):
                    raise ValueError(f"topics entry {item!r} is not NAME or BAG_TOPIC:=TOPIC")
                out[src] = dst if sep else src
        return out

    def wanted(self) -> list[tuple[str, int]]:
        """``wait_for`` as (topic, subscriber count) pairs."""
        out = []
        for item in self.wait_for:
            if item:
                topic, sep, n = item.rpartition(":")
                if not (sep and topic and n.isdigit()):
                    raise ValueError(f"wait_for entry {item!r} is not topic:N (N subscribers)")
                out.append((topic, int(n)))
        return out


def _time_msg(t: float) -> Clock:
    msg = Clock()
    msg.clock.sec, msg.clock.nanosec = split_seconds(t)
    return msg


class BagPlayer(Node):
    NAME = "bag_player"

    def __init__(self):
        super().__init__(self.NAME)
        self.p = declare_config(self, BagPlayerParams)
        self.clock_pub = self.create_publisher(Clock, CLOCK, 10)
        self.pubs = {}
        self.steps = []
        self.count = 0

    def _qos(self, bag_topic: str, topic: str, offers: dict) -> QoSProfile:
        """``ros2 bag play``'s choice from the recorded offers; without any, the topic table's."""
        recorded = next((v for k, v in offers.items() if absolute(k) == absolute(bag_topic)), [])
        q = playback_qos(recorded)
        if q is None:
            spec = BY_NAME.get(topic) or BY_NAME.get(topic.lstrip("/"))
            return QOS_BY_NAME[spec.qos] if spec else RELIABLE_QOS
        return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=q.depth,
                          reliability=(ReliabilityPolicy.BEST_EFFORT if q.reliability == "best_effort"
                                       else ReliabilityPolicy.RELIABLE),
                          durability=(DurabilityPolicy.TRANSIENT_LOCAL if q.latched else DurabilityPolicy.VOLATILE))

    def load(self) -> None:
        """Read the bag and plan the clock; BagError when it cannot be read or has nothing to play."""
        p = self.p
        played = p.played()
        names = list(played.values())
        # (filtered again: the reader reads every topic when none of these is in the bag)
        messages = [m for m in read_messages(p.bag, played) if m.topic in names]
        if not messages:
            raise BagError(f"{p.bag}: no messages on any of the input topics {list(played)}")
        t0 = messages[0].time
        start = t0 + p.start_s
        end = start + p.duration_s if p.duration_s > 0 else None
        self.steps = play_schedule(messages, p.clock_step, p.timing, start, end, p.lead_in_s)
        if not self.steps:
            raise BagError(f"{p.bag}: no input messages between {start:.2f} s and {end} s")
        # Clock after the last message, so the stack's last answers are published and recorded.
        last = self.steps[-1].time
        k = 1
        while k * p.clock_step <= p.tail_s + 1e-9:
            self.steps.append(type(self.steps[0])(round(last + k * p.clock_step, 9)))
            k += 1
        offers = bag_offers(p.bag)
        source = {dst: src for src, dst in played.items()}
        for m in messages:
            if m.topic not in self.pubs:
                self.pubs[m.topic] = self.create_publisher(message_class(m.msgtype), m.topic,
                                                           self._qos(source[m.topic], m.topic, offers))
        self.count = sum(len(s.messages) for s in self.steps)
        self.get_logger().info(
            f"{p.bag}: {self.count} messages on {sorted(self.pubs)} from {self.steps[0].time:.2f} to "
            f"{self.steps[-1].time:.2f} s (timing {p.timing}, clock step {p.clock_step} s, "
            f"x{p.real_time_factor} real time)")

    def _check_running(self) -> None:
        """ExternalShutdownException once Ctrl-C (rclpy's signal handler) has shut the context down."""
        if not self.context.ok():
            raise ExternalShutdownException()

    def wait_for_stack(self) -> bool:
        """Until every ``topic:count`` of ``wait_for`` has that many subscribers (False on timeout)."""
        wanted = self.p.wanted()
        deadline = time.monotonic() + self.p.ready_timeout_s
        while True:
            self._check_running()
            missing = [(t, n, self.count_subscribers(t)) for t, n in wanted if self.count_subscribers(t) < n]
            if not missing:
                break
            if time.monotonic() > deadline:
                self.get_logger().error("stack not ready after {:.0f} s: {}".format(
                    self.p.ready_timeout_s, ", ".join(f"{t} has {have}/{n} subscribers" for t, n, have in missing)))
                return False
            time.sleep(0.05)
        # The graph shows the nodes; give DDS time to match every pair before time starts.
        time.sleep(self.p.match_wait_s)
        self._check_running()
        return True

    def play(self) -> None:
        rtf, settle = self.p.real_time_factor, self.p.settle_s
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
            self._check_running()
            self.clock_pub.publish(_time_msg(step.time))
            previous = CLOCK
            for m in step.messages:
                if m.topic != previous:
                    # A node takes ready subscriptions in its own order, not in bag order: give
                    # it time to take the clock, and each topic, before the next topic arrives.
                    time.sleep(settle)
                    self._check_running()
                    previous = m.topic
                self.pubs[m.topic].publish(m.raw)
        self.get_logger().info(f"played {self.count} messages, bag time {t_first:.2f}-{self.steps[-1].time:.2f} s "
                               f"in {time.monotonic() - wall0:.1f} s wall ({late:.2f} s of it behind schedule)")


def play_bag(node: BagPlayer) -> int:
    """Read the bag, wait for the stack, play: 0, 1 (bad bag, stack never ready) or 130 (Ctrl-C)."""
    try:
        node.load()
        if not node.wait_for_stack():
            return 1
        node.play()
        return 0
    except BagError as exc:
        print(f"bag_player: {exc}", file=sys.stderr, flush=True)
        return 1
    except (KeyboardInterrupt, ExternalShutdownException):
        return 130
    except Exception:
        if node.context.ok():
            raise
        return 130              # a publish or graph query that met the Ctrl-C shutdown


def main(argv=None) -> int:
    return run_node(BagPlayer, argv, run=play_bag)


if __name__ == "__main__":
    raise SystemExit(main())
