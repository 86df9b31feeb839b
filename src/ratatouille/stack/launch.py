"""``ratatouille launch``: start a configured set of nodes as separate processes.

PyPI has no ROS launch tool, so this is a small one. A *stack file* (YAML) names
the nodes::

    name: sim-policy
    use_sim_time: true               # default for every node
    nodes:
      sim_bridge:
        module: ratatouille_nodes.sim_bridge
        params: params/sim_bridge.yaml    # relative to the repository root
        use_sim_time: false               # the bridge owns /clock
        ends_stack: true                  # its clean exit ends the run
        set: {real_time_factor: 1.0}      # parameter overrides
      policy:
        module: ratatouille_nodes.policy
        params: params/policy.yaml

``namespace: NS`` (top level, or per node) starts nodes in a robot namespace (``-r
__ns:=/NS``: relative topics such as ``platform/cmd_vel`` resolve under it); ``extends:
OTHER.yaml`` takes the nodes of another stack file and adds (or, by name, replaces) this
file's (the other file's ``use_sim_time`` and ``namespace`` are the defaults of this one).

Each node runs as ``python -m MODULE --ros-args -r __node:=NAME --params-file
FILE -p k:=v``, with ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` and one
``ROS_DOMAIN_ID`` for the whole stack. Its output is prefixed with ``[NAME]``.
Ctrl-C stops every node (SIGINT, then SIGKILL after a grace period). A node that
dies (or exits while not ``ends_stack``) stops the whole stack loudly.
"""

from __future__ import annotations

import copy
import os
import random
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TextIO

import yaml

from ratatouille import REPO_ROOT
from ratatouille.runtime.middleware import dds_environment

ROOT = REPO_ROOT


@dataclass
class NodeSpec:
    name: str
    module: str
    params: str = ""
    use_sim_time: bool = False
    ends_stack: bool = False
    set: dict = field(default_factory=dict)
    namespace: str = ""

    def command(self) -> list[str]:
        cmd = [sys.executable, "-m", self.module, "--ros-args", "-r", f"__node:={self.name}"]
        if self.namespace.strip("/"):
            cmd += ["-r", f"__ns:=/{self.namespace.strip('/')}"]
        if self.params:
            cmd += ["--params-file", str(resolve(self.params))]
        values = {"use_sim_time": self.use_sim_time, **self.set}
        for k, v in values.items():
            cmd += ["-p", f"{k}:={_ros_value(v)}"]
        return cmd


@dataclass
class StackSpec:
    name: str
    nodes: list[NodeSpec]
    use_sim_time: bool = False      # the file's defaults for its nodes (what a file extending it inherits)
    namespace: str = ""


def resolve(path: str | Path) -> Path:
    p = Path(path)
    return p if p.is_absolute() else ROOT / p


def _ros_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ",".join(_ros_value(x) for x in v) + "]"
    if isinstance(v, str) and (v == "" or any(c in v for c in " :,[]")):
        return f"'{v}'"
    return str(v)


def load_stack(path: str | Path, overrides: dict | None = None) -> StackSpec:
    """Read a stack file; ``overrides`` maps node name -> parameter overrides.

    Raises
    ------
    ValueError
        Naming the file and the problem (unknown node, missing module, bad key).
    """
    return _load(resolve(path), overrides, ())


