"""The shipped detector on held-out synthetic frames: AP50 for people within 10 m, and tracks
from its detections (through the tracker of the node stack) within 0.2 m of the truth."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from ratatouille.perception.detector import PersonDetector
from ratatouille.perception.metrics import average_precision, evaluate_detections, match_frame
from ratatouille.perception.render import world_scene_for
from ratatouille.perception.synth_data import make_frames, make_renderer
from ratatouille.sim.scenarios import load_scenarios
from ratatouille.sim.world import World
from ratatouille.runtime.tracking import HumanTracker, TrackerConfig

from ratatouille import REPO_ROOT as ROOT

MODEL = ROOT / "models" / "yolox_nano_person.pth"
HELD_OUT_SEED = 7          # synth_data: training uses set 1, the model card set 9


@pytest.fixture(scope="module")
def detector():
    if not MODEL.exists():
        pytest.skip("needs the shipped detector model")
    torch.set_num_threads(1)      # two threads on a shared 2-core machine are slower, not faster
    det = PersonDetector.from_checkpoint(MODEL, score_threshold=0.01)
    return det


def test_ap_metric_on_known_cases():
    gt = np.array([[0, 0, 10, 10], [20, 0, 30, 10]], dtype=float)
    counted = np.array([True, False])
    out, taken = match_frame(np.array([[0, 0, 10, 10], [20, 0, 30, 10], [50, 0, 60, 10]]),
                             np.array([0.9, 0.8, 0.7]), gt, counted)
    assert out.tolist() == [1, -1, 0] and taken.tolist() == [True, True]
    assert average_precision(np.array([0.9, 0.7]), np.array([1, 0]), 1) == pytest.approx(1.0)
    assert average_precision(np.array([0.9, 0.7]), np.array([0, 1]), 1) == pytest.approx(0.5)
    assert average_precision(np.array([0.9]), np.array([1]), 2) == pytest.approx(0.5)


def test_ap50_on_held_out_frames(detector):
    renderer = make_renderer(1024)
    frames = make_frames(HELD_OUT_SEED, 24, renderer)
    detector.set_metadata(renderer.meta)
    dets = []
    for f in frames:
        out = detector.detect(f.reflec, f.range)
        dets.append((out.boxes, out.scores))
    res = evaluate_detections(frames, dets, max_range=10.0)
    assert res["people"] >= 40
    assert res["ap50"] >= 0.9, res
    # the single recall figure (the goal's) is the people-weighted recall of the bins within 10 m
    bins = [b for k, b in res["recall_by_range"].items() if float(k.split("-")[1].split()[0]) <= 10 and b["people"]]
    assert res["recall"] == pytest.approx(sum(b["recall"] * b["people"] for b in bins) / sum(b["people"] for b in bins))


def test_per_sensor_figures_add_up_to_the_overall_ones():
    """``evaluate_checkpoint``'s per-sensor rows partition the frames: their people sum to the
    overall count and their people-weighted recall is the overall recall."""
    from ratatouille.perception.evaluate import evaluate_checkpoint

    res = evaluate_checkpoint(str(MODEL), frames=8, seed=HELD_OUT_SEED, world="realistic", position_score=0.4)
    rows = [r for r in res["by_sensor"].values() if r["people"]]
    assert len(res["by_sensor"]) >= 2 and sum(r["frames"] for r in res["by_sensor"].values()) == 8
    assert sum(r["people"] for r in rows) == res["people"] > 0
    assert sum(r["recall"] * r["people"] for r in rows) / res["people"] == pytest.approx(res["recall"])
    assert sum(r["false_positives"] for r in res["by_sensor"].values()) == res["false_positives"]


def test_a_paired_comparison_of_thresholds_on_one_checkpoint():
    """``compare_checkpoints`` on one checkpoint: at the same threshold every difference and
    interval is 0; at a higher one AP50 is unchanged (it ranks every score) and recall cannot rise."""
    from ratatouille.perception.evaluate import compare_checkpoints

    same = compare_checkpoints(str(MODEL), str(MODEL), 0.4, 0.4, frames=6, seed=HELD_OUT_SEED, resamples=20)
    for k in ("ap50", "recall"):
        assert same[k]["diff"] == same[k]["low"] == same[k]["high"] == 0.0
    higher = compare_checkpoints(str(MODEL), str(MODEL), 0.3, 0.8, frames=6, seed=HELD_OUT_SEED, resamples=20)
    assert higher["ap50"]["diff"] == 0.0 and higher["recall"]["diff"] < 0.0 and higher["recall"]["high"] <= 0.0
    assert higher["recall"]["baseline"] == pytest.approx(higher["recall"]["candidate"] - higher["recall"]["diff"])


def test_tracks_from_detections_follow_the_people(detector):
    """A held-out simulator episode at 10 Hz: the robot drives slowly along the path while people walk."""
    sc = next(s for s in load_scenarios("suite27") if s.name == "straight_s1_d6")
    world = World(sc, HELD_OUT_SEED * 100_000 + 99_999)
    renderer = make_renderer(1024)
    scene_of = world_scene_for(world, env_seed=HELD_OUT_SEED * 100_000 + 99_998, ground_z=renderer.ground_z)
    detector.set_metadata(renderer.meta)
    detector.score_threshold = 0.4                        # the node's default
    tracker = HumanTracker(TrackerConfig())
    rng = np.random.default_rng(HELD_OUT_SEED)
    states = [(world.pose.copy(), world.pos.copy())]
    errors = []
    dt = world.cfg.dt
    for j in range(50):                                    # 5 s of 10 Hz frames
        t = 0.1 * j
        k = int(t / dt + 1e-9)
        while len(states) < k + 2:                         # world states around t (0.25 s steps)
            world.step((0.2, 0.0))
            assert not world.done
            states.append((world.pose.copy(), world.pos.copy()))
        frac = (t - k * dt) / dt
        pose = states[k][0] + frac * (states[k + 1][0] - states[k][0])
        pos = states[k][1] + frac * (states[k + 1][1] - states[k][1])
        vel = (states[k + 1][1] - states[k][1]) / dt
        frame = renderer.render(scene_of.scene(pose, pos, vel, t), rng)
        out = detector.detect(frame.reflec, frame.range)
        found = tracker.step(t, out.positions[np.all(np.isfinite(out.positions), axis=1)], pose)
        if j < 10:                                         # tracks are confirmed and settled first
            continue
        tracks = np.array([tr.position for tr in found.tracks]).reshape(-1, 2)
        for i in set(frame.box_person[~frame.box_ignore].tolist()):   # people the sensor sees
            if np.hypot(*(pos[i] - pose[:2])) > 8.0:
                continue
            errors.append(np.min(np.linalg.norm(tracks - pos[i], axis=1)) if len(tracks) else np.inf)
    errors = np.asarray(errors)
    assert len(errors) > 100
    # A person is tracked when a track lies within the tracker's gate (1 m); the tracked share
    # covers missed detections and merges, the error how close the tracks are.
    tracked = errors < TrackerConfig().distance_threshold
    summary = (tracked.mean(), np.percentile(errors[tracked], [50, 90]), len(errors))
    assert tracked.mean() >= 0.9, summary
    assert np.percentile(errors[tracked], 90) < 0.2, summary
    assert np.median(errors[tracked]) < 0.1, summary


def test_backends_agree_on_the_conformance_vector():
    """The official conformance vector (test/data/yolox) through ONNX Runtime and torch."""
    from ratatouille.perception.detector import _onnx_runner, export_onnx
    from ratatouille.perception.yolox import YOLOX, load_yolox_state_dict, yolox_config

    z = np.load(ROOT / "test" / "data" / "yolox" / "yolox_nano_vector.npz")
    sd = {k[3:]: torch.from_numpy(z[k]) for k in z.files if k.startswith("sd/")}
    model = load_yolox_state_dict(YOLOX(yolox_config("nano")), sd).eval()
    x = torch.from_numpy(z["input"])
    with torch.no_grad():
        ref = model(x).numpy()[0]
    out = _onnx_runner(export_onnx(model, 64, 256), threads=1)(x)
    assert out.shape == ref.shape == z["output"].shape[1:]
    assert np.abs(out - ref).max() < 1e-4
    assert np.abs(out - z["output"][0]).max() < 1e-4


def test_backends_find_the_same_people():
    renderer = make_renderer(1024)
    frames = make_frames(HELD_OUT_SEED, 6, renderer)
    found = {}
    for backend in ("onnxruntime", "torch"):
        det = PersonDetector.from_checkpoint(MODEL, score_threshold=0.3, backend=backend)
        det.set_metadata(renderer.meta)
        found[backend] = [det.detect(f.reflec, f.range) for f in frames]
    assert sum(len(d.boxes) for d in found["torch"]) >= 6
    for a, b in zip(found["onnxruntime"], found["torch"]):
        assert a.boxes.shape == b.boxes.shape
        np.testing.assert_allclose(a.boxes, b.boxes, atol=1e-3)
        np.testing.assert_allclose(a.scores, b.scores, atol=1e-4)
        np.testing.assert_allclose(a.positions, b.positions, atol=1e-3)


def test_network_prepared_ahead_is_not_rebuilt_when_metadata_arrives():
    renderer = make_renderer(1024)
    det = PersonDetector.from_checkpoint(MODEL)
    det.prepare(renderer.meta.height, renderer.meta.width)
    built = det._runners[renderer.meta.height, renderer.meta.width]
    det.set_metadata(renderer.meta)
    assert det._net is built and len(det._runners) == 1
    with pytest.raises(ValueError, match="not a multiple of the network stride"):
        det.prepare(100, 1024)


def test_onnx_exports_are_bound_to_their_checkpoint_and_size(tmp_path):
    import shutil

    from ratatouille.perception.detector import onnx_path_for, write_onnx

    renderer = make_renderer(1024)
    h, w = renderer.meta.height, renderer.meta.width
    ckpt = tmp_path / "d.pth"
    shutil.copyfile(MODEL, ckpt)
    det = PersonDetector.from_checkpoint(ckpt)
    with pytest.raises(ValueError, match=r"no ONNX export for 128 x 1024 .*ratatouille export-onnx"):
        det.prepare(h, w, allow_export=False)
    # an export of another checkpoint under this one's name
    other = tmp_path / "other.pth"
    torch.save({**torch.load(ckpt, weights_only=True), "extra": 1}, other)
    write_onnx(other, h, w, out=onnx_path_for(ckpt, h, w))
    with pytest.raises(ValueError, match="exported from another checkpoint"):
        det.prepare(h, w, allow_export=False)
    # the right checkpoint but another size's file renamed
    write_onnx(ckpt, 64, 1024, out=onnx_path_for(ckpt, h, w))
    with pytest.raises(ValueError, match="is for 64x1024 images, not 128x1024"):
        det.prepare(h, w, allow_export=False)
    write_onnx(ckpt, h, w)
    assert det.prepare(h, w, allow_export=False) == "from its export"
    # a 512-column sensor runs the 1,024-column network (its columns repeated): the same export
    assert det.set_metadata(make_renderer(512).meta).startswith("built before; each column repeated 2x")
    # sensor metadata of another size: rebuilt once, in memory, and said so
    assert det.set_metadata(make_renderer(2048).meta).startswith("exported in memory")
    assert det.set_metadata(make_renderer(2048).meta) == "built before"


def test_a_narrow_frame_is_detected_as_its_columns_repeated_and_mapped_back():
    """The 512-column frame's detections are the network's on the frame with every column
    repeated (as a 1,024-column sensor of the same beams), with u halved; positions come from
    the sensor's own range image."""
    from dataclasses import replace

    from ratatouille.perception.ouster import Projection, box_position, range_image_to_metres

    renderer = make_renderer(512)
    frames = make_frames(HELD_OUT_SEED, 4, renderer)
    det = PersonDetector.from_checkpoint(MODEL, score_threshold=0.2)
    assert det.min_columns == 1024      # the checkpoint's nominal width (meta["input"]["width"])
    assert [det.column_repeat(w) for w in (512, 1024, 2048, 300)] == [2, 1, 1, 4]
    det.set_metadata(renderer.meta)
    plain = PersonDetector.from_checkpoint(MODEL, score_threshold=0.2, min_columns=0)
    assert plain.column_repeat(512) == 1
    plain.set_metadata(replace(renderer.meta, width=1024))
    proj, found = Projection(renderer.meta), 0
    for f in frames:
        out = det.detect(f.reflec, f.range)
        ref = plain.detect(np.repeat(f.reflec, 2, axis=1), np.repeat(f.range, 2, axis=1))
        assert out.boxes.shape == ref.boxes.shape
        np.testing.assert_allclose(out.boxes[:, [0, 2]], ref.boxes[:, [0, 2]] / 2)
        np.testing.assert_allclose(out.boxes[:, [1, 3]], ref.boxes[:, [1, 3]])
        np.testing.assert_allclose(out.scores, ref.scores)
        assert out.boxes[:, 2].max(initial=0) <= 512
        metres = range_image_to_metres(f.range)
        want = np.array([box_position(b, metres, proj, det.rule) for b in out.boxes]).reshape(-1, 3)
        np.testing.assert_allclose(out.positions, want)
        found += len(out.boxes)
    assert found >= 4
    with pytest.raises(ValueError, match="min_columns"):
        PersonDetector.from_checkpoint(MODEL, min_columns=-1)
    # a hand-made checkpoint's width: none is 0 (no widening), a malformed one a ValueError
    from ratatouille.perception.detector import nominal_width
    assert nominal_width({}) == nominal_width({"input": None}) == 0
    for bad in ("1024", None, -1, True, 1024.0):
        with pytest.raises(ValueError, match=r"meta\['input'\]\['width'\]"):
            nominal_width({"input": {"width": bad}})


