"""``ratatouille replay BAG``: a recorded session's mux inputs into override_mux + fake_jackal.

Launches ``params/stacks/replay_mux.yaml`` (bag player, override mux, fake Jackal, recorder of
the outputs) through :class:`ratatouille.stack.launch.Launcher`, with the mux's autonomous source
taken from the bag and the Jackal started at the recorded odometry pose, then compares the
replayed commands and odometry with the recorded ones (:mod:`ratatouille.bags.replay`).
"""

from __future__ import annotations

import json
import math
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import yaml

from ratatouille.bags import names as bag_names
from ratatouille.bags.extract import BagError
from ratatouille.runtime.mux import MuxConfig
from ratatouille.bags.replay import (COMMAND_TOPIC, MUX_INPUTS, ODOM_TOPIC, STATUS_TOPIC, CommandComparison,
                     OdometryComparison, autonomous_source, bag_topics, commands_of, compare_commands,
                     compare_odometry, comparison_start, poses_of, read_messages, recorder_lag,
                     resolve_replay_topics)

OUTPUTS = (COMMAND_TOPIC, STATUS_TOPIC, ODOM_TOPIC)
#: m over 1 s of motion. Equal commands may reach the platform up to the comparison window
#: apart (and it integrates on its own 50 Hz grid): an expert's yaw-rate step of 1 rad/s
#: shifted by 30 ms turns the next second's 1 m by 3 cm. Measured on the CI bag: 1.6 cm. A
#: replay whose commands differ (a missed override, another source) is off by decimetres.
SEGMENT_TOLERANCE = 0.05
#: Whole-run drift, share of the distance driven (+ 5 cm): those heading slips add up along
#: the path (CI bag: 0.28 m over 26 m, 1.1 %).
DRIFT_SHARE = 0.03


@dataclass
class ReplayReport:
    bag: str
    replay_bag: str
    autonomous_topic: str
    commands: CommandComparison
    odometry: OdometryComparison | None
    segment_tolerance: float = SEGMENT_TOLERANCE
    drift_share: float = DRIFT_SHARE

    @property
    def drift_tolerance(self) -> float:
        return 0.05 + self.drift_share * (self.odometry.distance if self.odometry is not None else 0.0)

    @property
    def odometry_ok(self) -> bool:
        o = self.odometry
        return o is None or (o.max_segment_error <= self.segment_tolerance
                             and o.max_position_error <= self.drift_tolerance)

    @property
    def ok(self) -> bool:
        return self.commands.ok and self.odometry_ok

    def lines(self) -> list[str]:
        c = self.commands
        out = [f"{self.bag}: replayed {self.autonomous_topic} + joy into override_mux -> fake_jackal "
               f"(outputs in {self.replay_bag})",
               f"commands {COMMAND_TOPIC} in [{c.t_from:.2f}, {c.t_to:.2f}] s: {c.count} recorded, {c.replayed} "
               f"replayed; matched {c.matched}/{c.count} ({100 * c.matched_share:.1f} %) within {c.window * 1e3:.0f} ms, "
               f"replayed matched {c.replay_matched}/{c.replayed}, same value at the same stamp "
               f"{c.same_stamp}/{c.count}; max |dv| {c.max_dv:.3g} m/s, max |domega| {c.max_domega:.3g} rad/s"]
        if self.odometry is not None:
            o = self.odometry
            out.append(f"odometry {ODOM_TOPIC}: {o.count} recorded poses over {o.distance:.2f} m; motion over "
                       f"{o.segment:.0f} s segments differs by at most {o.max_segment_error:.3f} m (tolerance "
                       f"{self.segment_tolerance:.3f} m); drift since {o.t_from:.2f} s at most "
                       f"{o.max_position_error:.3f} m (tolerance {self.drift_tolerance:.3f} m), yaw "
                       f"{o.max_yaw_error:.4f} rad")
        out.append("replay " + ("MATCHES the recording" if self.ok else "DIFFERS from the recording"))
        return out

    def summary(self) -> dict:
        return {"bag": self.bag, "ok": self.ok, "commands": asdict(self.commands),
                "matched_share": self.commands.matched_share,
                "odometry": asdict(self.odometry) if self.odometry else None}


