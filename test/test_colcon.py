"""ratatouille_nodes is a ROS 2 package: a Jazzy workspace holding the repository builds it with
colcon beside ratatouille_msgs, its installed entry points start from install/ and stop cleanly on
Ctrl-C, and its launch file declares the stack argument and starts one Node per stack node.

``ros2 run`` / ``ros2 launch`` are not on PyPI: the build, the installed executables and the
launch file's structure (parsed, and evaluated against stand-ins for launch / launch_ros) are
tested instead.
"""

from __future__ import annotations

import ast
import os
import subprocess
import sys
import time
import types
from pathlib import Path

import pytest

from ros_harness import interrupt, unique_domain

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "ratatouille_nodes"
LAUNCH_FILE = PKG / "launch" / "ratatouille.launch.py"
VENV_BIN = Path(sys.executable).parent


def _setup_nodes() -> tuple[str, ...]:
    """NODES of ratatouille_nodes/setup.py, read without running it."""
    tree = ast.parse((PKG / "setup.py").read_text())
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", "") == "NODES" for t in node.targets):
            return tuple(ast.literal_eval(node.value))
    raise AssertionError("setup.py has no NODES")


NODES = _setup_nodes()


def test_every_node_module_has_an_entry_point():
    modules = {p.stem for p in PKG.glob("*.py")} - {"__init__", "common", "ouster_sim", "setup"}
    assert set(NODES) == modules, "one console entry point per node module (setup.py NODES)"
    for name in NODES:
        assert "\ndef main(" in (PKG / f"{name}.py").read_text(), f"{name}.py has no main()"
    xml = (PKG / "package.xml").read_text()
    assert "<build_type>ament_python</build_type>" in xml and "<depend>ratatouille_msgs</depend>" in xml
    assert (PKG / "resource" / "ratatouille_nodes").is_file()
    assert "install_scripts=$base/lib/ratatouille_nodes" in (PKG / "setup.cfg").read_text()


# ---------------------------------------------------------------- the launch file
def test_launch_file_declares_the_stack_and_builds_one_node_per_stack_node():
    tree = ast.parse(LAUNCH_FILE.read_text())
    calls = [n for n in ast.walk(tree) if isinstance(n, ast.Call) and isinstance(n.func, ast.Name)]
    declared = [c for c in calls if c.func.id == "DeclareLaunchArgument"]
    assert [ast.literal_eval(c.args[0]) for c in declared] == ["stack"]
    loops = [n for n in ast.walk(tree) if isinstance(n, ast.For) and isinstance(n.iter, ast.Attribute)
             and n.iter.attr == "nodes"]
    assert len(loops) == 1, "one loop over the stack's nodes"
    in_loop = [n for n in ast.walk(loops[0]) if isinstance(n, ast.Call) and getattr(n.func, "id", "") == "Node"]
    assert len(in_loop) == 1, "one launch_ros Node per stack node"
    keywords = {k.arg for k in in_loop[0].keywords}
    assert {"package", "executable", "name", "namespace", "parameters"} <= keywords
    assert any(isinstance(n, ast.ImportFrom) and n.module == "ratatouille.stack.launch" for n in ast.walk(tree))


class _Recorded:
    """A stand-in launch action: keeps its arguments."""

    def __init__(self, *args, **kwargs):
        self.args, self.kwargs = args, kwargs


def _launch_stubs(stack_path: str) -> dict:
    class LaunchConfiguration(_Recorded):
        def perform(self, context):
            assert self.args == ("stack",)
            return stack_path

    launch = types.ModuleType("launch")
    launch.LaunchDescription = _Recorded
    actions = types.ModuleType("launch.actions")
    for name in ("DeclareLaunchArgument", "OpaqueFunction", "SetEnvironmentVariable", "Shutdown"):
        setattr(actions, name, type(name, (_Recorded,), {}))
    subs = types.ModuleType("launch.substitutions")
    subs.LaunchConfiguration = LaunchConfiguration
    ros = types.ModuleType("launch_ros")
    ros_actions = types.ModuleType("launch_ros.actions")
    ros_actions.Node = type("Node", (_Recorded,), {})
    return {"launch": launch, "launch.actions": actions, "launch.substitutions": subs, "launch_ros": ros,
            "launch_ros.actions": ros_actions}


