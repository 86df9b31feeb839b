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
              # or {type: file, file: my_path.csv, closed: false}   (x,y per line, relative to the YAML)
        static: 1                # humans standing on the path
        regular: 2               # dynamic ORCA humans crossing the crowd circle
        aggressive: 1            # the same with the reduced margin
        seeds: [1, 2, 3, 4]      # one episode per seed (non-negative, distinct)
        static_positions: [[3.0, 0.0]]   # optional: fixed static humans (else random on the path)
        crowd_center: [4.0, 0.0]         # optional: centre of the crossing circle
        crowd_radius: 5.0                # optional: its radius
        start_offset: [0.3, -0.2]        # optional: robot start, lateral m (left +) and heading rad
        walkers:                         # optional: dynamic humans walking a fixed route back and forth
          - {start: [6, 0.1], goal: [-1, 0], via: [[3, 0.1]], aggressive: false, speed: 0.8}
        sim: {}                          # optional per-scenario SimConfig overrides

Every key at every level is checked when the file is loaded: unknown keys (also inside
``path``, per path type, and inside a walker), wrong types, negative or impossible values and
counts that do not fit the path fail with a ``ValueError`` that names the file, the scenario
and the field.
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import asdict, dataclass, field, fields, replace
from pathlib import Path

import numpy as np
import yaml

from ratatouille.core.paths import PathPolyline, circle_path, straight_path
from .reward import RewardConfig
from .config import SimConfig

SCENARIO_DIR = Path(__file__).resolve().parent.parent / "scenarios"
_TOP_KEYS = {"name", "sim", "reward", "scenarios"}
_KEYS = {"name", "group", "path", "static", "regular", "aggressive", "seeds", "static_positions",
         "crowd_center", "crowd_radius", "start_offset", "walkers", "sim"}
#: The keys each path type takes (``type`` included).
PATH_KEYS = {"straight": {"type", "length"}, "circle": {"type", "diameter", "clockwise"},
             "polyline": {"type", "points", "closed"}, "file": {"type", "file", "closed"}}
WALKER_KEYS = {"start", "goal", "via", "aggressive", "speed"}
#: Largest heading offset of the robot's start (rad): it cannot reverse, so it must face forwards.
MAX_START_HEADING = math.pi / 2
#: Shortest leg of a walker's route (m).
MIN_WALKER_LEG = 0.5
#: Gap between crossing-circle humans at their start (m): the World's placement fallback.
CROWD_MIN_GAP = 0.7
#: SimConfig options that must be strictly positive (the others must be non-negative).
_POSITIVE_SIM = {"dt", "robot_radius", "v_max", "omega_max", "human_radius", "human_max_speed",
                 "human_pref_speed", "neighbor_dist", "max_neighbors", "time_horizon", "time_horizon_obst",
                 "crowd_radius", "goal_switch_dist", "goal_radius", "goal_angle", "max_deviation",
                 "stuck_steps"}


