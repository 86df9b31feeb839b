"""Where tick -> command goes: bench/pipeline_latency.py's stack (prediction on, one callback
thread) with the state and policy nodes timed from inside (bench/_instrumented_node.py).

For every state the policy acted on, from the state's stamp (the state node's tick) to the
probe's arrival of its command, in order:

* ``state_tick``: the state node's timer callback from entry to its publish call, of which
  ``assemble`` is :meth:`StateAssembler.assemble`;
* ``state_publish``: the state's ``publish()`` call (serialisation, Fast DDS's write and,
  on a busy machine, the readers it wakes);
* ``state_delivery``: that publish's return -> the policy node's state callback (DDS delivery,
  the policy's executor waking, taking and deserialising the message);
* ``policy_callback``: the callback's entry -> its command's publish call, of which ``infer``
  (the model) and ``shield`` (the safety shield); ``policy_other`` is the rest (message ->
  state, validation, executor, the command message);
* ``command_publish``: the command's ``publish()`` call;
* ``command_delivery``: its return -> the probe's arrival (what ``tick_to_command`` ends with);
* ``total``: stamp -> arrival, ``tick_to_command`` of these states.

Each as p50/p99 of the wall time (ms); ``cpu`` holds the nodes' CPU time (thread time, blind to
preemption) of the state tick and the policy callback, the work the nodes themselves do. The
last line is a JSON summary.

    python bench/pipeline_stages.py [--quick] [--checkpoint models/no_perturbation_cpu.pt]
"""

from __future__ import annotations

import argparse
import bisect
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path


ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))
sys.path.insert(0, str(ROOT / "test"))

import pipeline_latency  # noqa: E402
import ros_harness  # noqa: E402

INSTRUMENTED = {"state", "policy"}


class _Node(ros_harness.NodeProcess):
    """ros_harness.NodeProcess, the state and policy nodes started through the instrumented runner."""

    def __init__(self, module, domain, log_dir, params=None, params_file=None, remaps=None):
        if module not in INSTRUMENTED:
            super().__init__(module, domain, log_dir, params, params_file, remaps)
            return
        self.module = module
        self.log_path = Path(log_dir) / f"{module}.log"
        cmd = [sys.executable, str(ROOT / "bench" / "_instrumented_node.py"), module, "--ros-args"]
        if params_file:
            cmd += ["--params-file", str(params_file)]
        for k, v in (params or {}).items():
            cmd += ["-p", f"{k}:={ros_harness._param_arg(v)}"]
        for k, v in (remaps or {}).items():
            cmd += ["-r", f"{k}:={v}"]
        self._log = self.log_path.open("w")
        self.proc = subprocess.Popen(cmd, env=ros_harness.ros_env(domain), cwd=ROOT, stdout=self._log,
                                     stderr=subprocess.STDOUT)


def stages(rec: dict, state_spans: list, policy_spans: list) -> dict:
    st = {round(r["stamp"], 6): r for r in state_spans}
    po = {round(r["stamp"], 6): r for r in policy_spans if "infer" in r}
    arrivals = sorted(t for t, _ in rec["arrivals"]["policy"])
    rows: dict[str, list] = {k: [] for k in (
        "state_tick", "assemble", "state_publish", "state_delivery", "policy_callback", "infer", "shield",
        "policy_other", "command_publish", "command_delivery", "total")}
    cpu: dict[str, list] = {"state_tick": [], "assemble_and_message": [], "policy_callback": []}
    for stamp, a in st.items():
        b = po.get(stamp)
        if b is None:
            continue
        i = bisect.bisect_left(arrivals, b["publish1"] - 1e-3)      # the probe hears it after the call returns
        if i >= len(arrivals) or arrivals[i] - b["publish1"] > 0.05:
            continue
        arrive = arrivals[i]
        rows["state_tick"].append(a["publish0"] - stamp)
        rows["assemble"].append(a["assemble"])
        rows["state_publish"].append(a["publish1"] - a["publish0"])
        rows["state_delivery"].append(b["enter"] - a["publish1"])
        rows["policy_callback"].append(b["publish0"] - b["enter"])
        rows["infer"].append(b["infer"])
        rows["shield"].append(b["shield"])
        rows["policy_other"].append(b["publish0"] - b["enter"] - b["infer"] - b["shield"])
        rows["command_publish"].append(b["publish1"] - b["publish0"])
        rows["command_delivery"].append(arrive - b["publish1"])
        rows["total"].append(arrive - stamp)
        cpu["state_tick"].append(a["cpu_publish1"] - a["cpu_enter"])
        cpu["assemble_and_message"].append(a["cpu_publish0"] - a["cpu_enter"])
        cpu["policy_callback"].append(b["cpu_publish1"] - b["cpu_enter"])
    out = {k: pipeline_latency.pct(v) for k, v in rows.items()}
    out["cpu"] = {k: pipeline_latency.pct(v) for k, v in cpu.items()}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="15 s instead of 60 s")
    parser.add_argument("--seconds", type=float, help="measured seconds")
    parser.add_argument("--checkpoint", default=str(ROOT / "models" / "no_perturbation_cpu.pt"))
    parser.add_argument("--noise", type=float, default=0.001, help="detection noise per axis (m)")
    args = parser.parse_args()
    duration = args.seconds or (15.0 if args.quick else 60.0)
    spans = Path(tempfile.mkdtemp(prefix="pipeline_stages_"))
    os.environ["STAGES_DIR"] = str(spans)
    pipeline_latency.NodeProcess = _Node
    rec = pipeline_latency.run_stack(True, duration, args.checkpoint, args.noise, 1)
    lat = pipeline_latency.latency(rec, pipeline_latency.used_tracks(rec, True))
    result = stages(rec, json.loads((spans / "state.json").read_text()), json.loads((spans / "policy.json").read_text()))
    print(f"{result['total'].get('n', 0)} states traced over {duration:.0f} s "
          f"(bench tick_to_command: p50 {lat['tick_to_command'].get('p50_ms', float('nan')):.2f} ms, "
          f"p99 {lat['tick_to_command'].get('p99_ms', float('nan')):.2f} ms)")
    for name, val in [*((k, v) for k, v in result.items() if k != "cpu"),
                      *((f"cpu {k}", v) for k, v in result["cpu"].items())]:
        if val.get("n"):
            print(f"  {name:26s} p50 {val['p50_ms']:7.3f} ms   p99 {val['p99_ms']:7.3f} ms")
    print(json.dumps({"bench": "pipeline_stages", "quick": args.quick, "seconds": duration,
                      "tick_to_command": lat["tick_to_command"], "stages": result}))


if __name__ == "__main__":
    main()
