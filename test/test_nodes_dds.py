"""state and policy nodes as real processes over DDS (LOCALHOST, unique domains).

Three set-ups start together (start-up dominates the runtime):

* ``state``: the state node from params/state.yaml, fed by a probe in lock step with its own
  ticks: after each published state the probe sends the next input set (tracks, command, pose),
  well before the next tick, so every tick samples a known input set. The published states
  must equal ``build_state`` on those inputs exactly.
* ``policy``: the policy node with a freshly initialised checkpoint; its command must be the
  model's first action for a fresh state, and zero when states stop, are stale or malformed.
* ``bad``: the policy node with a checkpoint whose weights have the wrong shape: it stays up,
  publishes only zeros and logs the reason.
"""

from __future__ import annotations

import time

import numpy as np
import pytest
import torch

from ros_harness import NodeProcess, Probe, ROOT, unique_domain

from geometry_msgs.msg import PoseStamped, TwistStamped  # noqa: E402
from nav_msgs.msg import Odometry, Path as PathMsg  # noqa: E402

from ratatouille_msgs.msg import (ActionChunk, PolicyState as PolicyStateMsg, ShieldStatus, TrackedHuman,  # noqa: E402
                              TrackedHumanArray)
from ratatouille.core.paths import straight_path  # noqa: E402
from ratatouille.policy import PolicyConfig, RatatouillePolicy, load_policy, save_policy  # noqa: E402
from ratatouille.policy.checkpoint import policy_payload  # noqa: E402
from ratatouille.core.shield import SafetyShield, ShieldConfig  # noqa: E402
from ratatouille.core.state import StateConfig, build_state, collate_states  # noqa: E402
from ratatouille.core.geometry import set_yaw  # noqa: E402
from ratatouille.core.messages import (policy_state_from_msg, policy_state_to_msg, polyline_of_path,  # noqa: E402
                                       pose_of_odometry, split_seconds, stamp_seconds)
from ratatouille_nodes.common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS  # noqa: E402

START_TIMEOUT = 120.0  # a deadline, not a pass condition: processes start together on a busy 2-core machine


