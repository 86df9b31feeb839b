"""YOLOX: official names/shapes, the conformance vector, strict loading, NMS post-processing."""

from pathlib import Path

import numpy as np
import pytest
import torch

from ratatouille.perception.yolox import (YOLOX, StateDictMismatch, load_checkpoint, load_yolox_state_dict,
                                          postprocess, save_checkpoint, yolox_config)

REF = Path(__file__).parent / "data" / "yolox"   # the official state-dict listings (see its README)


def _reference_entries(name):
    lines = (REF / f"yolox_{name}_state_dict.txt").read_text().splitlines()
    return [tuple(line.split("\t")[:2]) for line in lines if line and not line.startswith("#")]


@pytest.mark.parametrize("name", ["nano", "tiny", "s", "m"])
def test_state_dict_names_and_shapes_match_official(name):
    sd = YOLOX(yolox_config(name)).state_dict()
    assert [(k, str(tuple(v.shape))) for k, v in sd.items()] == _reference_entries(name)


def test_conformance_vector_reproduced():
    z = np.load(REF / "yolox_nano_vector.npz")
    sd = {k[3:]: torch.from_numpy(z[k]) for k in z.files if k.startswith("sd/")}
    model = load_yolox_state_dict(YOLOX(yolox_config("nano")), sd).eval()
    with torch.no_grad():
        out = model(torch.from_numpy(z["input"])).numpy()
    assert out.shape == z["output"].shape == (1, 336, 85)
    assert np.abs(out - z["output"]).max() < 1e-3
    # The vector discriminates: a fresh model (other weights) is far from it.
    with torch.no_grad():
        other = YOLOX(yolox_config("nano")).eval()(torch.from_numpy(z["input"])).numpy()
    assert np.abs(other - z["output"]).max() > 1e-2


def test_missing_entry_is_named():
    model = YOLOX(yolox_config("nano", num_classes=1))
    sd = model.state_dict()
    del sd["head.obj_preds.1.weight"]
    with pytest.raises(StateDictMismatch, match=r"missing: head\.obj_preds\.1\.weight"):
        load_yolox_state_dict(YOLOX(yolox_config("nano", num_classes=1)), sd)


def test_misshapen_entry_is_named():
    sd = YOLOX(yolox_config("nano", num_classes=80)).state_dict()
    with pytest.raises(StateDictMismatch, match=r"head\.cls_preds\.0\.weight: checkpoint \(80, 64, 1, 1\), "
                                                r"model \(1, 64, 1, 1\)"):
        load_yolox_state_dict(YOLOX(yolox_config("nano", num_classes=1)), sd)
    # tiny's weights into nano: the stem is named
    with pytest.raises(StateDictMismatch, match=r"backbone\.backbone\.stem\.conv\.conv\.weight"):
        load_yolox_state_dict(YOLOX(yolox_config("nano")), YOLOX(yolox_config("tiny")).state_dict())


def test_official_style_checkpoint_loads(tmp_path):
    model = YOLOX(yolox_config("tiny"))
    torch.save({"model": model.state_dict(), "start_epoch": 300}, tmp_path / "yolox_tiny.pth")
    loaded, meta = load_checkpoint(tmp_path / "yolox_tiny.pth", name="tiny")
    assert meta["person_class"] == 0 and loaded.config.num_classes == 80 and not loaded.training
    with pytest.raises(StateDictMismatch, match="yolox_tiny.pth"):
        load_checkpoint(tmp_path / "yolox_tiny.pth", name="s")
    save_checkpoint(tmp_path / "ours.pth", YOLOX(yolox_config("nano", 1)), {"channels": "reflec_range"})
    ours, meta = load_checkpoint(tmp_path / "ours.pth")
    assert ours.config.num_classes == 1 and meta["channels"] == "reflec_range"


def test_postprocess_threshold_and_nms():
    # cx, cy, w, h, obj, cls0, cls1
    pred = np.array([[50, 50, 20, 40, 0.9, 0.9, 0.1],     # kept
                     [52, 50, 20, 40, 0.8, 0.9, 0.1],     # overlaps the first: suppressed
                     [52, 50, 20, 40, 0.8, 0.1, 0.9],     # same box, other class: kept (class-aware)
                     [200, 50, 10, 30, 0.9, 0.5, 0.0],    # kept
                     [300, 50, 10, 30, 0.2, 0.9, 0.0]],   # below threshold
                    dtype=np.float32)
    det = postprocess(pred, score_threshold=0.3, nms_iou=0.45)
    assert len(det) == 3
    np.testing.assert_allclose(det.boxes[0], [40, 30, 60, 70])
    assert sorted(det.classes.tolist()) == [0, 0, 1]
    person = postprocess(pred, score_threshold=0.3, classes=(0,))
    assert person.classes.tolist() == [0, 0]
    assert len(postprocess(pred[:0])) == 0


