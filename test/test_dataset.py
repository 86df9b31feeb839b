"""Dataset format: round trip through the writer, chunk targets, splits and bad files."""

import numpy as np
import pytest
import torch

from ratatouille.learn.dataset import DatasetWriter, DemoDataset
from ratatouille.core.state import collate_states
from synthetic import random_state


def _episode(rng, n, humans=(0, 5)):
    return [random_state(rng, int(rng.integers(*humans))) for _ in range(n)]


def test_round_trip_reproduces_states_and_chunks(tmp_path):
    rng = np.random.default_rng(0)
    writer = DatasetWriter(max_horizon=5)
    episodes = [_episode(rng, 7), _episode(rng, 3, humans=(0, 1)), _episode(rng, 6)]
    actions = [rng.uniform(-1, 1, (len(e), 2)) for e in episodes]
    for i, (states, acts) in enumerate(zip(episodes, actions)):
        writer.add_episode(states, acts, np.arange(len(states)) % 2, 0.25 * np.arange(len(states)), 10 + i)
    data = DemoDataset.load(writer.save(tmp_path / "d.npz"))
    assert len(data) == 16
    flat = [s for e in episodes for s in e]
    idx = torch.tensor([0, 8, 9, 15, 3])
    batch, target, mask = data.batch(idx, horizon=3)
    expect = collate_states([flat[i] for i in idx])
    n = expect.humans.shape[1]
    assert torch.equal(batch.humans[:, :n], expect.humans) and not batch.human_mask[:, n:].any()
    assert torch.equal(batch.path, expect.path) and torch.equal(batch.command_len, expect.command_len)
    # Sample 8 is step 1 of the 3-step episode: its chunk holds steps 1, 2 and is masked after.
    np.testing.assert_allclose(target[1, :2].numpy(), actions[1][1:3], rtol=1e-6)
    assert mask[1].tolist() == [True, True, False]
    assert mask[0].tolist() == [True, True, True]
    np.testing.assert_allclose(target[0].numpy(), actions[0][0:3], rtol=1e-6)
    assert data.episode[idx].tolist() == [10, 11, 11, 12, 10]
    assert data.source[idx].tolist() == [0, 1, 0, 1, 1]   # step % 2 within each episode


def test_split_by_episode_is_disjoint_and_seeded(tmp_path):
    rng = np.random.default_rng(1)
    writer = DatasetWriter()
    for ep in range(10):
        writer.add_episode(_episode(rng, 4), rng.uniform(0, 1, (4, 2)), np.zeros(4), np.arange(4.0), ep)
    data = DemoDataset.load(writer.save(tmp_path / "d.npz"))
    tr, va = data.split_by_episode(0.2, seed=3)
    assert len(tr) + len(va) == len(data) and len(va) == 8
    assert not set(tr.episode.tolist()) & set(va.episode.tolist())
    tr2, va2 = data.split_by_episode(0.2, seed=3)
    assert torch.equal(va.episode, va2.episode)
    # Ragged humans survive the re-packing.
    assert int(va.human_offset[-1]) == len(va.humans) == int(va.num_humans.sum())


def test_bad_files_give_clear_errors(tmp_path):
    (tmp_path / "junk.npz").write_bytes(b"\x00garbage")
    with pytest.raises(ValueError, match="junk.npz: not a readable dataset"):
        DemoDataset.load(tmp_path / "junk.npz")
    np.savez(tmp_path / "other.npz", x=np.zeros(3))
    with pytest.raises(ValueError, match="missing 'meta'"):
        DemoDataset.load(tmp_path / "other.npz")
    rng = np.random.default_rng(2)
    writer = DatasetWriter()
    with pytest.raises(ValueError, match="NaN"):
        writer.add_episode(_episode(rng, 2), np.array([[0.1, np.nan], [0, 0]]), np.zeros(2), np.zeros(2), 0)
    with pytest.raises(ValueError, match="horizon 6 exceeds"):
        writer.add_episode(_episode(rng, 2), np.zeros((2, 2)), np.zeros(2), np.zeros(2), 0)
        DemoDataset.load(writer.save(tmp_path / "ok.npz")).batch(torch.tensor([0]), 6)


def _write(tmp_path, name, rng, ids):
    writer = DatasetWriter(max_horizon=3)
    for i in ids:
        states = _episode(rng, int(rng.integers(2, 6)))
        writer.add_episode(states, rng.uniform(-1, 1, (len(states), 2)), np.zeros(len(states)),
                           0.25 * np.arange(len(states)), i)
    return writer.save(tmp_path / name)


def test_merge_concatenates_samples_and_refuses_repeated_episodes(tmp_path):
    from ratatouille.learn.dataset import merge_datasets

    rng = np.random.default_rng(3)
    a, b = _write(tmp_path, "a.npz", rng, [0, 1]), _write(tmp_path, "b.npz", rng, [2, 3, 4])
    merged = DemoDataset.load(merge_datasets([a, b], tmp_path / "m.npz"))
    da, db = DemoDataset.load(a), DemoDataset.load(b)
    assert len(merged) == len(da) + len(db)
    for part, index in ((da, torch.arange(len(da))), (db, len(da) + torch.arange(len(db)))):
        got, want = merged.batch(index, 3), part.batch(torch.arange(len(part)), 3)
        assert torch.equal(got[0].humans, want[0].humans) and torch.equal(got[0].human_len, want[0].human_len)
        assert torch.equal(got[1], want[1]) and torch.equal(got[2], want[2])
    with pytest.raises(ValueError, match="episode ids repeat"):
        merge_datasets([a, a], tmp_path / "bad.npz")


def test_subset_saves_and_loads_back(tmp_path):
    rng = np.random.default_rng(4)
    data = DemoDataset.load(_write(tmp_path, "a.npz", rng, [0, 1, 2]))
    index = torch.nonzero(data.episode != 1).flatten()
    back = DemoDataset.load(data.subset(index).save(tmp_path / "s.npz"))
    assert back.episode.unique().tolist() == [0, 2] and len(back) == len(index)
    got, want = back.batch(torch.arange(len(back)), 3), data.batch(index, 3)
    assert torch.equal(got[0].humans, want[0].humans) and torch.equal(got[1], want[1])
    assert torch.equal(back.source, data.source[index])
