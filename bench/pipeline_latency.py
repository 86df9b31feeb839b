"""Pipeline latency, and how current the humans in each state are, with and without prediction.

Starts tracker, state, policy, override_mux and fake_jackal as separate processes
(wall clock, loopback DDS, a private domain), twice: first with the state node's
``predict_tracks_to_tick`` off, then on (the default). A probe node plays the sensors:
the localised pose at 20 Hz (the robot stands at the world origin, heading 0, so its
frame is the world frame), the taught path, and person detections at 10 Hz, each frame
stamped at publication and holding the people where they are at that stamp, with ``--noise``
metres of Gaussian detection noise per axis (seeded; 1 mm by default: far below the lag, and
enough that no two tracks messages predict to the same positions, see below). The
five people are the ground truth: each stands still until the stack is warm, then walks
a straight lane at its own constant velocity (0.5-0.9 m/s, lanes 2 m apart). The probe
records every message's stamp and arrival.

Latency: causality is traced backwards for every command the policy issues:

    mux output <- policy command <- state (stamp) <- the tracks message it was built from
               <- the detection frame those tracks are stamped with

(the tracks message is identified by the state's humans: among the messages received up to
the tick, the one whose positions, moved to the state's stamp with their velocities when
prediction is on, are the state's, to float32 precision; with noise-free detections the
tracker's estimates are so exact that every recent message predicts to the same positions
within that precision, hence the default 1 mm of noise)

and reported, per run, as p50/p99 of

* ``end_to_end``: detection stamp -> the mux's output carrying the policy command
  (what the robot receives); includes waiting for the state (4 Hz) and mux (20 Hz) ticks;
* ``processing`` (= ``tick_to_command``): state stamp -> policy command arrival (network +
  inference);
* ``state_tick_to_output``: state stamp -> the mux output carrying its command;
* per stage: detection -> tracks (arrival), tracks -> state, state -> policy command,
  policy command -> mux output.

Humans: for every state published after the people have walked ``SETTLE_S`` (the Kalman
filter's velocity has caught up with the start), each human's current position (the last
valid row of its history) against the nearest person's ground truth at the state's stamp:

* ``error_m``: the distance, p50/p90/p99;
* ``position_age_ms``: how far back along that person's own lane the position lies
  ((truth - position) . v / |v|^2): the age of the position at the state's stamp as the
  ground truth measures it;
* ``tracks_age_ms``: the state's stamp minus the stamp of the tracks message it was built from
  (the tracker's estimate time, the detection frame's stamp): what prediction has to bridge.

Goals: end-to-end p99 <= 30 ms (issue 4); median position error with prediction at most half
of the error without (issue 16, ``goal_error_halved``). The top-level latency figures are the
default stack's (prediction on); ``prediction_off`` holds the other run's. The last line is a
JSON summary.

    python bench/pipeline_latency.py [--quick] [--noise 0.05] [--checkpoint models/ratatouille_cpu.pt]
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

from ratatouille.core.messages import header_seconds, policy_state_from_msg, split_seconds, stamp_seconds  # noqa: E402

#: The people (world frame = robot frame): where each is halfway through the measurement, and
#: its velocity. Lanes 2 m apart, all drifting 0.15 m/s in x, so no two people ever meet.
CENTRES = np.array([[2.0, 0.0], [4.0, 0.0], [6.0, 0.0], [8.0, 0.0], [10.0, 0.0]])
VELOCITIES = np.array([[0.15, 0.8], [0.15, -0.6], [0.15, 0.5], [0.15, -0.9], [0.15, 0.7]])
SETTLE_S = 3.0      # states of the people's first seconds of walking are not scored


class People:
    """Ground truth: standing until :meth:`start`, then constant velocity for ``duration`` s,
    centred on CENTRES halfway through."""

    def __init__(self, duration: float):
        self.duration = duration
        self.t_move: float | None = None

    def start(self, t: float) -> None:
        self.t_move = t

    def at(self, t: float) -> np.ndarray:
        walked = 0.0 if self.t_move is None else max(0.0, t - self.t_move)
        return CENTRES + VELOCITIES * (walked - self.duration / 2.0)


def _stamp(msg) -> float:
    return header_seconds(msg)


def pct(xs, scale: float = 1e3, unit: str = "ms", q=(50, 99)) -> dict:
    a = scale * np.asarray(xs, dtype=np.float64)
    if len(a) == 0:
        return {"n": 0}
    return {"n": int(len(a)), **{f"p{p}_{unit}": float(np.percentile(a, p)) for p in q}}


def run_stack(predict: bool, duration: float, checkpoint: str, noise: float = 0.0,
              callback_threads: int = 1) -> dict:
    """One run of the stack; returns what the probe recorded."""
    from geometry_msgs.msg import PoseStamped, TwistStamped
    from nav_msgs.msg import Odometry, Path as PathMsg
    from ratatouille_msgs.msg import (ActionChunk, PersonDetection, PersonDetectionArray, PolicyState,
                                      TrackedHumanArray)
    from ratatouille.core.geometry import set_yaw
    from ratatouille_nodes.common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS

    domain = unique_domain()
    logs = Path(tempfile.mkdtemp(prefix="pipeline_latency_"))
    nodes = [NodeProcess("fake_jackal", domain, logs, params_file=ROOT / "params/fake_jackal.yaml"),
             NodeProcess("override_mux", domain, logs, params_file=ROOT / "params/override_mux.yaml"),
             NodeProcess("tracker", domain, logs, params_file=ROOT / "params/tracker.yaml"),
             NodeProcess("state", domain, logs, params_file=ROOT / "params/state.yaml",
                         params={"predict_tracks_to_tick": predict}),
             NodeProcess("policy", domain, logs, params_file=ROOT / "params/policy.yaml",
                         params={"checkpoint": checkpoint, "callback_threads": callback_threads})]
    probe = Probe(domain, "latency_probe")
    n = probe.node
    det_pub = n.create_publisher(PersonDetectionArray, "/ratatouille/detections", SENSOR_QOS)
    pose_pub = n.create_publisher(Odometry, "/vtr/odometry", RELIABLE_QOS)
    path_pub = n.create_publisher(PathMsg, "/vtr/loc_path", LATCHED_QOS)
    arrivals: dict[str, list] = {k: [] for k in ("tracks", "chunk", "policy", "mux", "state")}

    def record(key):
        return lambda msg: arrivals[key].append((time.time(), msg))
    n.create_subscription(TrackedHumanArray, "/ratatouille/tracks", record("tracks"), RELIABLE_QOS)
    n.create_subscription(PolicyState, "/ratatouille/state", record("state"), RELIABLE_QOS)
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
    people = People(duration)
    det_stamps: list[float] = []
    rng = np.random.default_rng(0)

    def publish_pose():
        msg = Odometry()
        msg.header.stamp = n.get_clock().now().to_msg()
        msg.header.frame_id, msg.child_frame_id = "world", "base_link"
        set_yaw(msg.pose.pose.orientation, 0.0)
        pose_pub.publish(msg)

    def publish_detections():
        msg = PersonDetectionArray()
        msg.header.stamp.sec, msg.header.stamp.nanosec = split_seconds(time.time())
        msg.header.frame_id = "os_sensor"
        t = stamp_seconds(msg.header.stamp)
        seen = people.at(t) + (rng.normal(0.0, noise, CENTRES.shape) if noise > 0 else 0.0)
        for x, y in seen:                # sensor frame = world frame (robot at the origin)
            d = PersonDetection(score=0.9)
            d.position.x, d.position.y = float(x), float(y)
            msg.detections.append(d)
        det_stamps.append(t)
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
        people.start(time.time())
        probe.spin_for(duration)
    finally:
        probe.close()
        for node in nodes:
            node.stop()
    return {"arrivals": arrivals, "det_stamps": sorted(det_stamps), "people": people}


def _tracks(rec: dict) -> list:
    """Every tracks message: (arrival, stamp, ids, positions (N, 2), velocities (N, 2)), by arrival."""
    out = []
    for t, m in sorted(rec["arrivals"]["tracks"], key=lambda a: a[0]):
        pos = np.array([[h.position.x, h.position.y] for h in m.humans], dtype=np.float64).reshape(-1, 2)
        vel = np.array([[h.velocity.x, h.velocity.y] for h in m.humans], dtype=np.float64).reshape(-1, 2)
        out.append((t, _stamp(m), pos, vel))
    return out


def used_tracks(rec: dict, predict: bool, max_prediction_s: float = 0.5) -> dict:
    """``{round(state stamp, 6): index into _tracks(rec)}``: the tracks message each state was built
    from, found by its humans (the current positions of the state equal that message's, moved to
    the stamp when ``predict``); None where no candidate reproduces them within 1 mm."""
    tracks = _tracks(rec)
    arrivals = [t for t, *_ in tracks]
    out = {}
    for _, msg in rec["arrivals"]["state"]:
        s = _stamp(msg)
        st = policy_state_from_msg(msg)
        cur = np.array([st.humans[h, int(st.human_len[h]) - 1] for h in range(st.num_humans)
                        if st.human_len[h] > 0], dtype=np.float64).reshape(-1, 2)
        # Candidates: received up to the tick (the probe hears a message within milliseconds of
        # the state node), taken before it.
        lo, hi = bisect.bisect_left(arrivals, s - 0.6), bisect.bisect_right(arrivals, s + 0.05)
        best, best_res = None, 1e-3
        for i in range(lo, hi):
            _, stamp, pos, vel = tracks[i]
            if len(pos) != len(cur) or len(cur) == 0 or stamp > s:
                continue
            if predict:
                pos = pos + float(np.clip(s - stamp, -max_prediction_s, max_prediction_s)) * vel
            res = max(float(np.min(np.linalg.norm(pos - c, axis=1))) for c in cur)
            if res < best_res:
                best, best_res = i, res
        out[round(s, 6)] = best
    return out


def latency(rec: dict, used: dict) -> dict:
    arrivals = rec["arrivals"]
    tracks = [(t, stamp) for t, stamp, _, _ in _tracks(rec)]              # (arrival, estimate stamp)
    policy_msgs = sorted(((t, m.twist.linear.x, m.twist.angular.z) for t, m in arrivals["policy"]))
    policy = [t for t, _, _ in policy_msgs]
    mux = sorted(t for t, _ in arrivals["mux"])
    det = set(round(d, 6) for d in rec["det_stamps"])
    e2e, tick_out, processing, stage_dt, stage_ts, stage_sp, stage_pm = [], [], [], [], [], [], []
    for t_arrive, chunk in arrivals["chunk"]:
        s = _stamp(chunk)                                    # the state's stamp
        i = used.get(round(s, 6))                            # the tracks the state was built from
        if i is None:
            continue
        tr_arrival, d = tracks[i]                            # stamped with its detection frame
        if round(d, 6) not in det:
            continue                                         # a coasted step: no frame to trace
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
        stage_dt.append(tr_arrival - d)
        stage_ts.append(s - tr_arrival)
        stage_sp.append(pc - s)
        stage_pm.append(out - pc)
    return {"traced": len(e2e), "chunks": len(arrivals["chunk"]),
            "end_to_end": pct(e2e), "processing": pct(processing), "tick_to_command": pct(processing),
            "state_tick_to_output": pct(tick_out),
            "stages": {"detection_to_tracks": pct(stage_dt), "tracks_to_state": pct(stage_ts),
                       "state_to_policy_command": pct(stage_sp), "policy_command_to_mux_output": pct(stage_pm)},
            "_e2e": e2e}


def humans(rec: dict, used: dict) -> dict:
    """Each state's current human positions against the ground truth at the state's stamp."""
    arrivals, people = rec["arrivals"], rec["people"]
    tracks = _tracks(rec)
    err, age, tracks_age, states, unmatched, unidentified = [], [], [], 0, 0, 0
    for _, msg in arrivals["state"]:
        s = _stamp(msg)
        if s < people.t_move + SETTLE_S:
            continue
        st = policy_state_from_msg(msg)
        truth = people.at(s)
        states += 1
        i = used.get(round(s, 6))
        if i is not None:
            tracks_age.append(s - tracks[i][1])
        elif st.num_humans:
            unidentified += 1
        for h in range(st.num_humans):
            n_h = int(st.human_len[h])
            if n_h == 0:
                continue
            p = st.humans[h, n_h - 1].astype(np.float64)   # robot frame = world frame
            dist = np.linalg.norm(truth - p, axis=1)
            j = int(np.argmin(dist))
            if dist[j] > 1.0:
                unmatched += 1                             # not one of the people (a ghost track)
                continue
            v = VELOCITIES[j]
            err.append(dist[j])
            age.append(float(np.dot(truth[j] - p, v) / np.dot(v, v)))
    return {"states": states, "positions": len(err), "unmatched": unmatched, "tracks_unidentified": unidentified,
            "error_m": pct(err, 1.0, "m", (50, 90, 99)), "position_age_ms": pct(age),
            "tracks_age_ms": pct(tracks_age)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="15 s per run instead of 60 s")
    parser.add_argument("--checkpoint", default=str(ROOT / "models" / "no_perturbation_cpu.pt"))
    parser.add_argument("--seconds", type=float, help="measured seconds per run")
    parser.add_argument("--noise", type=float, default=0.001,
                        help="detection noise, standard deviation per axis (m; default 0.001)")
    args = parser.parse_args()
    duration = args.seconds or (15.0 if args.quick else 60.0)

    runs = {}
    # "two_threads": the policy node's inference and watchdog on a two-thread executor (its
    # callback groups apart), against the default one thread; prediction on.
    for name, predict, threads in (("off", False, 1), ("on", True, 1), ("two_threads", True, 2)):
        rec = run_stack(predict, duration, args.checkpoint, args.noise, threads)
        used = used_tracks(rec, predict)
        runs[name] = {"latency": latency(rec, used), "humans": humans(rec, used)}
    lat = runs["on"]["latency"]
    e2e = lat.pop("_e2e")
    runs["off"]["latency"].pop("_e2e")
    runs["two_threads"]["latency"].pop("_e2e")
    off_err, on_err = (runs[k]["humans"]["error_m"].get("p50_m") for k in ("off", "on"))
    summary = {"bench": "pipeline_latency", "quick": args.quick, "seconds": duration, "noise_m": args.noise,
               "end_to_end": lat["end_to_end"], "processing": lat["processing"],
               "tick_to_command": lat["tick_to_command"], "state_tick_to_output": lat["state_tick_to_output"],
               "stages": lat["stages"],
               "humans": {k: runs[k]["humans"] for k in ("off", "on")},
               "prediction_off": {k: runs["off"]["latency"][k] for k in
                                  ("end_to_end", "processing", "state_tick_to_output")},
               "two_callback_threads": {k: runs["two_threads"]["latency"][k] for k in
                                       ("end_to_end", "tick_to_command", "state_tick_to_output")},
               "goal_tick_to_command_p99_le_10ms": lat["tick_to_command"].get("p99_ms", float("inf")) <= 10.0,
               "goal_p99_le_30ms": bool(e2e) and float(np.percentile(1e3 * np.asarray(e2e), 99)) <= 30.0,
               "goal_error_halved": off_err is not None and on_err is not None and on_err <= 0.5 * off_err}
    for name in ("off", "on", "two_threads"):
        r = runs[name]
        label = "on, policy node on two callback threads" if name == "two_threads" else name
        print(f"prediction {label}: {r['latency']['traced']} traced commands of {r['latency']['chunks']} "
              f"action chunks over {duration:.0f} s")
        for label, val in [("end to end", r["latency"]["end_to_end"]),
                           ("tick to command (processing)", r["latency"]["processing"]),
                           ("state tick to output", r["latency"]["state_tick_to_output"]),
                           *r["latency"]["stages"].items()]:
            if val.get("n"):
                print(f"  {label:30s} p50 {val['p50_ms']:7.1f} ms   p99 {val['p99_ms']:7.1f} ms")
        h = r["humans"]
        if h["error_m"].get("n"):
            print(f"  humans: {h['positions']} positions in {h['states']} states ({h['unmatched']} unmatched): "
                  f"error p50 {100 * h['error_m']['p50_m']:.1f} cm, p90 {100 * h['error_m']['p90_m']:.1f} cm, "
                  f"p99 {100 * h['error_m']['p99_m']:.1f} cm; position age p50 "
                  f"{h['position_age_ms']['p50_ms']:.0f} ms; tracks age p50 {h['tracks_age_ms']['p50_ms']:.0f} ms, "
                  f"p99 {h['tracks_age_ms']['p99_ms']:.0f} ms")
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
