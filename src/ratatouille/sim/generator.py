"""Procedural scenes: seeded paths and crowds beyond the suite's three shapes.

A scene is a :class:`~ratatouille.sim.scenarios.Scenario` made from one seed and a
:class:`GeneratorConfig` (data: a frozen dataclass, or the ``generator:`` section of a YAML
file). The same (config, seed) always gives the same scene, and the scene's single episode
uses that seed too, so a generated file is an ordinary scenario file
(:func:`~ratatouille.sim.scenarios.dump_scenarios`) that loads and runs anywhere.

Path families (``GeneratorConfig.families`` weights them):

* ``straight``: a line of ``straight_length`` m;
* ``polyline``: ``corners`` sharp corners turning ``corner_angle`` degrees each (either way),
  legs of ``leg_length`` m, never passing within ``min_self_gap`` m of itself;
* ``scurve``: a lead-in, an arc of radius ``scurve_radius`` turning ``scurve_angle`` degrees,
  an optional straight, the opposite arc (another radius), a lead-out (``scurve_straight``);
* ``circle``: one lap of ``circle_diameter`` m, clockwise or not;
* ``route``: a taught route, an x,y CSV of ``routes`` (only when some are given).

Human layouts (``GeneratorConfig.layouts`` weights them), all humans explicit scenario keys
except the crossing circle's (drawn by the World from the seed):

* ``empty``; ``standing``: people standing on and beside the path; ``corridor``: standing
  people lining both sides of a stretch of the path, sometimes with a walker coming the other
  way inside; ``groups``: standing groups of 2-4 in rings beside or half on the path;
* ``crossing``: flows of walkers crossing the path back and forth; ``along``: slow walkers
  ahead going the robot's way (to overtake); ``head_on``: walkers coming along the path
  towards the robot; ``head_on_group``: 2-3 of them abreast;
* ``crowd``: the suite's crossing circle (``regular`` / ``aggressive``) around a path point;
* ``mixed``: two or three of the above together.

Every layout keeps the robot's start and goal clear, never blocks the path (a grid search
checks that a robot-sized gap runs from start to goal past the standing people) and caps the
total at ``humans[1]``; ``aggressive_share`` of the walkers and crossing humans are aggressive.

Seeds: :data:`SEED_RANGES`. Every generated seed is >= 2**32, so none can equal a seed written
in the shipped suites, a test, ``ratatouille collect``'s fresh seeds (32-bit draws) or
``collect-bags``' (100 000 + small offsets); train, validation and test never overlap.

``ratatouille scenes`` (:func:`add_subcommand`) previews and writes generated files.
"""

from __future__ import annotations

import argparse
import math
import shlex
from collections import Counter
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path

import numpy as np
import yaml

from ratatouille.core.paths import PathPolyline
from .scenarios import Scenario, dump_scenarios, load_scenarios, scenario_from_dict

#: Seed ranges [first, last + 1): one per split, plus one for reseeded copies of hand-written
#: suites (``suite27_x10.yaml``). All lie above 2**32 (see the module doc).
SEED_RANGES = {
    "train": (10_000_000_000, 11_000_000_000),
    "validation": (20_000_000_000, 21_000_000_000),
    "test": (30_000_000_000, 31_000_000_000),
    "reseed": (40_000_000_000, 41_000_000_000),
}
SPLITS = ("train", "validation", "test")
FAMILIES = ("straight", "polyline", "scurve", "circle", "route")
LAYOUTS = ("empty", "standing", "corridor", "groups", "crossing", "along", "head_on", "head_on_group",
           "crowd", "mixed")
#: Layouts a ``mixed`` scene combines.
MIX_PARTS = ("standing", "corridor", "groups", "crossing", "along", "head_on", "head_on_group", "crowd")
_SCENE_STREAM = 0x5CE4E  # the scene's random stream differs from its episode's (same seed)
_ROUND = 3               # decimals written for coordinates


def split_seeds(split: str, count: int, first: int = 0) -> list[int]:
    """``count`` seeds of ``split`` starting at its ``first``-th one.

    Raises
    ------
    ValueError
        For an unknown split or a request beyond the split's range.
    """
    if split not in SEED_RANGES:
        raise ValueError(f"unknown split {split!r}; known: {sorted(SEED_RANGES)}")
    lo, hi = SEED_RANGES[split]
    if count < 0 or first < 0 or lo + first + count > hi:
        raise ValueError(f"split {split} holds seeds {lo}..{hi - 1}: first={first}, count={count} do not fit")
    return list(range(lo + first, lo + first + count))


def seed_split(seed: int) -> str | None:
    """The range (``train``, ``validation``, ``test``, ``reseed``) a seed belongs to, or None."""
    for name, (lo, hi) in SEED_RANGES.items():
        if lo <= seed < hi:
            return name
    return None


# ------------------------------------------------------------------ config
_DEFAULT_FAMILIES = {"straight": 1.0, "polyline": 1.5, "scurve": 1.0, "circle": 1.0, "route": 1.0}
_DEFAULT_LAYOUTS = {"empty": 0.3, "standing": 1.0, "corridor": 1.0, "groups": 1.0, "crossing": 1.0,
                    "along": 0.7, "head_on": 1.0, "head_on_group": 0.7, "crowd": 1.0, "mixed": 2.0}
_RANGES = ("straight_length", "corners", "corner_angle", "leg_length", "scurve_radius", "scurve_angle",
           "scurve_straight", "circle_diameter", "humans", "standing", "corridor_half_width", "corridor_spacing",
           "corridor_length", "groups", "group_size", "crossing", "crossing_half_length", "along", "along_speed",
           "head_on", "head_on_speed", "crowd", "crowd_radius")
_INT_RANGES = {"corners", "humans", "standing", "groups", "group_size", "crossing", "along", "head_on", "crowd"}


