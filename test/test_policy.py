"""Policy network invariants, heads, overfitting and checkpoints."""

import json
import numpy as np
import pytest
import torch

from ratatouille.policy import CheckpointError, PolicyConfig, RatatouillePolicy, load_policy, save_policy
from ratatouille.policy.checkpoint import policy_payload
from ratatouille.core.state import collate_states
from synthetic import random_state

HEADS = [("hybrid", 3), ("continuous", 3), ("discrete", 1)]


def make(head="hybrid", horizon=3, seed=0, **kw):
    return RatatouillePolicy(PolicyConfig(head=head, horizon=horizon, **kw),
                             torch.Generator().manual_seed(seed)).eval()


def states(n=8, seed=0, humans=(0, 5)):
    rng = np.random.default_rng(seed)
    return [random_state(rng, int(rng.integers(*humans)) if humans[1] > humans[0] else humans[0])
            for _ in range(n)]


@pytest.mark.parametrize("head,h", HEADS)
def test_padded_human_with_zero_length_changes_nothing(head, h):
    policy = make(head, h)
    batch = collate_states(states(6, humans=(1, 5)))
    out = policy(batch)
    b, n, t, _ = batch.humans.shape
    padded = collate_states(states(6, humans=(1, 5)))
    padded.humans = torch.cat([batch.humans, torch.randn(b, 2, t, 2) * 5], dim=1)  # garbage values...
    padded.human_len = torch.cat([batch.human_len, torch.zeros(b, 2, dtype=torch.long)], dim=1)  # ...but length 0
    out2 = policy(padded)
    torch.testing.assert_close(out2.logits, out.logits, atol=1e-6, rtol=0)
    torch.testing.assert_close(out2.chunks, out.chunks, atol=1e-6, rtol=0)


@pytest.mark.parametrize("head,h", HEADS)
def test_permuting_humans_changes_nothing(head, h):
    policy = make(head, h)
    batch = collate_states(states(6, humans=(3, 7)))
    perm = torch.randperm(batch.humans.shape[1], generator=torch.Generator().manual_seed(3))
    permuted = collate_states(states(6, humans=(3, 7)))
    permuted.humans, permuted.human_len = batch.humans[:, perm], batch.human_len[:, perm]
    torch.testing.assert_close(policy(permuted).chunks, policy(batch).chunks, atol=1e-5, rtol=0)
    torch.testing.assert_close(policy(permuted).logits, policy(batch).logits, atol=1e-5, rtol=0)


def test_humans_matter():
    """Not vacuous: moving a real human does change the output."""
    policy = make()
    batch = collate_states(states(4, humans=(2, 3)))
    moved = collate_states(states(4, humans=(2, 3)))
    moved.humans = batch.humans + 1.0
    assert not torch.allclose(policy(moved).logits, policy(batch).logits, atol=1e-4)


@pytest.mark.parametrize("head,h", HEADS)
def test_zero_humans_and_short_histories(head, h):
    policy = make(head, h)
    rng = np.random.default_rng(5)
    batch = collate_states([random_state(rng, 0, history=1), random_state(rng, 0, history=3),
                            random_state(rng, 2, history=1)])
    out = policy(batch)
    assert torch.isfinite(out.logits).all() and torch.isfinite(out.chunks).all()
    assert policy.predict_action_chunk(random_state(rng, 0, history=1)).shape == (h, 2)


@pytest.mark.parametrize("h", [1, 2, 3, 4, 5])
@pytest.mark.parametrize("head", ["hybrid", "continuous"])
def test_horizon_shapes(head, h):
    policy = make(head, h)
    batch = collate_states(states(5))
    out = policy(batch)
    k = 3 ** h if head == "hybrid" else 1
    assert out.logits.shape == (5, k) and out.chunks.shape == (5, k, h, 2)
    assert policy.predict_action_chunk(batch).shape == (5, h, 2)
    assert policy.predict_action_chunk(states(1)[0]).shape == (h, 2)


