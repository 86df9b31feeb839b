"""YOLOX network: CSPDarknet backbone, PAFPN neck, decoupled anchor-free head.

Module names and parameter shapes follow the official checkpoints exactly
(``backbone.backbone.*`` for CSPDarknet, ``backbone.*`` for the PAFPN, ``head.*``), so an
official ``state_dict`` loads with :func:`..loading.load_yolox_state_dict`. Written from the
published architecture (Ge et al. 2021, "YOLOX: Exceeding YOLO Series in 2021") and the key
names/shapes listed in ``test/data/yolox`` (see its README); no code of the official project is used.
"""

from __future__ import annotations

import math

import torch
from torch import nn

from .config import YoloxConfig

#: The official models use BatchNorm eps 1e-3 and momentum 0.03 (PyTorch's defaults are 1e-5, 0.1).
BN_EPS = 1e-3
BN_MOMENTUM = 0.03
#: Classification and objectness biases start at the logit of this prior (focal-loss style init).
PRIOR_PROB = 1e-2


class ConvBnAct(nn.Module):
    """Conv2d (no bias) -> BatchNorm -> SiLU; 'same' padding. Official name: ``BaseConv``."""

    def __init__(self, cin: int, cout: int, ksize: int, stride: int = 1, groups: int = 1):
        super().__init__()
        self.conv = nn.Conv2d(cin, cout, ksize, stride, (ksize - 1) // 2, groups=groups, bias=False)
        self.bn = nn.BatchNorm2d(cout, eps=BN_EPS, momentum=BN_MOMENTUM)
        self.act = nn.SiLU(inplace=True)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.act(self.bn(self.conv(x)))


class DepthwiseSeparable(nn.Module):
    """Depthwise k x k ConvBnAct (``dconv``) then pointwise 1 x 1 ConvBnAct (``pconv``)."""

    def __init__(self, cin: int, cout: int, ksize: int, stride: int = 1):
        super().__init__()
        self.dconv = ConvBnAct(cin, cin, ksize, stride, groups=cin)
        self.pconv = ConvBnAct(cin, cout, 1, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.pconv(self.dconv(x))


def conv3x3(cin: int, cout: int, stride: int, depthwise: bool) -> nn.Module:
    """The 3 x 3 convolution of a block: depthwise-separable in nano, plain otherwise."""
    return DepthwiseSeparable(cin, cout, 3, stride) if depthwise else ConvBnAct(cin, cout, 3, stride)


class Bottleneck(nn.Module):
    """1 x 1 then 3 x 3 convolution with an optional residual connection."""

    def __init__(self, cin: int, cout: int, shortcut: bool, depthwise: bool):
        super().__init__()
        self.conv1 = ConvBnAct(cin, cout, 1)
        self.conv2 = conv3x3(cout, cout, 1, depthwise)
        self.residual = shortcut and cin == cout

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        y = self.conv2(self.conv1(x))
        return x + y if self.residual else y


class CSPLayer(nn.Module):
    """Cross-stage-partial block: half the channels through ``n`` bottlenecks, half straight."""

    def __init__(self, cin: int, cout: int, n: int, shortcut: bool, depthwise: bool):
        super().__init__()
        hidden = int(cout * 0.5)
        self.conv1 = ConvBnAct(cin, hidden, 1)
        self.conv2 = ConvBnAct(cin, hidden, 1)
        self.conv3 = ConvBnAct(2 * hidden, cout, 1)
        self.m = nn.Sequential(*[Bottleneck(hidden, hidden, shortcut, depthwise) for _ in range(n)])

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.conv3(torch.cat([self.m(self.conv1(x)), self.conv2(x)], dim=1))


class SPPBottleneck(nn.Module):
    """Spatial pyramid pooling: max-pools of 5, 9, 13 concatenated with the input."""

    def __init__(self, cin: int, cout: int, kernels=(5, 9, 13)):
        super().__init__()
        hidden = cin // 2
        self.conv1 = ConvBnAct(cin, hidden, 1)
        self.m = nn.ModuleList([nn.MaxPool2d(k, 1, k // 2) for k in kernels])
        self.conv2 = ConvBnAct(hidden * (len(kernels) + 1), cout, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        x = self.conv1(x)
        return self.conv2(torch.cat([x] + [pool(x) for pool in self.m], dim=1))


class Focus(nn.Module):
    """Space-to-depth (2 x 2 pixel blocks into channels) then a 3 x 3 ConvBnAct."""

    def __init__(self, cin: int, cout: int):
        super().__init__()
        self.conv = ConvBnAct(cin * 4, cout, 3, 1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        # Channel order: (even row, even col), (odd row, even col), (even row, odd col), (odd, odd).
        return self.conv(torch.cat([x[..., ::2, ::2], x[..., 1::2, ::2],
                                    x[..., ::2, 1::2], x[..., 1::2, 1::2]], dim=1))


class CSPDarknet(nn.Module):
    """Backbone; returns the stride-8, 16 and 32 feature maps (dark3, dark4, dark5)."""

    def __init__(self, depth: float, width: float, depthwise: bool, in_channels: int = 3):
        super().__init__()
        c = int(width * 64)
        n = max(round(depth * 3), 1)
        self.stem = Focus(in_channels, c)
        self.dark2 = nn.Sequential(conv3x3(c, 2 * c, 2, depthwise), CSPLayer(2 * c, 2 * c, n, True, depthwise))
        self.dark3 = nn.Sequential(conv3x3(2 * c, 4 * c, 2, depthwise),
                                   CSPLayer(4 * c, 4 * c, 3 * n, True, depthwise))
        self.dark4 = nn.Sequential(conv3x3(4 * c, 8 * c, 2, depthwise),
                                   CSPLayer(8 * c, 8 * c, 3 * n, True, depthwise))
        self.dark5 = nn.Sequential(conv3x3(8 * c, 16 * c, 2, depthwise), SPPBottleneck(16 * c, 16 * c),
                                   CSPLayer(16 * c, 16 * c, n, False, depthwise))

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        x = self.dark2(self.stem(x))
        c3 = self.dark3(x)
        c4 = self.dark4(c3)
        return c3, c4, self.dark5(c4)


class PAFPN(nn.Module):
    """Path-aggregation neck: top-down then bottom-up fusion of the three backbone levels.

    The official model nests the backbone inside the neck (``backbone.backbone``).
    """

    def __init__(self, depth: float, width: float, depthwise: bool, in_channels: int = 3):
        super().__init__()
        self.backbone = CSPDarknet(depth, width, depthwise, in_channels)
        c3, c4, c5 = (int(ch * width) for ch in (256, 512, 1024))
        n = round(3 * depth)
        self.upsample = nn.Upsample(scale_factor=2, mode="nearest")
        self.lateral_conv0 = ConvBnAct(c5, c4, 1)
        self.C3_p4 = CSPLayer(2 * c4, c4, n, False, depthwise)
        self.reduce_conv1 = ConvBnAct(c4, c3, 1)
        self.C3_p3 = CSPLayer(2 * c3, c3, n, False, depthwise)
        self.bu_conv2 = conv3x3(c3, c3, 2, depthwise)
        self.C3_n3 = CSPLayer(2 * c3, c4, n, False, depthwise)
        self.bu_conv1 = conv3x3(c4, c4, 2, depthwise)
        self.C3_n4 = CSPLayer(2 * c4, c5, n, False, depthwise)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        x3, x4, x5 = self.backbone(x)
        top5 = self.lateral_conv0(x5)                                        # stride 32
        p4 = self.C3_p4(torch.cat([self.upsample(top5), x4], dim=1))
        top4 = self.reduce_conv1(p4)                                         # stride 16
        out3 = self.C3_p3(torch.cat([self.upsample(top4), x3], dim=1))       # stride 8
        out4 = self.C3_n3(torch.cat([self.bu_conv2(out3), top4], dim=1))     # stride 16
        out5 = self.C3_n4(torch.cat([self.bu_conv1(out4), top5], dim=1))     # stride 32
        return out3, out4, out5


class DecoupledHead(nn.Module):
    """Per level: a 1 x 1 stem, then separate classification and regression branches of two
    3 x 3 convolutions; objectness comes off the regression branch. Official name: ``YOLOXHead``."""

    def __init__(self, num_classes: int, width: float, depthwise: bool):
        super().__init__()
        hidden = int(256 * width)
        ins = [int(ch * width) for ch in (256, 512, 1024)]
        self.cls_convs = nn.ModuleList([nn.Sequential(conv3x3(hidden, hidden, 1, depthwise),
                                                      conv3x3(hidden, hidden, 1, depthwise)) for _ in ins])
        self.reg_convs = nn.ModuleList([nn.Sequential(conv3x3(hidden, hidden, 1, depthwise),
                                                      conv3x3(hidden, hidden, 1, depthwise)) for _ in ins])
        self.cls_preds = nn.ModuleList([nn.Conv2d(hidden, num_classes, 1) for _ in ins])
        self.reg_preds = nn.ModuleList([nn.Conv2d(hidden, 4, 1) for _ in ins])
        self.obj_preds = nn.ModuleList([nn.Conv2d(hidden, 1, 1) for _ in ins])
        # Registered last, as in the official checkpoints (their state-dict order).
        self.stems = nn.ModuleList([ConvBnAct(c, hidden, 1) for c in ins])
        bias = -math.log((1 - PRIOR_PROB) / PRIOR_PROB)
        for conv in list(self.cls_preds) + list(self.obj_preds):
            nn.init.constant_(conv.bias, bias)

    def forward(self, feats) -> list[torch.Tensor]:
        """Raw per-level maps (B, 4 + 1 + C, H, W): box (dx, dy, log w, log h), objectness, class logits."""
        out = []
        for i, f in enumerate(feats):
            x = self.stems[i](f)
            reg = self.reg_convs[i](x)
            out.append(torch.cat([self.reg_preds[i](reg), self.obj_preds[i](reg),
                                  self.cls_preds[i](self.cls_convs[i](x))], dim=1))
        return out


class YOLOX(nn.Module):
    """The YOLOX detector.

    Parameters
    ----------
    config : YoloxConfig
    in_channels : int
        Image channels (3 for the official checkpoints).

    Notes
    -----
    ``forward`` returns, in eval and train mode alike, the decoded predictions
    (B, N, 5 + C): box centre x, y and width, height in input pixels, then objectness and class
    scores after a sigmoid (eval mode: the official ``decode_in_inference`` output). For
    training use :meth:`raw_levels` and :func:`..loss.yolox_loss`.
    """

    def __init__(self, config: YoloxConfig, in_channels: int = 3):
        super().__init__()
        self.config = config
        self.backbone = PAFPN(config.depth, config.width, config.depthwise, in_channels)
        self.head = DecoupledHead(config.num_classes, config.width, config.depthwise)
        self._grid_cache: dict = {}

    def raw_levels(self, x: torch.Tensor) -> list[torch.Tensor]:
        return self.head(self.backbone(x))

    def grids(self, shapes, device, dtype) -> tuple[torch.Tensor, torch.Tensor]:
        """Cell (x, y) of every prediction (N, 2) and its stride (N, 1), levels concatenated."""
        key = (tuple(shapes), device, dtype)
        if key not in self._grid_cache:
            cells, strides = [], []
            for (h, w), s in zip(shapes, self.config.strides):
                ys, xs = torch.meshgrid(torch.arange(h, device=device), torch.arange(w, device=device),
                                        indexing="ij")
                cells.append(torch.stack([xs, ys], dim=-1).reshape(-1, 2).to(dtype))
                strides.append(torch.full((h * w, 1), float(s), device=device, dtype=dtype))
            self._grid_cache = {key: (torch.cat(cells), torch.cat(strides))}
        return self._grid_cache[key]

    @staticmethod
    def flatten(levels) -> torch.Tensor:
        """Per-level maps -> (B, N, 5 + C), row-major cells, level after level."""
        return torch.cat([lv.flatten(2) for lv in levels], dim=2).permute(0, 2, 1)

    def decode_boxes(self, flat: torch.Tensor, shapes) -> torch.Tensor:
        """(dx, dy, log w, log h) -> (cx, cy, w, h) in input pixels."""
        cells, strides = self.grids(shapes, flat.device, flat.dtype)
        return torch.cat([(flat[..., :2] + cells) * strides, torch.exp(flat[..., 2:4]) * strides], dim=-1)

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        levels = self.raw_levels(x)
        shapes = [lv.shape[-2:] for lv in levels]
        flat = self.flatten(levels)
        return torch.cat([self.decode_boxes(flat, shapes), torch.sigmoid(flat[..., 4:])], dim=-1)