@dataclass
class Scenario:
    """One scenario: a path, a crowd and the seeds of its episodes.

    ``walkers`` holds dicts ``{start, goal, via, aggressive, speed}`` (``via`` a list of points,
    ``speed`` None for the simulator's preferred speed); ``start_offset`` is ``[lateral,
    heading]`` of the robot's start relative to the path's first pose.
    """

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
    walkers: list | None = None
    start_offset: list | None = None

    @property
    def clockwise(self) -> bool:
        """True for clockwise circles (``collect --no-cw`` drops these)."""
        return self.path_spec.get("type") == "circle" and bool(self.path_spec.get("clockwise", False))

    @property
    def dynamic(self) -> int:
        """Dynamic humans: the crossing circle's and the walkers."""
        return self.regular + self.aggressive + len(self.walkers or [])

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

    def start_pose(self, path: PathPolyline | None = None) -> np.ndarray:
        """The robot's initial (x, y, heading): the path's first pose moved by ``start_offset``."""
        start = (path or self.make_path()).pose_at(0.0)[0]
        if self.start_offset is None:
            return start
        lateral, heading = (float(v) for v in self.start_offset)
        th = start[2]
        return np.array([start[0] - lateral * np.sin(th), start[1] + lateral * np.cos(th),
                         math.remainder(th + heading, 2.0 * math.pi)])

    def with_seeds(self, seeds) -> "Scenario":
        return replace(self, seeds=[int(s) for s in seeds])

    def spec(self) -> dict:
        """Everything that fixes this scenario's episodes besides the seed (JSON-able).

        The keys of the original schema always; ``walkers`` and ``start_offset`` only when set,
        so the spec of a scenario without them is what it was before they existed.
        """
        out = {"path": self.path_spec, "counts": [self.static, self.regular, self.aggressive],
               "static_positions": self.static_positions, "crowd": [self.crowd_center, self.crowd_radius],
               "sim": asdict(self.sim), "reward": asdict(self.reward)}
        if self.walkers:
            out["walkers"] = self.walkers
        if self.start_offset is not None:
            out["start_offset"] = self.start_offset
        return out

    def to_dict(self, out_dir: str | Path | None = None) -> dict:
        """This scenario as a scenario-file entry (what :func:`load_scenarios` reads back).

        ``sim`` holds only the options that differ from the defaults; a ``file`` path is
        rewritten relative to ``out_dir`` (the directory of the file being written).
        """
        path = dict(self.path_spec)
        if path.get("type") == "file" and out_dir is not None:
            src = Path(self.base_dir) / path["file"]
            path["file"] = os.path.relpath(src.resolve(), Path(out_dir).resolve())
        d = {"name": self.name, "group": self.group or path["type"], "path": path, "static": self.static,
             "regular": self.regular, "aggressive": self.aggressive, "seeds": [int(s) for s in self.seeds]}
        for key in ("static_positions", "crowd_center", "crowd_radius", "start_offset", "walkers"):
            val = getattr(self, key)
            if val is not None and not (key == "walkers" and not val):
                d[key] = val
        default = asdict(SimConfig())
        sim = {k: v for k, v in asdict(self.sim).items() if v != default[k]}
        if sim:
            d["sim"] = sim
        return d


def suite_path(name: str) -> Path:
    """Path of a scenario file shipped with the package (``suite27``, ``validation``, ...)."""
    return SCENARIO_DIR / f"{name}.yaml"


# ------------------------------------------------------------------ validation helpers
def _fail(where: str, key: str, msg: str):
    raise ValueError(f"{where}: '{key}' {msg}")


def _is_num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _number(v, where: str, key: str, low: float | None = None, positive: bool = False) -> float:
    if not _is_num(v):
        _fail(where, key, f"must be a finite number, got {v!r}")
    if positive and v <= 0:
        _fail(where, key, f"must be positive, got {v!r}")
    if low is not None and v < low:
        _fail(where, key, f"must be >= {low}, got {v!r}")
    return float(v)


def _bool(v, where: str, key: str) -> bool:
    if not isinstance(v, bool):
        _fail(where, key, f"must be true or false, got {v!r}")
    return v


def _point(v, where: str, key: str) -> list:
    if not isinstance(v, (list, tuple)) or len(v) != 2 or not all(_is_num(c) for c in v):
        _fail(where, key, f"must be a point [x, y] of two finite numbers, got {v!r}")
    return [float(v[0]), float(v[1])]


def _points(v, where: str, key: str) -> list:
    if not isinstance(v, (list, tuple)):
        _fail(where, key, f"must be a list of points [x, y], got {v!r}")
    return [_point(p, where, f"{key}[{i}]") for i, p in enumerate(v)]


def _int(d: dict, key: str, where: str) -> int:
    val = d.get(key, 0)
    if isinstance(val, bool) or not isinstance(val, int) or val < 0:
        raise ValueError(f"{where}: '{key}' must be a non-negative integer, got {val!r}")
    return val


