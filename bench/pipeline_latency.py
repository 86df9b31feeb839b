"""Pipeline latency: from a detection message's stamp to the command it causes.

Starts tracker, state, policy, override_mux and fake_jackal as separate processes
(wall clock, loopback DDS, a private domain). A probe node plays the sensors:
person detections at 10 Hz (stamped at publication), the localised pose at 20 Hz
and the taught path. It records every message's stamp and arrival, then traces
causality backwards for every command the policy issues:

    mux output <- policy command <- state (stamp) <- latest tracks before it
               <- latest detection frame the tracker had before those tracks

and reports, over the run, p50/p99 of

* ``end_to_end``: detection stamp -> the mux's output carrying the policy command
  (what the robot receives); includes waiting for the tracker (10 Hz), state
  (4 Hz) and mux (20 Hz) ticks, which the fixed-rate design bounds by design;
* ``processing``: state stamp -> policy command arrival (network + inference);
* ``state_tick_to_output``: state stamp -> the mux output carrying its command (everything
  after the fixed-rate sampling wait);
* per stage: detection -> tracks, tracks -> state, state -> policy command,
  policy command -> mux output.

Goal (issue 4): end-to-end p99 <= 30 ms. The last line is a JSON summary.

    python bench/pipeline_latency.py [--quick] [--checkpoint models/ratatouille_cpu.pt]
"""

from __future__ import annotations

import argparse
import bisect
import json
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "test"))
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"

from ros_harness import NodeProcess, Probe, unique_domain  # noqa: E402

from ratatouille.core.messages import header_seconds  # noqa: E402


def _stamp(msg) -> float:
    return header_seconds(msg)


