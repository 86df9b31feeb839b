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


def test_train_detector_on_realistic_worlds_with_real_backgrounds(tmp_path, monkeypatch):
    """--world realistic, people composited into a (fixture) scan directory, one scan held out:
    the held-out scan is never trained on and scores the stored threshold."""
    from test_perception_eval_real import write_scan_dir

    from ratatouille import REPO_ROOT
    from ratatouille.core.contract import file_sha256

    scans = write_scan_dir(tmp_path / "scans", names=("a", "b", "c"))
    out = tmp_path / "det"
    init = tmp_path / "weights" / "start.pth"            # inside tmp_path: a leaked path would show below
    init.parent.mkdir()
    init.write_bytes((REPO_ROOT / "models" / "yolox_nano_person.pth").read_bytes())
    monkeypatch.chdir(scans)
    code = main(["train-detector", "--out", str(out), "--frames", "6", "--val-frames", "3", "--steps", "4",
                 "--batch", "2", "--eval-every", "2", "--no-progress", "--threads", "1", "--world", "realistic",
                 "--backgrounds", ".", "--val-backgrounds", "c", "--background-frames", "4",
                 "--hard-negative-share", "0.5", "--init", str(init)])
    assert code == 0
    _, meta = load_checkpoint(out / "detector.pth")
    train = meta["train"]
    assert train["background_scans"] == ["a", "b"] and train["held_out_scans"] == ["c"]
    # folders and files by name, never by their path on the training machine; the init by its digest
    assert train["backgrounds"] == "scans" and train["init"] == "start.pth"
    assert train["init_sha256"] == file_sha256(init) and str(tmp_path) not in json.dumps(meta)
    assert 0.05 <= meta["threshold"] <= 0.95
    choice = train["threshold_choice"]
    assert choice["basis"].startswith("training real scans a, b")          # never the held-out scan
    assert set(choice["held_out_real_fp"]) == {"c"}
    assert all("real_fp_per_frame_at_0.4" in e for e in train["validation"])
    assert len(train["hard_negatives_mined"]) == 2          # from the --init weights, then after the first evaluation


def test_a_scan_both_trained_on_and_held_out_is_refused(tmp_path):
    from test_perception_eval_real import write_scan_dir

    scans = write_scan_dir(tmp_path / "scans")
    code = main(["train-detector", "--out", str(tmp_path / "d"), "--frames", "2", "--val-frames", "1", "--steps", "1",
                 "--no-progress", "--threads", "1", "--backgrounds", str(scans), "--background-names", "a,b",
                 "--val-backgrounds", "b"])
    assert code == 2


def test_hard_negative_crops_cover_the_mined_column():
    import numpy as np

    from ratatouille.perception.render import Frame
    from ratatouille.perception.train_config import DetectorTrainConfig
    from ratatouille.perception.train_detector import CropSampler

    frames = [Frame(np.zeros((128, 1024), np.uint16), np.zeros((128, 1024), np.uint16), np.zeros((0, 4), np.float32),
                    np.zeros(0, np.int64), np.zeros(0, bool), np.zeros((0, 2)))]
    frames[0].reflec[:, 700] = 65535                 # a bright column where a false positive was mined
    sampler = CropSampler(frames, DetectorTrainConfig(batch=16, hard_negative_share=1.0), np.random.default_rng(0))
    sampler.hotspots = {0: np.array([700])}
    x, _ = sampler.sample()
    assert bool((x[:, 0].amax(dim=(1, 2)) > 0).all())       # every crop holds the mined column
    sampler.hotspots = {}
    x, _ = sampler.sample()
    assert bool((x[:, 0].amax(dim=(1, 2)) == 0).any())      # without mining most crops miss it
