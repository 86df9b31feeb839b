"""The bird's-eye view of the SCAND baseline: the builder, the 2-D ray cast against synthetic
OS0-128 scans of the same scenes, the flip, and the scand preset end to end."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from ratatouille.core.bev import BevConfig, bev_from_discs, bev_from_points, hit_points_of_discs, newest_positions
from ratatouille.core.geometry import world_to_robot
from ratatouille.core.state import collate_states
from synthetic import random_state

CFG = BevConfig()


def _cells(image):
    return {tuple(rc) for rc in np.argwhere(image[0] > 0)}


def test_known_points_fill_the_expected_cells():
    pts = np.array([
        [7.9, 5.9, 1.0],      # far front-left corner: row 0, column 0
        [-3.9, -5.9, 1.0],    # far back-right corner: last row, last column
        [0.1, 0.1, 1.0],      # just ahead and left of the robot
        [0.1, -0.1, 1.0],     # its mirror image
        [3.0, 0.0, 0.05],     # below the height band: ground
        [3.0, 0.0, 2.5],      # above it
        [9.0, 0.0, 1.0],      # beyond the front edge
        [np.nan, 0.0, 1.0],   # no return
    ])
    image = bev_from_points(pts, CFG)
    assert image.shape == (1, 48, 48) and image.dtype == np.float32
    assert _cells(image) == {(0, 0), (47, 47), (31, 23), (31, 24)}
    assert set(np.unique(image)) == {0.0, 1.0}


def test_config_is_validated():
    with pytest.raises(ValueError, match="not a whole number"):
        BevConfig(forward=8.1)
    with pytest.raises(ValueError, match="z_min must be below"):
        BevConfig(z_min=2.0, z_max=1.0)
    with pytest.raises(ValueError, match="resolution must be > 0"):
        BevConfig(resolution=0.0)


def test_ray_cast_hits_the_near_surface_and_a_person_hides_who_is_behind():
    hits = hit_points_of_discs(np.array([[3.0, 0.0]]), CFG)
    d = np.linalg.norm(hits - [3.0, 0.0], axis=1)
    assert len(hits) > 0 and np.allclose(d, CFG.body_radius, atol=1e-9)     # on the disc's edge
    assert np.all(hits[:, 0] < 3.0)                                          # only the near side
    both = bev_from_discs(np.array([[2.0, 0.0], [5.0, 0.0]]), CFG)
    alone = bev_from_discs(np.array([[2.0, 0.0]]), CFG)
    assert _cells(both) == _cells(alone)                                     # the one behind is hidden
    beside = bev_from_discs(np.array([[2.0, 0.0], [5.0, 3.0]]), CFG)
    assert _cells(beside) > _cells(alone)                                    # one beside is seen
    assert not bev_from_discs(np.zeros((0, 2)), CFG).any()
    far = bev_from_discs(np.array([[30.0, 0.0]]), CFG)
    assert not far.any()


def test_mirrored_people_give_the_mirrored_image_and_the_batch_flip_agrees():
    rng = np.random.default_rng(2)
    for _ in range(20):
        people = rng.uniform([-4, -6], [8, 6], (int(rng.integers(1, 8)), 2))
        mirrored = people * [1.0, -1.0]
        np.testing.assert_array_equal(bev_from_discs(mirrored, CFG), bev_from_discs(people, CFG)[..., ::-1])
    states = [random_state(rng, n) for n in (0, 3, 6, 2)]
    batch = collate_states(states)
    batch.bev = torch.from_numpy(np.stack([bev_from_discs(newest_positions(s.humans, s.human_len), CFG)
                                           for s in states]))
    which = torch.tensor([True, False, True, True])
    flipped = batch.flipped(which)
    for i, s in enumerate(states):
        # the image of the mirrored state's people is the flipped batch's image
        people = newest_positions(flipped.humans[i].numpy(), flipped.human_len[i].numpy())
        np.testing.assert_array_equal(flipped.bev[i].numpy(), bev_from_discs(people, CFG))
        assert torch.equal(flipped.bev[i], batch.bev[i].flip(-1) if which[i] else batch.bev[i])


def _near(a, b) -> float:
    """Share of a's occupied cells within one cell (8-neighbourhood) of an occupied cell of b."""
    ia, ib = np.argwhere(a[0] > 0), np.argwhere(b[0] > 0)
    if len(ia) == 0:
        return 1.0
    if len(ib) == 0:
        return 0.0
    return float(np.mean(np.abs(ia[:, None, :] - ib[None, :, :]).max(-1).min(1) <= 1))


