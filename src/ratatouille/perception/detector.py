"""The person detector: Ouster frame -> boxes, scores and sensor-frame 3-D positions (ROS-free).

The network runs on one of two backends (:data:`BACKENDS`), built once per image size by
:meth:`PersonDetector.prepare` (the node calls it at start-up for the configured sensor, so
the first scan does not wait for it):

``onnxruntime``
    The network exported to ONNX for that size and run by ONNX Runtime: about 2x the speed of
    the frozen trace on one CPU thread, outputs within about 2e-4 pixel of torch
    (bench/detector_latency.py measures both in one run). A checkpoint's exports sit beside it,
    one per image size (``models/x.pth`` -> ``models/x.128x1024.onnx``, written by ``ratatouille
    export-onnx``), each recording the checkpoint's SHA-256 and its size. :meth:`prepare` takes
    the matching file; with ``allow_export`` it exports in memory instead (0.7 s), which the node
    allows only when sensor metadata of another size arrives, never at start-up.
``torch``
    A TorchScript trace of the network, frozen (constants folded, BatchNorm fused), or the
    eager model with ``freeze=False``: the reference.

Frames narrower than the model's nominal width (``min_columns``; our checkpoints record it as
``meta["input"]["width"]``, 1,024 for the shipped one) are widened by repeating each column
before the network, and the boxes are mapped back. The network sees a person at a 512-column
sensor as wide as at 1,024 columns, the scale most of its training frames have: on the held-out
synthetic frames recall at 512 columns rose from 0.722 to 0.889 with the same weights
(``experiments/detector_image_scale.py``; shrinking 2,048-column frames to 1,024 lost recall, so
wider frames go in as they are). Such a frame costs what a 1,024-column frame costs.
"""

from __future__ import annotations

import io
import time
import warnings
from typing import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from .ouster import OusterMetadata, PositionRule, Projection, box_position, range_image_to_metres
from .preprocess import frame_to_tensor
from .yolox import NMS_IOU, YOLOX, load_checkpoint, postprocess


BACKENDS = ("onnxruntime", "torch")
#: ONNX opset of the detector's exports.
OPSET = 17
#: Metadata keys of an export: the checkpoint's SHA-256 and the image size, "HxW".
SHA_KEY, SIZE_KEY = "checkpoint_sha256", "image_size"
#: The sensor size the shipped exports are made for (OS0-128 in 1024x10 or 1024x20).
DEFAULT_SIZE = (128, 1024)


