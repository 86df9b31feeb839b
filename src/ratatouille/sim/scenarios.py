"""Scenario files: YAML descriptions of paths, crowds and episode seeds.

Schema (see docs/simulator.md for the full description)::

    name: suite27                # optional label
    sim: {time_per_metre: 3.0}   # optional SimConfig overrides for every scenario
    reward: {}                   # optional RewardConfig overrides
    scenarios:
      - name: straight_s1_d3     # unique
        group: straight          # optional table group (default: path type)
        path: {type: straight, length: 8.0}
              # or {type: circle, diameter: 8.0, clockwise: true}
              # or {type: polyline, points: [[0, 0], [4, 0], [6, 2]], closed: false}
              # or {type: file, file: my_path.csv}   (x,y per line, relative to the YAML)
        static: 1                # humans standing on the path
        regular: 2               # dynamic ORCA humans
        aggressive: 1            # dynamic ORCA humans with the reduced margin
        seeds: [1, 2, 3, 4]      # one episode per seed
        static_positions: [[3.0, 0.0]]   # optional: fixed static humans (else random on the path)
        crowd_center: [4.0, 0.0]         # optional: centre of the crossing circle
        crowd_radius: 5.0                # optional: its radius
        sim: {}                          # optional per-scenario SimConfig overrides
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import yaml

from ratatouille.core.paths import PathPolyline, circle_path, straight_path
from .reward import RewardConfig
from .config import SimConfig

SCENARIO_DIR = Path(__file__).resolve().parent.parent / "scenarios"
_KEYS = {"name", "group", "path", "static", "regular", "aggressive", "seeds", "static_positions",
         "crowd_center", "crowd_radius", "sim"}


@dataclass
class Scenario:
    """One scenario: a path, a crowd and the seeds of its episodes."""

    name: str
    path_spec: dict
    static: int = 0
    regular: int = 0
    aggressive: int = 0
    seeds: list = field(default_factory=list)
    group: str = ""
    static_positions: list | None = None
    crowd_center: list | None = None
    crowd_radius: float | None = None
    sim: SimConfig = field(default_factory=SimConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    base_dir: str = "."

    @property
    def clockwise(self) -> bool:
        """True for clockwise circles (``collect --no-cw`` drops these)."""
        return self.path_spec.get("type") == "circle" and bool(self.path_spec.get("clockwise", False))

    @property
    def dynamic(self) -> int:
        return self.regular + self.aggressive

    def make_path(self) -> PathPolyline:
        """The path as a 0.2 m node polyline."""
        spec = self.path_spec
        kind = spec.get("type")
        if kind == "straight":
            return straight_path(float(spec.get("length", 8.0)))
        if kind == "circle":
            return circle_path(float(spec.get("diameter", 8.0)), bool(spec.get("clockwise", False)))
        if kind == "polyline":
            pts = np.asarray(spec["points"], dtype=np.float64)
        elif kind == "file":
            pts = np.loadtxt(Path(self.base_dir) / spec["file"], delimiter=",", ndmin=2)
        else:
            raise ValueError(f"scenario {self.name}: unknown path type {kind!r}")
        return PathPolyline(pts, closed=bool(spec.get("closed", False))).resampled(0.2)

    def with_seeds(self, seeds) -> "Scenario":
        return replace(self, seeds=[int(s) for s in seeds])


def suite_path(name: str) -> Path:
    """Path of a scenario file shipped with the package (``suite27``, ``validation``, ``food_court``)."""
    return SCENARIO_DIR / f"{name}.yaml"


def _int(d: dict, key: str, where: str) -> int:
    val = d.get(key, 0)
    if isinstance(val, bool) or not isinstance(val, int) or val < 0:
        raise ValueError(f"{where}: '{key}' must be a non-negative integer, got {val!r}")
    return val


def _parse(d: dict, where: str, sim: dict, reward: RewardConfig, base_dir: Path) -> Scenario:
    if not isinstance(d, dict):
        raise ValueError(f"{where}: each scenario must be a mapping, got {type(d).__name__}")
    bad = sorted(set(d) - _KEYS)
    if bad:
        raise ValueError(f"{where}: unknown key(s) {bad}; allowed: {sorted(_KEYS)}")
    name = d.get("name")
    if not isinstance(name, str) or not name:
        raise ValueError(f"{where}: 'name' must be a non-empty string")
    where = f"{where} ({name})"
    path = d.get("path")
    if not isinstance(path, dict) or path.get("type") not in ("straight", "circle", "polyline", "file"):
        raise ValueError(f"{where}: 'path' must be a mapping with type straight|circle|polyline|file")
    seeds = d.get("seeds")
    if not isinstance(seeds, list) or not seeds or not all(isinstance(s, int) and not isinstance(s, bool)
                                                           for s in seeds):
        raise ValueError(f"{where}: 'seeds' must be a non-empty list of integers")
    for key in ("static_positions", "crowd_center"):
        if d.get(key) is not None:
            arr = np.asarray(d[key], dtype=np.float64)
            want = 2 if key == "crowd_center" else None
            if (want and arr.shape != (2,)) or (not want and (arr.ndim != 2 or arr.shape[1] != 2)):
                raise ValueError(f"{where}: '{key}' has the wrong shape {arr.shape}")
    try:
        cfg = SimConfig.from_dict({**sim, **(d.get("sim") or {})})
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{where}: {exc}") from exc
    sc = Scenario(name=name, path_spec=dict(path), static=_int(d, "static", where),
                  regular=_int(d, "regular", where), aggressive=_int(d, "aggressive", where),
                  seeds=list(seeds), group=str(d.get("group") or path["type"]),
                  static_positions=d.get("static_positions"), crowd_center=d.get("crowd_center"),
                  crowd_radius=d.get("crowd_radius"), sim=cfg, reward=reward, base_dir=str(base_dir))
    if d.get("static_positions") is not None and len(d["static_positions"]) != sc.static:
        raise ValueError(f"{where}: 'static' is {sc.static} but {len(d['static_positions'])} static_positions given")
    try:
        sc.make_path()
    except (ValueError, KeyError, OSError) as exc:
        raise ValueError(f"{where}: bad path: {exc}") from exc
    return sc


def load_scenarios(source: str | Path) -> list[Scenario]:
    """Load a scenario file (a path, or the name of a shipped suite).

    Raises
    ------
    ValueError
        For malformed YAML or a scenario that breaks the schema; the message
        names the file and the scenario.
    """
    p = Path(source)
    if not p.exists() and suite_path(str(source)).exists():
        p = suite_path(str(source))
    if not p.exists():
        raise ValueError(f"scenario file {source} not found")
    try:
        doc = yaml.safe_load(p.read_text())
    except yaml.YAMLError as exc:
        raise ValueError(f"{p}: not valid YAML ({exc})") from exc
    if not isinstance(doc, dict) or not isinstance(doc.get("scenarios"), list) or not doc["scenarios"]:
        raise ValueError(f"{p}: expected a mapping with a non-empty 'scenarios' list")
    sim = doc.get("sim") or {}
    if not isinstance(sim, dict):
        raise ValueError(f"{p}: 'sim' must be a mapping")
    SimConfig.from_dict(sim)  # fail early, naming the file
    try:
        reward = RewardConfig.from_dict(doc.get("reward"))
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{p}: {exc}") from exc
    out = [_parse(d, f"{p} scenario #{i}", sim, reward, p.parent) for i, d in enumerate(doc["scenarios"])]
    names = [s.name for s in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"{p}: duplicate scenario names {dup}")
    return out


def episodes(scenarios: list[Scenario]) -> list[tuple[Scenario, int]]:
    """Every (scenario, seed) pair, in file order."""
    return [(sc, seed) for sc in scenarios for seed in sc.seeds]
