"""What to look at: the ROS-free marker builder, and the markers node over DDS."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ratatouille.core.geometry import robot_to_world, unicycle_step
from ratatouille.runtime.markers import (candidate_markers, chunk_markers, path_markers, rollout,
                                         track_markers)


def added(markers, kind):
    return [m for m in markers if m.action == "add" and m.kind == kind]


def test_rollout_is_the_unicycle_model_step_by_step():
    v, w, dt = [1.0, 1.0, 0.5, 0.0], [0.0, 0.5, -1.0, 1.0], 0.25
    poses = rollout((1.0, 2.0, 0.3), v, w, dt)
    assert poses.shape == (5, 3)
    p = np.array([1.0, 2.0, 0.3])
    for k in range(4):
        p = unicycle_step(p, v[k], w[k], dt)
        np.testing.assert_allclose(poses[k + 1], p, atol=1e-12)
    np.testing.assert_allclose(rollout((0, 0, 0), [1.0] * 4, [0.0] * 4, 0.25)[-1], [1.0, 0.0, 0.0], atol=1e-12)


def test_tracks_have_a_body_an_id_and_a_velocity_arrow_when_moving():
    ms = track_markers([(7, 1.0, 2.0, 0.5, 0.0), (9, -1.0, 0.0, 0.0, 0.0)], arrow_s=2.0)
    assert ms[0].action == "delete_all" and ms[0].ns == "tracks"
    texts = [m.text for m in added(ms, "text")]
    assert texts == ["id 7", "id 9"]
    arrows = added(ms, "arrow")
    assert len(arrows) == 1                                   # the standing person has none
    (x0, y0, _), (x1, y1, _) = arrows[0].points
    assert (x0, y0) == (1.0, 2.0) and (x1, y1) == pytest.approx((2.0, 2.0))   # 0.5 m/s for 2 s
    assert len({m.id for m in ms[1:]}) == len(ms) - 1          # ids unique within the namespace
    assert all(m.frame == "world" for m in ms)


def test_path_and_chunks_in_the_world_with_a_pose_else_in_the_robot_frame():
    path = np.array([[0.0, 0.0, 1, 0], [1.0, 0.0, 1, 0], [2.0, 0.5, 1, 0]])
    pose = np.array([3.0, -1.0, math.pi / 2])
    world = path_markers(path.ravel().tolist(), pose)
    (line,) = added(world, "line_strip")
    assert line.frame == "world"
    np.testing.assert_allclose(np.array(line.points)[:, :2], robot_to_world(path[:, :2], pose), atol=1e-12)
    (robot,) = added(path_markers(path, None), "line_strip")
    assert robot.frame == "base_link" and robot.points[2][:2] == (2.0, 0.5)
    ex = chunk_markers([1.0, 1.0], [0.0, 0.0], 0.5, pose)
    end = ex[-1].points[-1]
    assert ex[-1].frame == "world" and end[:2] == pytest.approx((3.0, 0.0))     # 1 m along +y from (3, -1)


def test_candidates_opacity_follows_probability_and_the_executed_mode_is_wider():
    k, h = 3, 4
    v = np.tile([[0.5], [1.0], [0.2]], (1, h))
    w = np.tile([[0.0], [0.5], [-0.5]], (1, h))
    ms = candidate_markers(v.ravel(), w.ravel(), [0.2, 0.7, 0.1], selected=1, dt=0.25)
    lines = added(ms, "line_strip")
    assert len(lines) == k and all(len(m.points) == h + 1 for m in lines)
    alphas = [m.color[3] for m in lines]
    assert alphas[1] == 1.0 and alphas[0] > alphas[2]
    assert lines[1].scale[0] > lines[0].scale[0]
    assert [m.text for m in added(ms, "text")] == ["0.20", "0.70 *", "0.10"]
    np.testing.assert_allclose(lines[1].points[-1][:2], rollout((0, 0, 0), v[1], w[1], 0.25)[-1, :2])
    assert candidate_markers([], [], [], 0, 0.25)[0].action == "delete_all"


# ---------------------------------------------------------------- the node over DDS
def test_markers_node_draws_what_the_stack_publishes(tmp_path):
    pytest.importorskip("rclpy")
    from ros_harness import NodeProcess, Probe, ROOT, unique_domain

    from builtin_interfaces.msg import Time
    from nav_msgs.msg import Odometry
    from ratatouille_msgs.msg import ActionChunk, PolicyState, TrackedHuman, TrackedHumanArray
    from visualization_msgs.msg import Marker, MarkerArray

    from ratatouille_nodes.common import RELIABLE_QOS, SENSOR_QOS

    domain = unique_domain()
    node = NodeProcess("markers", domain, tmp_path, params_file=ROOT / "params/markers.yaml")
    probe = Probe(domain)
    try:
        got = {t: probe.listen(MarkerArray, f"/ratatouille/markers/{t}", RELIABLE_QOS)
               for t in ("tracks", "path", "chunk", "candidates")}
        n = probe.node
        odom_pub = n.create_publisher(Odometry, "/vtr/odometry", SENSOR_QOS)
        tracks_pub = n.create_publisher(TrackedHumanArray, "/ratatouille/tracks", RELIABLE_QOS)
        state_pub = n.create_publisher(PolicyState, "/ratatouille/state", RELIABLE_QOS)
        chunk_pub = n.create_publisher(ActionChunk, "/ratatouille/policy/action_chunk", RELIABLE_QOS)
        cand_pub = n.create_publisher(ActionChunk, "/ratatouille/policy/candidates", RELIABLE_QOS)
        pubs = (odom_pub, tracks_pub, state_pub, chunk_pub, cand_pub)
        assert probe.spin_until(lambda: all(p.get_subscription_count() for p in pubs) or not node.alive(),
                                60.0), node.log()
        probe.spin_for(0.5)
        stamp = Time(sec=100, nanosec=0)
        odom = Odometry()
        odom.header.stamp, odom.header.frame_id = stamp, "world"
        odom.pose.pose.position.x, odom.pose.pose.position.y = 2.0, 1.0
        odom.pose.pose.orientation.w = 1.0
        tracks = TrackedHumanArray()
        tracks.header.stamp, tracks.header.frame_id = stamp, "world"
        h = TrackedHuman(id=4, age=1.0)
        h.position.x, h.position.y, h.velocity.x = 5.0, 1.0, -1.0
        tracks.humans = [h]
        state = PolicyState()
        state.header.stamp, state.header.frame_id = stamp, "base_link"
        state.path = [0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0]
        chunk = ActionChunk(dt=0.25, v=[1.0] * 4, omega=[0.0] * 4, probabilities=[1.0], selected=0)
        chunk.header.stamp = stamp
        cand = ActionChunk(dt=0.25, v=[1.0] * 4 + [0.5] * 4, omega=[0.0] * 8, probabilities=[0.6, 0.4], selected=0)
        cand.header.stamp = stamp

        def send():
            odom_pub.publish(odom)
            probe.spin_for(0.1)
            for pub, msg in ((tracks_pub, tracks), (state_pub, state), (chunk_pub, chunk), (cand_pub, cand)):
                pub.publish(msg)
            probe.spin_for(0.5)

        for _ in range(10):
            if all(got.values()):
                break
            send()
        assert all(got.values()), ({k: len(v) for k, v in got.items()}, node.log())
        def of(topic, kind):
            return [m for m in got[topic][-1].markers if m.action == Marker.ADD and m.type == kind]

        assert got["tracks"][-1].markers[0].action == Marker.DELETEALL
        assert [m.text for m in of("tracks", Marker.TEXT_VIEW_FACING)] == ["id 4"]
        (arrow,) = of("tracks", Marker.ARROW)
        assert (arrow.points[1].x, arrow.points[1].y) == pytest.approx((4.0, 1.0))
        (path,) = of("path", Marker.LINE_STRIP)
        assert path.header.frame_id == "world" and (path.points[1].x, path.points[1].y) == pytest.approx((3.0, 1.0))
        (ex,) = of("chunk", Marker.LINE_STRIP)
        assert len(ex.points) == 5 and (ex.points[-1].x, ex.points[-1].y) == pytest.approx((3.0, 1.0))
        lines = of("candidates", Marker.LINE_STRIP)
        assert len(lines) == 2 and lines[1].points[-1].x == pytest.approx(2.5)
        assert lines[0].color.a > lines[1].color.a
    finally:
        probe.close()
        code = node.stop()
    assert code == 0, node.log()
    assert "[markers]: markers on" in node.log()


def test_foxglove_layout_shows_the_markers_the_images_and_the_mux_status():
    import json
    from pathlib import Path

    from ratatouille.core import topics

    layout = json.loads((Path(__file__).resolve().parents[1] / "params" / "foxglove_layout.json").read_text())
    panels = layout["configById"]

    def leaves(node):
        return [node] if isinstance(node, str) else leaves(node["first"]) + leaves(node["second"])

    assert sorted(leaves(layout["layout"])) == sorted(panels)          # every panel placed, nothing dangling
    three_d = next(v for k, v in panels.items() if k.startswith("3D!"))
    shown = {t for t, cfg in three_d["topics"].items() if cfg.get("visible")}
    assert {topics.MARKERS_TRACKS, topics.MARKERS_PATH, topics.MARKERS_CHUNK, topics.MARKERS_CANDIDATES} <= shown
    images = {v["imageMode"]["imageTopic"] for k, v in panels.items() if k.startswith("Image!")}
    assert images == {topics.REFLEC_IMAGE, topics.RANGE_IMAGE}
    text = json.dumps(panels)
    assert f"{topics.MUX_STATUS}.active_source" in text and f"{topics.MUX_STATUS}.estop" in text
