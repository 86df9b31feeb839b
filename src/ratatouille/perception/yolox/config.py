"""The YOLOX family as data: depth and width multipliers, depthwise flag, classes."""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace


@dataclass(frozen=True)
class YoloxConfig:
    """One member of the YOLOX family.

    Parameters
    ----------
    name : str
        Family member ("nano", "tiny", "s", "m", "l", "x") or a custom label.
    depth : float
        Depth multiplier (number of bottlenecks per CSP layer).
    width : float
        Width multiplier (channels; the base network has 64 stem channels at width 1).
    depthwise : bool
        Depthwise-separable 3x3 convolutions (nano).
    num_classes : int
        80 for the official COCO checkpoints (class 0 = person); 1 for our person model.
    strides : tuple of int
        Output strides of the three head levels; input sides must be multiples of the largest.
    """

    name: str = "nano"
    depth: float = 0.33
    width: float = 0.25
    depthwise: bool = True
    num_classes: int = 80
    strides: tuple = (8, 16, 32)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["strides"] = list(self.strides)
        return d

    @classmethod
    def from_dict(cls, d: dict) -> "YoloxConfig":
        d = dict(d)
        d["strides"] = tuple(d.get("strides", (8, 16, 32)))
        return cls(**d)


#: The official family (YOLOX exps/default): name -> (depth, width, depthwise).
YOLOX_FAMILY: dict[str, YoloxConfig] = {
    "nano": YoloxConfig("nano", 0.33, 0.25, True),
    "tiny": YoloxConfig("tiny", 0.33, 0.375, False),
    "s": YoloxConfig("s", 0.33, 0.50, False),
    "m": YoloxConfig("m", 0.67, 0.75, False),
    "l": YoloxConfig("l", 1.0, 1.0, False),
    "x": YoloxConfig("x", 1.33, 1.25, False),
}


def yolox_config(name: str, num_classes: int = 80) -> YoloxConfig:
    """The family member ``name`` with ``num_classes`` classes (KeyError names the choices)."""
    if name not in YOLOX_FAMILY:
        raise KeyError(f"unknown YOLOX model {name!r}; choose from {sorted(YOLOX_FAMILY)}")
    return replace(YOLOX_FAMILY[name], num_classes=int(num_classes))