def test_discrete_head_needs_horizon_one():
    with pytest.raises(ValueError, match="horizon 1"):
        PolicyConfig(head="discrete", horizon=3)
    out = make("discrete", 1)(collate_states(states(3)))
    assert out.logits.shape == (3, 25) and out.chunks.shape == (3, 25, 1, 2)


@pytest.mark.parametrize("h", [1, 3, 5])
def test_hybrid_outputs_lie_inside_their_bins(h):
    policy = make("hybrid", h)
    # Large random weights drive the squashing functions to their extremes.
    with torch.no_grad():
        for p in policy.head.parameters():
            p.mul_(50.0)
    out = policy(collate_states(states(16)))
    bins = policy.head.sequences                         # (K, H)
    low = -1.0 + (2.0 / 3.0) * bins.float()
    omega, v = out.chunks[..., 1], out.chunks[..., 0]
    assert (omega >= low - 1e-6).all() and (omega <= low + 2.0 / 3.0 + 1e-6).all()
    assert (v >= 0).all() and (v <= 1.0).all()


def test_continuous_chunk_within_limits():
    out = make("continuous", 3, v_max=0.8, omega_max=0.5)(collate_states(states(16)))
    assert (out.chunks[..., 0] >= 0).all() and (out.chunks[..., 0] <= 0.8).all()
    assert (out.chunks[..., 1].abs() <= 0.5).all()


def test_hybrid_decodes_most_likely_sequence():
    policy = make("hybrid", 2)
    batch = collate_states(states(4))
    out = policy(batch)
    best = out.logits.argmax(-1)
    torch.testing.assert_close(policy.predict_action_chunk(batch), out.chunks[torch.arange(4), best])


