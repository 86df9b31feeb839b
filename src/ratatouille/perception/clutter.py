"""Realistic synthetic worlds for the detector: the things a real scan is full of, and people among them.

The first renderer's scenes (:func:`~.render.random_scene`) hold people, poles, bins, pillars and
plain walls. Real OS0-128 / OS1-128 scans (docs/perception.md) hold cars, trees, signs, building
fronts with windows and doors, furniture within a couple of metres, bicycles; the shipped
detector's false positives on them were exactly those. Each builder here returns the renderer's
primitives (cylinders :data:`~.render.CYL_FIELDS`, upright boxes :data:`~.render.BOX_FIELDS`,
walls and their glass), owner -1 for everything that is not a person.

Albedos are diffuse reflectances (the renderer's ``ouster`` exposure reports ``100 x albedo`` as
the calibrated reflectivity); retro-reflectors (sign faces, number plates, rear lights) get
albedos of 1-2.5, i.e. calibrated reflectivities of 100-255, as a real Ouster reports them.

:func:`realistic_scene` draws a street, an indoor room or a plaza, with people alone, in groups,
next to cars and trees, partly hidden behind things, and cyclists (labelled people).
"""

from __future__ import annotations

import math

import numpy as np

from .render import BOX_FIELDS, CYL_FIELDS, GLASS_FIELDS, Scene, person_cylinders, person_look

SETTINGS = ("street", "indoor", "plaza")


class Parts:
    """Primitives being collected for one scene."""

    def __init__(self):
        self.cyl, self.por, self.box = [], [], []
        self.walls, self.glass = [], []

    def cylinder(self, x, y, r, z0, z1, albedo, owner=-1, porosity=0.0):
        self.cyl.append([x, y, r, z0, z1, albedo, owner])
        self.por.append(porosity)

    def add_cylinders(self, arr, porosity=0.0):
        for row in np.asarray(arr).reshape(-1, CYL_FIELDS):
            self.cyl.append(list(row))
            self.por.append(porosity)

    def boxes(self, x, y, hl, hw, z0, z1, yaw, albedo, owner=-1, porosity=0.0):
        self.box.append([x, y, hl, hw, z0, z1, yaw, albedo, owner, porosity])

    def wall(self, p0, p1, height, albedo, period, glass=(0.0, 0.0, 0.0)):
        self.walls.append([p0[0], p0[1], p1[0], p1[1], height, albedo, period])
        self.glass.append(list(glass))

    def scene(self, people, ground_albedo) -> Scene:
        return Scene(np.asarray(self.cyl, np.float64).reshape(-1, CYL_FIELDS),
                     np.asarray(self.walls, np.float64).reshape(-1, 7),
                     np.asarray(people, np.float64).reshape(-1, 2), ground_albedo,
                     boxes=np.asarray(self.box, np.float64).reshape(-1, BOX_FIELDS),
                     wall_glass=np.asarray(self.glass, np.float64).reshape(-1, GLASS_FIELDS),
                     cyl_porosity=np.asarray(self.por, np.float64))