def pct(xs) -> dict:
    a = 1e3 * np.asarray(xs)
    if len(a) == 0:
        return {"n": 0}
    return {"n": int(len(a)), "p50_ms": float(np.percentile(a, 50)), "p99_ms": float(np.percentile(a, 99))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="15 s instead of 60 s")
    parser.add_argument("--checkpoint", default=str(ROOT / "models" / "no_perturbation_cpu.pt"))
    parser.add_argument("--seconds", type=float)
    args = parser.parse_args()
    duration = args.seconds or (15.0 if args.quick else 60.0)

    from geometry_msgs.msg import PoseStamped, TwistStamped
    from nav_msgs.msg import Odometry, Path as PathMsg
    from ratatouille_msgs.msg import ActionChunk, PersonDetection, PersonDetectionArray, TrackedHumanArray
    from ratatouille.core.geometry import set_yaw
    from ratatouille_nodes.common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS

    domain = unique_domain()
    logs = Path(tempfile.mkdtemp(prefix="pipeline_latency_"))
    nodes = [NodeProcess("fake_jackal", domain, logs, params_file=ROOT / "params/fake_jackal.yaml"),
             NodeProcess("override_mux", domain, logs, params_file=ROOT / "params/override_mux.yaml"),
             NodeProcess("tracker", domain, logs, params_file=ROOT / "params/tracker.yaml"),
             NodeProcess("state", domain, logs, params_file=ROOT / "params/state.yaml"),
             NodeProcess("policy", domain, logs, params_file=ROOT / "params/policy.yaml",
                         params={"checkpoint": args.checkpoint})]
    probe = Probe(domain, "latency_probe")
    n = probe.node
    det_pub = n.create_publisher(PersonDetectionArray, "/ratatouille/detections", SENSOR_QOS)
    pose_pub = n.create_publisher(Odometry, "/vtr/odometry", RELIABLE_QOS)
    path_pub = n.create_publisher(PathMsg, "/vtr/loc_path", LATCHED_QOS)
    arrivals: dict[str, list] = {k: [] for k in ("tracks", "chunk", "policy", "mux")}

    def record(key):
        return lambda msg: arrivals[key].append((time.time(), msg))
    n.create_subscription(TrackedHumanArray, "/ratatouille/tracks", record("tracks"), RELIABLE_QOS)
    n.create_subscription(ActionChunk, "/ratatouille/policy/action_chunk", record("chunk"), RELIABLE_QOS)
    n.create_subscription(TwistStamped, "/ratatouille/policy/cmd_vel", record("policy"), RELIABLE_QOS)
    n.create_subscription(TwistStamped, "platform/cmd_vel", record("mux"), RELIABLE_QOS)

    path = PathMsg()
    path.header.frame_id = "world"
    for x in np.arange(0.0, 30.0, 0.2):
        ps = PoseStamped()
        ps.header.frame_id = "world"
        ps.pose.position.x = float(x)
        ps.pose.orientation.w = 1.0
        path.poses.append(ps)
    det_stamps: list[float] = []
    t_start = time.time()

    def publish_pose():
        msg = Odometry()
        msg.header.stamp = n.get_clock().now().to_msg()
        msg.header.frame_id, msg.child_frame_id = "world", "base_link"
        set_yaw(msg.pose.pose.orientation, 0.0)
        pose_pub.publish(msg)

    def publish_detections():
        msg = PersonDetectionArray()
        msg.header.stamp = n.get_clock().now().to_msg()
        msg.header.frame_id = "os_sensor"
        t = time.time() - t_start
        for k in range(5):  # five people walking across in front of the robot
            d = PersonDetection(score=0.9)
            d.position.x, d.position.y = 2.0 + 1.5 * k, float(np.sin(0.3 * t + k) * 3.0)
            msg.detections.append(d)
        det_stamps.append(_stamp(msg))
        det_pub.publish(msg)

    n.create_timer(0.05, publish_pose)
    n.create_timer(0.1, publish_detections)
    try:
        path.header.stamp = n.get_clock().now().to_msg()
        path_pub.publish(path)
        ok = probe.spin_until(lambda: len(arrivals["chunk"]) > 3, timeout=120.0)
        if not ok:
            raise SystemExit("the stack never produced an action chunk; logs in " + str(logs))
        for key in arrivals:
            arrivals[key].clear()
        probe.spin_for(duration)
    finally:
        probe.close()
        for node in nodes:
            node.stop()

    tracks = sorted(_stamp(m) for _, m in arrivals["tracks"])
    policy_msgs = sorted(((t, m.twist.linear.x, m.twist.angular.z) for t, m in arrivals["policy"]))
    policy = [t for t, _, _ in policy_msgs]
    mux = sorted(t for t, _ in arrivals["mux"])
    det_stamps.sort()
    e2e, tick_out, processing, stage_dt, stage_ts, stage_sp, stage_pm = [], [], [], [], [], [], []
    for t_arrive, chunk in arrivals["chunk"]:
        s = _stamp(chunk)                                    # the state's stamp
        i = bisect.bisect_right(tracks, s) - 1
        if i < 0:
            continue
        tr = tracks[i]
        j = bisect.bisect_right(det_stamps, tr) - 1
        if j < 0:
            continue
        d = det_stamps[j]
        # Its command: the one whose (v, omega) is the chunk's first action (receding
        # execution), among the commands that arrived within 100 ms of the chunk.
        v0, w0 = float(np.clip(chunk.v[0], 0.0, 1.0)), float(np.clip(chunk.omega[0], -1.0, 1.0))
        lo, hi = bisect.bisect_left(policy, t_arrive - 0.1), bisect.bisect_right(policy, t_arrive + 0.1)
        cands = [i for i in range(lo, hi)
                 if abs(policy_msgs[i][1] - v0) < 1e-5 and abs(policy_msgs[i][2] - w0) < 1e-5]
        if not cands:
            continue
        k = min(cands, key=lambda i: abs(policy[i] - t_arrive))
        pc = policy[k]
        m = bisect.bisect_left(mux, pc)                      # the next mux output carries it
        if m >= len(mux):
            continue
        out = mux[m]
        e2e.append(out - d)
        tick_out.append(out - s)
        processing.append(pc - s)
        stage_dt.append(tr - d)
        stage_ts.append(s - tr)
        stage_sp.append(pc - s)
        stage_pm.append(out - pc)
    summary = {"bench": "pipeline_latency", "quick": args.quick, "seconds": duration,
               "end_to_end": pct(e2e), "processing": pct(processing),
               "state_tick_to_output": pct(tick_out),
               "stages": {"detection_to_tracks": pct(stage_dt), "tracks_to_state": pct(stage_ts),
                          "state_to_policy_command": pct(stage_sp), "policy_command_to_mux_output": pct(stage_pm)},
               "goal_p99_le_30ms": bool(e2e) and float(np.percentile(1e3 * np.asarray(e2e), 99)) <= 30.0}
    print(f"{len(e2e)} traced commands of {len(arrivals['chunk'])} action chunks over {duration:.0f} s")
    for name, val in [("end to end", summary["end_to_end"]), ("processing", summary["processing"]),
                      ("state tick to output", summary["state_tick_to_output"]),
                      *summary["stages"].items()]:
        if val.get("n"):
            print(f"  {name:30s} p50 {val['p50_ms']:7.1f} ms   p99 {val['p99_ms']:7.1f} ms")
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
