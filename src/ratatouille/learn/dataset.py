"""The demonstration dataset: on-disk format, writer, and fast batching.

Format (one ``.npz`` file, written by :class:`DatasetWriter`, read by
:meth:`DemoDataset.load`). M samples, K humans over all samples, T history
steps, P path nodes, H_max stored chunk length:

==================  =================  ===========================================
key                 shape / dtype      meaning
==================  =================  ===========================================
``meta``            str (JSON)         format tag, version, StateConfig, H_max
``path``            (M, P, 4) f32      path nodes (see :mod:`ratatouille.core.state`)
``robot_history``   (M, T, 2) f32      robot positions, oldest first
``robot_len``       (M,) i64           valid rows of ``robot_history``
``command_history`` (M, T, 2) f32      executed commands, oldest first
``command_len``     (M,) i64           valid rows of ``command_history``
``human_offset``    (M + 1,) i64       sample i owns humans [off[i], off[i+1])
``humans``          (K, T, 2) f32      human histories, oldest first
``human_len``       (K,) i64           valid rows of each human history
``actions``         (M, H_max, 2) f32  target chunk: the actions executed at
                                       steps t .. t+H_max-1 of the episode
``action_mask``     (M, H_max) bool    False where the chunk runs past the
                                       episode's end
``episode``         (M,) i64           episode id
``source``          (M,) u8            who produced the action at t: 0 = MPC
                                       (path tracker), 1 = expert
``time``            (M,) f64           seconds since the episode start (or the
                                       bag's clock for extracted data)
==================  =================  ===========================================

Humans are stored ragged (``human_offset``) so a crowd of 30 costs nothing for
the many samples with none; :meth:`DemoDataset.batch` pads per batch.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np
import torch

from ratatouille.core.bev import BevConfig, bev_from_discs, newest_positions
from ratatouille.core.state import PolicyState, StateBatch, StateConfig

FORMAT = "ratatouille-demos"
VERSION = 1
DEFAULT_MAX_HORIZON = 5


class DatasetWriter:
    """Accumulates whole episodes and writes them in the format above.

    Parameters
    ----------
    state_config : StateConfig
        The configuration every added state was built with.
    max_horizon : int
        Longest action chunk stored per sample (trainers use the first H).
    """

    def __init__(self, state_config: StateConfig = StateConfig(), max_horizon: int = DEFAULT_MAX_HORIZON):
        self.state_config = state_config
        self.max_horizon = max_horizon
        self._states: list[PolicyState] = []
        self._actions: list[np.ndarray] = []
        self._mask: list[np.ndarray] = []
        self._episode: list[np.ndarray] = []
        self._source: list[np.ndarray] = []
        self._time: list[np.ndarray] = []

    def __len__(self) -> int:
        return len(self._states)

    def add_episode(self, states: Sequence[PolicyState], actions: np.ndarray, sources: np.ndarray,
                    times: np.ndarray, episode_id: int) -> None:
        """Add one episode: ``states[t]`` was answered by ``actions[t]`` (n, 2)."""
        n = len(states)
        actions = np.asarray(actions, dtype=np.float32).reshape(n, 2)
        sources = np.asarray(sources, dtype=np.uint8).reshape(n)
        times = np.asarray(times, dtype=np.float64).reshape(n)
        if n == 0:
            return
        if not np.all(np.isfinite(actions)):
            raise ValueError(f"episode {episode_id}: actions contain NaN or inf")
        for s in states:
            s.validate(self.state_config)
        h = self.max_horizon
        idx = np.arange(n)[:, None] + np.arange(h)[None, :]
        mask = idx < n
        chunks = actions[np.minimum(idx, n - 1)] * mask[..., None]
        self._states.extend(states)
        self._actions.append(chunks.astype(np.float32))
        self._mask.append(mask)
        self._episode.append(np.full(n, episode_id, dtype=np.int64))
        self._source.append(sources)
        self._time.append(times)

    def save(self, path: str | Path) -> Path:
        """Write the ``.npz`` file; returns its path."""
        if not self._states:
            raise ValueError("no samples to save")
        counts = np.array([s.num_humans for s in self._states], dtype=np.int64)
        t = self.state_config.history_steps
        humans = [s.humans for s in self._states if s.num_humans]
        lens = [s.human_len for s in self._states if s.num_humans]
        arrays = dict(
            path=np.stack([s.path for s in self._states]).astype(np.float32),
            robot_history=np.stack([s.robot_history for s in self._states]).astype(np.float32),
            robot_len=np.array([s.robot_len for s in self._states], dtype=np.int64),
            command_history=np.stack([s.command_history for s in self._states]).astype(np.float32),
            command_len=np.array([s.command_len for s in self._states], dtype=np.int64),
            human_offset=np.concatenate([[0], np.cumsum(counts)]).astype(np.int64),
            humans=(np.concatenate(humans) if humans else np.zeros((0, t, 2))).astype(np.float32),
            human_len=(np.concatenate(lens) if lens else np.zeros(0)).astype(np.int64),
            actions=np.concatenate(self._actions),
            action_mask=np.concatenate(self._mask),
            episode=np.concatenate(self._episode),
            source=np.concatenate(self._source),
            time=np.concatenate(self._time),
        )
        return _write_npz(path, _meta(self.state_config, self.max_horizon), arrays)


@dataclass
class DemoDataset:
    """A loaded dataset held as tensors; :meth:`batch` assembles padded batches."""

    state_config: StateConfig
    max_horizon: int
    path: torch.Tensor
    robot_history: torch.Tensor
    robot_len: torch.Tensor
    command_history: torch.Tensor
    command_len: torch.Tensor
    human_offset: torch.Tensor
    humans: torch.Tensor
    human_len: torch.Tensor
    actions: torch.Tensor
    action_mask: torch.Tensor
    episode: torch.Tensor
    source: torch.Tensor
    time: torch.Tensor

    def __len__(self) -> int:
        return int(self.path.shape[0])

    @classmethod
    def load(cls, path: str | Path) -> "DemoDataset":
        """Read a dataset file, raising ``ValueError`` that names what is wrong."""
        path = Path(path)
        try:
            with np.load(path, allow_pickle=False) as z:
                data = {k: z[k] for k in z.files}
        except Exception as exc:  # zipfile/np errors differ by corruption kind
            raise ValueError(f"{path}: not a readable dataset file ({exc})") from exc
        if "meta" not in data:
            raise ValueError(f"{path}: missing 'meta' entry; not a {FORMAT} file")
        meta = json.loads(str(data.pop("meta")))
        if meta.get("format") != FORMAT or meta.get("version") != VERSION:
            raise ValueError(f"{path}: format {meta.get('format')} v{meta.get('version')}, "
                             f"expected {FORMAT} v{VERSION}")
        missing = [f for f in cls.__dataclass_fields__ if f not in ("state_config", "max_horizon") and f not in data]
        if missing:
            raise ValueError(f"{path}: missing arrays {missing}")
        m = data["path"].shape[0]
        if data["human_offset"].shape != (m + 1,) or data["human_offset"][-1] != len(data["humans"]):
            raise ValueError(f"{path}: human_offset does not match humans")
        fields = {k: torch.from_numpy(np.ascontiguousarray(v)) for k, v in data.items()}
        fields["source"] = fields["source"].to(torch.int64)
        return cls(StateConfig(**meta["state_config"]), int(meta["max_horizon"]), **fields)

    def save(self, path: str | Path) -> Path:
        """Write this dataset (e.g. a :meth:`subset`) in the same file format, atomically."""
        arrays = {k: getattr(self, k).numpy() for k in self.__dataclass_fields__
                  if k not in ("state_config", "max_horizon")}
        arrays["source"] = arrays["source"].astype(np.uint8)
        return _write_npz(path, _meta(self.state_config, self.max_horizon), arrays)

    @property
    def num_humans(self) -> torch.Tensor:
        return self.human_offset[1:] - self.human_offset[:-1]

    def subset(self, index: torch.Tensor) -> "DemoDataset":
        """The samples at ``index`` (a new dataset; humans re-packed)."""
        index = torch.as_tensor(index, dtype=torch.int64)
        counts = self.num_humans[index]
        rows = _ragged_rows(self.human_offset[index], counts)
        offset = torch.cat([torch.zeros(1, dtype=torch.int64), torch.cumsum(counts, 0)])
        per_sample = ("path", "robot_history", "robot_len", "command_history", "command_len",
                      "actions", "action_mask", "episode", "source", "time")
        return DemoDataset(self.state_config, self.max_horizon, human_offset=offset,
                           humans=self.humans[rows], human_len=self.human_len[rows],
                           **{k: getattr(self, k)[index] for k in per_sample})

    def batch(self, index: torch.Tensor, horizon: int) -> tuple[StateBatch, torch.Tensor, torch.Tensor]:
        """Padded states, target chunks (B, horizon, 2) and their mask (B, horizon)."""
        if horizon > self.max_horizon:
            raise ValueError(f"horizon {horizon} exceeds the dataset's stored {self.max_horizon}")
        counts = self.num_humans[index]
        n = max(int(counts.max()) if len(counts) else 0, 1)
        j = torch.arange(n)
        valid = j[None, :] < counts[:, None]
        rows = torch.where(valid, self.human_offset[index][:, None] + j[None, :], 0)
        if len(self.humans) == 0:
            humans = torch.zeros(len(index), n, self.state_config.history_steps, 2)
            human_len = torch.zeros(len(index), n, dtype=torch.int64)
        else:
            humans = self.humans[rows] * valid[..., None, None]
            human_len = self.human_len[rows] * valid
        states = StateBatch(self.path[index], self.robot_history[index], self.robot_len[index],
                            self.command_history[index], self.command_len[index], humans, human_len)
        return states, self.actions[index, :horizon], self.action_mask[index, :horizon]

    def split_by_episode(self, val_fraction: float, seed: int) -> tuple["DemoDataset", "DemoDataset"]:
        """Train/validation split by whole episodes (seeded)."""
        episodes = torch.unique(self.episode)
        g = torch.Generator().manual_seed(seed)
        perm = episodes[torch.randperm(len(episodes), generator=g)]
        n_val = int(round(val_fraction * len(episodes)))
        if val_fraction > 0 and len(episodes) > 1:
            n_val = max(n_val, 1)
        is_val = torch.isin(self.episode, perm[:n_val])
        return (self.subset(torch.nonzero(~is_val).flatten()),
                self.subset(torch.nonzero(is_val).flatten()))


class BevImages:
    """The bird's-eye view of every sample of a dataset, cast once from its stored humans.

    Each sample's image is :func:`ratatouille.core.bev.bev_from_discs` of its humans' current
    positions (the dataset stores every human in the robot frame, with no range cut), kept
    bit-packed: 100k samples of 48 x 48 cells take 29 MB.

    Parameters
    ----------
    data : DemoDataset
    config : BevConfig
    """

    def __init__(self, data: DemoDataset, config: BevConfig):
        self.shape = config.shape
        offsets = data.human_offset.numpy()
        humans, lengths = data.humans.numpy(), data.human_len.numpy()
        packed = []
        for i in range(len(data)):
            a, b = offsets[i], offsets[i + 1]
            image = bev_from_discs(newest_positions(humans[a:b], lengths[a:b]), config)
            packed.append(np.packbits(image.astype(bool).ravel()))
        cells = int(np.prod(self.shape))
        self.packed = np.stack(packed) if packed else np.zeros((0, (cells + 7) // 8), np.uint8)

    def __len__(self) -> int:
        return len(self.packed)

    def batch(self, index: torch.Tensor) -> torch.Tensor:
        """The images (B, 1, rows, columns) float32 of the samples at ``index``."""
        cells = int(np.prod(self.shape))
        bits = np.unpackbits(self.packed[np.asarray(index)], axis=1, count=cells)
        return torch.from_numpy(bits.astype(np.float32).reshape(-1, *self.shape))


def merge_datasets(paths: Sequence[str | Path], out: str | Path) -> Path:
    """Concatenate dataset files (same StateConfig and H_max) into one; episode ids must not repeat.

    Used by resumable collection, which writes one file per shard of episodes.
    """
    parts = []
    for p in paths:
        with np.load(p, allow_pickle=False) as z:
            parts.append({k: z[k] for k in z.files})
    if not parts:
        raise ValueError("no dataset files to merge")
    metas = [json.loads(str(d.pop("meta"))) for d in parts]
    bad = [str(p) for p, m in zip(paths, metas) if m.get("format") != FORMAT or m.get("version") != VERSION]
    if bad:
        raise ValueError(f"not {FORMAT} v{VERSION} files: {', '.join(bad)}")
    if any(m != metas[0] for m in metas):
        raise ValueError("cannot merge datasets with different formats, state configs or chunk lengths")
    episodes = np.concatenate([np.unique(d["episode"]) for d in parts])
    if len(np.unique(episodes)) != len(episodes):
        raise ValueError("episode ids repeat across the files to merge")
    merged = {}
    for key in parts[0]:
        if key == "human_offset":
            base = np.cumsum([0] + [len(d["humans"]) for d in parts[:-1]])
            merged[key] = np.concatenate([[0]] + [d[key][1:] + b for d, b in zip(parts, base)]).astype(np.int64)
        else:
            merged[key] = np.concatenate([d[key] for d in parts])
    return _write_npz(out, metas[0], merged)


def _meta(state_config: StateConfig, max_horizon: int) -> dict:
    return {"format": FORMAT, "version": VERSION, "state_config": state_config.to_dict(),
            "max_horizon": max_horizon}


def _write_npz(path: str | Path, meta: dict, arrays: dict) -> Path:
    """Write ``meta`` and ``arrays`` as one dataset file; atomic: a reader never sees half a file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp.npz")
    np.savez_compressed(tmp, meta=np.array(json.dumps(meta)), **arrays)
    tmp.replace(path)
    return path


def _ragged_rows(starts: torch.Tensor, counts: torch.Tensor) -> torch.Tensor:
    total = int(counts.sum())
    if total == 0:
        return torch.zeros(0, dtype=torch.int64)
    seg_start = torch.cumsum(counts, 0) - counts
    within = torch.arange(total) - torch.repeat_interleave(seg_start, counts)
    return torch.repeat_interleave(starts, counts) + within