def test_hybrid_loss_matches_formula():
    """-w_d log p_i + sum_j p_j ||A_j - a*||^2, checked against a direct loop."""
    policy = make("hybrid", 2, discrete_weight=0.7).train()
    batch = collate_states(states(3))
    target = torch.tensor([[[0.5, -0.9], [0.4, 0.1]], [[0.1, 0.5], [0.9, 0.9]], [[0.3, 0.0], [0.0, -0.2]]])
    mask = torch.ones(3, 2, dtype=torch.bool)
    out = policy(batch)
    expected = 0.0
    for b in range(3):
        bins = [min(int((target[b, k, 1] + 1) // (2 / 3)), 2) for k in range(2)]
        i = bins[0] * 3 + bins[1]
        p = torch.softmax(out.logits[b], -1)
        expected += -0.7 * torch.log(p[i]) + sum(p[j] * ((out.chunks[b, j] - target[b]) ** 2).sum() for j in range(9))
    torch.testing.assert_close(policy.head.loss(out, target, mask), expected / 3, atol=1e-5, rtol=1e-5)


def test_masked_steps_do_not_count():
    policy = make("hybrid", 3).train()
    batch = collate_states(states(2))
    target = torch.rand(2, 3, 2)
    mask = torch.tensor([[True, True, False], [True, False, False]])
    out = policy(batch)
    other = target.clone()
    other[~mask] = torch.tensor([0.9, -0.95])      # change only masked steps
    torch.testing.assert_close(policy.head.loss(out, target, mask), policy.head.loss(out, other, mask))


@pytest.mark.parametrize("head,h", HEADS)
def test_each_head_overfits_64_samples(head, h):
    torch.manual_seed(0)
    policy = make(head, h).train()
    rng = np.random.default_rng(7)
    batch = collate_states([random_state(rng, int(rng.integers(0, 4))) for _ in range(64)])
    if head == "discrete":     # targets on the grid, so zero loss is reachable
        grid = policy.head.grid
        target = grid[torch.randint(0, 25, (64,), generator=torch.Generator().manual_seed(1))][:, None, :]
    else:
        g = torch.Generator().manual_seed(1)
        target = torch.stack([torch.rand(64, h, generator=g) * 0.8 + 0.1,
                              torch.rand(64, h, generator=g) * 1.6 - 0.8], dim=-1)
    mask = torch.ones(64, h, dtype=torch.bool)
    opt = torch.optim.Adam(policy.parameters(), lr=3e-3)
    first = policy.loss(batch, target, mask).item()
    for _ in range(400):
        loss = policy.loss(batch, target, mask)
        opt.zero_grad()
        loss.backward()
        opt.step()
    final = policy.loss(batch, target, mask).item()
    assert final < 0.02 and final < first / 50, (first, final)


@pytest.mark.parametrize("head,h", HEADS)
def test_checkpoint_round_trip_is_exact(tmp_path, head, h):
    policy = make(head, h, seed=3)
    batch = collate_states(states(5))
    path = save_policy(tmp_path / "p.pt", policy, {"note": "test"})
    loaded = load_policy(path)
    assert loaded.config == policy.config
    assert torch.equal(loaded(batch).chunks, policy(batch).chunks)
    assert torch.equal(loaded(batch).logits, policy(batch).logits)


def test_checkpoint_mismatch_names_what_is_wrong(tmp_path):
    policy = make("hybrid", 3)
    with pytest.raises(CheckpointError, match="horizon: 3 != 2"):
        load_policy(save_policy(tmp_path / "a.pt", policy), expected=PolicyConfig(horizon=2))
    payload = policy_payload(policy)
    payload["state_dict"]["head.net.0.weight"] = torch.zeros(3, 3)
    del payload["state_dict"]["encoder.null_human"]
    torch.save(payload, tmp_path / "b.pt")
    with pytest.raises(CheckpointError) as err:
        load_policy(tmp_path / "b.pt")
    assert "head.net.0.weight has shape (3, 3)" in str(err.value)
    assert "missing encoder.null_human" in str(err.value)
    (tmp_path / "c.pt").write_bytes(b"not a checkpoint")
    with pytest.raises(CheckpointError, match="c.pt"):
        load_policy(tmp_path / "c.pt")


def test_checkpoint_refuses_arbitrary_pickles(tmp_path):
    class Evil:
        def __reduce__(self):
            return (print, ("pwned",))
    torch.save({"format": "ratatouille-policy", "version": 1, "x": Evil()}, tmp_path / "e.pt")
    with pytest.raises(CheckpointError, match="e.pt: not a safe checkpoint: it pickles (builtins.)?print") as err:
        load_policy(tmp_path / "e.pt")
    _one_line_no_unsafe_advice(str(err.value))


def _one_line_no_unsafe_advice(text):
    assert "\n" not in text, text
    for advice in ("weights_only", "two options", "add_safe_globals", "trust", "Weights only load failed"):
        assert advice not in text, text


@pytest.mark.parametrize("kind", ["os_system", "class", "truncated", "junk"])
def test_checkpoint_refusals_are_one_line(tmp_path, kind):
    """Whatever is wrong with the file, the refusal is one line saying it is not a safe
    checkpoint and why (once torch's multi-line advice on loading it unsafely)."""
    import os
    f = tmp_path / "p.pt"

    class Evil:
        def __reduce__(self):
            return (os.system, ("echo pwned",))
    if kind == "os_system":
        torch.save({"format": "ratatouille-policy", "version": 1, "x": Evil()}, f)
        why = "it pickles posix.system|it pickles nt.system"
    elif kind == "class":
        torch.save({"format": "ratatouille-policy", "version": 1, "x": PolicyConfig()}, f)
        why = "it pickles ratatouille.policy.config.PolicyConfig"
    elif kind == "truncated":
        save_policy(f, make())
        f.write_bytes(f.read_bytes()[:300])
        why = "the file is truncated or corrupted"
    else:
        f.write_bytes(b"hello world")
        why = "not a PyTorch checkpoint"
    with pytest.raises(CheckpointError, match=f"p.pt: not a safe checkpoint: ({why})") as err:
        load_policy(f)
    _one_line_no_unsafe_advice(str(err.value))


def test_predict_rejects_malformed_state():
    policy = make()
    s = states(1)[0]
    s.path[0, 0] = np.nan
    with pytest.raises(ValueError, match="path contains NaN"):
        policy.predict_action_chunk(s)


@pytest.mark.parametrize("head,h", HEADS)
def test_batched_network_matches_reference_computation(head, h):
    """The padded, masked batch forward equals explicit per-human GRU and attention maths."""
    from ratatouille.policy.reference import reference_forward

    policy = make(head, h, seed=4)
    with torch.no_grad():  # non-trivial values everywhere, including the null token
        policy.encoder.null_human.normal_(0, 0.5, generator=torch.Generator().manual_seed(0))
    rng = np.random.default_rng(11)
    sts = [random_state(rng, n) for n in (0, 1, 4, 9)]
    out = policy(collate_states(sts))
    for i, s in enumerate(sts):
        logits, chunks = reference_forward(policy, s)
        torch.testing.assert_close(out.logits[i], logits, atol=2e-5, rtol=1e-4)
        torch.testing.assert_close(out.chunks[i], chunks, atol=2e-5, rtol=1e-4)


@pytest.mark.parametrize("case", ["version", "format", "config", "unexpected", "missing_file"])
def test_checkpoint_refuses_each_kind_of_wrong_file(tmp_path, case):
    """Each check of read_checkpoint / build_from_payload, one at a time (a removed check fails here)."""
    payload = policy_payload(make("hybrid", 3))
    path = tmp_path / "p.pt"
    if case == "version":
        payload["version"] = 2
        expect = "p.pt: version 2, this code reads 1"
    elif case == "format":
        payload["format"] = "something-else"
        expect = "p.pt: not a ratatouille-policy file"
    elif case == "config":
        payload["config"] = json.dumps({**json.loads(payload["config"]), "horizon": 99})
        expect = "p.pt: invalid policy config .*horizon"
    elif case == "unexpected":
        payload["state_dict"]["encoder.extra.weight"] = torch.zeros(2)
        expect = "p.pt: weights do not fit the network: unexpected encoder.extra.weight"
    if case != "missing_file":
        torch.save(payload, path)
    else:
        expect = "p.pt: no such checkpoint file"
    with pytest.raises(CheckpointError, match=expect):
        load_policy(path)


def test_checkpoint_keeps_its_provenance_and_saves_into_new_folders(tmp_path):
    from ratatouille.policy.checkpoint import checkpoint_meta

    path = save_policy(tmp_path / "a" / "b" / "p.pt", make("hybrid", 3), {"preset": "ratatouille", "step": 7})
    assert checkpoint_meta(path) == {"preset": "ratatouille", "step": 7}
    assert checkpoint_meta(save_policy(tmp_path / "q.pt", make("hybrid", 3))) == {}
    assert sorted(p.name for p in (tmp_path / "a" / "b").iterdir()) == ["p.onnx", "p.pt", "p.state.json"]


def test_checkpoint_without_weights_names_every_missing_tensor_joined_by_semicolons(tmp_path):
    payload = policy_payload(make("hybrid", 3))
    names = list(payload["state_dict"])
    del payload["state_dict"]
    torch.save(payload, tmp_path / "w.pt")
    with pytest.raises(CheckpointError) as err:
        load_policy(tmp_path / "w.pt")
    text = str(err.value)
    assert text.startswith(f"{tmp_path / 'w.pt'}: weights do not fit the network: missing {names[0]} ")
    assert text.count("; missing ") == len(names) - 1
    with pytest.raises(CheckpointError, match=r"config does not match the expected one: horizon: 3 != 2; "
                                              r"omega_bins: 3 != 5"):
        load_policy(save_policy(tmp_path / "c.pt", make("hybrid", 3)), expected=PolicyConfig(horizon=2, omega_bins=5))