def _rot(dx, dy, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return dx * c - dy * s, dx * s + dy * c


# ----------------------------------------------------------------------------- object builders
def car(parts: Parts, x, y, yaw, g, rng):
    """Body, glass cabin (mostly see-through, a seat row inside), wheels, number plates, lights."""
    L, W = rng.uniform(3.8, 4.9), rng.uniform(1.7, 1.95)
    paint = rng.uniform(0.04, 0.7)
    roof = rng.uniform(1.35, 1.65)
    parts.boxes(x, y, L / 2, W / 2, g + 0.25, g + 0.95, yaw, paint)
    cx, cy = (x, y) if True else (0, 0)
    ox, oy = _rot(-0.1 * L, 0.0, yaw)
    parts.boxes(x + ox, y + oy, 0.27 * L, W / 2 - 0.06, g + 0.95, g + roof, yaw, 0.03, porosity=0.65)
    parts.boxes(x + ox, y + oy, 0.2 * L, W / 2 - 0.2, g + 0.5, g + 1.2, yaw, rng.uniform(0.05, 0.25))  # seats
    parts.boxes(x + ox, y + oy, 0.27 * L, W / 2 - 0.06, g + roof - 0.05, g + roof, yaw, paint)        # roof
    for sx in (-0.33, 0.33):
        for sy in (-1, 1):
            wx, wy = _rot(sx * L, sy * (W / 2 - 0.12), yaw)
            parts.boxes(x + wx, y + wy, 0.32, 0.11, g, g + 0.62, yaw, 0.03)
    for sx in (-1, 1):
        px, py = _rot(sx * (L / 2 + 0.01), 0.0, yaw)
        parts.boxes(x + px, y + py, 0.02, 0.26, g + 0.4, g + 0.52, yaw, rng.uniform(1.2, 2.2))   # plate
        for sy in (-1, 1):
            lx, ly = _rot(sx * (L / 2 + 0.01), sy * (W / 2 - 0.15), yaw)
            parts.boxes(x + lx, y + ly, 0.02, 0.12, g + 0.75, g + 0.9, yaw, rng.uniform(0.8, 2.5))  # lights


def tree(parts: Parts, x, y, g, rng):
    trunk_r, trunk_h = rng.uniform(0.08, 0.4), rng.uniform(1.6, 3.5)
    parts.cylinder(x, y, trunk_r, g, g + trunk_h, rng.uniform(0.1, 0.35))
    crown_r = rng.uniform(1.0, 3.2)
    parts.cylinder(x + rng.normal(0, 0.2), y + rng.normal(0, 0.2), crown_r, g + trunk_h - 0.3,
                   g + trunk_h + rng.uniform(1.5, 5.0), rng.uniform(0.15, 0.5), porosity=rng.uniform(0.45, 0.85))
    if rng.random() < 0.3:          # a bush or a hedge at its foot
        parts.cylinder(x, y, rng.uniform(0.5, 1.2), g, g + rng.uniform(0.5, 1.3), rng.uniform(0.15, 0.45),
                       porosity=rng.uniform(0.2, 0.6))


def pole(parts: Parts, x, y, g, rng):
    parts.cylinder(x, y, rng.uniform(0.04, 0.16), g, g + rng.uniform(2.5, 8.0), rng.uniform(0.08, 0.5))


def sign(parts: Parts, x, y, yaw, g, rng):
    """A post with a retro-reflective plate (traffic sign, shop sign) or a flat board."""
    top = rng.uniform(1.6, 2.8)
    parts.cylinder(x, y, rng.uniform(0.03, 0.06), g, g + top, rng.uniform(0.1, 0.5))
    hx, hh = rng.uniform(0.25, 0.6), rng.uniform(0.25, 0.6)
    retro = rng.random() < 0.7
    parts.boxes(x, y, 0.015, hx, g + top - hh, g + top + 0.1, yaw, rng.uniform(1.2, 2.55) if retro
                else rng.uniform(0.1, 0.8))


def bicycle(parts: Parts, x, y, yaw, g, rng):
    """Two wheels (mostly spokes: porous), a frame, handlebars."""
    alb = rng.uniform(0.05, 0.6)
    for sx in (-0.52, 0.52):
        wx, wy = _rot(sx, 0.0, yaw)
        parts.boxes(x + wx, y + wy, 0.34, 0.025, g, g + 0.68, yaw, alb, porosity=rng.uniform(0.55, 0.8))
    parts.boxes(x, y, 0.45, 0.02, g + 0.35, g + 0.95, yaw, alb, porosity=0.6)
    hx, hy = _rot(0.45, 0.0, yaw)
    parts.boxes(x + hx, y + hy, 0.03, 0.3, g + 0.95, g + 1.05, yaw, alb)


def table(parts: Parts, x, y, yaw, g, rng):
    hl, hw, top = rng.uniform(0.35, 0.9), rng.uniform(0.3, 0.5), rng.uniform(0.68, 0.78)
    parts.boxes(x, y, hl, hw, g + top - 0.04, g + top, yaw, rng.uniform(0.1, 0.7))
    for sx in (-1, 1):
        for sy in (-1, 1):
            lx, ly = _rot(sx * (hl - 0.05), sy * (hw - 0.05), yaw)
            parts.cylinder(x + lx, y + ly, 0.025, g, g + top, rng.uniform(0.05, 0.6))


def chair(parts: Parts, x, y, yaw, g, rng):
    alb = rng.uniform(0.05, 0.6)
    parts.boxes(x, y, 0.22, 0.22, g + 0.42, g + 0.47, yaw, alb)
    bx, by = _rot(-0.21, 0.0, yaw)
    parts.boxes(x + bx, y + by, 0.02, 0.21, g + 0.47, g + rng.uniform(0.8, 1.15), yaw, alb)
    for sx in (-1, 1):
        for sy in (-1, 1):
            lx, ly = _rot(sx * 0.19, sy * 0.19, yaw)
            parts.cylinder(x + lx, y + ly, 0.015, g, g + 0.42, alb)
    if rng.random() < 0.3:      # a coat on the back: person-like cloth at person height
        parts.boxes(x + bx, y + by, 0.08, 0.24, g + 0.5, g + 1.15, yaw, rng.uniform(0.04, 0.6))


def cabinet(parts: Parts, x, y, yaw, g, rng):
    """Shelves, cabinets, a coat rack, a standing screen: upright, some person-sized."""
    parts.boxes(x, y, rng.uniform(0.2, 0.9), rng.uniform(0.15, 0.35), g, g + rng.uniform(0.8, 2.2), yaw,
                rng.uniform(0.05, 0.8), porosity=rng.choice([0.0, 0.0, 0.3]))


def sofa(parts: Parts, x, y, yaw, g, rng):
    alb = rng.uniform(0.04, 0.6)
    hl = rng.uniform(0.8, 1.1)
    parts.boxes(x, y, hl, 0.42, g, g + 0.45, yaw, alb)
    bx, by = _rot(0.0, -0.36, yaw)
    parts.boxes(x + bx, y + by, hl, 0.08, g + 0.45, g + 0.85, yaw, alb)


def facade(parts: Parts, p0, p1, rng, shop: bool = False):
    """A building front: windows (see-through glass) in bands, a recessed door."""
    p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
    height = rng.uniform(3.0, 12.0)
    alb, period = rng.uniform(0.08, 0.6), rng.uniform(1.5, 4.0)
    glass = (rng.uniform(0.2, 0.4), rng.uniform(2.4, 3.0), rng.uniform(0.6, 0.9)) if shop else \
        (rng.uniform(0.8, 1.1), rng.uniform(2.0, 2.5), rng.uniform(0.3, 0.65))
    length = float(np.linalg.norm(p1 - p0))
    if length > 4.0 and rng.random() < 0.6:
        # a door: a gap with a recessed panel behind it
        u = rng.uniform(0.2, 0.8)
        e = (p1 - p0) / length
        n = np.array([-e[1], e[0]])
        a, b = p0 + e * (u * length - 0.5), p0 + e * (u * length + 0.5)
        depth = rng.uniform(0.2, 0.6) * (1 if n @ (-(p0 + p1) / 2) < 0 else -1)   # away from the sensor
        parts.wall(p0, a, height, alb, period, glass)
        parts.wall(b, p1, height, alb, period, glass)
        parts.wall(a + n * depth, b + n * depth, height, rng.uniform(0.05, 0.6), 10.0,
                   (0.0, 2.1, 0.0) if rng.random() < 0.5 else (0.3, 2.0, 0.8))
    else:
        parts.wall(p0, p1, height, alb, period, glass)


def room(parts: Parts, rng, half_x, half_y, yaw, centre, glass_prob=0.5):
    c, s = math.cos(yaw), math.sin(yaw)
    corners = np.array([[-half_x, -half_y], [half_x, -half_y], [half_x, half_y], [-half_x, half_y]])
    corners = corners @ np.array([[c, s], [-s, c]]) + np.asarray(centre, float)
    for i in range(4):
        if rng.random() < 0.15:
            continue
        if rng.random() < glass_prob:
            facade(parts, corners[i], corners[(i + 1) % 4], rng, shop=rng.random() < 0.3)
        else:
            parts.wall(corners[i], corners[(i + 1) % 4], rng.uniform(2.4, 4.0), rng.uniform(0.1, 0.8),
                       rng.uniform(0.5, 4.0))


# ----------------------------------------------------------------------------- people
def _add_person(parts, people, x, y, g, rng, cyclist=False):
    i = len(people)
    body = person_look(rng)
    if cyclist:
        heading = rng.uniform(-np.pi, np.pi)
        bicycle(parts, x, y, heading, g, rng)
        h, shirt, trousers, head, scale = body
        parts.add_cylinders(person_cylinders(x, y, heading, i, rng, g + 0.3, phase=rng.uniform(0, 6.3),
                                             moving=True, body=(h * 0.85, shirt, trousers, head, scale)))
    else:
        parts.add_cylinders(person_cylinders(x, y, rng.uniform(-np.pi, np.pi), i, rng, g,
                                             phase=rng.uniform(0, 2 * np.pi), moving=rng.random() < 0.7, body=body))
    people.append((x, y))


def _free(people, x, y, spacing=0.55):
    return all(math.hypot(x - px, y - py) > spacing for px, py in people)


def _polar(rng, r_min, r_max, power=1.5):
    d = r_min + (r_max - r_min) * rng.random() ** power
    a = rng.uniform(-np.pi, np.pi)
    return d * math.cos(a), d * math.sin(a)


# ----------------------------------------------------------------------------- scenes
#: Share of the placement draws that put a group of 2-4 people (the rest: beside an object 0.2,
#: a cyclist 0.07, alone). In a scene with nothing to stand beside, the object's draws make groups
#: too, and indoors the cyclists' make people alone. The sets every model card cites are drawn with it.
GROUP_SHARE = 0.2


def check_group_share(group_share: float) -> float:
    """``group_share`` if it is a valid share (0-0.73: at most all the draws of people alone)."""
    if not 0.0 <= group_share <= 0.73:
        raise ValueError(f"group_share must be in [0, 0.73], got {group_share}")
    return group_share


def realistic_scene(rng: np.random.Generator, ground_z: float, setting: str | None = None,
                    max_people: int = 10, group_share: float = GROUP_SHARE) -> Scene:
    """A street, a room or a plaza with clutter and 0..``max_people`` people (some in groups,
    beside cars and trees, cyclists); ``group_share`` of the placements are groups (0-0.73, taken
    from the people alone)."""
    extra = check_group_share(group_share) - GROUP_SHARE      # exactly 0 by default: the cited sets draw as before
    setting = setting or SETTINGS[int(rng.choice(3, p=[0.45, 0.3, 0.25]))]
    g = ground_z
    parts, people = Parts(), []
    anchors = []            # (x, y, radius) of objects people may stand beside
    if setting == "street":
        yaw = rng.uniform(-np.pi, np.pi)
        half = rng.uniform(4.0, 12.0)          # half the street's width, facade to facade
        off = rng.uniform(-0.6, 0.6) * half
        e, n = np.array([math.cos(yaw), math.sin(yaw)]), np.array([-math.sin(yaw), math.cos(yaw)])
        for side in (-1, 1):
            if rng.random() < 0.15:
                continue
            base = n * (side * half + off)
            pos = -60.0
            while pos < 60.0:                  # buildings along the street
                length = rng.uniform(6.0, 25.0)
                setback = rng.uniform(0.0, 2.0) * side
                facade(parts, base + n * setback + e * pos, base + n * setback + e * (pos + length), rng,
                       shop=rng.random() < 0.35)
                pos += length + (rng.uniform(1, 8) if rng.random() < 0.3 else 0.0)
            # parked cars, trees, poles, signs along the kerb
            kerb = base - n * side * rng.uniform(1.5, 3.5)
            pos = rng.uniform(-40, -30)
            while pos < 40:
                p = kerb + e * pos
                k = rng.random()
                if k < 0.45:
                    car(parts, p[0], p[1], yaw + (np.pi if rng.random() < 0.5 else 0) + rng.normal(0, 0.05), g, rng)
                    anchors.append((p[0], p[1], 1.2))
                    pos += rng.uniform(4.5, 7.0)
                elif k < 0.65:
                    tree(parts, p[0], p[1], g, rng)
                    anchors.append((p[0], p[1], 0.5))
                    pos += rng.uniform(3.0, 9.0)
                elif k < 0.78:
                    pole(parts, p[0], p[1], g, rng)
                    pos += rng.uniform(2.0, 8.0)
                elif k < 0.88:
                    sign(parts, p[0], p[1], yaw + rng.normal(0, 0.3) + np.pi / 2, g, rng)
                    pos += rng.uniform(2.0, 8.0)
                else:
                    for j in range(int(rng.integers(1, 6))):      # a bicycle rack
                        q = p + e * 0.6 * j
                        bicycle(parts, q[0], q[1], yaw + np.pi / 2 + rng.normal(0, 0.1), g, rng)
                    pos += rng.uniform(3.0, 6.0)
        for _ in range(int(rng.integers(0, 4))):                  # moving cars in the road
            p = e * rng.uniform(-30, 30) + n * (off + rng.uniform(-0.5, 0.5) * half)
            if math.hypot(*p) > 3.0:
                car(parts, p[0], p[1], yaw + rng.normal(0, 0.05), g, rng)
                anchors.append((p[0], p[1], 1.2))
        if rng.random() < 0.5:                                    # far buildings at the street's ends
            for sgn in (-1, 1):
                c = e * sgn * rng.uniform(30, 70)
                facade(parts, c - n * 20, c + n * 20, rng)
    elif setting == "indoor":
        hx, hy = rng.uniform(2.0, 8.0), rng.uniform(2.0, 6.0)
        centre = rng.uniform(-0.7, 0.7, 2) * [hx, hy]
        room(parts, rng, hx, hy, rng.uniform(-np.pi, np.pi), centre)
        builders = (table, chair, chair, cabinet, sofa)
        for _ in range(int(rng.integers(3, 16))):                # furniture, much of it within 2 m
            x, y = _polar(rng, 0.6, max(hx, hy), power=2.0)
            builders[int(rng.integers(len(builders)))](parts, x, y, rng.uniform(-np.pi, np.pi), g, rng)
            anchors.append((x, y, 0.6))
        for _ in range(int(rng.integers(0, 4))):
            x, y = _polar(rng, 1.0, 6.0)
            parts.cylinder(x, y, rng.uniform(0.15, 0.45), g, g + rng.uniform(2.4, 4.0), rng.uniform(0.1, 0.7))
    else:   # plaza / campus: open, trees, bollards, benches, bins, bicycles, a few buildings
        for _ in range(int(rng.integers(2, 6))):
            a = rng.uniform(-np.pi, np.pi)
            d = rng.uniform(8, 40)
            c = np.array([d * math.cos(a), d * math.sin(a)])
            t = np.array([-math.sin(a), math.cos(a)]) * rng.uniform(5, 20)
            facade(parts, c - t, c + t, rng, shop=rng.random() < 0.3)
        for _ in range(int(rng.integers(2, 14))):
            x, y = _polar(rng, 1.5, 20.0, power=1.0)
            k = rng.random()
            if k < 0.35:
                tree(parts, x, y, g, rng)
                anchors.append((x, y, 0.5))
            elif k < 0.5:
                pole(parts, x, y, g, rng)
            elif k < 0.6:
                sign(parts, x, y, rng.uniform(-np.pi, np.pi), g, rng)
            elif k < 0.75:
                bicycle(parts, x, y, rng.uniform(-np.pi, np.pi), g, rng)
            elif k < 0.85:
                parts.boxes(x, y, rng.uniform(0.7, 1.0), 0.25, g + 0.4, g + 0.48, rng.uniform(-np.pi, np.pi),
                            rng.uniform(0.1, 0.6))            # bench
            else:
                parts.cylinder(x, y, rng.uniform(0.1, 0.3), g, g + rng.uniform(0.6, 1.8), rng.uniform(0.05, 0.9))
            if rng.random() < 0.15:
                car(parts, x + 3, y, rng.uniform(-np.pi, np.pi), g, rng)
                anchors.append((x + 3, y, 1.2))

    # people: alone, in groups, beside anchors (cars, trees, furniture), cyclists
    n_target = int(rng.integers(0, max_people + 1))
    far = 8.0 if setting == "indoor" else 20.0
    tries = 0
    while len(people) < n_target and tries < 200:
        tries += 1
        k = rng.random()
        if k < 0.2 and anchors:
            ax, ay, ar = anchors[int(rng.integers(len(anchors)))]
            a = rng.uniform(-np.pi, np.pi)
            x, y = ax + (ar + rng.uniform(0.3, 0.8)) * math.cos(a), ay + (ar + rng.uniform(0.3, 0.8)) * math.sin(a)
            if 0.7 < math.hypot(x, y) < far and _free(people, x, y):
                _add_person(parts, people, x, y, g, rng)
        elif k < 0.4 + extra:
            cx, cy = _polar(rng, 1.0, far)
            for _ in range(int(rng.integers(2, 5))):
                x, y = cx + rng.normal(0, 0.5), cy + rng.normal(0, 0.5)
                if len(people) < n_target and 0.7 < math.hypot(x, y) < far and _free(people, x, y, 0.5):
                    _add_person(parts, people, x, y, g, rng)
        elif k < 0.47 + extra and setting != "indoor":
            x, y = _polar(rng, 2.0, far)
            if _free(people, x, y, 1.2):
                _add_person(parts, people, x, y, g, rng, cyclist=True)
        else:
            x, y = _polar(rng, 0.7, far)
            if _free(people, x, y):
                _add_person(parts, people, x, y, g, rng)
    return parts.scene(people, float(rng.uniform(0.05, 0.3)))
