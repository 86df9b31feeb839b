"""Real Ouster scans as ouster-ros publishes them: backgrounds for training, frames for measuring
false positives.

A scan directory holds ``index.json`` (a list of entries with at least ``name``, ``file`` and
``metadata``: paths relative to the directory), ``frames/*.npz`` with the destaggered images
``reflec`` (uint16, auto-exposed reflectivity) and ``range`` (uint16, 4 mm units, 0 = no return),
optionally ``raw_reflectivity`` (uint8, the sensor's calibrated reflectivity), and the metadata
JSON of each sensor. Without ``index.json`` every ``*.npz`` under the directory is a scan and its
metadata is the ``metadata`` string stored in the npz.

The default directory is ``real_ouster`` in the external data folder, kept beside the repository
(:func:`external_data_dir`; docs/perception.md says what it holds); it is read, never copied.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ratatouille import REPO_ROOT

from .ouster import OusterMetadata

#: The environment variable that names the folder of data kept beside the repository.
EXTERNAL_DATA_ENV = "RATATOUILLE_EXTERNAL_DATA"


def external_data_dir() -> Path:
    """The folder of data kept beside the repository (not in a clone): ``$RATATOUILLE_EXTERNAL_DATA``,
    else ``shared/`` next to the repository's folder. The one owner of that location."""
    named = os.environ.get(EXTERNAL_DATA_ENV)
    return Path(named) if named else REPO_ROOT.parent / "shared"


#: Where the real scans live unless told otherwise (in the external data folder).
DEFAULT_REAL_DIR = external_data_dir() / "real_ouster"


@dataclass
class RealScan:
    """One real scan: its images, the sensor's metadata and, where stored, the raw reflectivity."""

    name: str
    meta: OusterMetadata
    reflec: np.ndarray
    range: np.ndarray
    raw_reflectivity: np.ndarray | None = None
    info: dict | None = None

    @property
    def prod_line(self) -> str:
        return self.meta.prod_line or (self.info or {}).get("prod_line", "")


def load_scans(directory: str | Path = DEFAULT_REAL_DIR, names=None) -> list[RealScan]:
    """The scans of ``directory`` (all, or those in ``names``), in index order."""
    root = Path(directory)
    if not root.is_dir():
        raise FileNotFoundError(f"{root}: no such scan directory")
    index = root / "index.json"
    scans: list[RealScan] = []
    if index.is_file():
        entries = json.loads(index.read_text())
        metas: dict[str, OusterMetadata] = {}
        for e in entries:
            if names is not None and e["name"] not in names:
                continue
            if e["metadata"] not in metas:
                metas[e["metadata"]] = OusterMetadata.from_json((root / e["metadata"]).read_text())
            meta = metas[e["metadata"]]
            if not meta.prod_line and e.get("prod_line"):
                meta.prod_line = e["prod_line"]
            scans.append(_scan(e["name"], root / e["file"], meta, e))
    else:
        for path in sorted(root.rglob("*.npz")):
            if names is not None and path.stem not in names:
                continue
            with np.load(path) as z:
                if "metadata" not in z.files:
                    raise ValueError(f"{path}: no index.json beside it and no 'metadata' in the file")
                meta = OusterMetadata.from_json(str(z["metadata"]))
            scans.append(_scan(path.stem, path, meta, None))
    if names is not None:
        missing = set(names) - {s.name for s in scans}
        if missing:
            raise KeyError(f"{root}: no scans named {', '.join(sorted(missing))}")
    return scans


def _scan(name: str, path: Path, meta: OusterMetadata, info) -> RealScan:
    with np.load(path) as z:
        reflec = np.asarray(z["reflec"], dtype=np.uint16)
        rng = np.asarray(z["range"], dtype=np.uint16)
        raw = np.asarray(z["raw_reflectivity"], dtype=np.uint8) if "raw_reflectivity" in z.files else None
    if reflec.shape != (meta.height, meta.width) or rng.shape != reflec.shape:
        raise ValueError(f"{path}: images {reflec.shape} / {rng.shape}, metadata says {meta.height} x {meta.width}")
    return RealScan(name, meta, reflec, rng, raw, info)


def exposure_gain(scan: RealScan) -> float:
    """ouster-ros's auto-exposed image is (to within rounding) ``min(raw * gain, 65535)`` with one
    gain per frame: the gain of this scan (median ratio over unsaturated pixels), or NaN without
    the raw reflectivity."""
    if scan.raw_reflectivity is None:
        return float("nan")
    raw = scan.raw_reflectivity.astype(np.float64)
    ok = (raw > 0) & (scan.reflec > 0) & (scan.reflec < 65535)
    if not ok.any():
        return float("nan")
    return float(np.median(scan.reflec[ok] / raw[ok]))