def _evaluate_launch(stack_path: Path) -> tuple[list, list]:
    """Run the launch file's functions against stand-ins: (its top-level actions, the Nodes)."""
    saved = {k: sys.modules.get(k) for k in _launch_stubs("")}
    sys.modules.update(_launch_stubs(str(stack_path)))
    try:
        ns: dict = {"__name__": "launch_file"}
        exec(compile(LAUNCH_FILE.read_text(), str(LAUNCH_FILE), "exec"), ns)
        description = ns["generate_launch_description"]()
        actions = description.args[0]
        opaque = next(a for a in actions if type(a).__name__ == "OpaqueFunction")
        return actions, opaque.kwargs["function"](object())
    finally:
        for k, v in saved.items():
            if v is None:
                sys.modules.pop(k, None)
            else:
                sys.modules[k] = v


STACKS = (sorted((ROOT / "params" / "stacks").glob("*.yaml")) + sorted((ROOT / "params" / "robot").glob("*/stack*.yaml"))
          + sorted((ROOT / "params" / "robot").glob("*/replay.yaml")))


@pytest.mark.parametrize("stack_file", STACKS, ids=lambda p: str(p.relative_to(ROOT)))
def test_launch_file_starts_the_stack_nodes_as_package_executables(stack_file):
    from ratatouille.stack.launch import load_stack, resolve

    actions, nodes = _evaluate_launch(stack_file)
    declared = next(a for a in actions if type(a).__name__ == "DeclareLaunchArgument")
    assert declared.args == ("stack",) and Path(declared.kwargs["default_value"]).is_file()
    stack = load_stack(stack_file)
    assert [n.kwargs["name"] for n in nodes] == [s.name for s in stack.nodes]
    for node, spec in zip(nodes, stack.nodes):
        kw = node.kwargs
        assert kw["package"] == "ratatouille_nodes" and kw["executable"] in NODES
        assert f"ratatouille_nodes.{kw['executable']}" == spec.module
        assert kw["namespace"] == spec.namespace
        params = kw["parameters"]
        if spec.params:
            assert params[0] == str(resolve(spec.params)) and Path(params[0]).is_file()
        assert params[-1] == {"use_sim_time": spec.use_sim_time, **spec.set}
        assert type(kw["on_exit"]).__name__ == "Shutdown"


# ---------------------------------------------------------------- colcon
@pytest.fixture(scope="module")
def workspace(tmp_path_factory):
    """The repository in a Jazzy workspace's src/, built with colcon (the pip ROS packages as the
    underlay), into a temporary directory."""
    colcon = VENV_BIN / "colcon"
    if not colcon.exists():
        pytest.skip("colcon is not installed (pip install -e '.[dev]')")
    ws = tmp_path_factory.mktemp("ws")
    (ws / "src").mkdir()
    (ws / "src" / "ratatouille").symlink_to(ROOT, target_is_directory=True)
    prefix = str(VENV_BIN.parent)
    env = {**os.environ, "PATH": f"{VENV_BIN}{os.pathsep}{os.environ.get('PATH', '')}",
           "AMENT_PREFIX_PATH": prefix, "CMAKE_PREFIX_PATH": prefix, "OMP_NUM_THREADS": "1",
           "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST", "ROS_DOMAIN_ID": str(unique_domain()),
           "MAKEFLAGS": "-j2"}
    listed = subprocess.run([str(colcon), "--log-base", str(ws / "log"), "list", "--names-only"], cwd=ws, env=env,
                            capture_output=True, text=True, timeout=120)
    assert listed.returncode == 0, listed.stderr
    assert sorted(listed.stdout.split()) == ["ratatouille_msgs", "ratatouille_nodes"]
    t0 = time.monotonic()
    built = subprocess.run([str(colcon), "--log-base", str(ws / "log"), "build", "--event-handlers",
                            "console_cohesion+", "--cmake-args", "-DBUILD_TESTING=OFF",
                            f"-DPython3_EXECUTABLE={sys.executable}"],
                           cwd=ws, env=env, capture_output=True, text=True, timeout=900)
    assert built.returncode == 0, (built.stdout + built.stderr)[-6000:]
    print(f"colcon build: {time.monotonic() - t0:.0f} s")
    assert not (PKG / "build").exists() and not list(PKG.glob("*.egg-info")), "the build wrote into the source"
    return ws, env


