"""detector: YOLOX person detection on the Ouster images -> sensor-frame person detections.

Subscribes to `/ouster/reflec_image` and `/ouster/range_image` (sensor_msgs/Image mono16,
SensorDataQoS, destaggered, as ouster-ros publishes them) and `/ouster/metadata` (std_msgs/String
JSON, reliable + transient local). The two images of one scan carry the same stamp; they are
paired by stamp (within `pair_tolerance`), run through
:class:`ratatouille.perception.detector.PersonDetector` and published as
ratatouille_msgs/PersonDetectionArray on `/ratatouille/detections` (the images' stamp). Every frame
is answered, an empty array included.

Frames: the positions are computed in the sensor frame (``os_sensor``: the metadata's
``lidar_to_sensor_transform`` applied) and labelled `frame_id` (default ``os_sensor``), whatever
frame the images carry (ouster-ros stamps them ``os_lidar``, 180 degrees about z from
``os_sensor``). With `frame_id` equal to `lidar_frame_id` (``os_lidar``) the positions are
transformed into the lidar frame instead, so the label always names the frame they are in.

Bad input never crashes the node and never produces output: a wrong encoding or size, images
before any metadata, unparsable metadata or metadata outside the sane bounds
(:data:`ratatouille.perception.ouster.LIDAR_COLUMNS`, ``LIDAR_RATES``, ``BEAM_COUNTS``, rows a
multiple of the network stride: checked before anything is allocated for the size), or an image whose partner never arrives (older than
`pair_window` behind the newest image) gets a clear error, rate-limited to one per
`error_period` seconds per kind.

Parameters: :class:`DetectorParams` (``params/detector.yaml`` holds what differs).
"""

from __future__ import annotations

import math
import pickle
import time
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rclpy.node import Node
from ratatouille_msgs.msg import PersonDetection, PersonDetectionArray
from sensor_msgs.msg import Image
from std_msgs.msg import String

from ratatouille.core import topics
from ratatouille.core.messages import image_array, stamp_nanoseconds

from .common import LATCHED_QOS, SENSOR_QOS, ParameterError, declare_config, run_node

# torch and the model load in __init__ (the import alone takes a second)


@dataclass(frozen=True)
class DetectorParams:
    """The detector node's parameters.

    Parameters
    ----------
    checkpoint : str
        Ours, or an official ``yolox_*.pth`` (then set ``model_name``).
    model_name : str
        Official checkpoints only: nano, tiny, s, m, l, x (COCO, person = class 0); "" for ours.
    channels : str
        Network input mode; "" = the checkpoint's own (official: gray = reflectivity x 3).
    score_threshold : float
        Objectness x person score, in [0, 1].
    nms_iou : float
        OpenCV NMS overlap, in (0, 1].
    backend : str
        Network backend: ``onnxruntime`` (default, about 2x faster) or ``torch`` (the reference);
        see :mod:`ratatouille.perception.detector`.
    threads : int
        Inference threads: the node shares the CPU with the stack.
    widen_columns : bool
        Frames narrower than the checkpoint's nominal width (its ``meta["input"]["width"]``: 1,024
        for the shipped model) go to the network with each column repeated, so that a 512-column
        sensor's people look as wide as in most training frames (recall 0.722 -> 0.889 at 512
        columns on held-out synthetic frames; models/yolox_nano_person.md). Such a frame costs
        what a 1,024-column one does, and uses that size's ONNX export. False: frames as they are.
    sensor_rows, sensor_columns : int
        The sensor's image size (beams x columns per scan, e.g. OS0-128 in 1024x10: 128 x 1024):
        the network is built for it at start-up, from the checkpoint's ONNX export for that size
        (widened, see ``widen_columns``: 128 x 512 runs the 128 x 1024 export)
        (``ratatouille export-onnx CHECKPOINT --size 128x1024``; the node refuses to start
        without it: the robot never exports at start-up), so the first scan does not wait.
        Metadata of another size still works: the network is rebuilt once for it when it arrives
        (an export in memory, logged). 0 x 0 builds nothing ahead.
    reflec_topic, range_topic, metadata_topic, detections_topic : str
    frame_id : str
        Frame of the detections (their label); positions are in the sensor frame, ``os_sensor``.
    lidar_frame_id : str
        The lidar frame's name: a `frame_id` equal to it gets the positions in the lidar frame.
    pair_tolerance : float
        s: the reflectivity and range images of one scan share a stamp (to within this).
    pair_window : float
        s: an image whose partner has not come this far behind the newest image is dropped.
    error_period : float
        s: bad-input errors are logged at most this often (per kind).
    """

    checkpoint: str = "models/yolox_nano_person.pth"
    model_name: str = ""
    channels: str = ""
    score_threshold: float = 0.4
    nms_iou: float = 0.45      # = ratatouille.perception.yolox.NMS_IOU (its owner; not imported: torch)
    backend: str = "onnxruntime"
    threads: int = 1
    widen_columns: bool = True
    sensor_rows: int = 128
    sensor_columns: int = 1024
    reflec_topic: str = topics.REFLEC_IMAGE
    range_topic: str = topics.RANGE_IMAGE
    metadata_topic: str = topics.OUSTER_METADATA
    detections_topic: str = topics.DETECTIONS
    frame_id: str = "os_sensor"
    lidar_frame_id: str = "os_lidar"
    pair_tolerance: float = 0.001
    pair_window: float = 0.3
    error_period: float = 2.0

    def __post_init__(self) -> None:
        if not self.checkpoint:
            raise ValueError("checkpoint is empty: give the detector's .pth file")
        if not self.frame_id:
            raise ValueError("frame_id is empty: name the frame of the detections (os_sensor: where they are computed)")
        if not 0.0 <= self.score_threshold <= 1.0:
            raise ValueError(f"score_threshold must be in [0, 1], got {self.score_threshold}")
        if not 0.0 < self.nms_iou <= 1.0:
            raise ValueError(f"nms_iou must be in (0, 1], got {self.nms_iou}")
        if self.backend not in ("onnxruntime", "torch"):
            raise ValueError(f"backend must be onnxruntime or torch, got {self.backend!r}")
        if self.threads < 1:
            raise ValueError(f"threads must be >= 1, got {self.threads}")
        if self.sensor_rows < 0 or self.sensor_columns < 0 or (self.sensor_rows == 0) != (self.sensor_columns == 0):
            raise ValueError(f"sensor_rows x sensor_columns must both be > 0 (or both 0: none), "
                             f"got {self.sensor_rows} x {self.sensor_columns}")
        if not (math.isfinite(self.pair_tolerance) and self.pair_tolerance >= 0.0):
            raise ValueError(f"pair_tolerance must be >= 0 s, got {self.pair_tolerance}")
        if not (math.isfinite(self.pair_window) and self.pair_window > 0.0):
            raise ValueError(f"pair_window must be > 0 s, got {self.pair_window}")
        if not self.error_period >= 0.0:
            raise ValueError(f"error_period must be >= 0 s, got {self.error_period}")


