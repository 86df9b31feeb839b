"""The real-robot parameter set (params/robot/jackal_j100): every key a parameter of its node, the
stack files loadable, Clearpath's conventions (namespace, joystick, e-stop, twist_mux input), and
the override mux started as the robot stack starts it, over DDS."""

from __future__ import annotations

import subprocess
import time
from pathlib import Path

import pytest
import yaml

from test_node_params import _declared, _flat

from ratatouille.stack.launch import load_stack, resolve

ROOT = Path(__file__).resolve().parents[1]
SET = ROOT / "params" / "robot" / "jackal_j100"
NODE_FILES = sorted((SET / "nodes").glob("*.yaml"))
STACK_FILES = sorted(SET.glob("stack*.yaml"))
NS = "j100_0000"
#: Nodes of the simulation that must never run on the robot (the fake Jackal publishes odometry
#: and listens to platform/cmd_vel; the bridge owns /clock).
SIM_ONLY = {"ratatouille_nodes.fake_jackal", "ratatouille_nodes.sim_bridge", "ratatouille_nodes.mpc",
            "ratatouille_nodes.bag_player"}


def _params(path) -> dict:
    doc = yaml.safe_load(Path(path).read_text()) or {}
    out = {}
    for section in doc.values():
        out.update(section.get("ros__parameters") or {})
    return out


def test_the_set_has_node_files_and_stacks():
    assert {p.stem for p in NODE_FILES} >= {"override_mux", "tracker"}
    assert [p.name for p in STACK_FILES] == ["stack.yaml", "stack_collect.yaml"]


@pytest.mark.parametrize("yaml_file", NODE_FILES, ids=lambda p: p.name)
def test_every_key_of_the_robot_set_is_a_parameter_of_its_node(yaml_file):
    doc = yaml.safe_load(yaml_file.read_text())
    keys = set()
    for section in doc.values():
        keys |= _flat(section.get("ros__parameters") or {})
    unknown = keys - _declared(yaml_file.stem)
    assert not unknown, f"{yaml_file.name}: {sorted(unknown)} are not parameters of ratatouille_nodes.{yaml_file.stem}"


@pytest.mark.parametrize("stack_file", STACK_FILES, ids=lambda p: p.name)
def test_robot_stacks_load_and_follow_clearpath_conventions(stack_file):
    stack = load_stack(stack_file)
    modules = {n.module for n in stack.nodes}
    assert not modules & SIM_ONLY, modules & SIM_ONLY
    assert {"ratatouille_nodes.detector", "ratatouille_nodes.tracker", "ratatouille_nodes.state",
            "ratatouille_nodes.override_mux"} <= modules
    for n in stack.nodes:
        assert n.namespace == NS and not n.use_sim_time
        assert resolve(n.params).is_file(), n.params
        if n.module in {"ratatouille_nodes.override_mux", "ratatouille_nodes.tracker"}:
            assert Path(n.params).parent == (SET / "nodes").relative_to(ROOT), n.params   # the robot's own file
    mux = next(n for n in stack.nodes if n.module == "ratatouille_nodes.override_mux")
    p = {**_params(resolve(mux.params)), **mux.set}
    # Clearpath's twist_mux publishes platform/cmd_vel: the mux feeds one of its inputs instead.
    assert p["output_topic"] == "ratatouille/cmd_vel"
    assert p["joy_topic"] == "joy_teleop/joy" and p["estop_topic"] == "platform/emergency_stop"
    assert (p["scale_linear.x"], p["scale_linear_turbo.x"], p["scale_angular.yaw"], p["scale_angular_turbo.yaw"]) == \
        (0.4, 2.0, 0.6, 1.4)
    if stack_file.name == "stack.yaml":
        assert p["autonomous_topic"] == "/ratatouille/policy/cmd_vel" and p["autonomous_stamped"] is True
        state = next(n for n in stack.nodes if n.name == "state")
        policy = next(n for n in stack.nodes if n.name == "policy")
        assert state.set["checkpoint"] == policy.set["checkpoint"]
    else:
        assert p["autonomous_topic"] == "/vtr/command" and p["autonomous_stamped"] is False
        assert "ratatouille_nodes.policy" not in modules
    # nothing else of the stack publishes the platform command either
    for n in stack.nodes:
        assert {**_params(resolve(n.params)), **n.set}.get("output_topic", "") != "platform/cmd_vel"


