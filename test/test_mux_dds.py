"""override_mux and fake_jackal as real processes over DDS (LOCALHOST, unique domains).

Two independent set-ups start together (process start-up dominates the runtime, so there
are only three processes):

* ``mux``: override_mux from params/override_mux.yaml (one override on the command line),
  driven by a probe that plays joystick, autonomous source (TwistStamped) and e-stop;
* ``chain``: the collection configuration on simulated time (the probe publishes
  ``/clock``, as sim_bridge does), unstamped ``/vtr/command`` -> override_mux (Twist out)
  -> fake_jackal (Twist in) -> ``platform/odom``, including a sim-time reset. After the
  chain test its mux is stopped and the probe commands the fake Jackal directly (its own
  command timeout can only be seen when nothing else publishes, and the mux always does).

Assertions are on behaviour (which source, zero, finite, within limits), with generous
waits, so a busy machine makes the test slower, not flaky.
"""

from __future__ import annotations

import math
import signal
import subprocess
import time

import numpy as np
import pytest

from ros_harness import NodeProcess, Probe, ROOT, unique_domain

from geometry_msgs.msg import Twist, TwistStamped  # noqa: E402
from builtin_interfaces.msg import Time  # noqa: E402
from nav_msgs.msg import Odometry  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402
from sensor_msgs.msg import Joy  # noqa: E402
from std_msgs.msg import Bool  # noqa: E402

from ratatouille_msgs.msg import MuxStatus  # noqa: E402
from ratatouille_nodes.common import LATCHED_QOS, RELIABLE_QOS, SENSOR_QOS  # noqa: E402

V_MAX, OMEGA_MAX = 1.0, 1.0
SCALE_LINEAR = 0.4     # overridden on the command line over the YAML's 0.5
START_TIMEOUT = 90.0   # processes start together on a busy 2-core machine (torch import: see report)


class Setup:
    def __init__(self, domain, procs, probe):
        self.domain, self.procs, self.probe = domain, procs, probe

    def logs(self) -> str:
        return "\n".join(f"--- {p.module} ---\n{p.log()[-3000:]}" for p in self.procs)


@pytest.fixture(scope="module")
def setups(tmp_path_factory):
    log_dir = tmp_path_factory.mktemp("mux_dds")
    started: list[NodeProcess] = []
    probes: list[Probe] = []
    try:
        dm, dc = unique_domain(), unique_domain()
        (log_dir / "mux").mkdir(), (log_dir / "chain").mkdir()
        mux = NodeProcess("override_mux", dm, log_dir / "mux", params_file=ROOT / "params/override_mux.yaml",
                          params={"scale_linear.x": SCALE_LINEAR})
        started.append(mux)
        chain = [NodeProcess("override_mux", dc, log_dir / "chain", params_file=ROOT / "params/override_mux.yaml",
                             params={"autonomous_topic": "/vtr/command", "autonomous_stamped": False,
                                     "use_stamped": False, "use_sim_time": True}),
                 NodeProcess("fake_jackal", dc, log_dir / "chain", params_file=ROOT / "params/fake_jackal.yaml",
                             params={"use_stamped": False, "use_sim_time": True})]
        started += chain
        out = {}
        for name, domain, procs in (("mux", dm, [mux]), ("chain", dc, chain)):
            probe = Probe(domain, name=f"probe_{name}")
            probes.append(probe)
            out[name] = Setup(domain, procs, probe)
        yield out
    finally:
        for p in probes:
            p.close()
        for proc in started:  # Ctrl-C them all first so they shut down in parallel
            if proc.alive():
                proc.proc.send_signal(signal.SIGINT)
        deadline = time.monotonic() + 10.0
        for proc in started:
            try:  # wait here: a second SIGINT from stop() would interrupt a clean teardown
                proc.proc.wait(max(deadline - time.monotonic(), 0.1))
            except subprocess.TimeoutExpired:
                pass
        codes = {f"{proc.module}@{proc.log_path.parent.name}": proc.stop() for proc in started}
        # A clean Ctrl-C exits 0: anything else is a crash in shutdown.
        assert all(c == 0 for c in codes.values()), codes


# ---------------------------------------------------------------------------- helpers
def joy(lin=0.0, ang=0.0, deadman=True) -> Joy:
    m = Joy()
    m.axes = [float(ang), float(lin), 0.0, 0.0, 0.0, 0.0]
    m.buttons = [0, 0, 0, 0, int(deadman), 0, 0, 0]
    return m


