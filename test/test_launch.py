"""The launcher: stack files, loud stop when a node dies, clean Ctrl-C.

The stack tests wait for what shows the nodes running -- a probe on the stack's domain hears
each node's timer output (the MPC node's command, the bridge's /clock), which only a spinning
node publishes -- with a generous deadline, never a fixed sleep.
"""

import io
import os
import signal
import subprocess
import sys

import pytest

from ratatouille.stack.launch import Launcher, load_stack, parse_overrides, stack_env
from ros_harness import ROOT, Probe, unique_domain

STACK = """
name: two-nodes
use_sim_time: false
nodes:
  mpc:
    module: ratatouille_nodes.mpc
    params: params/mpc.yaml
  bridge:
    module: ratatouille_nodes.sim_bridge
    params: params/sim_bridge.yaml
    ends_stack: true
    set: {scenario: straight_s1_d0, ready_timeout: 600.0}
"""

#: How long the stack's nodes may take to start on a loaded machine (a deadline, not a pace).
START_DEADLINE_S = 90.0


def wait_until_spinning(domain: int, command_topic: str, procs) -> str:
    """Block until both nodes of STACK publish from their timers (so each is spinning): the MPC
    node's command on ``command_topic`` and the bridge's /clock. Returns "" or, when a process in
    ``procs`` exits first or START_DEADLINE_S passes, what was missing."""
    from geometry_msgs.msg import Twist
    from rosgraph_msgs.msg import Clock

    from ratatouille_nodes.common import RELIABLE_QOS

    probe = Probe(domain, "launch_probe")
    try:
        commands = probe.listen(Twist, command_topic, RELIABLE_QOS)
        clock = probe.listen(Clock, "/clock", 10)
        probe.spin_until(lambda: bool(commands and clock) or any(p.poll() is not None for p in procs),
                         START_DEADLINE_S)
    finally:
        probe.close()
    missing = [what for what, box in (("mpc command", commands), ("bridge /clock", clock)) if not box]
    return f"not heard: {', '.join(missing)} (a process exited, or {START_DEADLINE_S:.0f} s passed)" if missing else ""


