"""Multi-process ROS 2 test harness: real nodes in subprocesses, a probe node in the test.

Every test gets its own ``ROS_DOMAIN_ID`` and ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST``,
so nothing leaves loopback and tests never hear each other.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from domains import unique_domain  # noqa: F401 - re-exported for the tests
from ratatouille.runtime.middleware import dds_environment

dds_environment()   # the probe in this process uses the stack's Fast DDS profile too
rclpy = pytest.importorskip("rclpy")
from rclpy.executors import SingleThreadedExecutor  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture
def ros(monkeypatch):
    """For a node run in this process (``run_node``): its own domain, LOCALHOST, and the rclpy
    context shut down afterwards. A test module takes it with ``from ros_harness import ros``."""
    monkeypatch.setenv("ROS_DOMAIN_ID", str(unique_domain()))
    monkeypatch.setenv("ROS_AUTOMATIC_DISCOVERY_RANGE", "LOCALHOST")
    yield
    if rclpy.ok():
        rclpy.shutdown()


def ros_env(domain: int, **extra: str) -> dict:
    env = {**os.environ, "ROS_DOMAIN_ID": str(domain), "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST",
           "PYTHONUNBUFFERED": "1", "OMP_NUM_THREADS": "1"}
    env.update(extra)
    return dds_environment(env)


def _param_arg(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (list, tuple)):
        return "[" + ",".join(_param_arg(v) for v in value) + "]"
    return str(value)


def interrupt(proc: subprocess.Popen, timeout: float = 15.0) -> int:
    """SIGINT ``proc`` (as Ctrl-C) if it still runs, kill it if it has not exited within ``timeout``;
    returns its exit code."""
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
    try:
        return proc.wait(timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        return proc.wait()


class NodeProcess:
    """A node module started as ``python -m ratatouille_nodes.<module>``; logs go to a file."""

    def __init__(self, module: str, domain: int, log_dir: Path, params: dict | None = None,
                 params_file: str | Path | None = None, remaps: dict | None = None):
        self.module = module
        self.log_path = Path(log_dir) / f"{module}.log"
        cmd = [sys.executable, "-m", f"ratatouille_nodes.{module}", "--ros-args"]
        if params_file:
            cmd += ["--params-file", str(params_file)]
        for k, v in (params or {}).items():
            cmd += ["-p", f"{k}:={_param_arg(v)}"]
        for k, v in (remaps or {}).items():
            cmd += ["-r", f"{k}:={v}"]
        self._log = self.log_path.open("w")
        self.proc = subprocess.Popen(cmd, env=ros_env(domain), cwd=ROOT, stdout=self._log,
                                     stderr=subprocess.STDOUT)

    def alive(self) -> bool:
        return self.proc.poll() is None

    def log(self) -> str:
        if not self._log.closed:        # still readable after stop()
            self._log.flush()
        return self.log_path.read_text()

    def stop(self, timeout: float = 15.0) -> int:
        """SIGINT (as Ctrl-C), then kill if it does not exit within ``timeout`` (generous: a
        node busy with a backlog on a loaded machine takes seconds); returns the exit code."""
        code = interrupt(self.proc, timeout)
        self._log.close()
        return code


class Probe:
    """An in-test rclpy node on its own context and domain, to publish and listen."""

    def __init__(self, domain: int, name: str = "probe"):
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.received: dict[str, list] = {}

    def listen(self, msg_type, topic: str, qos=10) -> list:
        box = self.received.setdefault(topic, [])
        self.node.create_subscription(msg_type, topic, box.append, qos)
        return box

    def spin_for(self, seconds: float) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.executor.spin_once(timeout_sec=min(0.01, max(end - time.monotonic(), 0.0)))

    def spin_until(self, predicate, timeout: float) -> bool:
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if predicate():
                return True
            self.executor.spin_once(timeout_sec=0.01)
        return predicate()

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.shutdown(context=self.context)