def _load(path: Path, overrides: dict | None, seen: tuple) -> StackSpec:
    if path in seen:
        raise ValueError(f"{path}: 'extends' loops back to itself")
    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f"{path}: cannot read stack file ({exc})") from exc
    if not isinstance(data, dict) or not isinstance(data.get("nodes"), dict) or not data["nodes"]:
        raise ValueError(f"{path}: a stack file needs a non-empty 'nodes' mapping")
    unknown = set(data) - {"name", "use_sim_time", "namespace", "extends", "nodes"}
    if unknown:
        raise ValueError(f"{path}: unknown top-level keys {sorted(unknown)}")
    base = _load(resolve(data["extends"]), None, seen + (path,)) if data.get("extends") else None
    default_sim = bool(data.get("use_sim_time", base.use_sim_time if base else False))
    default_ns = str(data.get("namespace", base.namespace if base else "") or "")
    nodes = list(base.nodes) if base else []
    for name, spec in data["nodes"].items():
        spec = dict(spec or {})
        if "module" not in spec:
            raise ValueError(f"{path}: node {name!r} has no 'module'")
        unknown = set(spec) - {"module", "params", "use_sim_time", "ends_stack", "set", "namespace"}
        if unknown:
            raise ValueError(f"{path}: node {name!r} has unknown keys {sorted(unknown)}")
        nodes = [n for n in nodes if n.name != name]
        nodes.append(NodeSpec(name=name, module=spec["module"], params=spec.get("params", ""),
                              use_sim_time=bool(spec.get("use_sim_time", default_sim)),
                              ends_stack=bool(spec.get("ends_stack", False)),
                              set=copy.deepcopy(spec.get("set") or {}),
                              namespace=str(spec.get("namespace", default_ns) or "")))
    for name, values in (overrides or {}).items():
        match = [n for n in nodes if n.name == name]
        if not match:
            raise ValueError(f"{path}: override for unknown node {name!r}")
        match[0].set.update(values)
    return StackSpec(data.get("name", path.stem), nodes, default_sim, default_ns)


def parse_overrides(items: list[str]) -> dict:
    """``["policy.checkpoint=models/x.pt", ...]`` -> ``{"policy": {"checkpoint": "models/x.pt"}}``."""
    out: dict = {}
    for item in items:
        key, sep, value = item.partition("=")
        node, dot, param = key.partition(".")
        if not sep or not dot or not node or not param:
            raise ValueError(f"--set expects NODE.PARAM=VALUE, got {item!r}")
        out.setdefault(node, {})[param] = yaml.safe_load(value) if value else ""
    return out


def stack_env(domain: int | None = None) -> dict:
    """The environment every node gets: loopback discovery and one domain id."""
    env = dict(os.environ)
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    dds_environment(env)
    if domain is not None:
        env["ROS_DOMAIN_ID"] = str(domain)
    elif "ROS_DOMAIN_ID" not in env:
        env["ROS_DOMAIN_ID"] = str(random.SystemRandom().randint(1, 100))
    env.setdefault("OMP_NUM_THREADS", "1")
    env["PYTHONUNBUFFERED"] = "1"
    return env


