"""recorder: records the stack's topics into a rosbag2 MCAP bag (rosbags, no ros2 CLI needed).

A thin shell around :class:`ratatouille.bags.writer.BagWriter`. It subscribes to every
configured topic with ``raw=True`` (the CDR bytes go into the bag untouched), stamps each
message with its receipt time on the node clock (sim time with ``use_sim_time``, as
``ros2 bag record --use-sim-time``), and checkpoints the bag every ``flush_period_s`` wall
seconds so that a SIGKILL loses at most that much. Images (``record_images``) are kept one
in ``image_decimation``. A write error (full disk) is logged once with the bag's path and the
node exits with code 1; the bag stays readable up to its last checkpoint. Ctrl-C closes the
bag cleanly. The bag is created once every parameter is accepted: a refused start (exit code 2)
leaves none behind.

As ``ros2 bag record``: topics are stored under their full names (resolved in the node's
namespace: ``joy`` in ``/j100_0000`` is ``/j100_0000/joy``), and each topic's offered QoS
profiles -- those its publishers offer, read from the ROS graph when its first message arrives
(and, until then, at every flush) -- go into ``metadata.yaml`` and its MCAP channel, so that
``ros2 bag play`` republishes the latched topics (taught path, e-stop) transient local.

Parameters: :class:`RecorderParams` (``params/recorder.yaml`` holds what differs).
"""

from __future__ import annotations

import importlib
import math
import shutil
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node

from ratatouille.bags.qos import offer
from ratatouille.bags.writer import BagWriteError, BagWriter
from ratatouille.core.topics import IMAGE_TOPICS, TOPICS, TopicSpec, topic_spec

from .common import QOS_BY_NAME, ParameterError, declare_config, refuse, run_node


def message_class(msgtype: str):
    """The rclpy message class of ``pkg/msg/Name``."""
    pkg, _, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{pkg}.msg"), name)


def offered_qos(node: Node, topic: str) -> list:
    """The QoS profiles the publishers of ``topic`` offer, as the graph reports them (rosbags ``Qos``)."""
    out = []
    for info in node.get_publishers_info_by_topic(topic):
        q = info.qos_profile
        out.append(offer(int(q.history), int(q.depth), int(q.reliability), int(q.durability),
                         q.deadline.nanoseconds, q.lifespan.nanoseconds, int(q.liveliness),
                         q.liveliness_lease_duration.nanoseconds, bool(q.avoid_ros_namespace_conventions)))
    return out


