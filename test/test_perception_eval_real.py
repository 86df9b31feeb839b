"""False positives per real frame: counted on a fixture with a known false positive, the threshold
choice, its cross-validation, the scan directory reader and ``ratatouille eval-detector``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from ratatouille import REPO_ROOT
from ratatouille.cli import main
from ratatouille.perception.composite import Background, composite
from ratatouille.perception.eval_real import (choose_threshold, cross_validated_fp, detect_scans, fold_report,
                                              false_positive_scores, fp_per_frame, real_report)
from ratatouille.perception.ouster import synthetic_os0_128
from ratatouille.perception.real_data import load_scans
from ratatouille.perception.render import Renderer, Scene, SensorModel

MODEL = REPO_ROOT / "models" / "yolox_nano_person.pth"


def write_scan_dir(root, names=("a", "b")):
    """A scan directory in the shared layout, made of tiny rendered people-free scenes."""
    meta = synthetic_os0_128(512)
    ren = Renderer(meta, SensorModel())
    (root / "frames").mkdir(parents=True)
    (root / "metadata").mkdir()
    (root / "metadata" / "s.json").write_text(meta.to_json())
    index = []
    for i, name in enumerate(names):
        pole = np.array([[2.0 + i, 0.5, 0.15, -0.55, 1.7, 0.5, -1]])
        wall = np.array([[5.0, -20.0, 5.0, 20.0, 3.0, 0.3, 1.0]])
        f = ren.render(Scene(pole, wall, np.zeros((0, 2))), np.random.default_rng(i))
        raw = np.clip(f.reflec // 1000, 0, 60).astype(np.uint8)
        np.savez(root / "frames" / f"{name}.npz", reflec=(raw.astype(np.uint16) * 700), range=f.range,
                 raw_reflectivity=raw, range_mm=f.range.astype(np.uint32) * 4)
        index.append({"name": name, "file": f"frames/{name}.npz", "metadata": "metadata/s.json",
                      "prod_line": "OS-0-128", "source_path": f"rec_{i}"})
    (root / "index.json").write_text(json.dumps(index))
    return root


def test_a_known_false_positive_is_counted_and_a_found_person_is_not(tmp_path):
    scan = load_scans(write_scan_dir(tmp_path / "scans"))[0]
    frame = composite(Background.of(scan), [(3.0, -1.0, -0.55)], np.random.default_rng(0))
    assert len(frame.boxes) == 1 and not frame.box_ignore[0]
    person = frame.boxes[0]
    pole_box = np.array([100.0, 50.0, 110.0, 90.0])                     # a box on the background
    boxes = np.stack([person + [0.5, 0.0, 0.5, 0.0], pole_box, pole_box + 30])
    scores = np.array([0.9, 0.6, 0.2])
    fps = false_positive_scores(boxes, scores, frame.boxes, frame.box_ignore)
    np.testing.assert_allclose(np.sort(fps), [0.2, 0.6])
    assert fp_per_frame([fps], 0.4) == 1.0 and fp_per_frame([fps], 0.1) == 2.0
    # a detection on an ignored fragment is no false alarm
    assert len(false_positive_scores(boxes[:1], scores[:1], frame.boxes, np.array([True]))) == 0
    # on a scan without people every detection is one
    np.testing.assert_allclose(false_positive_scores(boxes, scores), scores)


def test_report_on_a_scan_directory_counts_the_fixed_false_positive(tmp_path):
    scans = load_scans(write_scan_dir(tmp_path / "scans"))
    assert [s.name for s in scans] == ["a", "b"] and scans[0].meta.width == 512

    def detect(reflec, rng, meta):          # one known false positive on scan "a", a weak one on "b"
        assert reflec.shape == (128, 512) and meta.width == 512
        score = 0.7 if reflec is scans[0].reflec else 0.3
        return np.array([[10.0, 10.0, 20.0, 40.0]]), np.array([score])

    rep = real_report(detect_scans(detect, scans), threshold=0.4)
    assert rep["per_scan"]["a"]["false_positives"] == 1 and rep["per_scan"]["b"]["false_positives"] == 0
    assert rep["fp_per_frame"] == 0.5
    assert rep["threshold_for_target"] == pytest.approx(0.71)          # above both scores, on the grid


def test_threshold_choice_and_cross_validation():
    fps = {"a": np.array([0.9, 0.5]), "b": np.array([0.3]), "c": np.array([])}
    assert choose_threshold(list(fps.values()), target=0.0) == pytest.approx(0.91)
    assert choose_threshold(list(fps.values()), target=1.0) == pytest.approx(0.05)   # 2 + 1 + 0 per 3 frames
    assert choose_threshold(list(fps.values()), target=0.5) == pytest.approx(0.51)   # 1 per 3
    cv = cross_validated_fp(fps, target=0.0)
    # a is scored at what b and c choose (0.31): both its detections count
    assert cv["per_scan"]["a"] == {"threshold": pytest.approx(0.31), "false_positives": 2}
    assert cv["per_scan"]["b"]["false_positives"] == 0 and cv["fp_per_frame"] == pytest.approx(2 / 3)
    # frames of one recording never choose each other's threshold
    grouped = cross_validated_fp(fps, groups={"a": "r", "b": "r", "c": "s"}, target=0.0)
    assert grouped["per_scan"]["a"]["threshold"] == pytest.approx(0.05)


def test_load_scans_errors(tmp_path):
    with pytest.raises(FileNotFoundError):
        load_scans(tmp_path / "nowhere")
    root = write_scan_dir(tmp_path / "scans")
    with pytest.raises(KeyError, match="zzz"):
        load_scans(root, names=["zzz"])


def test_eval_detector_cli_on_a_scan_directory(tmp_path, capsys):
    if not MODEL.exists():
        pytest.skip("needs the shipped detector model")
    root = write_scan_dir(tmp_path / "scans")
    out = tmp_path / "r.json"
    code = main(["eval-detector", str(MODEL), "--real-dir", str(root), "--synthetic-frames", "0",
                 "--threshold", "0.4", "--json", str(out)])
    assert code == 0
    rep = json.loads(out.read_text())["real"]
    assert rep["frames"] == 2 and set(rep["per_scan"]) == {"a", "b"} and rep["threshold"] == 0.4
    assert rep["fp_per_frame"] == np.mean([v["false_positives"] for v in rep["per_scan"].values()])


def test_fold_report_scores_each_scan_by_the_fold_that_held_it_out():
    folds = {"A.pth": {"threshold": 0.5, "scores": {"a": np.array([0.6, 0.45]), "b": np.array([])}},
             "B.pth": {"threshold": 0.3, "scores": {"c": np.array([0.35])}}}
    rep = fold_report(folds, threshold=0.4)
    assert rep["scans"] == 3
    assert rep["per_scan"]["a"] == {"fold": "A.pth", "threshold": 0.5, "false_positives": 1,
                                    "false_positives_at_threshold": 2}
    assert rep["per_scan"]["c"]["false_positives"] == 1 and rep["per_scan"]["c"]["false_positives_at_threshold"] == 0
    assert rep["fp_per_frame_at_fold_thresholds"] == pytest.approx(2 / 3)
    assert rep["fp_per_frame_at_threshold"] == pytest.approx(2 / 3)
    folds["B.pth"]["scores"]["a"] = np.array([])
    with pytest.raises(ValueError, match="held out by both"):
        fold_report(folds, 0.4)


def test_eval_detector_folds_on_tiny_fold_models(tmp_path):
    """Two tiny fold models trained on a fixture directory, each holding one scan out."""
    root = write_scan_dir(tmp_path / "scans", names=("a", "b"))
    for held in ("a", "b"):
        assert main(["train-detector", "--out", str(tmp_path / held), "--frames", "2", "--val-frames", "1",
                     "--steps", "1", "--batch", "2", "--eval-every", "1", "--no-progress", "--threads", "1",
                     "--backgrounds", str(root), "--val-backgrounds", held]) == 0
    out = tmp_path / "r.json"
    folds = f"{tmp_path / 'a' / 'detector.pth'},{tmp_path / 'b' / 'detector.pth'}"
    assert main(["eval-detector", str(tmp_path / "a" / "detector.pth"), "--real-dir", str(root),
                 "--synthetic-frames", "0", "--threshold", "0.4", "--folds", folds, "--json", str(out)]) == 0
    cv = json.loads(out.read_text())["cross_validated_folds"]
    assert cv["scans"] == 2
    assert cv["per_scan"]["a"]["fold"].endswith("a/detector.pth")
    assert cv["per_scan"]["b"]["fold"].endswith("b/detector.pth")
