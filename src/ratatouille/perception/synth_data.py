"""Labelled synthetic Ouster frames for training and evaluation, seeded and disjoint.

Frame ``i`` of a set with seed ``S`` uses the seed ``S * 100_000 + i`` (its scene, its noise and,
for simulator frames, its episode seed), so sets with different seeds share no frame, no scene and
no episode. Training uses seed 1, the shipped model's held-out evaluation seed 9, the tests seed
7 (held out too). Simulator episode seeds (>= 100 000) never coincide with the scenario files'
own seeds (suite27 / validation use 1100-3900).

Half of a set comes from :func:`~.render.random_scene` (people anywhere from 0.7 to 20 m, clutter,
rooms); the other half from simulator episodes (``suite27`` scenarios, the human-blind MPC
driving, a frame every second), through :class:`~.render.WorldScene`, as the sim bridge renders.
"""

from __future__ import annotations

import numpy as np

from .ouster import OusterMetadata, synthetic_ouster
from .render import Frame, Renderer, SensorModel, random_scene, world_scene_for

SEED_STRIDE = 100_000

#: The sensor of the realistic frames: ouster-ros's exposure of a calibrated reflectivity
#: (render.EXPOSURES), scene albedos mapped to reflectivity as ``albedo ** 1.7`` (real materials
#: are darker than the uniform draws: this puts the median and the 90th percentile of the 8-bit
#: image where the real scans have them; docs/perception.md), speckle 15 %, and in a fifth of the
#: frames bright returns without range (too near to range, as in two of the real scans).
REALISTIC_SENSOR = SensorModel(exposure="ouster", near_blind=0.2, reflectivity_power=1.7, speckle=0.15)
#: (product line, columns, sensor height m, share of frames) of the realistic sets: mostly the
#: robot's OS0-128 in 1024 columns, and the other sensors and mounts of the real scans.
REALISTIC_SENSORS = (("OS-0-128", 1024, 0.55, 0.6), ("OS-0-128", 512, 0.65, 0.1),
                     ("OS-1-128", 1024, 0.55, 0.1), ("OS-1-128", 2048, 0.6, 0.1), ("OS-1-128", 2048, 2.1, 0.1))


def make_renderer(width: int = 1024, model: SensorModel = SensorModel(), sensor: str = "OS-0-128",
                  meta: OusterMetadata | None = None) -> Renderer:
    """A renderer of the synthetic ``sensor`` (:func:`~.ouster.synthetic_ouster`) in ``width``
    columns, or of the sensor that ``meta`` (a real unit's metadata) describes."""
    return Renderer(meta if meta is not None else synthetic_ouster(sensor, width), model)


def _sim_frames(seed: int, count: int, renderer: Renderer, frame_every: int = 4) -> list[Frame]:
    from ..sim.mpc import PathTrackingMPC
    from ..sim.scenarios import load_scenarios
    from ..sim.world import World

    scenarios = load_scenarios("suite27")
    rng = np.random.default_rng(seed)
    frames: list[Frame] = []
    episode = 0
    while len(frames) < count:
        sc = scenarios[int(rng.integers(len(scenarios)))]
        world = World(sc, seed + episode)
        scene_of = world_scene_for(world, env_seed=seed + episode, ground_z=renderer.ground_z)
        mpc = PathTrackingMPC(world.cfg)
        # a little lateral and heading offset of the sensor: the robot is not always on the path
        yaw_jitter = rng.normal(0, 0.3)
        step = 0
        while not world.done and len(frames) < count:
            if step % frame_every == 0:
                pose = world.pose.copy()
                pose[2] += yaw_jitter
                frames.append(renderer.render(scene_of.scene(pose, world.pos, world.vel, world.t), rng))
            world.step(mpc.act(world))
            step += 1
        episode += 1
    return frames