def test_stack_file_errors_name_the_problem(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("nodes: {x: {params: a.yaml}}")
    with pytest.raises(ValueError, match="node 'x' has no 'module'"):
        load_stack(bad)
    good = tmp_path / "good.yaml"
    good.write_text(STACK)
    with pytest.raises(ValueError, match="override for unknown node 'nope'"):
        load_stack(good, {"nope": {"a": 1}})
    stack = load_stack(good, parse_overrides(["mpc.rate_hz=5.0", "bridge.scenario=circle_cw_s1_d0"]))
    cmd = stack.nodes[0].command()
    assert "rate_hz:=5.0" in cmd and "__node:=mpc" in cmd and "use_sim_time:=false" in cmd
    assert "scenario:=circle_cw_s1_d0" in stack.nodes[1].command()
    with pytest.raises(ValueError, match="NODE.PARAM=VALUE"):
        parse_overrides(["justakey"])


def test_namespace_and_extends(tmp_path):
    base = tmp_path / "base.yaml"
    base.write_text(STACK.replace("use_sim_time: false", "use_sim_time: true\nnamespace: j100_0000"))
    child = tmp_path / "child.yaml"
    child.write_text(f"""
name: child
extends: {base}
nodes:
  mpc:
    module: ratatouille_nodes.mpc
    set: {{horizon: 3.0}}
  markers:
    module: ratatouille_nodes.markers
    namespace: ""
""")
    stack = load_stack(child)
    assert [n.name for n in stack.nodes] == ["bridge", "mpc", "markers"]      # mpc replaced, markers added
    bridge, mpc, markers = stack.nodes
    assert bridge.set["scenario"] == "straight_s1_d0" and mpc.set == {"horizon": 3.0} and not mpc.params
    assert mpc.use_sim_time and mpc.namespace == "j100_0000"                  # the base's defaults
    assert markers.namespace == "" and "__ns:=/j100_0000" not in " ".join(markers.command())
    cmd = mpc.command()
    assert cmd[cmd.index("__ns:=/j100_0000") - 1] == "-r"
    loop = tmp_path / "loop.yaml"
    loop.write_text(f"extends: {loop}\nnodes: {{a: {{module: ratatouille_nodes.mpc}}}}\n")
    with pytest.raises(ValueError, match="loops back"):
        load_stack(loop)
    typo = tmp_path / "typo.yaml"
    typo.write_text("namespaces: x\nnodes: {a: {module: ratatouille_nodes.mpc}}\n")
    with pytest.raises(ValueError, match="unknown top-level keys \\['namespaces'\\]"):
        load_stack(typo)


def test_a_node_dying_stops_the_whole_stack_loudly(tmp_path):
    stack_file = tmp_path / "s.yaml"
    stack_file.write_text(STACK)
    echo = io.StringIO()
    domain = unique_domain()
    launcher = Launcher(load_stack(stack_file), stack_env(domain), log_dir=tmp_path / "logs", echo=echo)
    launcher.start()
    try:
        missing = wait_until_spinning(domain, "/vtr/command", launcher.procs.values())
        assert all(p.poll() is None for p in launcher.procs.values()), echo.getvalue()[-2000:]
        assert not missing, missing + "\n" + echo.getvalue()[-2000:]
        launcher.procs["mpc"].kill()
        rc = launcher.wait(timeout=30)
    finally:
        launcher.stop()
    assert rc == 1
    assert "node 'mpc' exited with code -9: stopping the whole stack" in launcher.message
    assert all(p.poll() is not None for p in launcher.procs.values())   # the bridge was stopped too
    assert "[bridge]" in echo.getvalue()  # output is prefixed per node


@pytest.mark.parametrize("sig, said", [(signal.SIGINT, "Ctrl-C"), (signal.SIGTERM, "SIGTERM")])
def test_ctrl_c_stops_every_node(tmp_path, sig, said):
    """Ctrl-C, or a SIGTERM from a supervisor, stops every node (nodes run in their own sessions,
    so a launcher killed outright would leave them running)."""
    stack_file = tmp_path / "s.yaml"
    stack_file.write_text(STACK)
    marker = f"/vtr/command_{tmp_path.name}"     # a unique argument to find the node processes by
    domain = unique_domain()
    env = stack_env(domain)
    log_path = tmp_path / "launch.log"            # a file, not a pipe: nothing blocks on a full buffer
    log = log_path.open("w")
    proc = subprocess.Popen([sys.executable, "-m", "ratatouille.cli", "launch", str(stack_file),
                             "--set", f"mpc.command_topic={marker}"], env=env, cwd=ROOT,
                            stdout=log, stderr=subprocess.STDOUT, text=True)

    def node_pids():
        return subprocess.run(["pgrep", "-f", f"command_topic:={marker}"], capture_output=True, text=True).stdout.split()

    try:
        # Both nodes spinning (so the interrupt meets running spins, not a node still importing).
        missing = wait_until_spinning(domain, marker, [proc])
        assert proc.poll() is None, log_path.read_text()[-2000:]
        assert not missing, missing + "\n" + log_path.read_text()[-2000:]
        # Found by its arguments now, or the last check would prove nothing.
        assert node_pids(), "the mpc node's process is not found by its arguments"
        proc.send_signal(sig)
        proc.wait(timeout=60)                     # the launcher's own grace period is 5 s
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        log.close()
        left = node_pids()                        # after the launcher has exited
        for pid in left:                          # this test's own nodes (found by its marker)
            try:
                os.kill(int(pid), signal.SIGKILL)
            except ProcessLookupError:
                pass
    out = log_path.read_text()
    assert proc.returncode == 130, out[-2000:]
    assert f"{said}: stopping every node" in out
    assert left == [], "a node outlived the launcher"
