"""Node parameters have one owner each: bad settings refuse to start, YAML holds only known keys.

Every node declares its parameters from dataclasses (``ratatouille_nodes.common.declare_config``)
and starts through ``run_node``: a wrong type, an unknown key or a value the dataclass rejects
gives one line ``NODE: refusing to start: PARAM: reason`` and exit code 2. The state node takes
its state shape and period from the checkpoint it serves, or refuses when told otherwise.
"""

from __future__ import annotations

import subprocess
import sys
import time
from dataclasses import fields, is_dataclass
from pathlib import Path

import pytest
import yaml

from ros_harness import NodeProcess, ros_env, unique_domain

from ratatouille.core.state import StateConfig
from ratatouille.policy import PolicyConfig, RatatouillePolicy, save_policy

ROOT = Path(__file__).resolve().parents[1]

#: node module -> a parameter given a value of the wrong type.
WRONG_TYPE = {
    "state": ("frame_id", "1"),
    "policy": ("state_timeout", "soon"),
    "tracker": ("rate_hz", "fast"),
    "override_mux": ("v_max", "abc"),
    "fake_jackal": ("initial_pose", "[a, b, c]"),
    "detector": ("score_threshold", "high"),
    "mpc": ("horizon", "2.5"),
    "sim_bridge": ("seed", "one"),
    "recorder": ("flush_period_s", "often"),
    "bag_player": ("clock_step", "small"),
    "markers": ("pose_timeout", "soon"),
}


def _start(module: str, *params: str, timeout: float = 180.0) -> subprocess.CompletedProcess:
    cmd = [sys.executable, "-m", f"ratatouille_nodes.{module}", "--ros-args"]
    for p in params:
        cmd += ["-p", p]
    return subprocess.run(cmd, env=ros_env(unique_domain()), cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout)


def _refusal(result: subprocess.CompletedProcess) -> str:
    """The refusal line; asserts it is the only thing on stderr but rclpy's log lines."""
    lines = [ln for ln in result.stderr.splitlines() if ln.strip() and not ln.startswith("[")]
    assert result.returncode == 2, result.stderr[-2000:]
    assert "Traceback" not in result.stderr, result.stderr[-2000:]
    assert len(lines) == 1, result.stderr[-2000:]
    return lines[0]


@pytest.mark.parametrize("module", sorted(WRONG_TYPE))
def test_a_wrong_typed_parameter_refuses_with_one_line(module):
    param, value = WRONG_TYPE[module]
    line = _refusal(_start(module, f"{param}:={value}"))
    assert line.startswith(f"{module}: refusing to start: {param}: expected "), line


@pytest.mark.parametrize("module", ["override_mux", "state", "tracker", "fake_jackal"])
def test_an_unknown_parameter_refuses(module):
    line = _refusal(_start(module, "v_maxx:=0.3"))
    assert line == f"{module}: refusing to start: v_maxx: unknown parameter", line


@pytest.mark.parametrize("module, param, value, reason", [
    ("override_mux", "rate_hz", "0.0", "rate_hz must be > 0"),
    ("tracker", "initialization_delay", "20", "initialization_delay"),
    ("fake_jackal", "cmd_timeout", "-1.0", "cmd_timeout"),
    ("state", "pose_timeout", "-0.5", "timeouts must be positive"),
    ("policy", "shield.margin", "-1.0", "shield.margin: margin must be"),
])
def test_a_value_its_config_rejects_refuses(module, param, value, reason):
    line = _refusal(_start(module, f"{param}:={value}"))
    assert line.startswith(f"{module}: refusing to start: ") and reason in line, line


# ---------------------------------------------------------------- the state contract
def _checkpoint(tmp_path: Path, **state) -> Path:
    return save_policy(tmp_path / "policy.pt", RatatouillePolicy(PolicyConfig(state=StateConfig(**state))))


@pytest.mark.parametrize("trained, given, field", [
    ({"dt": 0.5}, "state.dt:=0.25", "state.dt"),
    ({"history_steps": 6}, "state.history_steps:=10", "state.history_steps"),
    ({"path_spacing": 0.3}, "state.path_spacing:=0.2", "state.path_spacing"),
])
def test_state_node_refuses_parameters_its_checkpoint_was_not_trained_with(tmp_path, trained, given, field):
    ckpt = _checkpoint(tmp_path, **trained)
    line = _refusal(_start("state", f"checkpoint:={ckpt}", given))
    assert line.startswith(f"state: refusing to start: {field}: {field} is "), line
    assert str(ckpt) in line and "trained with" in line


def test_state_node_names_every_disagreeing_field(tmp_path):
    ckpt = _checkpoint(tmp_path, dt=0.5, history_steps=6)
    line = _refusal(_start("state", f"checkpoint:={ckpt}", "state.dt:=0.25", "state.history_steps:=10"))
    assert "state.history_steps, state.dt" in line, line


def test_state_node_refuses_a_checkpoint_without_a_contract(tmp_path):
    ckpt = _checkpoint(tmp_path)
    ckpt.with_name("policy.state.json").unlink()
    line = _refusal(_start("state", f"checkpoint:={ckpt}"))
    assert line.startswith("state: refusing to start: checkpoint: ") and "missing" in line, line


def test_state_node_takes_period_and_shape_from_its_checkpoint(tmp_path):
    ckpt = _checkpoint(tmp_path, dt=0.5, history_steps=6)
    node = NodeProcess("state", unique_domain(), tmp_path, params={"checkpoint": str(ckpt)})
    try:
        deadline = time.monotonic() + 120.0
        while "states every" not in node.log() and node.alive() and time.monotonic() < deadline:
            time.sleep(0.1)
        assert "states every 0.5 s: 6 history steps" in node.log(), node.log()
    finally:
        assert node.stop() == 0, node.log()