class Launcher:
    """Runs a :class:`StackSpec` until it ends, a node dies, or Ctrl-C.

    Parameters
    ----------
    stack : StackSpec
    env : dict, optional
        Process environment (default :func:`stack_env`).
    log_dir : path, optional
        Also write each node's output to ``log_dir/NAME.log``.
    echo : file, optional
        Where prefixed output goes (default stdout; None to keep quiet).
    """

    def __init__(self, stack: StackSpec, env: dict | None = None, log_dir: str | Path | None = None,
                 echo: TextIO | None = sys.stdout, grace_s: float = 5.0):
        self.stack, self.env, self.grace_s, self.echo = stack, env or stack_env(), grace_s, echo
        self.log_dir = Path(log_dir) if log_dir else None
        self.procs: dict[str, subprocess.Popen] = {}
        self._threads: list[threading.Thread] = []
        self._lock = threading.Lock()
        self._interrupted = threading.Event()     # set by run()'s SIGINT / SIGTERM handlers
        self._signal_name = ""
        self.message = ""

    def _pump(self, name: str, stream) -> None:
        log = (self.log_dir / f"{name}.log").open("w") if self.log_dir else None
        for line in iter(stream.readline, ""):
            with self._lock:
                if self.echo is not None:
                    self.echo.write(f"[{name}] {line}")
                    self.echo.flush()
            if log:
                log.write(line)
                log.flush()
        if log:
            log.close()

    def start(self) -> None:
        if self.log_dir:
            self.log_dir.mkdir(parents=True, exist_ok=True)
        for node in self.stack.nodes:
            proc = subprocess.Popen(node.command(), env=self.env, cwd=ROOT, stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, text=True, bufsize=1,
                                    start_new_session=True)  # our Ctrl-C handling decides, not the tty
            self.procs[node.name] = proc
            t = threading.Thread(target=self._pump, args=(node.name, proc.stdout), daemon=True)
            t.start()
            self._threads.append(t)
        self._say(f"stack {self.stack.name!r}: {len(self.procs)} nodes on ROS_DOMAIN_ID="
                  f"{self.env['ROS_DOMAIN_ID']} (localhost only)")

    def _say(self, text: str) -> None:
        with self._lock:
            if self.echo is not None:
                self.echo.write(f"[launch] {text}\n")
                self.echo.flush()

    def stop(self) -> None:
        """SIGINT every running node, then SIGKILL what is left after the grace period."""
        for proc in self.procs.values():
            if proc.poll() is None:
                proc.send_signal(signal.SIGINT)
        deadline = time.monotonic() + self.grace_s
        for proc in self.procs.values():
            try:
                proc.wait(max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
        for t in self._threads:
            t.join(timeout=1.0)

    def wait(self, timeout: float | None = None) -> int:
        """Block until the stack ends; returns 0 (ended cleanly), 1 (a node died), 124 (timeout),
        130 (Ctrl-C or SIGTERM, see :meth:`run`)."""
        ends = {n.name for n in self.stack.nodes if n.ends_stack}
        deadline = None if timeout is None else time.monotonic() + timeout
        try:
            while True:
                if self._interrupted.is_set():
                    self.message = f"{self._signal_name}: stopping every node"
                    self._say(self.message)
                    return 130
                for name, proc in self.procs.items():
                    rc = proc.poll()
                    if rc is None:
                        continue
                    if name in ends and rc == 0:
                        self.message = f"{name} finished: stopping the stack"
                        self._say(self.message)
                        return 0
                    self.message = f"node {name!r} exited with code {rc}: stopping the whole stack"
                    self._say("ERROR " + self.message)
                    return 1
                if deadline is not None and time.monotonic() > deadline:
                    self.message = f"stack still running after {timeout:.0f} s: stopping it"
                    self._say("ERROR " + self.message)
                    return 124
                time.sleep(0.05)
        finally:
            self.stop()

    def _on_signal(self, signum, _frame) -> None:
        self._signal_name = "Ctrl-C" if signum == signal.SIGINT else signal.Signals(signum).name
        self._interrupted.set()

    def run(self, timeout: float | None = None) -> int:
        """Start the stack and wait for it; SIGINT and SIGTERM stop it (exit code 130).

        The signal handlers only set a flag that :meth:`wait` polls. A KeyboardInterrupt
        raised wherever the main thread happens to be can land between a lock's acquire and
        its ``with`` block (CPython does not protect that window), leaving the output lock
        held and the launcher hung after its nodes stopped; a flag has no such window."""
        handlers = {}
        if threading.current_thread() is threading.main_thread():
            for sig in (signal.SIGINT, signal.SIGTERM):
                handlers[sig] = signal.signal(sig, self._on_signal)
        try:
            self.start()
            return self.wait(timeout)
        finally:
            for sig, handler in handlers.items():
                signal.signal(sig, handler)


def launch_main(args) -> int:
    stack = load_stack(args.config, parse_overrides(args.set or []))
    return Launcher(stack, stack_env(args.domain), log_dir=args.log_dir).run(args.timeout)


def add_subcommand(sub) -> None:
    p = sub.add_parser("launch", help="start a stack of nodes (see ratatouille.stack.launch)")
    p.add_argument("config", help="stack file, e.g. params/stacks/sim_policy.yaml")
    p.add_argument("--set", action="append", metavar="NODE.PARAM=VALUE", help="parameter override")
    p.add_argument("--domain", type=int, help="ROS_DOMAIN_ID (default: $ROS_DOMAIN_ID or a random one)")
    p.add_argument("--log-dir", help="also write each node's output here")
    p.add_argument("--timeout", type=float, help="stop the stack after this many seconds")
    p.set_defaults(func=launch_main)