def make_frames(seed: int, count: int, renderer: Renderer | None = None, sim_share: float = 0.5,
                progress: bool = False) -> list[Frame]:
    """``count`` labelled frames of set ``seed`` (see the module notes)."""
    renderer = renderer or make_renderer()
    base = int(seed) * SEED_STRIDE
    n_sim = int(round(count * sim_share))
    frames = _sim_frames(base + 50_000, n_sim, renderer) if n_sim else []
    it = range(count - n_sim)
    if progress:
        from tqdm import tqdm
        it = tqdm(it, desc="render", leave=False)
    for i in it:
        rng = np.random.default_rng(base + i)
        frames.append(renderer.render(random_scene(rng, renderer.ground_z), rng))
    return frames


def sensor_shares(text: str) -> np.ndarray:
    """The weights of :data:`REALISTIC_SENSORS` from ``"w1,w2,..."`` (one per sensor, in its
    order; ``""``: the table's own shares), normalised to sum 1."""
    if not text:
        w = np.array([s[3] for s in REALISTIC_SENSORS], dtype=float)
    else:
        try:
            w = np.array([float(x) for x in text.split(",")])
        except ValueError:
            raise ValueError(f"sensor shares must be comma-separated numbers, got {text!r}") from None
    if len(w) != len(REALISTIC_SENSORS) or not np.all(np.isfinite(w)) or np.any(w < 0) or w.sum() <= 0:
        names = ", ".join(f"{p} {c} cols at {h} m" for p, c, h, _ in REALISTIC_SENSORS)
        raise ValueError(f"sensor shares need {len(REALISTIC_SENSORS)} finite weights >= 0, not all 0 "
                         f"({names}), got {text!r}")
    return w / w.sum()


def make_realistic_frames(seed: int, count: int, sim_share: float = 0.2, v1_share: float = 0.2,
                          progress: bool = False, shares: str = "", group_share: float | None = None) -> list[Frame]:
    """``count`` frames of set ``seed`` in the realistic worlds (:func:`~.clutter.realistic_scene`:
    streets, rooms, plazas with cars, trees, signs, furniture, bicycles, groups, cyclists), seen by
    the sensors of :data:`REALISTIC_SENSORS` with :data:`REALISTIC_SENSOR`; ``v1_share`` of them are
    the first renderer's scenes and ``sim_share`` simulator episodes (OS0-128, 1024 columns), in
    the same sensor model. Frames differ in width (512 / 1024 / 2048). ``shares`` reweights the
    sensors (:func:`sensor_shares`) and ``group_share`` the realistic scenes' groups (default
    :data:`~.clutter.GROUP_SHARE`); with the defaults the sets are the ones every model card cites."""
    from dataclasses import replace

    from .clutter import GROUP_SHARE, check_group_share, realistic_scene

    group_share = GROUP_SHARE if group_share is None else check_group_share(group_share)

    renderers = {}

    def renderer_for(prod, width, height):
        key = (prod, width, height)
        if key not in renderers:
            renderers[key] = make_renderer(width, replace(REALISTIC_SENSOR, sensor_height=height), sensor=prod)
        return renderers[key]

    base = int(seed) * SEED_STRIDE
    n_sim = int(round(count * sim_share))
    frames = _sim_frames(base + 50_000, n_sim, renderer_for("OS-0-128", 1024, 0.55)) if n_sim else []
    p_sensor = sensor_shares(shares)
    it = range(count - n_sim)
    if progress:
        from tqdm import tqdm
        it = tqdm(it, desc="render", leave=False)
    for i in it:
        rng = np.random.default_rng(base + i)
        prod, width, height, _ = REALISTIC_SENSORS[int(rng.choice(len(p_sensor), p=p_sensor))]
        ren = renderer_for(prod, width, height)
        scene = (random_scene(rng, ren.ground_z) if rng.random() < v1_share
                 else realistic_scene(rng, ren.ground_z, group_share=group_share))
        frames.append(ren.render(scene, rng))
    return frames
