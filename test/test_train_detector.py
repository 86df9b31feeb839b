"""``ratatouille train-detector`` end to end on a tiny budget (8 frames, 4 steps)."""

import json

from ratatouille.cli import main
from ratatouille.perception.yolox import load_checkpoint


def test_train_detector_writes_model_curves_and_metrics(tmp_path):
    out = tmp_path / "det"
    code = main(["train-detector", "--out", str(out), "--frames", "8", "--val-frames", "4", "--steps", "4",
                 "--batch", "2", "--eval-every", "4", "--no-progress", "--threads", "1"])
    assert code == 0
    for name in ("detector.pth", "train.csv", "eval.json", "curves.png"):
        assert (out / name).exists(), name
    model, meta = load_checkpoint(out / "detector.pth")
    assert model.config.num_classes == 1 and meta["channels"] == "reflec_range"
    assert meta["train"]["steps"] == 4 and meta["input"]["train_crop"] == 256
    summary = json.loads((out / "eval.json").read_text())
    assert summary["validation"][-1]["step"] == 4