def test_simota_assigns_cells_of_each_box_and_loss_falls_when_fitting():
    threads = torch.get_num_threads()
    torch.set_num_threads(1)   # a shared 2-core machine: two OpenMP threads wait on each other
    try:
        _simota_and_fit()
    finally:
        torch.set_num_threads(threads)


def _simota_and_fit():
    from ratatouille.perception.yolox.loss import simota_assign, yolox_loss

    model = YOLOX(yolox_config("nano", num_classes=1))
    x = torch.rand(2, 3, 64, 128) * 255   # small: the default suite stays fast
    targets = [torch.tensor([[0, 40.0, 30.0, 20.0, 40.0], [0, 100.0, 32.0, 12.0, 30.0]]), torch.zeros((0, 5))]
    levels = model.raw_levels(x)
    shapes = [lv.shape[-2:] for lv in levels]
    flat = model.flatten(levels)
    boxes = model.decode_boxes(flat, shapes)
    cells, strides = model.grids(shapes, flat.device, flat.dtype)
    centres = (cells + 0.5) * strides
    fg, matched, ious = simota_assign(boxes[0].detach(), flat[0, :, 4].detach(), flat[0, :, 5:].detach(), centres,
                                      strides[:, 0], targets[0][:, 1:5], targets[0][:, 0].long(), 1)
    assert fg.sum() == len(matched) == len(ious) and set(matched.tolist()) == {0, 1}
    c = centres[fg]
    gt = targets[0][matched, 1:5]
    assert torch.all((c - gt[:, :2]).abs() <= gt[:, 2:] / 2 + 2.5 * strides[fg])   # in the box or centre region
    # a few optimiser steps on one batch reduce the loss (the loss is differentiable end to end)
    opt = torch.optim.AdamW(model.parameters(), 2e-3)
    first = None
    for _ in range(4):
        loss = yolox_loss(model, model.raw_levels(x), targets)
        opt.zero_grad()
        loss["total"].backward()
        opt.step()
        first = first if first is not None else float(loss["total"].detach())
    assert float(loss["total"].detach()) < first


def _evil_pth(path):
    import os

    class Evil:
        def __reduce__(self):
            return (os.system, ("echo pwned",))
    torch.save({"model": Evil()}, path)
    return path


def _one_line_safe_refusal(text):
    assert "\n" not in text and "not a safe checkpoint" in text, text
    for advice in ("weights_only", "two options", "add_safe_globals", "trust"):
        assert advice not in text, text


def test_detector_checkpoint_refusals_are_one_line(tmp_path):
    from ratatouille.policy.checkpoint import CheckpointError
    with pytest.raises(CheckpointError, match="it pickles (posix|nt).system") as err:
        load_checkpoint(_evil_pth(tmp_path / "evil.pth"))
    _one_line_safe_refusal(str(err.value))
    (tmp_path / "junk.pth").write_bytes(b"\x00" * 64)
    with pytest.raises(CheckpointError) as err:
        load_checkpoint(tmp_path / "junk.pth")
    _one_line_safe_refusal(str(err.value))
    with pytest.raises(CheckpointError, match="no such checkpoint file"):
        load_checkpoint(tmp_path / "missing.pth")


def test_train_detector_init_refuses_an_unsafe_checkpoint_in_one_line(tmp_path, caplog):
    """`train-detector --init` with a pickle: exit 2 and one line, before any frame is made."""
    from ratatouille.cli import main
    evil = _evil_pth(tmp_path / "evil.pth")
    code = main(["train-detector", "--out", str(tmp_path / "out"), "--init", str(evil), "--no-progress",
                 "--threads", "1"])
    assert code == 2
    errors = [r.getMessage() for r in caplog.records if r.levelname == "ERROR"]
    assert len(errors) == 1, errors
    _one_line_safe_refusal(errors[0])
