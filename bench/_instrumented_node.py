"""A state or policy node with timing spans, for bench/pipeline_stages.py (not for the robot).

    python bench/_instrumented_node.py state|policy --ros-args ...

Runs ``ratatouille_nodes.<module>`` unchanged except that its tick (state: the timer callback
to the return of the state's publish) or its state callback (policy: entry to the return of
the command's publish) records, per published message, wall-clock marks (``time.time()``, the
clock the bench's probe stamps arrivals with) and the thread's CPU time (``time.thread_time()``,
blind to time spent preempted), and dumps them as JSON to ``$STAGES_DIR/<module>.json`` at exit.
"""

from __future__ import annotations

import atexit
import importlib
import json
import os
import sys
import time

module = sys.argv.pop(1)
records: list[dict] = []
atexit.register(lambda: json.dump(records, open(os.path.join(os.environ["STAGES_DIR"], module + ".json"), "w")))
mod = importlib.import_module(f"ratatouille_nodes.{module}")


def _timed(obj, name: str, marks: dict, key: str) -> None:
    """Wrap ``obj.name`` so each call adds its wall span to ``marks[key]`` (s)."""
    inner = getattr(obj, name)

    def call(*args):
        t0 = time.perf_counter()
        try:
            return inner(*args)
        finally:
            marks[key] = time.perf_counter() - t0
    setattr(obj, name, call)


def _publish_marks(pub, marks: dict) -> None:
    inner = pub.publish

    def publish(msg):
        marks["publish0"], marks["cpu_publish0"] = time.time(), time.thread_time()
        inner(msg)
        marks["publish1"], marks["cpu_publish1"] = time.time(), time.thread_time()
        if hasattr(msg, "header"):
            marks.setdefault("msg_stamp", msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec)
    pub.publish = publish


if module == "state":
    cls, callback = mod.StateNode, "_on_timer"

    def setup(node, marks):
        _publish_marks(node.pub, marks)
        _timed(node.assembler, "assemble", marks, "assemble")
elif module == "policy":
    cls, callback = mod.PolicyNode, "_on_state"

    def setup(node, marks):
        _publish_marks(node.cmd_pub, marks)
        if node.policy is not None:
            _timed(node.policy, "infer", marks, "infer")
        _timed(node.shield, "decide", marks, "shield")
else:
    raise SystemExit(f"no spans for module {module!r}")

original = getattr(cls, callback)


def wrapped(self, *args):
    if not hasattr(self, "_stage_marks"):
        self._stage_marks = {}
        setup(self, self._stage_marks)
    marks = self._stage_marks
    marks.clear()
    enter, cpu_enter = time.time(), time.thread_time()
    original(self, *args)
    if "publish1" in marks:
        stamp = marks.pop("msg_stamp")
        if module == "policy":            # keyed by the state's stamp, as the state node's record
            stamp = args[0].header.stamp.sec + 1e-9 * args[0].header.stamp.nanosec
        records.append(dict(marks, stamp=stamp, enter=enter, cpu_enter=cpu_enter, exit=time.time(),
                            cpu_exit=time.thread_time()))


setattr(cls, callback, wrapped)
sys.argv[0] = module
sys.exit(mod.main())
