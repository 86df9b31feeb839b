"""The policy's inference backends: ONNX Runtime agrees with torch, handles empty crowds, and
uses an exported file only when it belongs to the checkpoint."""

from pathlib import Path

import numpy as np
import pytest
import torch

from ratatouille.core.contract import SHIPPED_POLICY, file_sha256
from ratatouille.core.state import empty_state
from ratatouille.learn.dataset import DemoDataset
from ratatouille.policy import CheckpointError, PolicyConfig, RatatouillePolicy, save_policy
from ratatouille.policy.inference import (OnnxInference, TorchInference, export_onnx, load_inference,
                                          onnx_path_for, write_onnx)
from synthetic import random_state

ROOT = Path(__file__).resolve().parents[1]
DEMOS = Path(__file__).parent / "data" / "demos_suite27_r1.npz"
HEADS = [("hybrid", 3), ("continuous", 3), ("discrete", 1)]
TOL = 1e-4


def fresh(head="hybrid", horizon=3, seed=0):
    return RatatouillePolicy(PolicyConfig(head=head, horizon=horizon),
                             torch.Generator().manual_seed(seed)).eval()


@pytest.mark.parametrize("head,h", HEADS)
def test_onnx_agrees_with_torch_on_every_crowd_size(head, h):
    policy = fresh(head, h)
    ort, ref = OnnxInference(export_onnx(policy), policy.config), TorchInference(policy)
    rng = np.random.default_rng(3)
    for n in (0, 1, 2, 7, 30, 61):     # the export saw 3: smaller, larger and none all work
        state = random_state(rng, n)
        (p_o, m_o), (p_t, m_t) = ort.infer(state), ref.infer(state)
        assert m_o.shape == m_t.shape == (policy.head.num_candidates, h, 2)
        np.testing.assert_allclose(p_o, p_t, atol=TOL)
        np.testing.assert_allclose(m_o, m_t, atol=TOL)


def test_zero_humans_run_and_depend_on_the_path():
    policy = fresh()
    ort = OnnxInference(export_onnx(policy), policy.config)
    state = empty_state(policy.config.state)
    probs, modes = ort.infer(state)
    assert np.all(np.isfinite(probs)) and np.all(np.isfinite(modes))
    assert probs.sum() == pytest.approx(1.0, abs=1e-6)
    turned = empty_state(policy.config.state)
    turned.path[:, 1] = np.linspace(0.0, 2.0, len(turned.path))      # the path bends left
    assert np.abs(ort.infer(turned)[1] - modes).max() > 1e-3


def test_onnx_agrees_with_torch_on_recorded_states():
    """States as the trainer sees them (the project's own demonstrations), batched with padding."""
    data = DemoDataset.load(DEMOS)
    policy = fresh(seed=4)
    ort = OnnxInference(export_onnx(policy), policy.config)
    index = torch.from_numpy(np.random.default_rng(0).choice(len(data), 256, replace=False))
    batch, _, _ = data.batch(index, policy.config.horizon)
    batch.human_len[:8] = 0            # and a few with nobody around
    crowd = batch.human_mask.sum(1)
    assert int(crowd.min()) == 0 and len(set(crowd.tolist())) > 3     # padding in every amount
    with torch.inference_mode():
        out = policy(batch)
    logits, chunks = ort.run({f: getattr(batch, f).numpy() for f in ("path", "robot_history", "robot_len",
                                                                    "command_history", "command_len",
                                                                    "humans", "human_len")})
    np.testing.assert_allclose(logits, out.logits.numpy(), atol=TOL)
    np.testing.assert_allclose(chunks, out.chunks.numpy(), atol=TOL)


def test_shipped_onnx_belongs_to_the_shipped_checkpoint():
    checkpoint = ROOT / SHIPPED_POLICY
    session = load_inference(checkpoint, "onnxruntime", onnx_file=onnx_path_for(checkpoint))
    assert session.checkpoint_sha256 == file_sha256(checkpoint)
    ref = load_inference(checkpoint, "torch")
    state = random_state(np.random.default_rng(1), 12)
    np.testing.assert_allclose(session.infer(state)[1], ref.infer(state)[1], atol=TOL)


def test_every_saved_policy_has_its_own_export(tmp_path):
    path = save_policy(tmp_path / "p.pt", fresh(seed=6))
    session = load_inference(path, "onnxruntime")
    assert session.name == "onnxruntime" and session.checkpoint_sha256 == file_sha256(path)
    state = random_state(np.random.default_rng(5), 4)
    np.testing.assert_allclose(session.infer(state)[1], TorchInference(fresh(seed=6)).infer(state)[1], atol=TOL)


def test_stale_or_missing_onnx_file_is_refused_with_the_fix(tmp_path):
    """The robot never exports at start-up: a file of another checkpoint, or none, is refused."""
    first, second = tmp_path / "a.pt", tmp_path / "b.pt"
    save_policy(first, fresh(seed=1))
    save_policy(second, fresh(seed=2), onnx=False)
    assert not onnx_path_for(second).exists()
    with pytest.raises(CheckpointError, match=r"no ONNX export of .*b\.pt .*ratatouille export-onnx"):
        load_inference(second, "onnxruntime")
    write_onnx(first, onnx_path_for(second))      # b.onnx holds a's network
    with pytest.raises(CheckpointError, match="exported from another checkpoint.*ratatouille export-onnx"):
        load_inference(second, "onnxruntime")
    write_onnx(second)                            # the command's fix
    state = random_state(np.random.default_rng(5), 4)
    np.testing.assert_allclose(load_inference(second, "onnxruntime").infer(state)[1],
                               TorchInference(fresh(seed=2)).infer(state)[1], atol=TOL)
    assert load_inference(second, "torch").name == "torch"      # torch needs no export


def test_corrupt_onnx_file_is_refused(tmp_path):
    path = save_policy(tmp_path / "p.pt", fresh())
    onnx_path_for(path).write_bytes(b"not an onnx model")
    with pytest.raises(CheckpointError, match="ONNX Runtime cannot load"):
        load_inference(path, "onnxruntime")


def test_unknown_backend_is_refused():
    with pytest.raises(ValueError, match="backend must be one of"):
        load_inference(ROOT / SHIPPED_POLICY, "tensorrt")


def test_an_export_refuses_a_file_rewritten_while_it_was_read(tmp_path, monkeypatch):
    """A trainer may rewrite best.pt while `ratatouille export-onnx` reads it: the export must not
    carry one file's hash and the other's weights."""
    import ratatouille.policy.inference as inference

    path = save_policy(tmp_path / "best.pt", fresh(seed=1), onnx=False)
    real_load = inference.load_policy

    def load_then_rewrite(checkpoint):
        policy = real_load(checkpoint)
        save_policy(checkpoint, fresh(seed=2), onnx=False)      # the trainer's next best
        return policy

    monkeypatch.setattr(inference, "load_policy", load_then_rewrite)
    with pytest.raises(CheckpointError, match="changed while it was being exported"):
        write_onnx(path)
    assert not onnx_path_for(path).exists() and not list(tmp_path.glob("*.tmp"))
    monkeypatch.setattr(inference, "load_policy", real_load)
    write_onnx(path)                                 # a quiet file exports, bound to itself
    assert load_inference(path, "onnxruntime").checkpoint_sha256 == file_sha256(path)