def _mux_timeout(params_file: Path) -> float:
    """The longest source timeout of the mux parameters (how far back an output can depend)."""
    data = yaml.safe_load(params_file.read_text()) or {}
    p = next(iter(data.values()), {}).get("ros__parameters", {})
    d = MuxConfig()
    return max(float(p.get("joy_timeout", d.joy_timeout)), float(p.get("autonomous_timeout", d.autonomous_timeout)))


def replay_bag(bag, out, stack="params/stacks/replay_mux.yaml", domain: int | None = None,
               real_time_factor: float = 1.0, timing: str = "stamp", start_s: float = 0.0,
               duration_s: float = 0.0, window: float | None = None, echo=None, timeout: float | None = None,
               names: bag_names.TopicNames = bag_names.TopicNames()) -> ReplayReport:
    """Replay ``bag`` against the stack, record its outputs under ``out``, compare.

    ``names`` says how the bag names the roles (:mod:`ratatouille.bags.names`): the bag's topics
    are played onto, and compared as, the stack's own names.

    Raises
    ------
    BagError
        The bag cannot be read, has no mux output to compare with (the message names the missing
        role and lists the bag's topics), or no autonomous source; or the stack failed (the
        message names the node and the log directory).
    """
    from ratatouille.stack.launch import Launcher, load_stack, resolve, stack_env

    bag = Path(bag)
    available = bag_topics(bag)
    roles = resolve_replay_topics(bag, names, required=())
    rename = roles.rename()                      # bag topic -> the stack's name for its role
    topics = {rename[t]: info for t, info in available.items() if t in rename}
    try:
        auto, stamped = autonomous_source(topics, bag)
    except BagError as exc:
        raise BagError(f"{exc} (give --topic mpc_command=NAME or policy_command=NAME); the bag has: "
                       f"{', '.join(sorted(available)) or 'no topics'}") from None
    if topics.get(COMMAND_TOPIC, ("", 0))[1] == 0:
        resolve_replay_topics(bag, names)        # raises, naming the missing role and the bag's topics
    lost: list = []
    recorded = read_messages(bag, rename, lost)
    for line in lost:
        print(f"WARNING {bag}: salvaged, {line}", file=sys.stderr)
    inputs = [m for m in recorded if m.topic in MUX_INPUTS]
    spec = load_stack(stack)
    mux_params = next(n for n in spec.nodes if n.name == "override_mux").params
    t_first = inputs[0].time
    t_from = max(comparison_start(inputs, MUX_INPUTS, _mux_timeout(resolve(mux_params))),
                 t_first + start_s + _mux_timeout(resolve(mux_params)))
    t_to = t_first + start_s + duration_s if duration_s > 0 else None
    rec_odom = poses_of(recorded)
    start_pose = [0.0, 0.0, 0.0]
    if len(rec_odom):
        k = min(int(rec_odom[:, 0].searchsorted(t_first + start_s)), len(rec_odom) - 1)
        start_pose = [float(v) for v in rec_odom[k, 1:]]

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    replay_bag_dir = out / "bag"
    if replay_bag_dir.exists():
        raise BagError(f"{replay_bag_dir}: exists; give another --out")
    wait_for = ["/clock:3", "joy:1", f"{auto}:1", f"{COMMAND_TOPIC}:2", f"{STATUS_TOPIC}:1", f"{ODOM_TOPIC}:1"]
    spec = load_stack(stack, {
        "bag_player": {"bag": str(bag.resolve()), "timing": timing, "real_time_factor": real_time_factor,
                       "start_s": start_s, "duration_s": duration_s, "wait_for": wait_for,
                       "topics": [t if t == name else f"{t}:={name}" for t, name in rename.items()
                                  if name in MUX_INPUTS]},
        "override_mux": {"autonomous_topic": auto, "autonomous_stamped": stamped},
        "fake_jackal": {"initial_pose": start_pose},
        "recorder": {"bag": str(replay_bag_dir.resolve())}})
    span = (duration_s or (recorded[-1].time - t_first - start_s)) / real_time_factor
    launcher = Launcher(spec, stack_env(domain), log_dir=out / "logs", echo=echo)
    rc = launcher.run(timeout if timeout is not None else span + 120.0)
    if rc != 0:
        raise BagError(f"{bag}: replay stack failed ({launcher.message}); node logs in {out / 'logs'}")
    if not replay_bag_dir.exists():
        raise BagError(f"{bag}: the replay recorded nothing ({replay_bag_dir} missing); logs in {out / 'logs'}")
    replayed = read_messages(replay_bag_dir, OUTPUTS)
    if window is None:
        window = default_window(recorded, t_from)
    commands = compare_commands(commands_of(recorded), commands_of(replayed), t_from, t_to, window=window)
    odometry = None
    rep_odom = poses_of(replayed)
    if len(rec_odom) >= 2 and len(rep_odom) >= 2:
        odometry = compare_odometry(rec_odom, rep_odom, t_from, commands.t_to)
    return ReplayReport(str(bag), str(replay_bag_dir), auto, commands, odometry)