def test_the_trainers_evaluation_sees_frames_as_the_node_does():
    """Thresholds and hard negatives are chosen on what the node will run: the trainer's
    predictions on a 512-column frame equal the detector's (frames widened to the model's width)."""
    from ratatouille.perception.train_detector import predict_frames
    from ratatouille.perception.yolox import load_checkpoint

    renderer = make_renderer(512)
    frames = make_frames(HELD_OUT_SEED, 3, renderer)
    model, meta = load_checkpoint(MODEL)
    det = PersonDetector(model, channels=meta["channels"], score_threshold=0.05, backend="torch", freeze=False,
                         min_columns=1024)
    det.set_metadata(renderer.meta)
    widened = predict_frames(model, frames, meta["channels"], 0.05, min_columns=1024)
    native = predict_frames(model, frames, meta["channels"], 0.05)
    assert sum(len(b) for b, _ in widened) >= 3
    for f, (boxes, scores), (nb, _) in zip(frames, widened, native):
        out = det.detect(f.reflec, f.range)
        np.testing.assert_allclose(boxes, out.boxes, atol=1e-4)
        np.testing.assert_allclose(scores, out.scores, atol=1e-5)
    assert any(len(a) != len(b) or not np.allclose(a, b) for (a, _), (b, _) in zip(widened, native))
