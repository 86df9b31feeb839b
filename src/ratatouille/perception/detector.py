"""The person detector: Ouster frame -> boxes, scores and sensor-frame 3-D positions (ROS-free)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from .ouster import OusterMetadata, PositionRule, Projection, box_position, range_image_to_metres
from .preprocess import frame_to_tensor
from .yolox import YOLOX, load_checkpoint, postprocess


@dataclass
class PersonDetections:
    """Detections of one frame: ``boxes`` (M, 4) u_min, v_min, u_max, v_max; ``scores`` (M,);
    ``positions`` (M, 3) sensor frame, NaN rows where the range image had no support;
    ``timing`` seconds spent in pre-processing, the network and post-processing."""

    boxes: np.ndarray
    scores: np.ndarray
    positions: np.ndarray
    timing: dict = field(default_factory=dict)


class PersonDetector:
    """YOLOX on the reflectivity (and range) image plus the range-image position rule.

    Parameters
    ----------
    model : YOLOX
        In eval mode.
    channels : str
        Input channel mode (see :mod:`.preprocess`); checkpoints record theirs.
    person_class : int
        Class index of "person" (0 for COCO and for ours).
    score_threshold, nms_iou : float
    rule : PositionRule
    freeze : bool
        Run a TorchScript trace of the network, frozen (constants folded, BatchNorm fused) for the
        metadata's image size: about 1.5x faster on CPU than eager mode (bench/detector_latency.py);
        outputs agree to about 1e-4 pixel.
    """

    def __init__(self, model: YOLOX, channels: str = "reflec_range", person_class: int = 0,
                 score_threshold: float = 0.3, nms_iou: float = 0.45, rule: PositionRule = PositionRule(),
                 freeze: bool = True):
        self.model = model.eval()
        self.freeze = freeze
        self._net = None
        self.channels = channels
        self.person_class = person_class
        self.score_threshold = score_threshold
        self.nms_iou = nms_iou
        self.rule = rule
        self._proj: Projection | None = None
        self._meta: OusterMetadata | None = None

    @classmethod
    def from_checkpoint(cls, path: str | Path, name: str | None = None, **kwargs) -> "PersonDetector":
        model, meta = load_checkpoint(path, name)
        kwargs.setdefault("channels", meta.get("channels", "gray"))
        kwargs.setdefault("person_class", int(meta.get("person_class", 0)))
        return cls(model, **kwargs)

    def set_metadata(self, meta: OusterMetadata) -> None:
        self._meta = meta
        self._proj = Projection(meta)
        self._net = None
        stride = max(self.model.config.strides)
        if self.freeze and meta.height % stride == 0 and meta.width % stride == 0:
            example = torch.zeros(1, 3, meta.height, meta.width)
            with torch.inference_mode():
                self._net = torch.jit.freeze(torch.jit.trace(self.model, example))

    def clear_metadata(self) -> None:
        """Forget the sensor metadata: frames are rejected until :meth:`set_metadata` again."""
        self._meta = self._proj = self._net = None

    @property
    def metadata(self) -> OusterMetadata | None:
        return self._meta

    def check_frame(self, reflec: np.ndarray, range_counts: np.ndarray) -> None:
        """Raise ValueError when the images cannot go through the network with this metadata."""
        if self._meta is None:
            raise ValueError("no sensor metadata yet")
        h, w = self._meta.height, self._meta.width
        for name, im in (("reflectivity", reflec), ("range", range_counts)):
            if im.shape != (h, w):
                raise ValueError(f"{name} image is {im.shape[0]} x {im.shape[1]}, metadata says {h} x {w}")
        stride = max(self.model.config.strides)
        if h % stride or w % stride:
            raise ValueError(f"image {h} x {w} is not a multiple of the network stride {stride}")

    @torch.inference_mode()
    def detect(self, reflec: np.ndarray, range_counts: np.ndarray) -> PersonDetections:
        """Detect people in one destaggered frame (mono16 images, range in 4 mm units)."""
        self.check_frame(reflec, range_counts)
        t0 = time.perf_counter()
        x = frame_to_tensor(reflec, range_counts, self.channels)
        t1 = time.perf_counter()
        pred = (self._net or self.model)(x)[0].numpy()
        t2 = time.perf_counter()
        det = postprocess(pred, self.score_threshold, self.nms_iou, classes=(self.person_class,),
                          image_size=(reflec.shape[1], reflec.shape[0]))
        metres = range_image_to_metres(range_counts)
        pos = np.array([box_position(b, metres, self._proj, self.rule) for b in det.boxes]).reshape(-1, 3)
        t3 = time.perf_counter()
        return PersonDetections(det.boxes, det.scores, pos, {"pre": t1 - t0, "net": t2 - t1, "post": t3 - t2})
