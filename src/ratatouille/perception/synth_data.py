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