# ---------------------------------------------------------------- the YAML files
def _parameter_names(cls, prefix: str = "", names: dict | None = None) -> set[str]:
    out = set()
    for f in fields(cls):
        default = f.default if not callable(f.default_factory) else f.default_factory()
        if is_dataclass(default):
            sub = {k.split(".", 1)[1]: v for k, v in (names or {}).items() if k.startswith(f.name + ".")}
            out |= _parameter_names(type(default), prefix + f.name + ".", sub)
        else:
            out.add((names or {}).get(f.name, prefix + f.name))
    return out


def _declared(module: str) -> set[str]:
    """Every parameter name the node module's dataclasses declare."""
    import importlib
    mod = importlib.import_module(f"ratatouille_nodes.{module}")
    names = set()
    for obj in vars(mod).values():
        if isinstance(obj, type) and is_dataclass(obj) and obj.__module__.startswith("ratatouille"):
            names |= _parameter_names(obj, names=getattr(mod, "JOY_PARAMS", None) if obj.__name__ == "MuxConfig"
                                      else None)
    return names


def _flat(d: dict, prefix: str = "") -> set[str]:
    out = set()
    for k, v in (d or {}).items():
        out |= _flat(v, f"{prefix}{k}.") if isinstance(v, dict) else {prefix + k}
    return out


@pytest.mark.parametrize("yaml_file", sorted((ROOT / "params").glob("*.yaml")), ids=lambda p: p.name)
def test_every_yaml_key_is_a_parameter_of_its_node(yaml_file):
    module = yaml_file.stem
    doc = yaml.safe_load(yaml_file.read_text())
    keys = set()
    for section in doc.values():
        keys |= _flat(section.get("ros__parameters") or {})
    unknown = keys - _declared(module)
    assert not unknown, f"{yaml_file.name}: {sorted(unknown)} are not parameters of ratatouille_nodes.{module}"


def test_detector_refuses_an_unsafe_checkpoint_in_one_line(tmp_path):
    """A pickle that would run code, given as the detector's checkpoint: one line saying it is
    not a safe checkpoint and why, never torch's advice on loading it unsafely."""
    import os
    import torch

    class Evil:
        def __reduce__(self):
            return (os.system, ("echo pwned",))
    evil = tmp_path / "evil.pth"
    torch.save({"model": Evil()}, evil)
    line = _refusal(_start("detector", f"checkpoint:={evil}"))
    assert line.startswith(f"detector: refusing to start: checkpoint: {evil}: not a safe checkpoint: it pickles "), line
    assert "weights_only" not in line and "two options" not in line


@pytest.mark.parametrize("module", ["override_mux", "policy"])
def test_a_node_refuses_to_start_without_localhost_discovery(module):
    # OFF (no discovery at all), never SUBNET: should the refusal break, the node still
    # sends nothing beyond loopback.
    env = {**ros_env(unique_domain()), "ROS_AUTOMATIC_DISCOVERY_RANGE": "OFF"}
    result = subprocess.run([sys.executable, "-m", f"ratatouille_nodes.{module}"], env=env, cwd=ROOT,
                            capture_output=True, text=True, timeout=180)
    assert _refusal(result) == f"{module}: refusing to start: ROS_AUTOMATIC_DISCOVERY_RANGE must be LOCALHOST"


def test_detector_without_an_onnx_export_for_its_sensor_refuses(tmp_path):
    """The robot never exports at start-up: a checkpoint with no export for the configured sensor
    size is refused with the command that writes it; with the export beside it, the node starts."""
    import shutil

    ckpt = tmp_path / "detector.pth"
    shutil.copyfile(ROOT / "models" / "yolox_nano_person.pth", ckpt)
    line = _refusal(_start("detector", f"checkpoint:={ckpt}"))
    assert line.startswith("detector: refusing to start: checkpoint: ") and "no ONNX export for 128 x 1024" in line
    assert "ratatouille export-onnx" in line, line
    line = _refusal(_start("detector", f"checkpoint:={ckpt}", "sensor_rows:=64", "sensor_columns:=1024"))
    assert "no ONNX export for 64 x 1024" in line, line
    # a 512-column sensor runs the 1,024-column network (widen_columns), or its own size without it
    line = _refusal(_start("detector", f"checkpoint:={ckpt}", "sensor_columns:=512", "widen_columns:=false"))
    assert "no ONNX export for 128 x 512" in line, line
    # An export is bound to the checkpoint's bytes (SHA-256), not its name: the shipped one fits the
    # copy, and a 512-column sensor starts from it.
    (tmp_path / "log").mkdir()
    shutil.copyfile(ROOT / "models" / "yolox_nano_person.128x1024.onnx", tmp_path / "detector.128x1024.onnx")
    proc = NodeProcess("detector", unique_domain(), tmp_path / "log",
                       params={"checkpoint": str(ckpt), "sensor_columns": 512})
    try:
        deadline = time.monotonic() + 120.0
        while "waiting for" not in proc.log() and proc.alive() and time.monotonic() < deadline:
            time.sleep(0.2)
        assert "built for 128 x 512 images from its export (each column repeated 2x" in proc.log() and proc.alive(), proc.log()[-2000:]
    finally:
        proc.stop()


def test_the_detector_nodes_nms_default_is_the_librarys():
    """The node keeps a literal (importing the library's owner would load torch with the module)."""
    from ratatouille.perception.yolox import NMS_IOU
    from ratatouille_nodes.detector import DetectorParams

    assert DetectorParams().nms_iou == NMS_IOU