def default_window(recorded, t_from: float, clock_step: float = 0.01) -> float:
    """The comparison window: the recorder's longest lag in the bag plus a clock step, >= 50 ms.

    The bag places each unstamped input at the recorder's receipt, which trails the mux's by up
    to the recorder's lag (measured on the stamped topics); one clock step more covers which
    side of a tick the replayed mux takes it. 50 ms (one mux period) at least.
    """
    return max(0.05, math.ceil((recorder_lag(recorded, t_from) + clock_step) / clock_step - 1e-6) * clock_step)


def replay_main(args) -> int:
    out = Path(args.out or f"runs/replay/{Path(args.bag).name}_{time.strftime('%Y%m%d_%H%M%S')}")
    try:
        report = replay_bag(args.bag, out, args.stack, args.domain, args.real_time_factor, args.timing,
                            args.start, args.duration, None if args.window is None else args.window / 1e3,
                            echo=sys.stdout if args.verbose else None, names=bag_names.from_arguments(args))
    except (BagError, ValueError) as exc:
        print(f"ERROR {exc}", file=sys.stderr)
        return 1
    for line in report.lines():
        print(line)
    print(json.dumps(report.summary()))
    return 0 if report.ok else 1


def add_subcommand(sub) -> None:
    p = sub.add_parser("replay", help="play a bag's inputs into override_mux + fake_jackal; compare with the bag")
    p.add_argument("bag", help="rosbag2 bag directory")
    p.add_argument("--out", help="replay outputs (bag, node logs); default runs/replay/BAG_TIME")
    p.add_argument("--stack", default="params/stacks/replay_mux.yaml")
    p.add_argument("--real-time-factor", type=float, default=1.0, help="below 1 is gentler on a loaded machine")
    p.add_argument("--timing", choices=("stamp", "receipt"), default="stamp",
                   help="play stamped messages at their header stamp (default) or everything at receipt")
    p.add_argument("--start", type=float, default=0.0, help="s into the bag to start")
    p.add_argument("--duration", type=float, default=0.0, help="s to play (0 = to the end)")
    p.add_argument("--window", type=float, help="ms: a recorded command matches a replayed one with the same "
                   "value this close in time (default: the recorder's longest lag in the bag + 10 ms, >= 50 ms)")
    p.add_argument("--domain", type=int, help="ROS_DOMAIN_ID (default: $ROS_DOMAIN_ID or a random one)")
    p.add_argument("--verbose", action="store_true", help="show the nodes' output")
    bag_names.add_arguments(p)
    p.set_defaults(func=replay_main)