class DetectorNode(Node):
    NAME = "detector"

    def __init__(self):
        super().__init__(self.NAME)
        p = self.p = declare_config(self, DetectorParams)
        if not Path(p.checkpoint).is_file():
            raise ParameterError("checkpoint", f"{p.checkpoint}: no such file")
        import torch

        from ratatouille.perception.detector import PersonDetector
        from ratatouille.perception.ouster import MetadataError, OusterMetadata
        from ratatouille.perception.preprocess import CHANNEL_MODES

        if p.channels and p.channels not in CHANNEL_MODES:
            raise ParameterError("channels", f"unknown channel mode {p.channels!r}: \"\" (the checkpoint's) or "
                                             f"one of {CHANNEL_MODES}")
        torch.set_num_threads(p.threads)
        self._metadata_cls, self._metadata_error = OusterMetadata, MetadataError
        kwargs = {"score_threshold": p.score_threshold, "nms_iou": p.nms_iou, "backend": p.backend,
                  "threads": p.threads, "min_columns": None if p.widen_columns else 0}   # None: the checkpoint's width
        if p.channels:
            kwargs["channels"] = p.channels
        try:
            self.detector = PersonDetector.from_checkpoint(p.checkpoint, p.model_name or None, **kwargs)
        except (ValueError, RuntimeError, EOFError, pickle.UnpicklingError) as exc:
            # not a checkpoint, not a YOLOX one, or model_name does not fit it
            reason = (str(exc).splitlines()[0] if isinstance(exc, ValueError)
                      else f"not a loadable PyTorch checkpoint ({type(exc).__name__})")
            if not reason.startswith(str(p.checkpoint)):
                reason = f"{p.checkpoint}: {reason}"
            raise ParameterError("checkpoint", reason) from None
        if p.sensor_rows:
            t0 = time.monotonic()
            try:
                how = self.detector.prepare(p.sensor_rows, p.sensor_columns, allow_export=False)
            except ValueError as exc:
                raise ParameterError("checkpoint", str(exc)) from None
            repeat = self.detector.column_repeat(p.sensor_columns)
            widened = f" (each column repeated {repeat}x: the model's width is {self.detector.min_columns})" if repeat > 1 else ""
            self.get_logger().info(f"network ({p.backend}) built for {p.sensor_rows} x {p.sensor_columns} "
                                   f"images {how}{widened} in {time.monotonic() - t0:.1f} s")
        self.pending: dict[str, OrderedDict] = {"reflec": OrderedDict(), "range": OrderedDict()}
        self.frames = 0
        self._last_error: dict[str, float] = {}
        self.pub = self.create_publisher(PersonDetectionArray, p.detections_topic, SENSOR_QOS)
        self.create_subscription(String, p.metadata_topic, self._on_metadata, LATCHED_QOS)
        self.create_subscription(Image, p.reflec_topic, lambda m: self._on_image("reflec", m), SENSOR_QOS)
        self.create_subscription(Image, p.range_topic, lambda m: self._on_image("range", m), SENSOR_QOS)
        cfg = self.detector.model.config
        self.get_logger().info(f"YOLOX-{cfg.name} ({cfg.num_classes} classes, input '{self.detector.channels}') "
                               f"from {p.checkpoint}; waiting for {p.metadata_topic}")

    def _error(self, kind: str, text: str) -> None:
        """Log ``text`` unless an error of the same ``kind`` was logged less than ``error_period`` ago."""
        now = time.monotonic()
        if now - self._last_error.get(kind, -math.inf) >= self.p.error_period:
            self._last_error[kind] = now
            self.get_logger().error(text)

    def _on_metadata(self, msg: String) -> None:
        try:
            meta = self._metadata_cls.from_json(msg.data)
        except (self._metadata_error, TypeError, ValueError, OverflowError) as exc:
            self._error("metadata", f"bad sensor metadata on {self.p.metadata_topic}: {exc}; no detections "
                                    f"until valid metadata arrives")
            self.detector.clear_metadata()
            return
        stride = max(self.detector.model.config.strides)
        if meta.height % stride or meta.width % stride:
            self._error("metadata", f"sensor metadata describes {meta.height} x {meta.width} images, not a multiple "
                                    f"of the network stride {stride}; no detections")
            self.detector.clear_metadata()
            return
        t0 = time.monotonic()
        try:
            how = self.detector.set_metadata(meta)    # builds the network for this size unless built already
        except Exception as exc:  # noqa: BLE001 - torch's and ONNX Runtime's errors alike
            # The parser's bounds should make this unreachable; input never ends the node.
            first = (str(exc).splitlines() or [type(exc).__name__])[0]
            self._error("metadata", f"sensor metadata for {meta.height} x {meta.width} images ({meta.lidar_mode}) "
                                    f"could not be used: {first}; no detections")
            self.detector.clear_metadata()
            return
        level = self.get_logger().warn if how.startswith("exported") else self.get_logger().info
        level(f"sensor metadata: {meta.height} beams x {meta.width} columns ({meta.lidar_mode}); "
              f"network for that size {how} ({time.monotonic() - t0:.1f} s)")

    def _on_image(self, kind: str, msg: Image) -> None:
        meta = self.detector.metadata
        if meta is None:
            self._error("missing_metadata", f"no valid sensor metadata on {self.p.metadata_topic} yet: "
                                            f"{kind} image dropped, no detections")
            return
        try:
            arr = image_array(msg, (meta.height, meta.width))
        except ValueError as exc:
            self._error(f"image {kind}", f"{kind} image on {getattr(self.p, kind + '_topic')} rejected: {exc}")
            return
        t = stamp_nanoseconds(msg.header.stamp)
        other = "range" if kind == "reflec" else "reflec"
        tol = int(self.p.pair_tolerance * 1e9)
        match = next((s for s in self.pending[other] if abs(s - t) <= tol), None)
        if match is None:
            self.pending[kind][t] = (arr, msg.header)
            self._prune(t)
            return
        other_arr, _ = self.pending[other].pop(match)
        reflec, rng = (arr, other_arr) if kind == "reflec" else (other_arr, arr)
        self._prune(t)
        self._detect(reflec, rng, msg.header)

    def _prune(self, newest: int) -> None:
        window = int(self.p.pair_window * 1e9)
        for kind, box in self.pending.items():
            for s in [s for s in box if newest - s > window]:
                box.pop(s)
                self._error("unpaired", f"unpaired {kind} image at t={s * 1e-9:.3f} s: no "
                                        f"{'range' if kind == 'reflec' else 'reflectivity'} image with its stamp "
                                        f"within {self.p.pair_window} s; dropped, no detections")
            while len(box) > 8:
                box.popitem(last=False)

    def _detect(self, reflec: np.ndarray, rng: np.ndarray, header) -> None:
        try:
            found = self.detector.detect(reflec, rng)
        except ValueError as exc:
            self._error("image", f"frame rejected: {exc}")
            return
        out = PersonDetectionArray()
        out.header.stamp = header.stamp
        out.header.frame_id = self.p.frame_id
        positions = found.positions
        if self.p.frame_id == self.p.lidar_frame_id and len(positions):
            positions = self.detector.metadata.sensor_to_lidar(positions)   # computed in os_sensor
        for box, score, pos in zip(found.boxes, found.scores, positions):
            if not np.all(np.isfinite(pos)):
                continue            # a box with no range support cannot be placed
            d = PersonDetection(u_min=float(box[0]), v_min=float(box[1]), u_max=float(box[2]),
                                v_max=float(box[3]), score=float(score))
            d.position.x, d.position.y, d.position.z = (float(v) for v in pos)
            out.detections.append(d)
        self.pub.publish(out)
        self.frames += 1
        if self.frames == 1:
            self.get_logger().info(f"first frame: {len(out.detections)} people "
                                   f"({1e3 * sum(found.timing.values()):.0f} ms)")


def main() -> int:
    return run_node(DetectorNode)


if __name__ == "__main__":
    raise SystemExit(main())