def column_repeat(width: int, min_columns: int) -> int:
    """How many times each column of a ``width``-column frame is repeated for a network whose
    nominal width is ``min_columns`` (1 when the frame is that wide already, or for 0)."""
    return -(-min_columns // width) if 0 < width < min_columns else 1


def widen(image: np.ndarray, repeat: int) -> np.ndarray:
    """``image`` (H, W) with each column repeated ``repeat`` times: (H, W * repeat)."""
    return image if repeat == 1 else np.repeat(image, repeat, axis=1)


def unwiden_boxes(boxes: np.ndarray, repeat: int) -> np.ndarray:
    """Boxes found on a widened image, in the sensor's columns: a pixel edge u there is u / repeat."""
    if repeat == 1:
        return boxes
    out = np.array(boxes, copy=True)
    out[:, [0, 2]] /= repeat
    return out


def _whole(value, what: str) -> int:
    """``value`` if it is a whole number >= 0 (not a bool, a float or a string), else ValueError."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise ValueError(f"{what} must be a whole number >= 0, got {value!r}")
    return int(value)


def nominal_width(meta: dict) -> int:
    """The width a checkpoint's network was trained for (``meta["input"]["width"]``), 0 if none."""
    return _whole((meta.get("input") or {}).get("width", 0), "the checkpoint's meta['input']['width']")


def onnx_path_for(checkpoint: str | Path, height: int, width: int) -> Path:
    """``models/x.pth`` -> ``models/x.128x1024.onnx``."""
    p = Path(checkpoint)
    return p.with_name(f"{p.stem}.{height}x{width}.onnx")


def export_onnx(model: YOLOX, height: int, width: int, checkpoint_sha256: str = "") -> bytes:
    """The network as an ONNX model for (1, 3, ``height``, ``width``) images, with its provenance."""
    import onnx   # export-time only

    buffer = io.BytesIO()
    with warnings.catch_warnings(), torch.no_grad():
        warnings.simplefilter("ignore")     # the tracer's notes on Python-int shapes: fixed here
        torch.onnx.export(model.eval(), (torch.zeros(1, 3, height, width),), buffer, dynamo=False,
                          opset_version=OPSET, input_names=["image"], output_names=["predictions"])
    proto = onnx.load_from_string(buffer.getvalue())
    for key, value in ((SHA_KEY, checkpoint_sha256), (SIZE_KEY, f"{height}x{width}")):
        entry = proto.metadata_props.add()
        entry.key, entry.value = key, value
    return proto.SerializeToString()


def write_onnx(checkpoint: str | Path, height: int, width: int, out: str | Path | None = None,
               name: str | None = None) -> Path:
    """Export the detector checkpoint for ``height`` x ``width`` images beside it (or to ``out``)."""
    from ratatouille.core.contract import file_sha256

    model, _ = load_checkpoint(checkpoint, name)
    out = Path(out) if out else onnx_path_for(checkpoint, height, width)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_bytes(export_onnx(model, height, width, file_sha256(checkpoint)))
    tmp.replace(out)
    return out


def _session(model: bytes, threads: int):
    import onnxruntime as ort

    options = ort.SessionOptions()
    options.intra_op_num_threads = threads
    options.inter_op_num_threads = 1
    options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    options.log_severity_level = 3
    return ort.InferenceSession(model, options, providers=["CPUExecutionProvider"])


def _onnx_runner(model: bytes, threads: int) -> Callable[[torch.Tensor], np.ndarray]:
    """An ONNX Runtime session of an exported network: x -> (N, 5 + C)."""
    session = _session(model, threads)
    return lambda x: session.run(None, {"image": x.numpy()})[0][0]


def check_export(path: Path, checkpoint_sha256: str, height: int, width: int) -> bytes:
    """The bytes of the export at ``path`` if it is this checkpoint's for this size; ValueError saying why not."""
    fix = f"`ratatouille export-onnx CHECKPOINT --size {height}x{width}` writes it"
    if not path.is_file():
        raise ValueError(f"{path}: no ONNX export for {height} x {width} images ({fix})")
    data = path.read_bytes()
    try:
        found = _session(data, 1).get_modelmeta().custom_metadata_map
    except Exception as exc:  # noqa: BLE001 - ONNX Runtime's own exception types
        raise ValueError(f"{path}: ONNX Runtime cannot load it ({str(exc).splitlines()[0][:160]})") from None
    if found.get(SHA_KEY) != checkpoint_sha256:
        raise ValueError(f"{path} was exported from another checkpoint ({fix})")
    if found.get(SIZE_KEY) != f"{height}x{width}":
        raise ValueError(f"{path} is for {found.get(SIZE_KEY)} images, not {height}x{width} ({fix})")
    return data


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
    backend : {"onnxruntime", "torch"}
        See the module docstring.
    freeze : bool
        torch backend: run a TorchScript trace of the network, frozen (constants folded,
        BatchNorm fused) for the metadata's image size: about 1.5x faster on CPU than eager mode
        (bench/detector_latency.py); outputs agree to about 1e-4 pixel.
    threads : int
        onnxruntime backend: the session's threads (torch's are set process-wide by the caller).
    min_columns : int
        Frames narrower than this are widened by a whole-number column repetition to at least
        this many columns (see the module docstring); 0 = frames go in as they are.
        :meth:`from_checkpoint` takes the checkpoint's nominal width when it is not given (or None).
    source : Path, optional
        The checkpoint file the model came from: its exports are looked up beside it.
    """

    def __init__(self, model: YOLOX, channels: str = "reflec_range", person_class: int = 0,
                 score_threshold: float = 0.3, nms_iou: float = NMS_IOU, rule: PositionRule = PositionRule(),
                 freeze: bool = True, backend: str = "onnxruntime", threads: int = 1,
                 min_columns: int = 0, source: str | Path | None = None):
        if backend not in BACKENDS:
            raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
        self.min_columns = _whole(min_columns, "min_columns")
        self._repeat = 1
        self.model = model.eval()
        self.freeze = freeze
        self.backend = backend
        self.threads = threads
        self.source = Path(source) if source else None
        self._source_sha = None
        self._net: Callable[[torch.Tensor], np.ndarray] | None = None
        self._runners: dict[tuple[int, int], Callable[[torch.Tensor], np.ndarray]] = {}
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
        if kwargs.get("min_columns") is None:
            kwargs["min_columns"] = nominal_width(meta)
        return cls(model, source=path, **kwargs)

    def column_repeat(self, width: int) -> int:
        """How many times each column of a ``width``-column frame is repeated for the network."""
        return column_repeat(width, self.min_columns)

    def network_size(self, height: int, width: int) -> tuple[int, int]:
        """The image size the network runs at for ``height`` x ``width`` sensor frames."""
        return height, width * self.column_repeat(width)

    def prepare(self, height: int, width: int, allow_export: bool = True) -> str:
        """Build the network runner for ``height`` x ``width`` sensor frames now (kept for later
        frames); it runs at :meth:`network_size`, whose export it looks for.

        onnxruntime backend: the checkpoint's export for that size (:func:`onnx_path_for`); when
        there is none (or the model has no file), an export in memory if ``allow_export``, else
        ValueError naming the command that writes it. Returns how it was built, for the log.
        """
        sensor = f"{height} x {width}"
        height, width = self.network_size(height, width)
        if f"{height} x {width}" != sensor:
            sensor += f" (each column repeated: {height} x {width})"
        stride = max(self.model.config.strides)
        if height % stride or width % stride:
            raise ValueError(f"image {sensor} is not a multiple of the network stride {stride}")
        if (height, width) in self._runners:
            return "built before"
        example = torch.zeros(1, 3, height, width)
        if self.backend == "onnxruntime":
            how = "from its export"
            try:
                if self.source is None:
                    raise ValueError("the model has no checkpoint file to find exports beside")
                if self._source_sha is None:
                    from ratatouille.core.contract import file_sha256
                    self._source_sha = file_sha256(self.source)
                data = check_export(onnx_path_for(self.source, height, width), self._source_sha, height, width)
            except ValueError as exc:
                if not allow_export:
                    raise
                data, how = export_onnx(self.model, height, width), f"exported in memory ({exc})"
            self._runners[height, width] = _onnx_runner(data, self.threads)
            return how
        if self.freeze:
            with torch.inference_mode():
                net = torch.jit.freeze(torch.jit.trace(self.model, example))
            self._runners[height, width] = lambda x: net(x)[0].numpy()
        else:
            self._runners[height, width] = lambda x: self.model(x)[0].numpy()
        return "traced" if self.freeze else "eager"

    def set_metadata(self, meta: OusterMetadata) -> str:
        """Use ``meta``'s sensor from now on; returns how its network was built (:meth:`prepare`)."""
        self._meta = meta
        self._proj = Projection(meta)
        self._net = None
        self._repeat = self.column_repeat(meta.width)
        size = self.network_size(meta.height, meta.width)
        stride = max(self.model.config.strides)
        if size[0] % stride or size[1] % stride:
            return "not built: the size is not a multiple of the network stride"
        how = self.prepare(meta.height, meta.width)
        self._net = self._runners[size]
        if self._repeat > 1:
            how += f"; each column repeated {self._repeat}x (the model's width is {self.min_columns})"
        return how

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
        nh, nw = h, w * self._repeat
        if nh % stride or nw % stride:
            raise ValueError(f"image {nh} x {nw} is not a multiple of the network stride {stride}")

    @torch.inference_mode()
    def detect(self, reflec: np.ndarray, range_counts: np.ndarray) -> PersonDetections:
        """Detect people in one destaggered frame (mono16 images, range in 4 mm units)."""
        self.check_frame(reflec, range_counts)
        t0 = time.perf_counter()
        k = self._repeat
        wide = (widen(reflec, k), widen(range_counts, k))
        x = frame_to_tensor(*wide, self.channels)
        t1 = time.perf_counter()
        pred = self._net(x)
        t2 = time.perf_counter()
        det = postprocess(pred, self.score_threshold, self.nms_iou, classes=(self.person_class,),
                          image_size=(wide[0].shape[1], wide[0].shape[0]))
        boxes = unwiden_boxes(det.boxes, k)
        metres = range_image_to_metres(range_counts)
        pos = np.array([box_position(b, metres, self._proj, self.rule) for b in boxes]).reshape(-1, 3)
        t3 = time.perf_counter()
        return PersonDetections(boxes, det.scores, pos, {"pre": t1 - t0, "net": t2 - t1, "post": t3 - t2})
