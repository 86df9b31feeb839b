"""YOLOX (Megvii, 2021) in plain torch, state-dict compatible with the official checkpoints."""

from .config import YOLOX_FAMILY, YoloxConfig, yolox_config
from .loading import StateDictMismatch, load_yolox_state_dict, load_checkpoint, save_checkpoint
from .model import YOLOX
from .postprocess import NMS_IOU, Detections, postprocess

__all__ = ["YOLOX", "YOLOX_FAMILY", "YoloxConfig", "yolox_config", "StateDictMismatch",
           "load_yolox_state_dict", "load_checkpoint", "save_checkpoint", "Detections", "NMS_IOU", "postprocess"]