def _install_env(ws: Path, env: dict) -> dict:
    """The environment after ``source install/setup.bash``."""
    out = subprocess.run(["bash", "-c", f"source {ws / 'install' / 'setup.bash'} && env -0"], env=env,
                         capture_output=True, timeout=60, check=True).stdout
    return dict(item.split("=", 1) for item in out.decode().split("\0") if "=" in item)


def test_colcon_installs_every_entry_point_the_marker_and_the_launch_file(workspace):
    ws, env = workspace
    share = ws / "install" / "ratatouille_nodes" / "share"
    assert (share / "ament_index" / "resource_index" / "packages" / "ratatouille_nodes").is_file()
    assert (share / "ratatouille_nodes" / "package.xml").is_file()
    assert (share / "ratatouille_nodes" / "launch" / "ratatouille.launch.py").read_text() == LAUNCH_FILE.read_text()
    lib = ws / "install" / "ratatouille_nodes" / "lib" / "ratatouille_nodes"
    assert sorted(p.name for p in lib.iterdir()) == sorted(NODES)
    installed = next((ws / "install" / "ratatouille_nodes" / "lib").glob("python3*/site-packages/ratatouille_nodes"))
    assert not (installed / "setup.py").exists()
    # Every entry point loads its main() from the installed package, not the repository's.
    code = ("import importlib.metadata as m, ratatouille_nodes, ratatouille_msgs; "
            "eps = [e for e in m.distribution('ratatouille_nodes').entry_points if e.group == 'console_scripts']; "
            "assert all(callable(e.load()) for e in eps); "
            "print(len(eps), ratatouille_nodes.__file__, ratatouille_msgs.__file__)")
    r = subprocess.run([sys.executable, "-c", code], env=_install_env(ws, env), capture_output=True, text=True,
                       timeout=300, cwd=ws)
    assert r.returncode == 0, r.stderr[-3000:]
    count, nodes_file, msgs_file = r.stdout.split()
    assert int(count) == len(NODES)
    assert nodes_file.startswith(str(ws / "install" / "ratatouille_nodes"))
    assert msgs_file.startswith(str(ws / "install" / "ratatouille_msgs"))


@pytest.mark.parametrize("node, ready", [("override_mux", "active source: none"), ("markers", "markers on")])
def test_installed_entry_points_start_and_stop_cleanly(workspace, tmp_path, node, ready):
    ws, env = workspace
    exe = ws / "install" / "ratatouille_nodes" / "lib" / "ratatouille_nodes" / node
    log = tmp_path / f"{node}.log"
    with log.open("w") as out:
        proc = subprocess.Popen([str(exe), "--ros-args", "-r", f"__node:=installed_{node}"],
                                env={**_install_env(ws, env), "PYTHONUNBUFFERED": "1"}, cwd=tmp_path,
                                stdout=out, stderr=subprocess.STDOUT)
        try:
            deadline = time.monotonic() + 90.0
            while ready not in log.read_text() and proc.poll() is None and time.monotonic() < deadline:
                time.sleep(0.1)
            text = log.read_text()
            assert proc.poll() is None and ready in text, text[-3000:]
            assert f"[installed_{node}]: " in text          # rclpy's log lines carry the node's name
        finally:
            code = interrupt(proc, 20)
    assert code == 0, log.read_text()[-3000:]
    assert "Traceback" not in log.read_text()