@pytest.fixture(scope="module")
def setups(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("nodes_dds")
    good, bad = tmp / "policy.pt", tmp / "wrong_shape.pt"
    policy = RatatouillePolicy(PolicyConfig(), torch.Generator().manual_seed(0))
    save_policy(good, policy)
    payload = policy_payload(policy)
    name = next(iter(payload["state_dict"]))
    payload["state_dict"][name] = torch.zeros(3, 7)
    torch.save(payload, bad)
    # Loads (every shape fits) but answers NaN: the last layer's bias is NaN.
    nan = tmp / "nan_output.pt"
    broken = RatatouillePolicy(PolicyConfig(), torch.Generator().manual_seed(0))
    with torch.no_grad():
        broken.head.net[-1].bias.fill_(float("nan"))
    save_policy(nan, broken)
    procs, probes = {}, {}
    try:
        for key in ("state", "policy", "bad", "nan"):
            (tmp / key).mkdir()
        ds, dp, db, dn = unique_domain(), unique_domain(), unique_domain(), unique_domain()
        procs["state"] = NodeProcess("state", ds, tmp / "state", params_file=ROOT / "params/state.yaml")
        procs["policy"] = NodeProcess("policy", dp, tmp / "policy", params_file=ROOT / "params/policy.yaml",
                                      params={"checkpoint": str(good)})
        procs["bad"] = NodeProcess("policy", db, tmp / "bad", params_file=ROOT / "params/policy.yaml",
                                   params={"checkpoint": str(bad)})
        procs["nan"] = NodeProcess("policy", dn, tmp / "nan", params_file=ROOT / "params/policy.yaml",
                                   params={"checkpoint": str(nan)})
        for key, domain in (("state", ds), ("policy", dp), ("bad", db), ("nan", dn)):
            probes[key] = Probe(domain, name=f"probe_{key}")
        yield {"procs": procs, "probes": probes, "good": good, "bad_tensor": name}
    finally:
        for p in probes.values():
            p.close()
        for p in procs.values():
            p.stop()


def _wait_matched(probe: Probe, pubs, proc: NodeProcess) -> None:
    ok = probe.spin_until(lambda: all(p.get_subscription_count() > 0 for p in pubs) or not proc.alive(),
                          START_TIMEOUT)
    assert ok and proc.alive(), proc.log()[-3000:]


# ---------------------------------------------------------------------------- state node
def _inputs(k: int, probe: Probe):
    """Input set k: odometry, tracks {id: xy}, command (v, omega)."""
    t = 0.25 * k
    odom = Odometry()
    odom.header.stamp = probe.node.get_clock().now().to_msg()
    odom.header.frame_id, odom.child_frame_id = "world", "base_link"
    odom.pose.pose.position.x, odom.pose.pose.position.y = 0.3 + 0.8 * t, 0.1 * np.sin(t)
    set_yaw(odom.pose.pose.orientation, 0.05 * t - 0.02)
    tracks = {3: (4.0 - 0.6 * t, 0.5), 8: (2.0 + 0.2 * t, -1.5 + 0.1 * t)}
    if 4 <= k < 6:
        del tracks[8]                     # id 8 vanishes for two ticks: its history ends
    if k >= 2:
        tracks[11] = (6.0, 1.0 - 0.05 * k)
    cmd = (0.4 + 0.03 * k, 0.3 * np.cos(k))
    return odom, tracks, cmd


def test_state_node_state_equals_the_core_library(setups):
    proc, probe = setups["procs"]["state"], setups["probes"]["state"]
    n = probe.node
    path_pub = n.create_publisher(PathMsg, "/vtr/loc_path", LATCHED_QOS)
    odom_pub = n.create_publisher(Odometry, "/vtr/odometry", SENSOR_QOS)
    tracks_pub = n.create_publisher(TrackedHumanArray, "/ratatouille/tracks", RELIABLE_QOS)
    cmd_pub = n.create_publisher(TwistStamped, "platform/cmd_vel", RELIABLE_QOS)
    states = probe.listen(PolicyStateMsg, "/ratatouille/state", RELIABLE_QOS)
    _wait_matched(probe, [path_pub, odom_pub, tracks_pub, cmd_pub], proc)

    path_msg = PathMsg()
    path_msg.header.frame_id = "world"
    for x, y in straight_path(12.0).points:
        ps = PoseStamped()
        ps.pose.position.x, ps.pose.position.y = float(x), float(y)
        path_msg.poses.append(ps)
    path_pub.publish(path_msg)

    def send(k):
        odom, tracks, cmd = _inputs(k, probe)
        arr = TrackedHumanArray()
        arr.header.stamp, arr.header.frame_id = probe.node.get_clock().now().to_msg(), "world"
        for tid, (x, y) in tracks.items():
            h = TrackedHuman()
            h.id, h.position.x, h.position.y = tid, float(x), float(y)
            arr.humans.append(h)
        tw = TwistStamped()
        tw.header.stamp, tw.header.frame_id = probe.node.get_clock().now().to_msg(), "base_link"
        tw.twist.linear.x, tw.twist.angular.z = float(cmd[0]), float(cmd[1])
        tracks_pub.publish(arr)
        cmd_pub.publish(tw)
        probe.spin_for(0.01)
        odom_pub.publish(odom)            # the pose last: no sample is taken before it arrives
        return pose_of_odometry(odom), tracks, np.array(cmd)

    # No pose yet: nothing is published, whatever else arrives.
    probe.spin_for(0.6)
    assert states == [] and proc.alive()

    # Set 0 again and again until the first state comes back (a first message can be lost
    # while discovery settles); each repeat the node sampled shows up in the state's lengths.
    ticks = 12
    sent = [send(0)]
    end = time.monotonic() + START_TIMEOUT
    while not probe.spin_until(lambda: len(states) > 0, 0.1):
        assert time.monotonic() < end and proc.alive(), proc.log()[-3000:]
        send(0)
    received = [states[0]]
    sent.append(send(1))
    while len(received) < ticks:
        assert probe.spin_until(lambda: len(states) > len(received), 5.0), proc.log()[-3000:]
        received.append(states[len(received)])
        if len(sent) < ticks:
            sent.append(send(len(sent)))   # well before the next tick (0.25 s away)

    # Which input set each tick sampled is read off the state's executed commands (unique per
    # set and copied verbatim), so a tick delayed on a busy machine (sampling a set twice) is
    # accounted for instead of making the test flaky; the rest must then match exactly.
    path = polyline_of_path(path_msg)
    cfg = StateConfig()
    sent_cmds = np.array([c for _, _, c in sent], dtype=np.float32)
    checked = 0
    for k, msg in enumerate(received):
        got = policy_state_from_msg(msg)
        assert msg.header.frame_id == "base_link"
        rows = got.command_history[: got.command_len]
        idx = [int(np.flatnonzero(np.all(sent_cmds == r, axis=1))[0]) for r in rows]
        assert idx == sorted(idx) and idx[-1] <= k + 1, idx
        if got.robot_len != got.command_len:
            continue                       # the first command and pose arrived on different ticks
        hist: dict = {}
        for j in idx:                      # tracks missing at a tick end
            hist = {tid: hist.get(tid, []) + [np.array(xy)] for tid, xy in sent[j][1].items()}
        want, _ = build_state(np.array([sent[j][0] for j in idx]), [np.array(hist[t]) for t in sorted(hist)],
                              path, np.array([sent[j][2] for j in idx]), cfg)
        assert got.equals(want, atol=0.0), f"state {k} (sets {idx}) differs from build_state"
        checked += 1
    assert checked >= ticks - 2
    # The history advanced through the sets (a tick delayed on a loaded machine may sample a set
    # twice, which the check above accounts for; a node that never resampled would give one set).
    assert got.robot_len == 10 and len(set(idx)) >= 3
    assert list(got.human_len)[0] == 10 and got.num_humans == 3

    # Inputs stop: the node goes quiet and says why.
    count = len(states)
    probe.spin_for(1.2)
    assert len(states) <= count + 2 and proc.alive()
    assert "no state published: robot pose is stale" in proc.log()


def test_state_node_never_publishes_a_non_finite_state(setups):
    """Poses, path points and tracks near float32 overflow (once 18 states with inf / NaN): the
    node publishes no state for them, logs why, lives, and publishes finite states again after."""
    proc, probe = setups["procs"]["state"], setups["probes"]["state"]
    n = probe.node
    path_pub = n.create_publisher(PathMsg, "/vtr/loc_path", LATCHED_QOS)
    odom_pub = n.create_publisher(Odometry, "/vtr/odometry", SENSOR_QOS)
    tracks_pub = n.create_publisher(TrackedHumanArray, "/ratatouille/tracks", RELIABLE_QOS)
    states = probe.listen(PolicyStateMsg, "/ratatouille/state", RELIABLE_QOS)
    _wait_matched(probe, [path_pub, odom_pub, tracks_pub], proc)
    huge = 0.9 * float(np.finfo(np.float32).max)

    def path_msg(scale):
        msg = PathMsg()
        msg.header.frame_id = "world"
        for x, y in straight_path(12.0).points:
            ps = PoseStamped()
            ps.pose.position.x, ps.pose.position.y = float(x) * scale, float(y)
            msg.poses.append(ps)
        return msg

    def send(x, human_x):
        arr = TrackedHumanArray()
        arr.header.stamp, arr.header.frame_id = n.get_clock().now().to_msg(), "world"
        h = TrackedHuman()
        h.id, h.position.x, h.position.y = 1, float(human_x), 0.5
        arr.humans.append(h)
        tracks_pub.publish(arr)
        odom = Odometry()
        odom.header.stamp, odom.header.frame_id = n.get_clock().now().to_msg(), "world"
        odom.pose.pose.position.x = float(x)
        set_yaw(odom.pose.pose.orientation, 0.0)
        odom_pub.publish(odom)
        probe.spin_for(0.1)

    path_pub.publish(path_msg(1.0))
    for x, human_x in [(huge, 2.0), (-huge, huge), (0.5, huge), (0.5, -huge)] * 4:
        send(x, human_x)
    path_pub.publish(path_msg(huge / 12.0))          # path points near overflow
    for _ in range(8):
        send(0.5, 2.0)
    bad = len(states)
    path_pub.publish(path_msg(1.0))
    for _ in range(30):
        send(0.5, 2.0)
        if len(states) > bad + 2:
            break
    assert proc.alive(), proc.log()[-3000:]
    assert "state refused" in proc.log(), proc.log()[-3000:]
    non_finite = [m for m in states if not all(np.all(np.isfinite(np.asarray(a, dtype=np.float64)))
                                               for a in (m.path, m.robot_history, m.command_history, m.humans))]
    assert non_finite == []
    assert len(states) > bad, "no state after the inputs became sane again"


def test_state_node_predicts_each_track_to_its_tick(setups):
    """Tracks estimated 0.15 s before they are sent, with their velocities: every state holds the
    walker where it is at the state's stamp (the robot stands at the origin, so the robot frame is
    the world frame), the older history samples where they were observed; a track with a NaN
    velocity is used as estimated and logged, and the node lives."""
    proc, probe = setups["procs"]["state"], setups["probes"]["state"]
    n = probe.node
    path_pub = n.create_publisher(PathMsg, "/vtr/loc_path", LATCHED_QOS)
    odom_pub = n.create_publisher(Odometry, "/vtr/odometry", SENSOR_QOS)
    tracks_pub = n.create_publisher(TrackedHumanArray, "/ratatouille/tracks", RELIABLE_QOS)
    states = probe.listen(PolicyStateMsg, "/ratatouille/state", RELIABLE_QOS)
    _wait_matched(probe, [path_pub, odom_pub, tracks_pub], proc)
    path_msg = PathMsg()
    path_msg.header.frame_id = "world"
    for x, y in straight_path(12.0).points:
        ps = PoseStamped()
        ps.pose.position.x, ps.pose.position.y = float(x), float(y)
        path_msg.poses.append(ps)
    path_pub.publish(path_msg)
    t0 = n.get_clock().now().nanoseconds * 1e-9
    v = np.array([0.9, -0.4])

    def walker(t):
        return np.array([3.0, 1.5]) + v * (t - t0)

    def send():
        now = n.get_clock().now().nanoseconds * 1e-9
        arr = TrackedHumanArray()
        arr.header.frame_id = "world"
        arr.header.stamp.sec, arr.header.stamp.nanosec = split_seconds(now - 0.15)
        stamp = stamp_seconds(arr.header.stamp)
        for tid, xy, vel in ((21, walker(stamp), v), (22, np.array([5.0, -2.0]), (float("nan"), 0.0))):
            h = TrackedHuman()
            h.id, (h.position.x, h.position.y) = tid, (float(xy[0]), float(xy[1]))
            h.velocity.x, h.velocity.y = float(vel[0]), float(vel[1])
            arr.humans.append(h)
        tracks_pub.publish(arr)
        odom = Odometry()
        odom.header.stamp, odom.header.frame_id = n.get_clock().now().to_msg(), "world"
        set_yaw(odom.pose.pose.orientation, 0.0)
        odom_pub.publish(odom)

    first = len(states)
    end = time.monotonic() + 30.0
    while len({m.header.stamp.nanosec for m in states[first:]}) < 14 and time.monotonic() < end and proc.alive():
        send()
        probe.spin_for(0.05)
    assert proc.alive(), proc.log()[-3000:]
    # One entry per state (the probe's earlier subscriptions to the topic append to the same list).
    unique = {(m.header.stamp.sec, m.header.stamp.nanosec): m for m in states[first:]}
    got = [(stamp_seconds(m.header.stamp), policy_state_from_msg(m)) for _, m in sorted(unique.items())]
    full = 0
    for k, (s, st) in enumerate(got):
        if k < 2 or st.num_humans != 2:      # the first ticks may precede this test's first pose
            continue
        walk = int(np.argmax([np.linalg.norm(st.humans[i, st.human_len[i] - 1] - [5.0, -2.0]) for i in range(2)]))
        other = 1 - walk
        n_w = int(st.human_len[walk])
        np.testing.assert_allclose(st.humans[walk, n_w - 1], walker(s), atol=1e-4)
        np.testing.assert_allclose(st.humans[other, : st.human_len[other]], [[5.0, -2.0]] * int(st.human_len[other]),
                                   atol=1e-5)
        # The earlier samples stay where they were observed: on the walker's line, at the stamp of
        # a tracks message sent before that earlier tick (estimated 0.15 s before it was sent, so
        # 0.15 s or more behind the tick), never moved to the tick.
        stamps = [g[0] for g in got[max(0, k - n_w + 1): k + 1]]
        if len(stamps) == n_w and np.all(np.diff(stamps) < 0.3):
            for j, tick in enumerate(stamps[:-1]):
                x, y = st.humans[walk, j]
                seen_at = t0 + (x - 3.0) / v[0]                 # when the walker was there
                np.testing.assert_allclose(y, walker(seen_at)[1], atol=1e-4)
                assert 0.149 <= tick - seen_at <= 0.45, (tick - seen_at, j, k)
            full += 1
    assert full >= 5
    assert "have a non-finite velocity: not predicted" in proc.log()


# ---------------------------------------------------------------------------- policy node
def _state_msg(probe: Probe, seed: int, age: float = 0.0, human_x: float = 6.0,
               human_y: float | None = None) -> tuple[PolicyStateMsg, object]:
    """A state with one person walking at the robot, now ``human_x - 1.5`` m ahead of it."""
    rng = np.random.default_rng(seed)
    poses = np.column_stack([np.linspace(0, 1.5, 6), rng.normal(0, 0.05, 6), rng.normal(0, 0.05, 6)])
    lateral = rng.uniform(-1, 1) if human_y is None else human_y
    tracks = [np.column_stack([np.linspace(human_x + 1, human_x, 4), np.full(4, lateral)])]
    state, _ = build_state(poses, tracks, straight_path(10.0), rng.uniform([0, -1], [1, 1], (5, 2)))
    msg = PolicyStateMsg()
    stamp = probe.node.get_clock().now().nanoseconds * 1e-9 - age
    msg.header.stamp.sec, msg.header.stamp.nanosec = int(stamp), int((stamp % 1.0) * 1e9)
    msg.header.frame_id = "base_link"
    policy_state_to_msg(state, msg)
    return msg, state


def _shielded(policy, state):
    """The core library's decision for ``state``: the model's modes through the safety shield."""
    with torch.no_grad():
        out = policy(collate_states([state]))
    return SafetyShield(ShieldConfig(), policy.config.state.dt).decide(
        out.probs[0].numpy().astype(np.float64), out.chunks[0].numpy().astype(np.float64), state)


def test_policy_node_drives_on_fresh_states_and_stops_when_they_stop(setups):
    proc, probe = setups["procs"]["policy"], setups["probes"]["policy"]
    pub = probe.node.create_publisher(PolicyStateMsg, "/ratatouille/state", RELIABLE_QOS)
    cmds = probe.listen(TwistStamped, "/ratatouille/policy/cmd_vel", RELIABLE_QOS)
    chunks = probe.listen(ActionChunk, "/ratatouille/policy/action_chunk", RELIABLE_QOS)
    candidates = probe.listen(ActionChunk, "/ratatouille/policy/candidates", RELIABLE_QOS)
    _wait_matched(probe, [pub], proc)
    policy = load_policy(setups["good"])

    # Before any state: zeros from the watchdog.
    assert probe.spin_until(lambda: len(cmds) >= 3, 10.0), proc.log()[-3000:]
    assert all(c.twist.linear.x == 0.0 and c.twist.angular.z == 0.0 for c in cmds)

    # Fresh states at 4 Hz: commands are the model's first action (receding horizon).
    for k in range(6):
        msg, state = _state_msg(probe, k)
        end = time.monotonic() + (START_TIMEOUT if k == 0 else 5.0)
        stamps = []                       # the same state, re-stamped if a first message is lost
        while True:
            pub.publish(msg)
            stamps.append(msg.header.stamp)
            if probe.spin_until(lambda: any(c.header.stamp in stamps for c in chunks), 0.4):
                break
            assert time.monotonic() < end and proc.alive(), proc.log()[-3000:]
            msg, state = _state_msg(probe, k)
        want = policy.predict_action_chunk(state)
        # The person is far: the shield keeps the most probable mode, the plain policy's chunk.
        assert _shielded(policy, state).action == "kept"
        ch = [c for c in chunks if c.header.stamp in stamps][-1]
        np.testing.assert_allclose(np.column_stack([ch.v, ch.omega]), want, atol=1e-5)
        assert abs(sum(ch.probabilities) - 1.0) < 1e-4 and len(ch.probabilities) == 27
        assert ch.selected == int(np.argmax(ch.probabilities))
        # every mode (what the markers node draws): K x H, the executed one among them
        probe.spin_until(lambda: any(c.header.stamp == ch.header.stamp for c in candidates), 2.0)
        cand = [c for c in candidates if c.header.stamp == ch.header.stamp][-1]
        k_modes, h = len(cand.probabilities), len(ch.v)
        assert k_modes == 27 and len(cand.v) == len(cand.omega) == k_modes * h and cand.selected == ch.selected
        modes = np.stack([np.reshape(cand.v, (k_modes, h)), np.reshape(cand.omega, (k_modes, h))], -1)
        np.testing.assert_allclose(modes[cand.selected], want, atol=1e-5)
        probe.spin_for(0.02)
        driving = [c for c in cmds if c.twist.linear.x != 0.0]
        assert driving, "no non-zero command for a fresh state"
        np.testing.assert_allclose([driving[-1].twist.linear.x, driving[-1].twist.angular.z], want[0], atol=1e-5)
        probe.spin_for(0.2)

    # States stop: the robot is stopped, judged on the node's own stamps (its clock), not on when
    # the probe heard it: no zero command before the last state is state_timeout old, and every
    # command after that is zero.
    last_state = stamp_seconds(msg.header.stamp)
    assert probe.spin_until(lambda: cmds[-1].twist.linear.x == 0.0 and cmds[-1].twist.angular.z == 0.0, 30.0)
    n = len(cmds)
    assert probe.spin_until(lambda: len(cmds) >= n + 3, 30.0)                  # and stays stopped
    after = [c for c in cmds if stamp_seconds(c.header.stamp) > last_state]
    zero = [stamp_seconds(c.header.stamp) - last_state for c in after
            if c.twist.linear.x == 0.0 and c.twist.angular.z == 0.0]
    moving = [stamp_seconds(c.header.stamp) - last_state for c in after if c.twist.linear.x != 0.0]
    assert zero and min(zero) >= 0.5 - 1e-3, zero[:3]           # not before the 0.5 s timeout
    assert not moving or max(moving) < min(zero), (moving[-3:], zero[:3])   # never moving again

    # A stale state (1 s old by its stamp), a NaN one and an inconsistent one: zero, never motion.
    stale, _ = _state_msg(probe, 10, age=1.0)
    nan, _ = _state_msg(probe, 11)
    nan.path[3] = float("nan")
    sizes, _ = _state_msg(probe, 12)
    sizes.human_len = [4, 4]              # sizes inconsistent with the humans array
    for msg in (stale, nan, sizes):
        n = len(cmds)
        pub.publish(msg)
        probe.spin_for(0.3)
        assert len(cmds) > n and all(c.twist.linear.x == 0.0 and c.twist.angular.z == 0.0 for c in cmds[n:])
    assert proc.alive()
    log = proc.log()
    assert "state is stale" in log and "malformed state" in log and "stopping the robot" in log


def test_policy_node_shield_acts_on_a_person_walking_into_the_robot(setups):
    """A person 0.7 m ahead walking at the robot: the node does what the core shield decides, says so."""
    proc, probe = setups["procs"]["policy"], setups["probes"]["policy"]
    pub = probe.node.create_publisher(PolicyStateMsg, "/ratatouille/state", RELIABLE_QOS)
    chunks = probe.listen(ActionChunk, "/ratatouille/policy/action_chunk", RELIABLE_QOS)
    shield = probe.listen(ShieldStatus, "/ratatouille/policy/shield", RELIABLE_QOS)
    _wait_matched(probe, [pub], proc)
    policy = load_policy(setups["good"])
    seen = 0
    for k in range(3):
        msg, state = _state_msg(probe, 20 + k, human_x=2.2, human_y=0.0)
        want = _shielded(policy, state)
        assert want.intervened                      # the test's premise: the shield has to act
        end = time.monotonic() + START_TIMEOUT
        while not any(s.header.stamp == msg.header.stamp for s in shield):
            pub.publish(msg)
            probe.spin_until(lambda: any(s.header.stamp == msg.header.stamp for s in shield), 0.4)
            assert time.monotonic() < end and proc.alive(), proc.log()[-3000:]
            if not any(s.header.stamp == msg.header.stamp for s in shield):
                msg, state = _state_msg(probe, 20 + k, human_x=2.2, human_y=0.0)
                want = _shielded(policy, state)
        probe.spin_until(lambda: any(c.header.stamp == msg.header.stamp for c in chunks), 2.0)
        s = [s for s in shield if s.header.stamp == msg.header.stamp][-1]
        assert s.enabled and s.intervened and s.action == want.action and s.mode == want.mode
        assert s.rank == want.rank and abs(s.clearance - want.clearance) < 1e-4
        ch = [c for c in chunks if c.header.stamp == msg.header.stamp][-1]
        np.testing.assert_allclose(np.column_stack([ch.v, ch.omega]), want.chunk, atol=1e-5)
        seen += 1
    assert seen == 3 and "shield " in proc.log()


def _feed_states_expect_zeros(setups, key: str, commands: int):
    """Four fresh states to the policy node ``key``; it stays up, publishes at least ``commands``
    zero commands and no chunk. Returns the node process."""
    proc, probe = setups["procs"][key], setups["probes"][key]
    pub = probe.node.create_publisher(PolicyStateMsg, "/ratatouille/state", RELIABLE_QOS)
    cmds = probe.listen(TwistStamped, "/ratatouille/policy/cmd_vel", RELIABLE_QOS)
    chunks = probe.listen(ActionChunk, "/ratatouille/policy/action_chunk", RELIABLE_QOS)
    _wait_matched(probe, [pub], proc)
    for k in range(4):
        pub.publish(_state_msg(probe, k)[0])
        probe.spin_for(0.25)
    assert probe.spin_until(lambda: len(cmds) >= commands, 5.0)
    assert all(c.twist.linear.x == 0.0 and c.twist.angular.z == 0.0 for c in cmds)
    assert chunks == [] and proc.alive()
    return proc, probe


def test_policy_node_with_a_wrong_shape_checkpoint_stays_up_and_publishes_zeros(setups):
    proc, _ = _feed_states_expect_zeros(setups, "bad", commands=5)
    log = proc.log()
    assert "policy not loaded, publishing only zero commands" in log
    assert setups["bad_tensor"] in log and "has shape (3, 7)" in log


def test_policy_node_stops_on_a_model_output_with_nan(setups):
    proc, probe = _feed_states_expect_zeros(setups, "nan", commands=4)
    assert probe.spin_until(lambda: "model output contains NaN or inf" in proc.log(), 5.0), proc.log()[-2000:]