def _check_values(cfg, where: str, section: str, positive: set = frozenset(), signed: bool = False) -> None:
    """Every option of a config dataclass is a finite number of its default's type (and sign)."""
    for f in fields(cfg):
        val = getattr(cfg, f.name)
        key = f"{section}.{f.name}"
        if isinstance(f.default, int) and not isinstance(f.default, bool):
            if isinstance(val, bool) or not isinstance(val, int):
                _fail(where, key, f"must be an integer, got {val!r}")
        if not _is_num(val):
            _fail(where, key, f"must be a finite number, got {val!r}")
        if f.name in positive and val <= 0:
            _fail(where, key, f"must be positive, got {val!r}")
        if not signed and val < 0:
            _fail(where, key, f"must be non-negative, got {val!r}")


def _sim_config(d: dict, where: str) -> SimConfig:
    try:
        cfg = SimConfig.from_dict(d)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{where}: {exc}") from exc
    _check_values(cfg, where, "sim", _POSITIVE_SIM)
    return cfg


def _read_csv(path: Path, where: str, key: str) -> list:
    """The x,y rows of a path file (blank lines and ``#`` comments skipped)."""
    try:
        text = path.read_text()
    except OSError as exc:
        _fail(where, key, f"bad path: cannot read {path}: {exc.strerror or exc}")
    pts = []
    for n, line in enumerate(text.splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        cells = [c.strip() for c in line.split(",")]
        try:
            xy = [float(c) for c in cells]
        except ValueError:
            xy = []
        if len(xy) != 2 or not all(math.isfinite(c) for c in xy):
            _fail(where, key, f"bad path: {path} line {n} is not 'x,y' (two finite numbers): {line!r}")
        pts.append(xy)
    return pts


def _check_path(path, where: str, base_dir: Path) -> dict:
    """Validate a ``path`` mapping (keys per type, values); returns it unchanged."""
    if not isinstance(path, dict) or path.get("type") not in PATH_KEYS:
        raise ValueError(f"{where}: 'path' must be a mapping with type straight|circle|polyline|file")
    kind = path["type"]
    bad = sorted(set(path) - PATH_KEYS[kind])
    if bad:
        _fail(where, "path", f"of type {kind} has unknown key(s) {bad}; allowed: {sorted(PATH_KEYS[kind])}")
    if "length" in path:
        _number(path["length"], where, "path.length", positive=True)
    if "diameter" in path:
        _number(path["diameter"], where, "path.diameter", positive=True)
    for key in ("clockwise", "closed"):
        if key in path:
            _bool(path[key], where, f"path.{key}")
    if kind == "polyline":
        if "points" not in path:
            _fail(where, "path.points", "is missing (a polyline needs its points)")
        pts = _points(path["points"], where, "path.points")
    elif kind == "file":
        if not isinstance(path.get("file"), str) or not path["file"]:
            _fail(where, "path.file", "must be the name of an x,y CSV file (relative to the scenario file)")
        pts = _read_csv(base_dir / path["file"], where, "path.file")
    else:
        return path
    distinct = {tuple(p) for p in pts}
    if len(distinct) < 2:
        _fail(where, f"path.{'points' if kind == 'polyline' else 'file'}",
              f"bad path: needs at least 2 distinct points, got {len(distinct)}")
    return path


def _check_walker(w, where: str, key: str, cfg: SimConfig) -> dict:
    if not isinstance(w, dict):
        _fail(where, key, f"must be a mapping {{start, goal, via, aggressive, speed}}, got {w!r}")
    bad = sorted(set(w) - WALKER_KEYS)
    if bad:
        _fail(where, key, f"has unknown key(s) {bad}; allowed: {sorted(WALKER_KEYS)}")
    for need in ("start", "goal"):
        if need not in w:
            _fail(where, f"{key}.{need}", "is missing")
    out = {"start": _point(w["start"], where, f"{key}.start"), "goal": _point(w["goal"], where, f"{key}.goal")}
    if w.get("via") is not None:
        out["via"] = _points(w["via"], where, f"{key}.via")
    out["aggressive"] = _bool(w.get("aggressive", False), where, f"{key}.aggressive")
    if w.get("speed") is not None:
        sp = _number(w["speed"], where, f"{key}.speed", positive=True)
        if sp > cfg.human_max_speed:
            _fail(where, f"{key}.speed", f"is {sp} but humans walk at most {cfg.human_max_speed} m/s "
                                          "(sim.human_max_speed)")
        out["speed"] = sp
    route = [out["start"], *out.get("via", []), out["goal"]]
    for i in range(len(route) - 1):
        if math.dist(route[i], route[i + 1]) < MIN_WALKER_LEG:
            _fail(where, key, f"route leg {i} ({route[i]} -> {route[i + 1]}) is shorter than {MIN_WALKER_LEG} m")
    return out


def _check_fit(sc: Scenario, where: str, path: PathPolyline) -> None:
    """Counts and positions that cannot work on this path: rejected before any episode runs."""
    cfg = sc.sim
    start = sc.start_pose(path)[:2]
    touch_robot = cfg.robot_radius + cfg.human_radius
    touch_human = 2.0 * cfg.human_radius
    if sc.static_positions is None and sc.static:
        lo, hi, gap, n = cfg.static_margin_start, path.length - cfg.static_margin_end, cfg.static_min_gap, sc.static
        width = hi - lo
        if width < gap * (n - 1):
            _fail(where, "static", f"is {n}: path too short for {n} static humans ({path.length:.2f} m path, "
                                   f"{lo} m / {cfg.static_margin_end} m margins, {gap} m apart)")
        # Chance that n uniform draws keep the gap (spacings of uniform order statistics):
        # the World tries 10000 times, so below 1e-3 it would place them too close.
        if n >= 2 and (1.0 - gap * (n - 1) / width) ** n < 1e-3:
            _fail(where, "static", f"is {n}: path too short for {n} static humans {gap} m apart at random "
                                   f"({width:.2f} m of path between the margins); give static_positions")
    statics = [np.asarray(p) for p in (sc.static_positions or [])]
    for i, p in enumerate(statics):
        if np.linalg.norm(p - start) <= touch_robot:
            _fail(where, f"static_positions[{i}]", f"{p.tolist()} overlaps the robot's start {start.round(3).tolist()}")
        for j in range(i):
            if np.linalg.norm(p - statics[j]) < touch_human:
                _fail(where, f"static_positions[{i}]", f"{p.tolist()} overlaps static_positions[{j}]")
    n_crowd = sc.regular + sc.aggressive
    radius = sc.crowd_radius if sc.crowd_radius is not None else cfg.crowd_radius
    room = int(2.0 * math.pi * radius / CROWD_MIN_GAP)
    if n_crowd > room:
        _fail(where, "crowd_radius", f"is {radius}: a crossing circle of that radius holds at most {room} dynamic "
                                     f"humans {CROWD_MIN_GAP} m apart, regular + aggressive = {n_crowd}")
    starts = []
    for i, w in enumerate(sc.walkers or []):
        key = f"walkers[{i}]"
        p = np.asarray(w["start"])
        if np.linalg.norm(p - start) <= touch_robot:
            _fail(where, f"{key}.start", f"{w['start']} overlaps the robot's start {start.round(3).tolist()}")
        for j, q in enumerate(statics):
            if np.linalg.norm(p - q) < touch_human:
                _fail(where, f"{key}.start", f"{w['start']} overlaps static_positions[{j}]")
            for name, pt in [("goal", w["goal"]), *[(f"via[{k}]", v) for k, v in enumerate(w.get("via", []))]]:
                if np.linalg.norm(np.asarray(pt) - q) < touch_human:
                    _fail(where, f"{key}.{name}", f"{pt} lies on static_positions[{j}]: the walker cannot reach it")
        for j, q in enumerate(starts):
            if np.linalg.norm(p - q) < touch_human:
                _fail(where, f"{key}.start", f"{w['start']} overlaps walkers[{j}].start")
        starts.append(p)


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
    path = _check_path(d.get("path"), where, base_dir)
    group = d.get("group")
    if group is not None and (not isinstance(group, str) or not group):
        _fail(where, "group", f"must be a non-empty string, got {group!r}")
    seeds = d.get("seeds")
    if not isinstance(seeds, list) or not seeds or not all(isinstance(s, int) and not isinstance(s, bool)
                                                           for s in seeds):
        raise ValueError(f"{where}: 'seeds' must be a non-empty list of integers")
    if any(s < 0 for s in seeds):
        _fail(where, "seeds", f"must be non-negative, got {[s for s in seeds if s < 0]}")
    dup = sorted({s for s in seeds if seeds.count(s) > 1})
    if dup:
        _fail(where, "seeds", f"repeats seed(s) {dup}: each seed is one episode")
    local_sim = d.get("sim")
    if local_sim is not None and not isinstance(local_sim, dict):
        _fail(where, "sim", f"must be a mapping, got {local_sim!r}")
    cfg = _sim_config({**sim, **(local_sim or {})}, where)
    static_positions = crowd_center = crowd_radius = start_offset = walkers = None
    if d.get("static_positions") is not None:
        static_positions = _points(d["static_positions"], where, "static_positions")
    if d.get("crowd_center") is not None:
        crowd_center = _point(d["crowd_center"], where, "crowd_center")
    if d.get("crowd_radius") is not None:
        crowd_radius = _number(d["crowd_radius"], where, "crowd_radius", positive=True)
    if d.get("start_offset") is not None:
        off = _point(d["start_offset"], where, "start_offset")
        if abs(off[0]) >= cfg.max_deviation:
            _fail(where, "start_offset", f"lateral {off[0]} m is outside the {cfg.max_deviation} m corridor "
                                         "(sim.max_deviation): the episode would end at once")
        if abs(off[1]) > MAX_START_HEADING:
            _fail(where, "start_offset", f"heading {off[1]} rad is beyond +-pi/2: the robot cannot reverse")
        start_offset = off
    if d.get("walkers") is not None:
        if not isinstance(d["walkers"], list):
            _fail(where, "walkers", f"must be a list of walkers, got {d['walkers']!r}")
        walkers = [_check_walker(w, where, f"walkers[{i}]", cfg) for i, w in enumerate(d["walkers"])]
    sc = Scenario(name=name, path_spec=dict(path), static=_int(d, "static", where),
                  regular=_int(d, "regular", where), aggressive=_int(d, "aggressive", where),
                  seeds=list(seeds), group=str(group or path["type"]),
                  static_positions=static_positions, crowd_center=crowd_center,
                  crowd_radius=crowd_radius, sim=cfg, reward=reward, base_dir=str(base_dir),
                  walkers=walkers, start_offset=start_offset)
    if static_positions is not None and len(static_positions) != sc.static:
        raise ValueError(f"{where}: 'static' is {sc.static} but {len(static_positions)} static_positions given")
    try:
        built = sc.make_path()
    except (ValueError, KeyError, OSError) as exc:
        raise ValueError(f"{where}: bad path: {exc}") from exc
    _check_fit(sc, where, built)
    return sc


def scenario_from_dict(d: dict, where: str = "scenario", sim: dict | None = None,
                       reward: RewardConfig = RewardConfig(), base_dir: str | Path = ".") -> Scenario:
    """One scenario-file entry, validated exactly as :func:`load_scenarios` does."""
    return _parse(d, where, dict(sim or {}), reward, Path(base_dir))


def load_scenarios(source: str | Path) -> list[Scenario]:
    """Load a scenario file (a path, or the name of a shipped suite).

    Raises
    ------
    ValueError
        For malformed YAML or a scenario that breaks the schema; the message
        names the file, the scenario and the field.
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
    bad = sorted(set(doc) - _TOP_KEYS)
    if bad:
        raise ValueError(f"{p}: unknown top-level key(s) {bad}; allowed: {sorted(_TOP_KEYS)}")
    if doc.get("name") is not None and not isinstance(doc["name"], str):
        raise ValueError(f"{p}: 'name' must be a string, got {doc['name']!r}")
    sim = doc.get("sim") or {}
    if not isinstance(sim, dict):
        raise ValueError(f"{p}: 'sim' must be a mapping")
    _sim_config(sim, str(p))  # fail early, naming the file
    reward_doc = doc.get("reward")
    if reward_doc is not None and not isinstance(reward_doc, dict):
        raise ValueError(f"{p}: 'reward' must be a mapping")
    try:
        reward = RewardConfig.from_dict(reward_doc)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{p}: {exc}") from exc
    _check_values(reward, str(p), "reward", signed=True)
    out = [_parse(d, f"{p} scenario #{i}", sim, reward, p.parent) for i, d in enumerate(doc["scenarios"])]
    names = [s.name for s in out]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"{p}: duplicate scenario names {dup}")
    return out


def _flow(value) -> str:
    """``value`` as one line of YAML flow style (round-trips through ``yaml.safe_load``)."""
    text = yaml.safe_dump(value, default_flow_style=True, sort_keys=False, width=float("inf")).strip()
    return text[:-3].rstrip() if text.endswith("\n...") else text


def dump_scenarios(scenarios: list[Scenario], out: str | Path, name: str | None = None,
                   header: str = "") -> Path:
    """Write ``scenarios`` as a scenario file that :func:`load_scenarios` reads back equal.

    ``header`` becomes comment lines at the top. The scenarios must share one
    :class:`RewardConfig` (a file has one ``reward:`` section).

    Raises
    ------
    ValueError
        If the scenarios have different reward settings.
    """
    out = Path(out)
    rewards = {json.dumps(asdict(sc.reward), sort_keys=True) for sc in scenarios}
    if len(rewards) > 1:
        raise ValueError("dump_scenarios: the scenarios have different reward settings; write one file each")
    lines = [f"# {line}".rstrip() for line in header.splitlines()]
    if name:
        lines.append(f"name: {_flow(name)}")
    if scenarios:
        default = asdict(RewardConfig())
        reward = {k: v for k, v in asdict(scenarios[0].reward).items() if v != default[k]}
        if reward:
            lines.append(f"reward: {_flow(reward)}")
    lines.append("scenarios:")
    for sc in scenarios:
        d = sc.to_dict(out.parent)
        first = True
        for key, val in d.items():
            if key == "walkers":
                lines.append("    walkers:")
                lines.extend(f"      - {_flow(w)}" for w in val)
                continue
            lines.append(f"{'  - ' if first else '    '}{key}: {_flow(val)}")
            first = False
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines) + "\n")
    return out


def load_scenario_set(spec: str) -> list[Scenario]:
    """Scenarios from a comma-separated list of files or shipped names, each optionally ``name:K``
    for its first K scenarios: ``"validation,generated_validation:54"``.

    Raises
    ------
    ValueError
        For an empty list, a bad count, or (from :func:`load_scenarios`) a bad file.
    """
    out: list[Scenario] = []
    parts = [p.strip() for p in str(spec).split(",") if p.strip()]
    if not parts:
        raise ValueError(f"no scenario files in {spec!r}")
    for part in parts:
        name, _, count = part.rpartition(":")
        if not (name and count.isdigit()):       # no count given (a path may hold ':' too)
            name, count = part, ""
        scs = load_scenarios(name)
        if count:
            if int(count) < 1:
                raise ValueError(f"{part}: the count after ':' must be >= 1")
            scs = scs[: int(count)]
        out += scs
    names = [sc.name for sc in out]
    if len(set(names)) != len(names):
        raise ValueError(f"{spec}: scenario names repeat across the files")
    return out


def episodes(scenarios: list[Scenario]) -> list[tuple[Scenario, int]]:
    """Every (scenario, seed) pair, in file order."""
    return [(sc, seed) for sc in scenarios for seed in sc.seeds]