def test_ray_cast_matches_the_image_of_synthetic_scans_on_simulator_frames():
    """The 2-D cast (training and evaluation) against the image the robot's path builds from
    synthetic OS0-128 scans of the same people (rendered bodies: legs, torso, arms, head).
    Tolerances (measured: 1.0 / 0.92 / 0.45 on these 40 frames):

    * on every frame, at least 95 % of the cast's occupied cells lie within one cell (0.25 m) of
      an occupied cell of the scan image: what the cast shows, the scan shows;
    * on average, at least 85 % of the scan image's cells lie within one cell of the cast's: the
      3-D scan also sees past the edge of a nearer person (beams above and below it, the gaps
      between legs and arms), which the 2-D cast of discs hides;
    * the mean IoU stays above 0.35: a scan marks a body's width at every beam, the cast its
      nearest edge.
    """
    from ratatouille.perception.bev import bev_from_scan
    from ratatouille.perception.ouster import Projection
    from ratatouille.perception.render import Scene, world_scene_for
    from ratatouille.perception.synth_data import make_renderer
    from ratatouille.sim.mpc import PathTrackingMPC
    from ratatouille.sim.scenarios import load_scenarios
    from ratatouille.sim.world import World

    renderer = make_renderer(1024)
    proj = Projection(renderer.meta)
    rng = np.random.default_rng(0)
    cast_in_scan, scan_in_cast, ious, frames = [], [], [], 0
    for sc in load_scenarios("suite27")[::2]:
        world = World(sc, 123)
        scene_of = world_scene_for(world, env_seed=5, ground_z=renderer.ground_z)
        mpc = PathTrackingMPC(world.cfg)
        for step in range(12):      # the path-tracking MPC ignores people: early steps, before contact
            if world.done:
                break
            if step % 4 == 1:
                full = scene_of.scene(world.pose.copy(), world.pos, world.vel, world.t)
                people = full.cylinders[full.cylinders[:, 6] >= 0]      # the simulator has no walls
                frame = renderer.render(Scene(people, np.zeros((0, 7)), full.people, full.ground_albedo), rng)
                # the sensor sits at base_link, the ground renderer.ground_z below it
                scan = bev_from_scan(frame.range, proj, CFG, ground_z=renderer.ground_z)
                cast = bev_from_discs(world_to_robot(world.pos, world.pose), CFG)
                cast_in_scan.append(_near(cast, scan))
                scan_in_cast.append(_near(scan, cast))
                ious.append((scan * cast).sum() / max(((scan + cast) > 0).sum(), 1))
                frames += 1
            world.step(mpc.act(world))
    assert frames >= 30
    assert min(cast_in_scan) >= 0.95, cast_in_scan
    assert np.mean(scan_in_cast) >= 0.85, scan_in_cast
    assert np.mean(ious) > 0.35, ious


def test_scand_preset_trains_and_its_checkpoint_runs_on_both_node_backends(tmp_path):
    from pathlib import Path

    from ratatouille.learn.presets import make_config
    from ratatouille.learn.train import train
    from ratatouille.policy.inference import load_inference

    data = Path(__file__).parent / "data" / "demos_suite27_r1.npz"
    cfg = make_config("scand", "smoke", steps=20)
    assert cfg.policy.encoder == "bev" and cfg.policy.head == "continuous"
    summary = train(cfg, data, tmp_path / "run", progress=False)
    assert summary["finished"] and summary["steps"] == 20
    state = random_state(np.random.default_rng(7), 5)
    ort = load_inference(tmp_path / "run" / "policy.pt", "onnxruntime")
    ref = load_inference(tmp_path / "run" / "policy.pt", "torch")
    assert "bev" in ort.input_names and "humans" not in ort.input_names
    image = bev_from_discs(newest_positions(state.humans, state.human_len), CFG)
    for bev in (None, image, np.zeros_like(image)):
        np.testing.assert_allclose(ort.infer(state, bev)[1], ref.infer(state, bev)[1], atol=1e-5)
    # the image is the policy's whole view of the crowd: another image, another action
    assert np.abs(ref.infer(state, np.ones_like(image))[1] - ref.infer(state, image)[1]).max() > 1e-4