def test_robot_replay_stack_replays_with_the_robot_mux_on_the_replay_topics():
    stack = load_stack(SET / "replay.yaml")
    base = load_stack(ROOT / "params/stacks/replay_mux.yaml")
    assert sorted(n.name for n in stack.nodes) == sorted(n.name for n in base.nodes)
    mux = next(n for n in stack.nodes if n.name == "override_mux")
    p = {**_params(resolve(mux.params)), **mux.set}
    assert (p["scale_linear.x"], p["scale_angular.yaw"]) == (0.4, 0.6)          # the robot's mapping
    assert (p["output_topic"], p["joy_topic"], p["estop_topic"]) == ("platform/cmd_vel", "joy", "/ratatouille/estop")
    assert all(not n.namespace for n in stack.nodes)
    assert next(n for n in stack.nodes if n.name == "bag_player").ends_stack


def test_robot_override_mux_over_dds(tmp_path):
    """The robot stack's mux: joystick on joy_teleop/joy with Clearpath's scales, output on the
    twist_mux input, nothing on platform/cmd_vel, and a volatile platform/emergency_stop locks it."""
    pytest.importorskip("rclpy")
    from geometry_msgs.msg import TwistStamped
    from sensor_msgs.msg import Joy
    from std_msgs.msg import Bool

    from ratatouille_msgs.msg import MuxStatus
    from ratatouille_nodes.common import RELIABLE_QOS, SENSOR_QOS
    from ros_harness import Probe, interrupt, ros_env, unique_domain

    mux = next(n for n in load_stack(SET / "stack.yaml").nodes if n.name == "override_mux")
    domain = unique_domain()
    log = tmp_path / "mux.log"
    with log.open("w") as out:
        proc = subprocess.Popen(mux.command(), env=ros_env(domain), cwd=ROOT, stdout=out, stderr=subprocess.STDOUT)
    probe = Probe(domain)
    try:
        status = probe.listen(MuxStatus, "/ratatouille/mux/status", RELIABLE_QOS)
        cmds = probe.listen(TwistStamped, f"/{NS}/ratatouille/cmd_vel", RELIABLE_QOS)
        joy_pub = probe.node.create_publisher(Joy, f"/{NS}/joy_teleop/joy", SENSOR_QOS)
        estop_pub = probe.node.create_publisher(Bool, f"/{NS}/platform/emergency_stop", RELIABLE_QOS)   # volatile
        assert probe.spin_until(lambda: status and estop_pub.get_subscription_count() >= 1 or proc.poll() is not None,
                                90.0), log.read_text()
        assert probe.node.count_publishers(f"/{NS}/platform/cmd_vel") == 0
        assert probe.node.count_publishers(f"/{NS}/ratatouille/cmd_vel") == 1
        assert f"[{NS}.override_mux]" in log.read_text()

        def drive_until(pred, seconds=10.0):
            j = Joy()
            j.axes = [0.5, 1.0, 0.0, 0.0]                  # left stick: full ahead, half left
            j.buttons = [0, 0, 0, 0, 1, 0]                 # L1 held
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                n = len(status)
                joy_pub.publish(j)
                probe.spin_for(0.05)
                if any(pred(m) for m in status[n:]):
                    return True
            return False

        assert drive_until(lambda m: m.active_source == "joystick"), log.read_text()
        m = status[-1]
        assert m.command.linear.x == pytest.approx(0.4) and m.command.angular.z == pytest.approx(0.3)
        assert cmds and cmds[-1].twist.linear.x == pytest.approx(0.4)
        estop_pub.publish(Bool(data=True))
        assert drive_until(lambda m: m.estop and m.command.linear.x == 0.0), log.read_text()
        estop_pub.publish(Bool(data=False))
        assert drive_until(lambda m: not m.estop and m.active_source == "joystick"), log.read_text()
    finally:
        probe.close()
        code = interrupt(proc, 20)
    assert code == 0, log.read_text()