@dataclass(frozen=True)
class RecorderParams:
    """The recorder's parameters.

    Parameters
    ----------
    bag : str
        Bag directory, must not exist; "" = ``runs/bags/rat_YYYYmmdd_HHMMSS``.
    topics : tuple of str
        Topics of the table in :mod:`ratatouille.core.topics` (which gives types and QoS);
        default: all of :data:`~ratatouille.core.topics.TOPICS`.
    extra_topics : tuple of str
        More topics, as ``NAME:pkg/msg/Type`` (RELIABLE subscription).
    record_images : bool
        Also record ``image_topics``, decimated.
    image_topics : tuple of str
        Default: :data:`~ratatouille.core.topics.IMAGE_TOPICS` (the Ouster images).
    image_decimation : int
        Keep one image in this many (5: 10 Hz -> 2 Hz).
    split_size_mb : float
        New file past this size; 0 = never.
    split_duration_s : float
        New file past this span of message time; 0 = never.
    flush_period_s : float
        Wall seconds between checkpoints: what a SIGKILL can lose.
    """

    bag: str = ""
    topics: tuple[str, ...] = tuple(t.name for t in TOPICS)
    extra_topics: tuple[str, ...] = ()
    record_images: bool = False
    image_topics: tuple[str, ...] = tuple(t.name for t in IMAGE_TOPICS)
    image_decimation: int = 5
    split_size_mb: float = 0.0
    split_duration_s: float = 0.0
    flush_period_s: float = 1.0

    def __post_init__(self) -> None:
        for item in self.extra_topics:
            name, sep, msgtype = item.rpartition(":")
            if not (sep and name and msgtype.count("/") == 2):
                raise ValueError(f"extra_topics entry {item!r} is not NAME:pkg/msg/Type")
        if self.image_decimation < 1:
            raise ValueError(f"image_decimation must be >= 1, got {self.image_decimation}")
        for name in ("split_size_mb", "split_duration_s"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be >= 0 (0 = never split), got {value}")
        if not (math.isfinite(self.flush_period_s) and 0 < self.flush_period_s <= MAX_FLUSH_PERIOD_S):
            raise ValueError(f"flush_period_s must be in (0, {MAX_FLUSH_PERIOD_S:g}] s (what a SIGKILL can lose), "
                             f"got {self.flush_period_s}")


#: The longest flush period accepted (s): beyond it a crash loses more than a session's minute.
MAX_FLUSH_PERIOD_S = 60.0


class Recorder(Node):
    NAME = "recorder"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, RecorderParams)
        self.exit_code = 0
        self._closed = False
        try:
            specs = [topic_spec(name) for name in p.topics if name]
            # extra_topics: "NAME:TYPE" for topics the table does not know (RELIABLE subscription).
            for item in p.extra_topics:
                name, _, msgtype = item.rpartition(":")
                specs.append(topic_spec(name, msgtype))
        except ValueError as exc:
            raise ParameterError("topics", str(exc)) from exc
        try:
            images = [topic_spec(name) for name in p.image_topics if name] if p.record_images else []
        except ValueError as exc:
            raise ParameterError("image_topics", str(exc)) from exc
        self.specs = specs + images
        # The bag's names: full, resolved in this node's namespace (and remappings), as rosbag2's.
        self.full = {t.name: self.resolve_topic_name(t.name) for t in self.specs}
        self.qos_pending = set(self.full.values())     # topics whose offers are not known yet
        try:
            self.classes = {t.name: message_class(t.msgtype) for t in self.specs}
        except (ImportError, AttributeError, ValueError) as exc:
            raise ParameterError("extra_topics", f"unknown message type: {exc}") from exc
        self.decimation = {t.name: p.image_decimation for t in images}
        self.seen = {t.name: 0 for t in images}
        self.early: list = []
        self.bag = Path(p.bag or f"runs/bags/rat_{datetime.now():%Y%m%d_%H%M%S}")
        if self.bag.exists():
            raise ParameterError("bag", f"{self.bag} exists already: not overwriting a bag")
        self.writer: BagWriter | None = None

    def start(self) -> None:
        """Create the bag and subscribe (once the node's parameters are all accepted: a refused
        start leaves no bag behind)."""
        p = self.p
        if self.bag.exists():
            raise FileExistsError(f"{self.bag} exists already: not overwriting a bag")
        # The bag folder is ours from here: a failure before the node is recording removes it
        # (and the parents it made), so it cannot block the next start ("exists already").
        made = [d for d in [self.bag, *self.bag.parents] if not d.exists()]
        try:
            self.writer = BagWriter(self.bag, [TopicSpec(self.full[t.name], t.msgtype, t.qos, t.what)
                                               for t in self.specs],
                                    split_size=int(p.split_size_mb * 1e6),
                                    split_duration=p.split_duration_s, flush_period=p.flush_period_s,
                                    custom_data={"recorder": "ratatouille_nodes.recorder"})
            for spec in self.specs:
                self.create_subscription(self.classes[spec.name], spec.name, self._callback(spec.name),
                                         QOS_BY_NAME[spec.qos], raw=True)
            self.create_timer(p.flush_period_s, self._flush)
        except BaseException:
            self._remove_unstarted(made)
            raise
        self.get_logger().info(f"recording {len(self.specs)} topics to {self.bag.resolve()}")

    def _remove_unstarted(self, made: list) -> None:
        """Close and delete a bag that never recorded (the folders in ``made`` were created for it)."""
        writer, self.writer = self.writer, None
        self._closed = True
        if writer is not None:
            try:
                writer.close()
            except Exception:  # noqa: BLE001 - it is being deleted anyway
                pass
        if made and made[0].exists():
            shutil.rmtree(made[0], ignore_errors=True)
        for d in made[1:]:
            try:
                d.rmdir()               # only while empty: never another's files
            except OSError:
                break

    def _learn_qos(self, full: str) -> None:
        """Ask the graph for ``full``'s publishers' offers (kept once some publisher is seen)."""
        offers = offered_qos(self, full)
        if offers:
            self.writer.set_offered_qos(full, offers)
            self.qos_pending.discard(full)

    def _callback(self, name: str):
        decimation = self.decimation.get(name, 1)
        topic = self.full[name]

        def on_message(data: bytes) -> None:
            if decimation > 1:
                self.seen[name] += 1
                if (self.seen[name] - 1) % decimation:
                    return
            if self.writer.failed:
                return
            if topic in self.qos_pending:
                # Its first message: the publisher that sent it is in the graph now. The offers
                # go into the topic's channel with this message and are fixed from here on.
                self._learn_qos(topic)
                self.qos_pending.discard(topic)
            stamp = self.get_clock().now().nanoseconds
            if stamp <= 0:
                # Sim time before the first /clock: keep it (a latched path arrives now) and
                # write it with the first clock time.
                self.early.append((topic, bytes(data)))
                return
            try:
                for early_topic, early in self.early:
                    self.writer.write(early_topic, stamp, early)
                self.early.clear()
                self.writer.write(topic, stamp, bytes(data))
            except BagWriteError as exc:
                self._fail(exc)

        return on_message

    def _flush(self) -> None:
        if self.writer.failed:
            return
        for topic in sorted(self.qos_pending):   # topics with publishers but no message yet
            self._learn_qos(topic)
        try:
            self.writer.flush()
        except BagWriteError as exc:
            self._fail(exc)

    def _fail(self, exc: BagWriteError) -> None:
        self.get_logger().error(str(exc.strerror or exc))
        self.exit_code = 1
        rclpy.try_shutdown()

    def close(self) -> None:
        """Close the bag (once); a failure to write its last part is logged and sets exit code 1."""
        if self._closed or self.writer is None:
            return
        self._closed = True
        try:
            self.writer.close()
            if not self.writer.failed:
                self.get_logger().info(f"bag closed: {self.writer.path} ({self.writer.message_count} messages)")
        except BagWriteError as exc:
            self.get_logger().error(str(exc.strerror or exc))
            self.exit_code = 1

    def destroy_node(self) -> None:
        if hasattr(self, "writer"):     # not when __init__ refused the parameters
            self.close()
        super().destroy_node()


def record(node: Recorder) -> int:
    """Create the bag, spin until Ctrl-C or a write failure, then close the bag (the exit code
    counts a failure to write its last part too)."""
    try:
        node.start()
    except OSError as exc:              # created since __init__ looked, or not writable
        node.exit_code = refuse(node.get_name(), f"bag: {exc}")
        return node.exit_code
    except Exception as exc:  # noqa: BLE001 - the bag it made is gone (start()); one line, exit 2
        first = (str(exc).splitlines() or [type(exc).__name__])[0]
        node.exit_code = refuse(node.get_name(), f"bag: could not start recording ({type(exc).__name__}: "
                                                 f"{first}); {node.bag} removed")
        return node.exit_code
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.close()
    return node.exit_code


def main() -> int:
    return run_node(Recorder, run=record)


if __name__ == "__main__":
    raise SystemExit(main())
