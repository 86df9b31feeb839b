"""recorder: records the stack's topics into a rosbag2 MCAP bag (rosbags, no ros2 CLI needed).

A thin shell around :class:`ratatouille.bags.writer.BagWriter`. It subscribes to every
configured topic with ``raw=True`` (the CDR bytes go into the bag untouched), stamps each
message with its receipt time on the node clock (sim time with ``use_sim_time``, as
``ros2 bag record --use-sim-time``), and checkpoints the bag every ``flush_period`` wall
seconds so that a SIGKILL loses at most that much. Images (``record_images``) are kept one
in ``image_decimation``. A write error (full disk) is logged once with the bag's path and the
node exits with code 1; the bag stays readable up to its last checkpoint. Ctrl-C closes the
bag cleanly.

Parameters: ``params/recorder.yaml``.
"""

from __future__ import annotations

import importlib
import sys
from datetime import datetime
from pathlib import Path

import rclpy
from rclpy.exceptions import ParameterException
from rclpy.node import Node

from ratatouille.bags.topics import IMAGE_TOPICS, TOPICS, topic_spec
from ratatouille.bags.writer import BagWriteError, BagWriter

from .common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS, declare, run_node

QOS = {"sensor": SENSOR_QOS, "reliable": RELIABLE_QOS, "latched": LATCHED_QOS}


def message_class(msgtype: str):
    """The rclpy message class of ``pkg/msg/Name``."""
    pkg, _, name = msgtype.split("/")
    return getattr(importlib.import_module(f"{pkg}.msg"), name)


class Recorder(Node):
    def __init__(self):
        super().__init__("recorder")
        p = declare(self, bag="", topics=[t.name for t in TOPICS], extra_topics=[""], record_images=False,
                    image_topics=[t.name for t in IMAGE_TOPICS], image_decimation=5, split_size_mb=0.0,
                    split_duration_s=0.0, flush_period_s=1.0)
        self.exit_code = 0
        specs = [topic_spec(name) for name in p["topics"] if name]
        # extra_topics: "NAME:TYPE" for topics the table does not know (RELIABLE subscription).
        for item in p["extra_topics"]:
            if item:
                name, sep, msgtype = item.rpartition(":")
                if not sep:
                    raise ValueError(f"extra_topics entry {item!r} is not NAME:pkg/msg/Type")
                specs.append(topic_spec(name, msgtype))
        images = [topic_spec(name) for name in p["image_topics"] if name] if p["record_images"] else []
        if p["image_decimation"] < 1:
            raise ValueError(f"image_decimation must be >= 1, got {p['image_decimation']}")
        self.decimation = {t.name: int(p["image_decimation"]) for t in images}
        self.seen = {t.name: 0 for t in images}
        self.early: list = []
        bag = p["bag"] or f"runs/bags/rat_{datetime.now():%Y%m%d_%H%M%S}"
        self.writer = BagWriter(bag, specs + images, split_size=int(p["split_size_mb"] * 1e6),
                                split_duration=p["split_duration_s"], flush_period=p["flush_period_s"],
                                custom_data={"recorder": "ratatouille_nodes.recorder"})
        for spec in specs + images:
            self.create_subscription(message_class(spec.msgtype), spec.name, self._callback(spec.name),
                                     QOS[spec.qos], raw=True)
        self.create_timer(p["flush_period_s"], self._flush)
        self.get_logger().info(f"recording {len(specs) + len(images)} topics to {Path(bag).resolve()}")

    def _callback(self, topic: str):
        decimation = self.decimation.get(topic, 1)

        def on_message(data: bytes) -> None:
            if decimation > 1:
                self.seen[topic] += 1
                if (self.seen[topic] - 1) % decimation:
                    return
            if self.writer.failed:
                return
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
        try:
            self.writer.flush()
        except BagWriteError as exc:
            self._fail(exc)

    def _fail(self, exc: BagWriteError) -> None:
        self.get_logger().error(str(exc.strerror or exc))
        self.exit_code = 1
        rclpy.try_shutdown()

    def destroy_node(self) -> None:
        try:
            self.writer.close()
            if not self.writer.failed:
                self.get_logger().info(f"bag closed: {self.writer.path} ({self.writer.message_count} messages)")
        except BagWriteError as exc:
            self.get_logger().error(str(exc.strerror or exc))
            self.exit_code = 1
        super().destroy_node()


def main() -> int:
    try:
        return run_node(Recorder)
    except (ValueError, ParameterException, FileExistsError) as exc:
        print(f"recorder: refusing to start: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