@dataclass(frozen=True)
class GeneratorConfig:
    """What the scene generator draws from (ranges are inclusive ``(low, high)``).

    Lengths in metres, angles of path corners in degrees, the start offset's heading in
    radians, speeds in m/s, counts of people as integers.
    """

    families: dict = field(default_factory=lambda: dict(_DEFAULT_FAMILIES))
    layouts: dict = field(default_factory=lambda: dict(_DEFAULT_LAYOUTS))
    routes: tuple = ()                      # x,y CSV files of taught routes (the ``route`` family)
    straight_length: tuple = (5.0, 15.0)
    corners: tuple = (1, 3)
    corner_angle: tuple = (20.0, 120.0)
    leg_length: tuple = (2.5, 6.0)
    sharp_leg: float = 4.0                  # legs next to a corner turning more than 90 degrees are >= this
    min_self_gap: float = 3.0               # a polyline's non-adjacent legs stay this far apart
    scurve_radius: tuple = (2.5, 6.0)
    scurve_angle: tuple = (40.0, 100.0)
    scurve_straight: tuple = (1.0, 3.0)     # lead-in, lead-out; the middle straight is 0 to its high
    circle_diameter: tuple = (4.0, 10.0)
    start_offset_share: float = 0.5         # share of scenes whose robot starts off the path
    start_lateral: float = 0.5              # |lateral offset| <= this (m)
    start_heading: float = 0.5              # |heading offset| <= this (rad)
    humans: tuple = (0, 20)                 # total people in a scene
    aggressive_share: float = 0.3
    standing: tuple = (1, 6)
    standing_on_path: float = 0.5           # share of standing people on the path (else beside it)
    corridor_half_width: tuple = (1.3, 1.6)
    corridor_spacing: tuple = (0.8, 1.4)
    corridor_length: tuple = (4.0, 10.0)
    corridor_walker: float = 0.5            # chance of a walker coming the other way in the corridor
    groups: tuple = (1, 3)
    group_size: tuple = (2, 4)
    crossing: tuple = (2, 8)                # walkers in crossing flows
    crossing_half_length: tuple = (3.0, 5.0)
    along: tuple = (1, 3)
    along_speed: tuple = (0.3, 0.7)
    head_on: tuple = (1, 3)
    head_on_speed: tuple = (0.6, 1.0)
    crowd: tuple = (2, 6)                   # crossing-circle humans
    crowd_radius: tuple = (3.5, 5.0)
    clear_start: float = 1.5                # nobody starts within this of the robot (m)
    clear_goal: float = 1.2                 # nobody stands within this of the goal (m)

    def __post_init__(self):
        for name, allowed in (("families", FAMILIES), ("layouts", LAYOUTS)):
            weights = getattr(self, name)
            if not isinstance(weights, dict):
                raise ValueError(f"generator: '{name}' must be a mapping name -> weight, got {weights!r}")
            bad = sorted(set(weights) - set(allowed))
            if bad:
                raise ValueError(f"generator: '{name}' has unknown name(s) {bad}; known: {list(allowed)}")
            for k, w in weights.items():
                if isinstance(w, bool) or not isinstance(w, (int, float)) or not math.isfinite(w) or w < 0:
                    raise ValueError(f"generator: '{name}.{k}' must be a non-negative weight, got {w!r}")
        fam = {k: w for k, w in self.families.items() if w > 0 and (k != "route" or self.routes)}
        if not fam:
            raise ValueError("generator: 'families' gives no family a positive weight "
                             "(the route family needs 'routes')")
        if not any(w > 0 for w in self.layouts.values()):
            raise ValueError("generator: 'layouts' gives no layout a positive weight")
        if not isinstance(self.routes, tuple) or not all(isinstance(r, str) and r for r in self.routes):
            raise ValueError(f"generator: 'routes' must be a list of CSV file names, got {self.routes!r}")
        for name in _RANGES:
            val = getattr(self, name)
            integer = name in _INT_RANGES
            if (not isinstance(val, tuple) or len(val) != 2
                    or not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                               for v in val)
                    or (integer and not all(isinstance(v, int) for v in val))):
                raise ValueError(f"generator: '{name}' must be a range [low, high] of "
                                 f"{'integers' if integer else 'numbers'}, got {val!r}")
            if val[0] > val[1] or val[0] < 0:
                raise ValueError(f"generator: '{name}' must have 0 <= low <= high, got {list(val)}")
        for name in ("straight_length", "leg_length", "scurve_radius", "circle_diameter", "corridor_spacing",
                     "corridor_half_width", "corridor_length", "along_speed", "head_on_speed", "crowd_radius",
                     "crossing_half_length"):
            if getattr(self, name)[0] <= 0:
                raise ValueError(f"generator: '{name}' must be positive, got {list(getattr(self, name))}")
        for name in ("corners", "group_size"):
            if getattr(self, name)[0] < 1:
                raise ValueError(f"generator: '{name}' must be at least 1, got {list(getattr(self, name))}")
        if not (0 < self.corner_angle[0] and self.corner_angle[1] < 180):
            raise ValueError(f"generator: 'corner_angle' must lie in (0, 180) degrees, got {list(self.corner_angle)}")
        if not (0 < self.scurve_angle[0] and self.scurve_angle[1] <= 150):
            raise ValueError(f"generator: 'scurve_angle' must lie in (0, 150] degrees, got {list(self.scurve_angle)}")
        if max(self.along_speed[1], self.head_on_speed[1]) > 1.0:
            raise ValueError("generator: walker speeds must be at most 1.0 m/s (the humans' top speed)")
        for name in ("start_offset_share", "aggressive_share", "standing_on_path", "corridor_walker"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not 0.0 <= v <= 1.0:
                raise ValueError(f"generator: '{name}' must be a share in [0, 1], got {v!r}")
        for name in ("min_self_gap", "sharp_leg", "start_lateral", "start_heading", "clear_start", "clear_goal"):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v) or v < 0:
                raise ValueError(f"generator: '{name}' must be a non-negative number, got {v!r}")
        if self.start_lateral >= 1.6 or self.start_heading > math.pi / 2:
            raise ValueError("generator: the start offset must stay inside the corridor (< 1.6 m) and "
                             "face forwards (<= pi/2 rad)")

    @classmethod
    def from_dict(cls, d: dict | None) -> "GeneratorConfig":
        """Build from a YAML mapping (lists become ranges), rejecting unknown keys by name."""
        d = dict(d or {})
        known = {f.name for f in fields(cls)}
        bad = sorted(set(d) - known)
        if bad:
            raise ValueError(f"generator: unknown option(s) {bad}; known: {sorted(known)}")
        out = {}
        for k, v in d.items():
            if k in ("families", "layouts") and isinstance(v, dict):
                base = dict(_DEFAULT_FAMILIES if k == "families" else _DEFAULT_LAYOUTS)
                base.update(v)
                v = base
            out[k] = tuple(v) if isinstance(v, list) else v
        return cls(**out)

    @classmethod
    def from_file(cls, path: str | Path) -> "GeneratorConfig":
        """The ``generator:`` section of a YAML file (``routes`` relative to the file)."""
        p = Path(path)
        try:
            doc = yaml.safe_load(p.read_text())
        except (OSError, yaml.YAMLError) as exc:
            raise ValueError(f"{p}: cannot read a generator config ({exc})") from exc
        if not isinstance(doc, dict) or not isinstance(doc.get("generator"), dict) or set(doc) - {"generator"}:
            raise ValueError(f"{p}: expected a mapping with one key, 'generator'")
        sec = dict(doc["generator"])
        if isinstance(sec.get("routes"), list):
            sec["routes"] = [str((p.parent / r).resolve()) if isinstance(r, str) else r for r in sec["routes"]]
        try:
            return cls.from_dict(sec)
        except (TypeError, ValueError) as exc:
            raise ValueError(f"{p}: {exc}") from exc

    def to_dict(self) -> dict:
        """JSON/YAML-able form (ranges as lists)."""
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items()}