def stamped(probe: Probe, v: float, w: float) -> TwistStamped:
    m = TwistStamped()
    m.header.stamp = probe.node.get_clock().now().to_msg()
    m.header.frame_id = "base_link"
    m.twist.linear.x, m.twist.angular.z = float(v), float(w)
    return m


class MuxDriver:
    """Probe publishers and listeners for the ``mux`` set-up."""

    def __init__(self, s: Setup):
        self.s, p = s, s.probe
        if not hasattr(p, "_mux_pubs"):
            n = p.node
            p._mux_pubs = (n.create_publisher(Joy, "joy", RELIABLE_QOS),
                           n.create_publisher(TwistStamped, "/ratatouille/policy/cmd_vel", RELIABLE_QOS),
                           n.create_publisher(Bool, "/ratatouille/estop", LATCHED_QOS))
            p.listen(MuxStatus, "/ratatouille/mux/status", RELIABLE_QOS)
            p.listen(TwistStamped, "platform/cmd_vel", RELIABLE_QOS)
        self.joy_pub, self.auto_pub, self.estop_pub = p._mux_pubs
        self.status = p.received["/ratatouille/mux/status"]
        self.cmds = p.received["platform/cmd_vel"]

    def wait_started(self):
        ok = self.s.probe.spin_until(lambda: len(self.status) > 0, START_TIMEOUT)
        assert ok, f"no mux status within {START_TIMEOUT} s\n{self.s.logs()}"

    def drive(self, seconds, joy_msg=None, auto=None, period=0.05):
        """Publish the given inputs every ``period`` for ``seconds`` while spinning."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            if joy_msg is not None:
                self.joy_pub.publish(joy_msg)
            if auto is not None:
                self.auto_pub.publish(stamped(self.s.probe, *auto))
            self.s.probe.spin_for(period)

    def wait_status(self, pred, timeout=10.0, **inputs):
        """Keep publishing ``inputs`` until a status received after now satisfies ``pred``."""
        start = len(self.status)
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if any(pred(m) for m in self.status[start:]):
                return True
            self.drive(0.05, **inputs)
        return False

    def settle_silent(self):
        assert self.wait_status(lambda m: m.active_source == "none" and not m.estop), self.s.logs()


def assert_sane(cmds, limits=(0.0, V_MAX, OMEGA_MAX)):
    vmin, vmax, wmax = limits
    for c in cmds:
        t = c.twist if hasattr(c, "twist") else c
        v, w = t.linear.x, t.angular.z
        assert math.isfinite(v) and math.isfinite(w), (v, w)
        assert vmin <= v <= vmax and -wmax <= w <= wmax, (v, w)
        assert t.linear.y == t.linear.z == t.angular.x == t.angular.y == 0.0


# ---------------------------------------------------------------------------- mux
def test_mux_zero_when_all_sources_silent(setups):
    d = MuxDriver(setups["mux"])
    d.wait_started()
    d.settle_silent()
    d.drive(0.5)
    recent = d.status[-5:]
    assert all(m.active_source == "none" and m.command.linear.x == 0.0 and m.command.angular.z == 0.0
               for m in recent), [m.reason for m in recent]
    assert "silent" in recent[-1].reason or "stale" in recent[-1].reason
    assert d.s.probe.spin_until(lambda: len(d.cmds) > 0, 5.0)
    assert d.cmds[-1].header.frame_id == "base_link" and d.cmds[-1].twist.linear.x == 0.0


def test_mux_joystick_wins_while_deadman_held_then_autonomous_returns(setups):
    d = MuxDriver(setups["mux"])
    d.wait_started()
    d.settle_silent()
    both = dict(joy_msg=joy(lin=1.0, ang=-0.5), auto=(0.8, 0.2))
    assert d.wait_status(lambda m: m.active_source == "joystick", **both), d.s.logs()
    start = len(d.status)
    d.drive(1.0, **both)
    held = d.status[start:]
    assert len(held) >= 3
    for m in held:
        # The autonomous source may only appear if the joystick stream really timed out.
        assert m.active_source == "joystick" or "joystick stale" in m.reason, m.reason
    drove = [m for m in held if m.active_source == "joystick"]
    assert len(drove) >= 0.5 * len(held), [m.reason for m in held]
    for m in drove:
        assert m.expert_override and not m.estop
        assert m.command.linear.x == pytest.approx(SCALE_LINEAR) and m.command.angular.z == pytest.approx(-0.5)
    # Release the deadman (the driver keeps publishing): the autonomous source returns.
    released = dict(joy_msg=joy(lin=1.0, deadman=False), auto=(0.8, 0.2))
    assert d.wait_status(lambda m: m.active_source == "autonomous", timeout=5.0, **released), d.s.logs()
    m = d.status[-1]
    assert not m.expert_override and m.command.linear.x == pytest.approx(0.8)
    assert m.command.angular.z == pytest.approx(0.2)
    # Silence: zero within the timeout, not the last command forever.
    d.settle_silent()
    assert d.status[-1].command.linear.x == 0.0


def test_mux_estop_lock_holds(setups):
    d = MuxDriver(setups["mux"])
    d.wait_started()
    d.settle_silent()
    try:
        d.estop_pub.publish(Bool(data=True))
        assert d.wait_status(lambda m: m.estop), d.s.logs()
        start_s, start_c = len(d.status), len(d.cmds)
        d.drive(1.0, joy_msg=joy(lin=1.0, ang=1.0), auto=(1.0, 1.0))
        locked = d.status[start_s:]
        assert len(locked) >= 3
        for m in locked:
            assert m.estop and m.active_source == "none" and not m.expert_override, m.reason
            assert m.command.linear.x == 0.0 and m.command.angular.z == 0.0
        assert all(c.twist.linear.x == 0.0 and c.twist.angular.z == 0.0 for c in d.cmds[start_c:])
    finally:
        d.estop_pub.publish(Bool(data=False))
    assert d.wait_status(lambda m: not m.estop and m.active_source == "autonomous", auto=(0.5, 0.0)), d.s.logs()
    d.settle_silent()


def test_mux_estop_release_resumes_no_command_received_while_locked(setups):
    """A joystick command sent while locked, then the release: the mux stays at zero until a
    source sends a new message (it once resumed the locked-time command for 5 outputs)."""
    d = MuxDriver(setups["mux"])
    d.wait_started()
    d.settle_silent()
    d.estop_pub.publish(Bool(data=True))
    assert d.wait_status(lambda m: m.estop), d.s.logs()
    d.drive(0.15, joy_msg=joy(lin=1.0))          # held while locked: fresh when the release comes
    d.estop_pub.publish(Bool(data=False))
    assert d.wait_status(lambda m: not m.estop, timeout=5.0), d.s.logs()
    start = len(d.status)
    d.s.probe.spin_for(0.3)                        # within the joystick's 0.5 s timeout
    after = d.status[start:]
    assert after and all(m.command.linear.x == 0.0 and m.active_source == "none" for m in after), \
        [(m.active_source, m.reason) for m in after]
    assert d.wait_status(lambda m: m.active_source == "joystick", joy_msg=joy(lin=1.0)), d.s.logs()
    d.settle_silent()


def test_mux_garbage_never_nan_over_limit_or_stale(setups):
    d = MuxDriver(setups["mux"])
    d.wait_started()
    d.settle_silent()
    rng = np.random.default_rng(42)
    bad = [math.nan, math.inf, -math.inf, 1e308, -1e308, 1e6]
    start = len(d.cmds)

    def value():
        return float(rng.choice(bad)) if rng.random() < 0.5 else float(rng.uniform(-5, 5))

    end = time.monotonic() + 2.5
    while time.monotonic() < end:
        for _ in range(int(rng.integers(0, 8))):  # bursts
            r = rng.random()
            if r < 0.5:
                m = Joy()
                m.axes = [value() for _ in range(int(rng.integers(0, 5)))]
                m.buttons = [int(rng.integers(0, 2)) for _ in range(int(rng.integers(0, 7)))]
                d.joy_pub.publish(m)
            else:
                d.auto_pub.publish(stamped(d.s.probe, value(), value()))
        # Occasional silences longer than the timeouts.
        d.s.probe.spin_for(0.6 if rng.random() < 0.1 else 0.02)
    d.s.probe.spin_for(1.2)  # silence: everything goes stale
    got = d.cmds[start:]
    assert len(got) >= 10
    assert_sane(got)
    assert all(c.twist.linear.x == 0.0 and c.twist.angular.z == 0.0 for c in d.cmds[-5:]), "stale command"
    assert d.status[-1].active_source == "none"
    assert d.s.procs[0].alive(), d.s.logs()
    assert "dropped" in d.s.procs[0].log()   # garbage is reported, not silently eaten


# ---------------------------------------------------------------------------- chain and fake Jackal
class SimClock:
    """The probe plays sim_bridge's ``/clock`` (about real time) while spinning."""

    def __init__(self, probe: Probe, t0: float = 100.0, period: float = 0.01):
        if not hasattr(probe, "_clock_pub"):
            probe._clock_pub = probe.node.create_publisher(Clock, "/clock", 10)
        self.probe, self.pub, self.t, self.period = probe, probe._clock_pub, t0, period

    def time_msg(self) -> Time:
        ns = int(round(self.t * 1e9))
        return Time(sec=ns // 10**9, nanosec=ns % 10**9)

    def run_until(self, pred, wall_timeout: float, each=None, every: int = 5) -> bool:
        """Tick until ``pred()``; ``each()`` is called every ``every`` ticks (a 20 Hz source)."""
        end, k = time.monotonic() + wall_timeout, 0
        while time.monotonic() < end:
            if pred():
                return True
            self.t += self.period
            self.pub.publish(Clock(clock=self.time_msg()))
            if each is not None and k % every == 0:
                each()
            k += 1
            self.probe.spin_for(self.period)
        return pred()


def test_unstamped_chain_vtr_command_to_odometry_on_sim_time(setups):
    s = setups["chain"]
    p = s.probe
    clock = SimClock(p)
    pub = p.node.create_publisher(Twist, "/vtr/command", RELIABLE_QOS)
    odom = p.listen(Odometry, "platform/odom", SENSOR_QOS)
    cmds = p.listen(Twist, "platform/cmd_vel", RELIABLE_QOS)
    status = p.listen(MuxStatus, "/ratatouille/mux/status", RELIABLE_QOS)
    ready = clock.run_until(lambda: odom and status and pub.get_subscription_count() > 0, START_TIMEOUT)
    assert ready, s.logs()
    drive = lambda: pub.publish(twist(0.6, 0.3))  # noqa: E731
    for phase in ("first run", "after a sim-time reset"):
        n0 = len(odom)
        assert clock.run_until(lambda: any(m.twist.twist.linear.x == pytest.approx(0.6) for m in odom[n0:]),
                               15.0, each=drive), f"{phase}\n{s.logs()}"
        m = next(m for m in odom[n0:] if m.twist.twist.linear.x == pytest.approx(0.6))
        assert m.twist.twist.angular.z == pytest.approx(0.3), m.twist.twist
        assert stamp_s(m.header) >= clock.t - 5.0          # stamped with sim time
        assert clock.run_until(lambda: status[-1].active_source == "autonomous", 5.0, each=drive), \
            [m.reason for m in status[-5:]]
        assert_sane(cmds)
        # The collection source stops: the mux sends zeros and the robot stops.
        n0 = len(odom)
        assert clock.run_until(lambda: any(m.twist.twist.linear.x == 0.0 for m in odom[n0:]), 10.0), s.logs()
        assert clock.run_until(lambda: status[-1].active_source == "none", 5.0), status[-1].reason
        clock.t = 0.0       # the simulator restarts its clock (next episode)
    assert all(proc.alive() for proc in s.procs), s.logs()
    assert "time went backwards" in s.procs[0].log()


def stamp_s(header) -> float:
    return header.stamp.sec + 1e-9 * header.stamp.nanosec


def twist(v: float, w: float) -> Twist:
    m = Twist()
    m.linear.x, m.angular.z = float(v), float(w)
    return m


def test_fake_jackal_moves_as_commanded_and_stops_after_timeout(setups):
    s = setups["chain"]
    p = s.probe
    mux, jackal = s.procs
    code = mux.stop()                     # from here on only the probe commands the platform
    assert code == 0, f"override_mux exit code {code}\n{s.logs()}"

    pub = p.node.create_publisher(Twist, "platform/cmd_vel", RELIABLE_QOS)
    odom = p.received.get("platform/odom") or p.listen(Odometry, "platform/odom", SENSOR_QOS)
    clock = SimClock(p, t0=10.0)
    assert clock.run_until(lambda: len(odom) > 0 and pub.get_subscription_count() > 0, START_TIMEOUT), s.logs()
    n_ready = len(odom)
    assert clock.run_until(lambda: len(odom) > n_ready + 5, 10.0), s.logs()   # fresh odometry after the restart
    assert odom[-1].header.frame_id == "odom" and odom[-1].child_frame_id == "base_link"
    assert odom[-1].twist.twist.linear.x == 0.0
    start = odom[-1].pose.pose

    def command():  # 0.5 m/s straight, with NaN garbage mixed in (ignored)
        pub.publish(twist(0.5, 0.0))
        pub.publish(twist(math.nan, math.inf))
        pub.publish(twist(0.5, 0.0))

    n_cmd, t_end = len(odom), clock.t + 1.0
    clock.run_until(lambda: clock.t >= t_end, 30.0, each=command)
    last_send = clock.t - clock.period      # sim time of the last command
    moving = [m.twist.twist.linear.x for m in odom[n_cmd:] if m.twist.twist.linear.x > 0.0]
    assert moving and max(moving) == pytest.approx(0.5), s.logs()
    # Stop commanding: the platform keeps the command for its 0.5 s timeout, then stops.
    n0 = len(odom)
    assert clock.run_until(lambda: any(m.twist.twist.linear.x == 0.0 for m in odom[n0:]), 20.0), s.logs()
    first_stop = next(m for m in odom[n0:] if m.twist.twist.linear.x == 0.0)
    assert stamp_s(first_stop.header) - last_send >= 0.5, "stopped before the command timeout"
    assert stamp_s(first_stop.header) - last_send <= 2.0, "did not stop after the command timeout"
    assert [m.twist.twist.linear.x for m in odom[n0:] if stamp_s(m.header) - last_send < 0.45].count(0.0) == 0
    n1 = len(odom)
    clock.run_until(lambda: len(odom) > n1 + 10, 10.0)
    end_pose = odom[-1].pose.pose
    assert all(m.pose.pose == end_pose for m in odom[-5:]), "still moving after the stop"
    dist = math.hypot(end_pose.position.x - start.position.x, end_pose.position.y - start.position.y)
    assert 0.5 <= dist <= 1.2     # 1 s commanded + 0.5 s until the timeout, at 0.5 m/s
    assert end_pose.orientation == start.orientation    # straight: heading unchanged
    assert jackal.alive() and "non-finite command ignored" in jackal.log()


# ---------------------------------------------------------------------------- e-stop from any publisher
def _estop_driver(s: Setup):
    d = MuxDriver(s)
    d.wait_started()
    d.settle_silent()
    return d


def _locks_and_releases(d: MuxDriver, pub) -> None:
    """``pub`` locks the mux (zero under joystick and autonomous input), then releases it."""
    pub.publish(Bool(data=True))
    assert d.wait_status(lambda m: m.estop, auto=(0.5, 0.0)), d.s.logs()
    start = len(d.status)
    d.drive(0.6, joy_msg=joy(lin=1.0), auto=(1.0, 0.5))
    locked = d.status[start:]
    assert len(locked) >= 3 and all(m.estop and m.command.linear.x == 0.0 for m in locked), \
        [m.reason for m in locked]
    pub.publish(Bool(data=False))
    assert d.wait_status(lambda m: not m.estop and m.active_source == "autonomous", auto=(0.5, 0.0)), d.s.logs()
    d.settle_silent()


def test_mux_estop_locks_from_a_volatile_publisher(setups):
    # Clearpath's platform/emergency_stop is published volatile: a transient-local subscription
    # alone never matches it (0 messages and an incompatible-QoS warning).
    d = _estop_driver(setups["mux"])
    p = d.s.probe
    pub = p.node.create_publisher(Bool, "/ratatouille/estop", RELIABLE_QOS)
    assert p.spin_until(lambda: pub.get_subscription_count() >= 1, 20.0), d.s.logs()
    p.spin_for(0.3)
    _locks_and_releases(d, pub)
    # a best-effort publisher is heard too
    best_effort = p.node.create_publisher(Bool, "/ratatouille/estop", SENSOR_QOS)
    assert p.spin_until(lambda: best_effort.get_subscription_count() >= 1, 20.0), d.s.logs()
    p.spin_for(0.3)
    _locks_and_releases(d, best_effort)
    assert "incompatible QoS" not in d.s.procs[0].log()
    p.node.destroy_publisher(pub)
    p.node.destroy_publisher(best_effort)


def test_mux_estop_locks_from_a_transient_local_publisher_once_each(setups):
    d = _estop_driver(setups["mux"])
    p = d.s.probe
    pub = p.node.create_publisher(Bool, "/ratatouille/estop", LATCHED_QOS)
    assert p.spin_until(lambda: pub.get_subscription_count() >= 3, 20.0), d.s.logs()   # all three match it
    p.spin_for(0.3)
    log0 = d.s.procs[0].log().count("e-stop LOCKED")
    _locks_and_releases(d, pub)
    # heard through two subscriptions, applied once: one lock, one release in the log
    assert d.s.procs[0].log().count("e-stop LOCKED") == log0 + 1
    # releases and locks in quick succession: each applied once, in order (a copy of a release
    # heard late through another subscription must not unlock again), ending locked
    locks0, releases0 = (d.s.procs[0].log().count(w) for w in ("e-stop LOCKED", "e-stop released"))
    for _ in range(5):
        pub.publish(Bool(data=False))
        p.spin_for(0.05)
        pub.publish(Bool(data=True))
        p.spin_for(0.05)
    assert d.wait_status(lambda m: m.estop, auto=(0.5, 0.0)), d.s.logs()
    p.spin_for(0.5)
    log = d.s.procs[0].log()
    assert (log.count("e-stop LOCKED") - locks0, log.count("e-stop released") - releases0) == (5, 4)
    start = len(d.status)
    d.drive(0.8, auto=(0.5, 0.0))
    assert all(m.estop for m in d.status[start:]), [m.reason for m in d.status[start:]]
    pub.publish(Bool(data=False))
    assert d.wait_status(lambda m: not m.estop, auto=(0.5, 0.0)), d.s.logs()
    d.settle_silent()
    p.node.destroy_publisher(pub)


@pytest.fixture(scope="module")
def fresh_muxes(tmp_path_factory):
    """Two more muxes: one started after a transient-local publisher latched a lock, one in
    heartbeat mode (``estop_timeout``)."""
    log_dir = tmp_path_factory.mktemp("mux_estop")
    dl, dh = unique_domain(), unique_domain()
    latched = Probe(dl, name="probe_latched")
    pub = latched.node.create_publisher(Bool, "/ratatouille/estop", LATCHED_QOS)
    pub.publish(Bool(data=True))                     # locked before the mux exists
    (log_dir / "latched").mkdir(), (log_dir / "heartbeat").mkdir()
    procs = [NodeProcess("override_mux", dl, log_dir / "latched", params_file=ROOT / "params/override_mux.yaml"),
             NodeProcess("override_mux", dh, log_dir / "heartbeat", params_file=ROOT / "params/override_mux.yaml",
                         params={"estop_timeout": 0.5})]
    heartbeat = Probe(dh, name="probe_heartbeat")
    try:
        yield {"latched": Setup(dl, procs[:1], latched), "latched_pub": pub,
               "heartbeat": Setup(dh, procs[1:], heartbeat)}
    finally:
        latched.close()
        heartbeat.close()
        codes = [proc.stop() for proc in procs]
        assert codes == [0, 0], codes


def test_mux_hears_a_lock_latched_before_it_started(fresh_muxes):
    s = fresh_muxes["latched"]
    d = MuxDriver(s)
    d.wait_started()
    # the latched lock arrives through the transient-local subscription: locked from the start
    assert d.wait_status(lambda m: m.estop, auto=(0.8, 0.0)), s.logs()
    start = len(d.status)
    d.drive(0.6, joy_msg=joy(lin=1.0), auto=(0.8, 0.0))
    assert all(m.estop and m.command.linear.x == 0.0 for m in d.status[start:])
    fresh_muxes["latched_pub"].publish(Bool(data=False))
    assert d.wait_status(lambda m: not m.estop and m.active_source == "autonomous", auto=(0.8, 0.0)), s.logs()


def test_mux_heartbeat_estop_locks_when_the_heartbeat_stops(fresh_muxes):
    s = fresh_muxes["heartbeat"]
    d = MuxDriver(s)
    d.wait_started()
    p = s.probe
    pub = p.node.create_publisher(Bool, "/ratatouille/estop", RELIABLE_QOS)    # a volatile heartbeat
    assert p.spin_until(lambda: pub.get_subscription_count() >= 1, 20.0), s.logs()

    def beat(seconds):
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            pub.publish(Bool(data=False))
            d.drive(0.1, auto=(0.6, 0.0))

    beat(0.5)
    assert d.wait_status(lambda m: not m.estop and m.active_source == "autonomous", auto=(0.6, 0.0)), s.logs()
    start = len(d.status)
    beat(1.0)
    assert not any(m.estop for m in d.status[start:]), [m.reason for m in d.status[start:]]
    # silence: locked within the 0.5 s timeout (and a margin for a busy machine), inputs or not
    assert d.wait_status(lambda m: m.estop, timeout=3.0, auto=(0.6, 0.0)), s.logs()
    assert d.status[-1].command.linear.x == 0.0
    beat(0.5)
    assert d.wait_status(lambda m: not m.estop, auto=(0.6, 0.0)), s.logs()
