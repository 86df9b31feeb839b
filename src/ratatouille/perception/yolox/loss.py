"""The YOLOX training loss: SimOTA label assignment, IoU, objectness and classification terms.

Written from the YOLOX paper (section 2.1, "SimOTA"): for every ground-truth box the candidate
predictions are those whose cell centre lies inside the box or within 2.5 strides of its centre;
the cost of assigning a prediction to a box is its classification cost plus 3 x -log(IoU) (plus a
large penalty unless the cell is inside both the box and the centre region); each box takes its
``k`` cheapest candidates, ``k`` = the sum of its 10 best IoUs (at least 1); a prediction claimed
by several boxes goes to the cheapest. Losses, each normalised by the number of positives:
``5 * (1 - IoU^2)`` on the positives' boxes, BCE on objectness everywhere (target 1 at positives),
BCE on the positives' classes with the IoU as the soft target. (The official L1 term of the last
epochs is left out: our schedules are short.)
"""

from __future__ import annotations

import torch
import torch.nn.functional as F

REG_WEIGHT = 5.0
CENTRE_RADIUS = 2.5
TOPK_IOU = 10


def box_iou_cxcywh(a: torch.Tensor, b: torch.Tensor, pairwise: bool = True) -> torch.Tensor:
    """IoU of (cx, cy, w, h) boxes: (A, B) pairwise, or (A,) element-wise."""
    if pairwise:
        a, b = a[:, None, :], b[None, :, :]
    tl = torch.maximum(a[..., :2] - a[..., 2:] / 2, b[..., :2] - b[..., 2:] / 2)
    br = torch.minimum(a[..., :2] + a[..., 2:] / 2, b[..., :2] + b[..., 2:] / 2)
    inter = (br - tl).clamp(min=0).prod(-1)
    union = a[..., 2:].prod(-1) + b[..., 2:].prod(-1) - inter
    return inter / union.clamp(min=1e-9)


@torch.no_grad()
def simota_assign(pred_boxes, obj_logits, cls_logits, centres, strides, gt_boxes, gt_classes, num_classes):
    """SimOTA for one image.

    Parameters
    ----------
    pred_boxes : (N, 4) cx, cy, w, h;  obj_logits : (N,);  cls_logits : (N, C)
    centres : (N, 2) cell centres in pixels;  strides : (N,)
    gt_boxes : (G, 4) cx, cy, w, h;  gt_classes : (G,) long

    Returns
    -------
    fg : (N,) bool, matched : (num_fg,) gt index of each positive, ious : (num_fg,)
    """
    n = len(pred_boxes)
    tl, br = gt_boxes[:, None, :2] - gt_boxes[:, None, 2:] / 2, gt_boxes[:, None, :2] + gt_boxes[:, None, 2:] / 2
    c = centres[None]
    in_box = ((c > tl) & (c < br)).all(-1)                                        # (G, N)
    r = CENTRE_RADIUS * strides[None, :, None]
    in_ctr = ((c - gt_boxes[:, None, :2]).abs() < r).all(-1)
    cand = (in_box | in_ctr).any(0)
    fg = torch.zeros(n, dtype=torch.bool, device=pred_boxes.device)
    if not cand.any():
        return fg, torch.zeros(0, dtype=torch.long), torch.zeros(0)
    both = (in_box & in_ctr)[:, cand]
    ious = box_iou_cxcywh(gt_boxes, pred_boxes[cand])                            # (G, Nc)
    p = (torch.sigmoid(cls_logits[cand].float()) * torch.sigmoid(obj_logits[cand].float())[:, None]).sqrt()
    onehot = F.one_hot(gt_classes, num_classes).float()                           # (G, C)
    cls_cost = F.binary_cross_entropy(p[None].expand(len(gt_boxes), -1, -1).clamp(1e-6, 1 - 1e-6),
                                      onehot[:, None, :].expand(-1, p.shape[0], -1), reduction="none").sum(-1)
    cost = cls_cost + 3.0 * -torch.log(ious + 1e-8) + 1e5 * (~both).float()
    k = torch.topk(ious, min(TOPK_IOU, ious.shape[1]), dim=1).values.sum(1).int().clamp(min=1)
    match = torch.zeros_like(cost, dtype=torch.bool)
    for g in range(len(gt_boxes)):
        idx = torch.topk(cost[g], int(min(k[g], cost.shape[1])), largest=False).indices
        match[g, idx] = True
    multi = match.sum(0) > 1
    if multi.any():
        best = cost[:, multi].argmin(0)
        match[:, multi] = False
        match[best, multi.nonzero().squeeze(1)] = True
    pos = match.any(0)
    matched = match[:, pos].float().argmax(0)
    cand_idx = cand.nonzero().squeeze(1)
    fg[cand_idx[pos]] = True
    return fg, matched, ious[matched, pos.nonzero().squeeze(1)]


def yolox_loss(model, levels, targets) -> dict:
    """Loss of a batch.

    Parameters
    ----------
    model : YOLOX
    levels : list of (B, 5 + C, H, W) raw head maps (``model.raw_levels``)
    targets : list of (G, 5) tensors: class, cx, cy, w, h (input pixels), one per image

    Returns
    -------
    dict with ``total``, ``iou``, ``obj``, ``cls`` (tensors) and ``num_fg`` (float)
    """
    shapes = [lv.shape[-2:] for lv in levels]
    flat = model.flatten(levels)
    boxes = model.decode_boxes(flat, shapes)
    cells, strides = model.grids(shapes, flat.device, flat.dtype)
    centres = (cells + 0.5) * strides
    strides = strides[:, 0]
    nc = model.config.num_classes
    obj_t = torch.zeros(flat.shape[:2], device=flat.device)
    fg_all, box_t, cls_t = [], [], []
    for b, gt in enumerate(targets):
        fg = torch.zeros(flat.shape[1], dtype=torch.bool, device=flat.device)
        if len(gt):
            fg, matched, ious = simota_assign(boxes[b].detach(), flat[b, :, 4].detach(), flat[b, :, 5:].detach(),
                                              centres, strides, gt[:, 1:5], gt[:, 0].long(), nc)
            box_t.append(gt[matched, 1:5])
            cls_t.append(F.one_hot(gt[matched, 0].long(), nc).float() * ious[:, None])
        fg_all.append(fg)
        obj_t[b] = fg.float()
    fg = torch.stack(fg_all)
    num_fg = max(float(fg.sum()), 1.0)
    loss_obj = F.binary_cross_entropy_with_logits(flat[..., 4], obj_t, reduction="sum") / num_fg
    if fg.any():
        iou = box_iou_cxcywh(boxes[fg], torch.cat(box_t), pairwise=False)
        loss_iou = (1.0 - iou ** 2).sum() / num_fg
        loss_cls = F.binary_cross_entropy_with_logits(flat[..., 5:][fg], torch.cat(cls_t), reduction="sum") / num_fg
    else:
        loss_iou = loss_cls = flat.sum() * 0.0
    total = REG_WEIGHT * loss_iou + loss_obj + loss_cls
    return {"total": total, "iou": loss_iou, "obj": loss_obj, "cls": loss_cls, "num_fg": float(fg.sum())}