# ------------------------------------------------------------------ geometry helpers
def _r(x) -> float:
    return round(float(x), _ROUND)


def _pt(p) -> list:
    return [_r(p[0]), _r(p[1])]


def _seg_dist(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance from points p (N, 2) to segments a-b (M, 2): (N, M)."""
    ab = b - a
    den = np.maximum(np.sum(ab * ab, axis=1), 1e-12)
    t = np.clip(np.einsum("nmk,mk->nm", p[:, None] - a[None], ab) / den, 0.0, 1.0)
    return np.linalg.norm(p[:, None] - (a[None] + t[..., None] * ab[None]), axis=-1)


def _arc(start: np.ndarray, heading: float, radius: float, turn: float, step: float = 0.4):
    """Points along an arc from ``start`` (excluded); ``turn`` signed radians (left +)."""
    n = max(2, int(math.ceil(abs(turn) * radius / step)))
    sign = 1.0 if turn > 0 else -1.0
    centre = start + sign * radius * np.array([-math.sin(heading), math.cos(heading)])
    pts = []
    for k in range(1, n + 1):
        th = heading + turn * k / n
        pts.append(centre + sign * radius * np.array([math.sin(th), -math.cos(th)]))
    return pts, heading + turn


@dataclass
class Scene:
    """A generated scene: the scenario and what it was drawn from."""

    scenario: Scenario
    family: str
    layout: str
    params: dict

    @property
    def humans(self) -> int:
        sc = self.scenario
        return sc.static + sc.regular + sc.aggressive + len(sc.walkers or [])


class _Placer:
    """Positions of people on one path, with the checks that keep the scene solvable."""

    LATERAL = 1.0     # the robot's centre may use |lateral| <= this to get past (corridor 1.6; the expert's soft limit)
    PASS = 1.0        # centre distance the robot keeps from a standing person to get past (0.6 + 0.4)
    GAP = 0.75        # centre distance between people placed here
    SHARP = 40.0      # a corner turning more than this (degrees) within 0.6 m is sharp
    CORNER_CLEAR = 2.0  # m: no standing person, crossing route or expected encounter this near a sharp corner

    def __init__(self, path: PathPolyline, start: np.ndarray, cfg: GeneratorConfig, rng):
        self.path, self.cfg, self.rng = path, cfg, rng
        self.start = start
        self.goal = path.pose_at(path.length)[0]
        self.statics: list[np.ndarray] = []
        self.walkers: list[dict] = []
        self.a, self.b = path.points[:-1], path.points[1:]
        self.corner_s = self._sharp_corners()
        self.corner_xy = path.pose_at(self.corner_s)[:, :2] if len(self.corner_s) else np.zeros((0, 2))

    def _sharp_corners(self) -> np.ndarray:
        """Arc lengths of sharp corners (where the expert, avoiding someone, would cut far inside:
        the World's progress then stays on the first leg and the corridor rule ends the episode)."""
        L = self.path.length
        s = np.arange(0.3, L - 0.3 + 1e-9, 0.1)
        if not len(s):
            return np.zeros(0)
        turn = np.abs(np.degrees(np.angle(np.exp(1j * (self.path.pose_at(s + 0.3)[:, 2]
                                                       - self.path.pose_at(s - 0.3)[:, 2])))))
        sharp = turn > self.SHARP
        out, k = [], 0
        while k < len(s):
            if sharp[k]:
                j = k
                while j + 1 < len(s) and sharp[j + 1]:
                    j += 1
                out.append(0.5 * (s[k] + s[j]))  # the middle of the turn
                k = j + 1
            else:
                k += 1
        return np.array(out)

    def near_corner_s(self, s: float, clear: float | None = None) -> bool:
        """Whether arc length ``s`` is within ``clear`` (default CORNER_CLEAR) of a sharp corner."""
        clear = self.CORNER_CLEAR if clear is None else clear
        return bool(len(self.corner_s) and np.min(np.abs(self.corner_s - s)) < clear)

    def near_corner_xy(self, pts, clear: float | None = None) -> bool:
        """Whether a point (or a route through the points) comes within ``clear`` of a sharp corner."""
        clear = self.CORNER_CLEAR if clear is None else clear
        if not len(self.corner_xy):
            return False
        pts = np.atleast_2d(np.asarray(pts, dtype=np.float64))
        if len(pts) == 1:
            return bool(np.linalg.norm(self.corner_xy - pts[0], axis=1).min() < clear)
        return bool(_seg_dist(self.corner_xy, pts[:-1], pts[1:]).min() < clear)

    # -- frames
    def pose(self, s: float) -> np.ndarray:
        return self.path.pose_at(s)[0]

    def at(self, s: float, lateral: float) -> np.ndarray:
        """The point ``lateral`` m left of the path at arc length ``s`` (extended past either end)."""
        L = self.path.length
        p = self.pose(min(max(s, 0.0), L))
        if s < 0 or s > L:
            p = p.copy()
            p[:2] += (s - min(max(s, 0.0), L)) * np.array([math.cos(p[2]), math.sin(p[2])])
        return p[:2] + lateral * np.array([-math.sin(p[2]), math.cos(p[2])])

    def path_dist(self, p) -> float:
        return float(_seg_dist(np.asarray(p, dtype=np.float64)[None], self.a, self.b).min())

    # -- checks
    def _clear_of_people(self, p, gap: float | None = None) -> bool:
        gap = self.GAP if gap is None else gap
        people = self.statics + [np.asarray(w["start"]) for w in self.walkers]
        return all(np.linalg.norm(p - q) >= gap for q in people)

    def _clear_of_routes(self, p, gap: float = 0.8) -> bool:
        for w in self.walkers:
            r = np.array([w["start"], *w.get("via", []), w["goal"]])
            if _seg_dist(np.asarray(p)[None], r[:-1], r[1:]).min() < gap:
                return False
        return True

    def passable(self, statics: list[np.ndarray]) -> bool:
        """A robot-sized gap runs from the start to the goal past ``statics`` (grid search along the path).

        Rows every 0.1 m of arc length, columns every 0.05 m of lateral offset in
        [-LATERAL, LATERAL]; a cell is free when no standing person is within PASS of it
        (in path coordinates). The robot may move one column per row either way.
        """
        if not statics:
            return True
        L = self.path.length
        pts = np.array(statics)
        s_h = np.array([self.path.project(p) for p in pts])
        poses = self.path.pose_at(s_h)
        lat = np.einsum("nk,nk->n", pts - poses[:, :2], np.column_stack([-np.sin(poses[:, 2]), np.cos(poses[:, 2])]))
        rows = np.arange(0.0, L + 1e-9, 0.1)
        cols = np.arange(-self.LATERAL, self.LATERAL + 1e-9, 0.05)
        ds = rows[:, None] - s_h[None]
        if self.path.closed:
            ds = (ds + L / 2) % L - L / 2
        free = np.ones((len(rows), len(cols)), bool)
        near = np.abs(ds) < self.PASS
        for j in range(len(pts)):
            r = np.nonzero(near[:, j])[0]
            if len(r):
                free[r] &= ds[r, j, None] ** 2 + (cols[None] - lat[j]) ** 2 >= self.PASS ** 2
        reach = free[0] & (np.abs(cols) < 0.5)
        for i in range(1, len(rows)):
            grow = reach.copy()
            grow[1:] |= reach[:-1]
            grow[:-1] |= reach[1:]
            cur = free[i] & grow
            if not cur.any():
                return False
            # Spread along contiguous free runs of the row.
            run = np.cumsum(np.concatenate([[1], np.diff(free[i].astype(int)) != 0]))
            hit = np.unique(run[cur])
            reach = free[i] & np.isin(run, hit)
        return bool((reach & (np.abs(cols) <= 0.25)).any())

    def add_static(self, p, check_path: bool = True) -> bool:
        """Add a standing person at ``p`` unless it crowds someone, the start, the goal or a route, or
        blocks the way."""
        p = np.asarray(_pt(p), dtype=np.float64)
        c = self.cfg
        if np.linalg.norm(p - self.start[:2]) < c.clear_start or np.linalg.norm(p - self.goal[:2]) < c.clear_goal:
            return False
        if not self._clear_of_people(p) or not self._clear_of_routes(p) or self.near_corner_xy(p):
            return False
        if check_path and self.path_dist(p) < self.LATERAL + self.PASS and not self.passable(self.statics + [p]):
            return False
        self.statics.append(p)
        return True

    def add_walker(self, route: list, speed: float | None, aggressive: bool, min_start: float | None = None) -> bool:
        """Add a walker on ``route`` (start first) unless it starts too near the robot or someone,
        or its route runs through a standing person."""
        route = [np.asarray(_pt(p), dtype=np.float64) for p in route]
        # Drop points closer than 0.6 m to the previous kept one (the schema's shortest leg is 0.5 m).
        kept = [route[0]]
        for p in route[1:]:
            if np.linalg.norm(p - kept[-1]) >= 0.6:
                kept.append(p)
        if len(kept) < 2:
            return False
        start = kept[0]
        need = self.cfg.clear_start if min_start is None else min_start
        if np.linalg.norm(start - self.start[:2]) < need or not self._clear_of_people(start, 0.8):
            return False
        r = np.array(kept)
        if self.statics and _seg_dist(np.array(self.statics), r[:-1], r[1:]).min() < 0.8:
            return False
        w = {"start": _pt(kept[0]), "goal": _pt(kept[-1])}
        if len(kept) > 2:
            w["via"] = [_pt(p) for p in kept[1:-1]]
        w["aggressive"] = bool(aggressive)
        if speed is not None:
            w["speed"] = _r(speed)
        self.walkers.append(w)
        return True

    def along_route(self, s_from: float, s_to: float, lateral: float, step: float = 1.0) -> list:
        """Points following the path from ``s_from`` to ``s_to`` at ``lateral``, straight runs merged."""
        n = max(1, int(math.ceil(abs(s_to - s_from) / step)))
        pts = [self.at(s, lateral) for s in np.linspace(s_from, s_to, n + 1)]
        out = [pts[0]]
        for i in range(1, len(pts) - 1):
            a, b, c = out[-1], pts[i], pts[i + 1]
            ab, ac = b - a, c - a
            cross = abs(ab[0] * ac[1] - ab[1] * ac[0]) / max(np.linalg.norm(ac), 1e-9)
            if cross > 0.05:
                out.append(b)
        out.append(pts[-1])
        return out


# ------------------------------------------------------------------ the generator
class SceneGenerator:
    """Scenes from seeds: ``SceneGenerator(config).scene(seed, name)``."""

    def __init__(self, config: GeneratorConfig = GeneratorConfig()):
        self.cfg = config
        fam = {k: float(w) for k, w in config.families.items() if w > 0 and (k != "route" or config.routes)}
        self.families = [k for k in FAMILIES if k in fam]
        self.family_p = np.array([fam[k] for k in self.families]) / sum(fam.values())
        lay = {k: float(w) for k, w in config.layouts.items() if w > 0}
        self.layouts = [k for k in LAYOUTS if k in lay]
        self.layout_p = np.array([lay[k] for k in self.layouts]) / sum(lay.values())

    # -- ranges
    @staticmethod
    def _u(rng, rng_range) -> float:
        return float(rng.uniform(rng_range[0], rng_range[1]))

    @staticmethod
    def _i(rng, rng_range) -> int:
        return int(rng.integers(rng_range[0], rng_range[1] + 1))

    # -- paths
    def _path(self, family: str, rng) -> tuple[dict, dict]:
        c = self.cfg
        if family == "straight":
            length = _r(self._u(rng, c.straight_length))
            return {"type": "straight", "length": length}, {"length": length}
        if family == "circle":
            d = _r(self._u(rng, c.circle_diameter))
            cw = bool(rng.random() < 0.5)
            return {"type": "circle", "diameter": d, "clockwise": cw}, {"diameter": d, "clockwise": cw}
        if family == "route":
            f = c.routes[int(rng.integers(len(c.routes)))]
            return {"type": "file", "file": str(Path(f).resolve())}, {"route": f}
        if family == "polyline":
            for _ in range(200):
                n = self._i(rng, c.corners)
                turns = [math.radians(self._u(rng, c.corner_angle)) * (1 if rng.random() < 0.5 else -1)
                         for _ in range(n)]
                legs = [self._u(rng, c.leg_length) for _ in range(n + 1)]
                for k, t in enumerate(turns):  # an acute V invites cutting across it: long legs
                    if abs(t) > math.pi / 2:
                        legs[k], legs[k + 1] = max(legs[k], c.sharp_leg), max(legs[k + 1], c.sharp_leg)
                pts, th = [np.zeros(2)], 0.0
                for k, leg in enumerate(legs):
                    pts.append(pts[-1] + leg * np.array([math.cos(th), math.sin(th)]))
                    if k < n:
                        th += turns[k]
                pts = np.array([_pt(p) for p in pts])
                if self._self_gap(pts) >= c.min_self_gap:
                    return ({"type": "polyline", "points": pts.tolist()},
                            {"corners": [_r(math.degrees(t)) for t in turns], "legs": [_r(x) for x in legs]})
            raise ValueError("generator: no polyline kept min_self_gap in 200 tries; lower it or the corners")
        if family == "scurve":
            a, b = self._u(rng, c.scurve_straight), self._u(rng, c.scurve_straight)
            mid = float(rng.uniform(0.0, c.scurve_straight[1]))
            r1, r2 = self._u(rng, c.scurve_radius), self._u(rng, c.scurve_radius)
            turn = math.radians(self._u(rng, c.scurve_angle)) * (1 if rng.random() < 0.5 else -1)
            pts, th = [np.zeros(2), np.array([a, 0.0])], 0.0
            arc, th = _arc(pts[-1], th, r1, turn)
            pts += arc
            if mid > 0.6:
                pts.append(pts[-1] + mid * np.array([math.cos(th), math.sin(th)]))
            arc, th = _arc(pts[-1], th, r2, -turn)
            pts += arc
            pts.append(pts[-1] + b * np.array([math.cos(th), math.sin(th)]))
            pts = [_pt(p) for p in pts]
            return ({"type": "polyline", "points": pts},
                    {"radii": [_r(r1), _r(r2)], "turn": _r(math.degrees(turn)), "lead": [_r(a), _r(mid), _r(b)]})
        raise ValueError(f"generator: unknown family {family!r}")

    @staticmethod
    def _self_gap(pts: np.ndarray) -> float:
        """Smallest distance between non-adjacent legs of a polyline."""
        a, b = pts[:-1], pts[1:]
        best = np.inf
        for i in range(len(a)):
            for j in range(i + 2, len(a)):
                ends = np.array([a[i], b[i]])
                d1 = _seg_dist(ends, a[j:j + 1], b[j:j + 1]).min()
                d2 = _seg_dist(np.array([a[j], b[j]]), a[i:i + 1], b[i:i + 1]).min()
                best = min(best, d1, d2)
        return float(best)

    # -- layouts
    def _standing(self, pl: _Placer, n: int, rng) -> None:
        c, L = self.cfg, pl.path.length
        for _ in range(n):
            for _try in range(40):
                s = float(rng.uniform(2.0, max(2.0, L - c.clear_goal)))
                if rng.random() < c.standing_on_path:
                    lat = float(rng.normal(0.0, 0.1))
                else:
                    lat = float(rng.uniform(0.7, 2.5)) * (1 if rng.random() < 0.5 else -1)
                p = pl.at(s, lat)
                if abs(lat) >= 0.7 and pl.path_dist(p) < abs(lat) - 0.1:
                    continue  # beside this part of the path but on another one
                if pl.add_static(p):
                    break

    def _corridor(self, pl: _Placer, n: int, rng) -> dict:
        c, L = self.cfg, pl.path.length
        half = self._u(rng, c.corridor_half_width)
        gap = self._u(rng, c.corridor_spacing)
        length = min(self._u(rng, c.corridor_length), L - 2.5)
        s0 = float(rng.uniform(1.0, max(1.0, L - 1.0 - length)))
        placed = 0
        for k in range(int(length / gap) + 1):
            for side in (1, -1):
                if placed >= n:
                    break
                s = s0 + k * gap + (gap / 2 if side < 0 else 0.0) + float(rng.normal(0.0, 0.05))
                p = pl.at(s, side * (half + float(rng.normal(0.0, 0.05))))
                if pl.path_dist(p) < half - 0.15:
                    continue  # the inside of a bend: this spot is on or near the path
                placed += pl.add_static(p)
        info = {"half_width": _r(half), "spacing": _r(gap), "from": _r(s0), "length": _r(length)}
        if placed < n and rng.random() < c.corridor_walker:
            s_end = min(L, s0 + length + 1.0)
            if s_end > 4.0:
                self._walk(pl, [pl.along_route(s_end, -1.5, float(rng.uniform(-0.2, 0.2)))],
                           self._u(rng, c.head_on_speed), rng, min_start=3.0)
                info["walker"] = True
        return info

    def _groups(self, pl: _Placer, n: int, rng) -> None:
        c, L = self.cfg, pl.path.length
        left = n
        for _ in range(self._i(rng, c.groups)):
            size = min(self._i(rng, c.group_size), left)
            if size < 2:
                break
            ring = 0.35 + 0.1 * size
            for _try in range(30):
                s = float(rng.uniform(2.5, max(2.5, L - 1.5)))
                lat = float(rng.uniform(0.6, 2.5)) * (1 if rng.random() < 0.5 else -1)
                centre = pl.at(s, lat)
                if pl.path_dist(centre) < abs(lat) - 0.1:
                    continue
                phase = float(rng.uniform(0, 2 * math.pi))
                members = [centre + ring * np.array([math.cos(phase + 2 * math.pi * k / size),
                                                     math.sin(phase + 2 * math.pi * k / size)])
                           + rng.normal(0.0, 0.05, 2) for k in range(size)]
                before = list(pl.statics)
                if all(pl.add_static(m) for m in members):
                    left -= size
                    break
                pl.statics = before
            if left < 2:
                break

    def _walk(self, pl: _Placer, routes: list, speed: float | None, rng, min_start=None) -> int:
        added = 0
        for r in routes:
            added += pl.add_walker(r, speed, bool(rng.random() < self.cfg.aggressive_share), min_start)
        return added

    #: The robot's typical speed among people (m/s), to place where walkers will meet it.
    ROBOT_SPEED = 0.7

    def _crossing(self, pl: _Placer, n: int, rng) -> None:
        c, L = self.cfg, pl.path.length
        flows = 1 if n < 4 or rng.random() < 0.5 else 2
        left = n
        for f in range(flows):
            m = left if f == flows - 1 else left // 2
            left -= m
            for _try in range(20):
                s = float(rng.uniform(2.5, max(2.5, L - 1.5)))
                if not pl.near_corner_s(s, pl.CORNER_CLEAR + 1.0):
                    break
            else:
                continue
            p = pl.pose(s)
            tilt = float(rng.uniform(-0.5, 0.5))
            u = np.array([-math.sin(p[2] + tilt), math.cos(p[2] + tilt)])     # across the path
            t = np.array([math.cos(p[2] + tilt), math.sin(p[2] + tilt)])
            half = self._u(rng, c.crossing_half_length)
            spacing = float(rng.uniform(1.2, 2.2))
            for k in range(m):
                side = 1 if (k % 2 == 0 or rng.random() < 0.3) else -1
                along = float(rng.uniform(-0.6, 0.6))
                a = p[:2] + side * (half + k * spacing / 2) * u + along * t
                b = p[:2] - side * half * u + along * t
                for _try in range(5):
                    if not pl.near_corner_xy([a, b]) and self._walk(pl, [[a, b]], float(rng.uniform(0.7, 1.0)), rng):
                        break
                    a = a + side * 0.5 * u

    def _along(self, pl: _Placer, n: int, rng) -> None:
        c, L = self.cfg, pl.path.length
        for _ in range(n):
            for _try in range(20):
                s0 = float(rng.uniform(2.5, max(2.5, min(L - 2.0, 7.0))))
                speed = self._u(rng, c.along_speed)
                catch = s0 * self.ROBOT_SPEED / max(self.ROBOT_SPEED - speed, 1e-3)  # where the robot catches up
                if catch < L and pl.near_corner_s(catch):
                    continue
                lat = float(rng.uniform(-0.3, 0.3))
                if self._walk(pl, [pl.along_route(s0, L + 1.5, lat)], speed, rng):
                    break

    def _head_on(self, pl: _Placer, n: int, rng, abreast: bool = False) -> None:
        c, L = self.cfg, pl.path.length

        def meets_at_corner(s0: float, speed: float) -> bool:
            return pl.near_corner_s(s0 * self.ROBOT_SPEED / (self.ROBOT_SPEED + speed))

        # Walkers start up to 5 m past the goal (coming onto the path's end), except on a loop (a
        # circle), whose end is its start: there they start on the lap, 3 m or more before its end.
        loop = np.linalg.norm(pl.goal[:2] - pl.path.pose_at(0.0)[0, :2]) < 3.0
        top = L - 3.0 if loop else L + 5.0

        if abreast:
            # Side by side, all on one side of the path: the other side stays free to pass.
            for _try in range(20):
                s0 = float(rng.uniform(min(5.0, top), max(5.0, top)))
                speed = self._u(rng, c.head_on_speed)
                if not meets_at_corner(s0, speed):
                    break
            else:
                return
            spread = float(rng.uniform(0.85, 1.0))
            side = 1 if rng.random() < 0.5 else -1
            inner = float(rng.uniform(0.1, 0.4))
            jitter = rng.normal(0, 0.1, n)
            before = list(pl.walkers)
            for flip in (1, -1):  # the other side if this one does not hold them all (a small circle's inside)
                pl.walkers = list(before)
                for k in range(n):
                    lat = flip * side * (inner + k * spread)
                    self._walk(pl, [pl.along_route(s0 + float(jitter[k]), -2.0, lat)], speed, rng, min_start=3.0)
                if len(pl.walkers) - len(before) == n:
                    break
            return
        for k in range(n):
            for _try in range(20):
                s0 = float(rng.uniform(min(4.0, top), top))
                speed = self._u(rng, c.head_on_speed)
                if meets_at_corner(s0, speed):
                    continue
                lat = float(rng.uniform(0.05, 0.4)) * (1 if rng.random() < 0.5 else -1)
                if self._walk(pl, [pl.along_route(s0, -2.0, lat)], speed, rng, min_start=3.0):
                    break

    def _crowd(self, pl: _Placer, n: int, rng) -> dict:
        c, L = self.cfg, pl.path.length
        s = float(rng.uniform(0.3 * L, 0.7 * L))
        centre = pl.at(s, float(rng.uniform(-1.0, 1.0)))
        agg = int(rng.binomial(n, c.aggressive_share))
        return {"regular": n - agg, "aggressive": agg, "crowd_center": _pt(centre),
                "crowd_radius": _r(self._u(rng, c.crowd_radius))}

    def _count(self, layout: str, rng) -> int:
        c = self.cfg
        ranges = {"standing": c.standing, "corridor": (6, 20), "groups": (2, c.groups[1] * c.group_size[1]),
                  "crossing": c.crossing, "along": c.along, "head_on": c.head_on, "head_on_group": (2, 3),
                  "crowd": c.crowd}
        lo, hi = ranges[layout]
        lo, hi = max(lo, c.humans[0]), min(hi, c.humans[1])
        return self._i(rng, (lo, hi)) if lo <= hi else min(hi, ranges[layout][1])

    def _fill(self, pl: _Placer, layout: str, n: int, rng, out: dict) -> None:
        if n <= 0:
            return
        if layout == "standing":
            self._standing(pl, n, rng)
        elif layout == "corridor":
            out["corridor"] = self._corridor(pl, n, rng)
        elif layout == "groups":
            self._groups(pl, n, rng)
        elif layout == "crossing":
            self._crossing(pl, n, rng)
        elif layout == "along":
            self._along(pl, n, rng)
        elif layout == "head_on":
            self._head_on(pl, n, rng)
        elif layout == "head_on_group":
            self._head_on(pl, min(n, 3), rng, abreast=True)
        elif layout == "crowd":
            out["crowd"] = self._crowd(pl, n, rng)

    def scene(self, seed: int, name: str | None = None) -> Scene:
        """The scene of ``seed`` (its one episode uses ``seed`` too)."""
        c = self.cfg
        rng = np.random.default_rng([int(seed), _SCENE_STREAM])
        family = self.families[int(rng.choice(len(self.families), p=self.family_p))]
        layout = self.layouts[int(rng.choice(len(self.layouts), p=self.layout_p))]
        spec, params = self._path(family, rng)
        offset = None
        if rng.random() < c.start_offset_share:
            offset = [_r(rng.uniform(-c.start_lateral, c.start_lateral)),
                      _r(rng.uniform(-c.start_heading, c.start_heading))]
        probe = Scenario("probe", spec, start_offset=offset)
        path = probe.make_path()
        pl = _Placer(path, probe.start_pose(path), c, rng)
        extra: dict = {}
        if layout == "empty":
            parts = []
        elif layout == "mixed":
            k = 2 if rng.random() < 0.6 else 3
            parts = list(rng.choice(MIX_PARTS, size=k, replace=False))
            # Standing people first (walkers route around them), the crossing circle last.
            parts.sort(key=lambda p: (p not in ("corridor", "groups", "standing"), p == "crowd"))
        else:
            parts = [layout]
        budget = self._i(rng, (max(5, c.humans[0]), c.humans[1])) if layout == "mixed" else None
        for part in parts:
            used = len(pl.statics) + len(pl.walkers) + sum(extra.get("crowd", {}).get(k, 0)
                                                          for k in ("regular", "aggressive"))
            n = self._count(part, rng)
            if budget is not None:
                n = min(n, max(0, budget - used) if part == parts[-1] else max(1, (budget - used) // 2))
            n = min(n, c.humans[1] - used)
            self._fill(pl, part, n, rng, extra)
        params.update({k: v for k, v in extra.items() if k != "crowd"})
        if layout != "empty" and not (pl.statics or pl.walkers or "crowd" in extra):
            layout = "empty"  # nobody fitted (a layout that cannot work on this path): say so
        if layout == "mixed":
            params["parts"] = [str(p) for p in parts]
        label = name or f"scene_{seed}"
        d = {"name": label, "group": family, "path": spec, "static": len(pl.statics), "seeds": [int(seed)]}
        if pl.statics:
            d["static_positions"] = [_pt(p) for p in pl.statics]
        if "crowd" in extra:
            d.update(extra["crowd"])
        if pl.walkers:
            d["walkers"] = pl.walkers
        if offset is not None:
            d["start_offset"] = offset
        sc = scenario_from_dict(d, where=f"generated scene {label} (seed {seed})")
        return Scene(sc, family, layout, params)

    def scenes(self, split: str, count: int, first: int = 0) -> list[Scene]:
        """``count`` scenes of ``split`` (its seeds from the ``first``-th on), named ``SPLIT_K_FAMILY_LAYOUT``."""
        if split not in SPLITS:
            raise ValueError(f"unknown split {split!r}; choose from {SPLITS}")
        out = []
        lo = SEED_RANGES[split][0]
        for seed in split_seeds(split, count, first):
            sc = self.scene(seed)
            sc.scenario.name = f"{split}_{seed - lo:06d}_{sc.family}_{sc.layout}"
            out.append(sc)
        return out


def generate(split: str, count: int, first: int = 0, config: GeneratorConfig = GeneratorConfig()) -> list[Scenario]:
    """``count`` generated scenarios of ``split`` (see :class:`SceneGenerator`)."""
    return [s.scenario for s in SceneGenerator(config).scenes(split, count, first)]


def reseed(scenarios: list[Scenario], per_scenario: int, first: int = 0) -> list[Scenario]:
    """Copies of ``scenarios`` with ``per_scenario`` seeds each from the ``reseed`` range
    (scenario i gets ``lo + first + i * per_scenario + j``)."""
    seeds = split_seeds("reseed", per_scenario * len(scenarios), first)
    return [sc.with_seeds(seeds[i * per_scenario:(i + 1) * per_scenario]) for i, sc in enumerate(scenarios)]


def summary(scenes: list[Scene]) -> str:
    """Counts per family and per layout, and the spread of people per scene."""
    fam, lay = Counter(s.family for s in scenes), Counter(s.layout for s in scenes)
    humans = np.array([s.humans for s in scenes]) if scenes else np.zeros(1)
    lines = [f"{len(scenes)} scenes, people per scene: min {humans.min()}, mean {humans.mean():.1f}, "
             f"max {humans.max()}"]
    lines.append("family: " + ", ".join(f"{k} {fam[k]}" for k in FAMILIES if fam[k]))
    lines.append("layout: " + ", ".join(f"{k} {lay[k]}" for k in LAYOUTS if lay[k]))
    walkers = sum(len(s.scenario.walkers or []) for s in scenes)
    statics = sum(s.scenario.static for s in scenes)
    crowd = sum(s.scenario.regular + s.scenario.aggressive for s in scenes)
    aggr = sum(s.scenario.aggressive + sum(w["aggressive"] for w in s.scenario.walkers or []) for s in scenes)
    offset = sum(s.scenario.start_offset is not None for s in scenes)
    lines.append(f"people: {statics} standing, {walkers} walkers, {crowd} crossing-circle; {aggr} aggressive; "
                 f"{offset} scenes start off the path")
    return "\n".join(lines)


# ------------------------------------------------------------------ command line
def _command(args: argparse.Namespace) -> str:
    """The ``ratatouille scenes`` command that makes ``args``' file (for its header)."""
    q = shlex.quote
    if args.reseed:
        parts = ["--reseed", q(args.reseed), "--per-scenario", str(args.per_scenario)]
    else:
        parts = ["--split", args.split, "--count", str(args.count)]
        parts += [f"--config {q(args.config)}"] if args.config else []
        parts += [f"--route {q(r)}" for r in args.route or []]
    parts += ["--first", str(args.first)] if args.first else []
    parts += ["--name", q(args.name)] if args.name else []
    return " ".join(["ratatouille scenes", *parts, "--out", q(str(args.out))])


def cmd_scenes(args: argparse.Namespace) -> int:
    """``ratatouille scenes``: preview, write or reseed (see :func:`add_subcommand`)."""
    if args.count < 0 or args.first < 0 or args.per_scenario < 1:
        raise ValueError("--count and --first must be >= 0, --per-scenario >= 1")
    if args.reseed:
        if not args.out:
            raise ValueError("--reseed needs --out")
        scs = reseed(load_scenarios(args.reseed), args.per_scenario, args.first)
        seeds = [s for sc in scs for s in sc.seeds]
        header = (f"The scenarios of {args.reseed} with {args.per_scenario} seeds each from the 'reseed' range,\n"
                  f"seeds {seeds[0]}..{seeds[-1]}, used nowhere else (docs/simulator.md, 'Seed ranges').\n"
                  f"Written by the scene generator; do not edit by hand. Made with:\n  {_command(args)}\n"
                  "Schema: docs/simulator.md.")
        dump_scenarios(scs, args.out, name=args.name or Path(args.out).stem, header=header)
        print(f"wrote {args.out}: {len(scs)} scenarios, {len(seeds)} episodes")
        return 0
    cfg = GeneratorConfig.from_file(args.config) if args.config else GeneratorConfig()
    if args.route:
        cfg = GeneratorConfig.from_dict({**cfg.to_dict(), "routes": [str(Path(r).resolve()) for r in args.route]})
    for r in cfg.routes:
        if not Path(r).exists():
            raise ValueError(f"route file {r} not found")
    scenes = SceneGenerator(cfg).scenes(args.split, args.count, args.first)
    print(summary(scenes))
    if args.out and not args.preview:
        lo = SEED_RANGES[args.split][0]
        header = (f"Generated scenes (src/ratatouille/sim/generator.py); do not edit by hand. Made with:\n"
                  f"  {_command(args)}\n"
                  f"Split {args.split}: seeds {lo + args.first}..{lo + args.first + args.count - 1}, one episode "
                  f"per scene; group = path family, name = SPLIT_INDEX_FAMILY_LAYOUT.\n"
                  "Generator config: "
                  f"{'the defaults (GeneratorConfig())' if cfg == GeneratorConfig() else cfg.to_dict()}\n"
                  + summary(scenes) + "\nSchema: docs/simulator.md.")
        dump_scenarios([s.scenario for s in scenes], args.out, name=args.name or Path(args.out).stem,
                       header=header)
        print(f"wrote {args.out}")
    return 0


def add_subcommand(sub) -> None:
    """Register ``scenes`` (generate, preview or reseed scenario files) on an argparse subparsers object."""
    p = sub.add_parser("scenes", help="generate scenario files from seeded scenes (or reseed a suite)",
                       description="Generate the scenes of a seed split into a scenario file, preview their "
                                   "counts per family and layout (--preview, or no --out), or copy a suite "
                                   "with fresh seeds (--reseed).")
    p.add_argument("--split", choices=SPLITS, default="test", help="seed split (docs/simulator.md)")
    p.add_argument("--count", type=int, default=100, help="scenes (one episode each)")
    p.add_argument("--first", type=int, default=0, help="index of the first seed within the range")
    p.add_argument("--config", help="YAML file with a 'generator:' section (GeneratorConfig fields)")
    p.add_argument("--route", action="append", help="x,y CSV of a taught route (the route family; repeatable)")
    p.add_argument("--out", help="scenario YAML to write")
    p.add_argument("--name", help="the file's name: label (default: the output's stem)")
    p.add_argument("--preview", action="store_true", help="only print counts per family and layout")
    p.add_argument("--reseed", metavar="SCENARIOS",
                   help="copy this scenario file (or shipped suite) with fresh seeds from the reseed range")
    p.add_argument("--per-scenario", type=int, default=10, help="seeds per scenario with --reseed")
    p.set_defaults(func=cmd_scenes)
