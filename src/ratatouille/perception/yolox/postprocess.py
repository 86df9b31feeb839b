"""From decoded YOLOX predictions to boxes: score threshold, then OpenCV's NMS."""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

#: IoU above which NMS suppresses the lower-scored of two boxes: YOLOX's own value. Raising it does
#: not find the people of groups the shipped detector misses (experiments/detector_nms.py).
NMS_IOU = 0.45


@dataclass
class Detections:
    """Boxes of one image: ``boxes`` (M, 4) x_min, y_min, x_max, y_max in pixels, ``scores`` (M,),
    ``classes`` (M,) int."""

    boxes: np.ndarray
    scores: np.ndarray
    classes: np.ndarray

    def __len__(self) -> int:
        return len(self.scores)


def postprocess(pred: np.ndarray, score_threshold: float = 0.3, nms_iou: float = NMS_IOU,
                classes: tuple | None = None, max_detections: int = 100,
                image_size: tuple | None = None) -> Detections:
    """Decoded predictions of one image (N, 5 + C) -> detections after per-class NMS.

    Parameters
    ----------
    pred : ndarray (N, 5 + C)
        cx, cy, w, h, objectness, class scores (the eval-mode output of :class:`YOLOX`).
    score_threshold : float
        Keep predictions with objectness x best class score at least this.
    nms_iou : float
        IoU above which a lower-scored box of the same class is suppressed.
    classes : tuple of int, optional
        Only these class ids (e.g. ``(0,)`` = person for COCO models).
    max_detections : int
    image_size : (width, height), optional
        Clip the boxes to the image (a wild size regression must not leave it).

    Notes
    -----
    Non-maximum suppression is ``cv2.dnn.NMSBoxesBatched`` (class-aware), not hand-written.
    """
    pred = np.asarray(pred, dtype=np.float32)
    cls_scores = pred[:, 5:]
    if classes is not None:
        mask = np.zeros(cls_scores.shape[1], dtype=bool)
        mask[list(classes)] = True
        cls_scores = np.where(mask[None, :], cls_scores, 0.0)
    cls = np.argmax(cls_scores, axis=1)
    score = pred[:, 4] * cls_scores[np.arange(len(pred)), cls]
    keep = score >= score_threshold
    empty = Detections(np.zeros((0, 4), np.float32), np.zeros(0, np.float32), np.zeros(0, np.int64))
    if not np.any(keep):
        return empty
    p, score, cls = pred[keep], score[keep], cls[keep]
    xywh = np.stack([p[:, 0] - p[:, 2] / 2, p[:, 1] - p[:, 3] / 2, p[:, 2], p[:, 3]], axis=1)
    idx = cv2.dnn.NMSBoxesBatched(xywh.tolist(), score.tolist(), cls.tolist(), float(score_threshold),
                                  float(nms_iou), top_k=int(max_detections))
    idx = np.asarray(idx, dtype=np.int64).reshape(-1)
    if idx.size == 0:
        return empty
    idx = idx[np.argsort(-score[idx], kind="stable")][:max_detections]
    boxes = np.stack([xywh[idx, 0], xywh[idx, 1], xywh[idx, 0] + xywh[idx, 2], xywh[idx, 1] + xywh[idx, 3]], axis=1)
    if image_size is not None:
        boxes[:, [0, 2]] = np.clip(boxes[:, [0, 2]], 0, image_size[0])
        boxes[:, [1, 3]] = np.clip(boxes[:, [1, 3]], 0, image_size[1])
    return Detections(boxes.astype(np.float32), score[idx].astype(np.float32), cls[idx].astype(np.int64))
