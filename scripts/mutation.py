"""Mutation testing of the modules whose mistakes move the robot or poison data (mutmut).

For each module below, a copy of the committed tree is made under ``runs/mutation/<name>/``
(mutmut writes its ``mutants/`` beside the code it mutates, so the working tree is never
touched), mutmut mutates that one module and runs the tests listed for it against every
mutant, and the outcome is summarised in ``runs/mutation/report.md``: the score per module
(killed / (killed + survived); mutants mutmut could not judge are listed apart) and every
surviving mutant by name, to read with ``mutmut show NAME`` in that module's directory.

    bash scripts/mutation.sh [--only mux,reward] [--children 2]

Slow (minutes per module): not part of the default test run. docs/testing.md has the figures.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "runs" / "mutation"

# name: (module to mutate, the tests that guard it)
MODULES = {
    "mux": ("src/ratatouille/runtime/mux.py", ["test/test_mux.py"]),
    "chunk_execution": ("src/ratatouille/core/chunk_execution.py", ["test/test_chunk_execution.py"]),
    "state": ("src/ratatouille/core/state.py", ["test/test_state.py", "test/test_train.py"]),
    "state_assembly": ("src/ratatouille/core/state_assembly.py", ["test/test_state_assembly.py"]),
    "extract": ("src/ratatouille/bags/extract.py", ["test/test_extract_rules.py", "test/test_bags.py"]),
    "checkpoint": ("src/ratatouille/policy/checkpoint.py", ["test/test_policy.py", "test/test_contract.py"]),
    "perturbation": ("src/ratatouille/learn/perturbation.py", ["test/test_train.py"]),
    "train": ("src/ratatouille/learn/train.py", ["test/test_train.py"]),
    "reward": ("src/ratatouille/sim/reward.py", ["test/test_sim_reward.py"]),
    "metrics": ("src/ratatouille/sim/metrics.py", ["test/test_sim_metrics.py", "test/test_sim_intervals.py"]),
}
KILLED = {"killed"}
SURVIVED = {"survived"}


def prepare(name: str, module: str, tests: list[str]) -> Path:
    """A fresh copy of the committed tree with a [tool.mutmut] section for this module."""
    work = OUT / name
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    archive = subprocess.run(["git", "archive", "HEAD"], cwd=ROOT, capture_output=True, check=True).stdout
    subprocess.run(["tar", "-x", "-C", str(work)], input=archive, check=True)
    with (work / "pyproject.toml").open("a") as f:
        f.write("\n[tool.mutmut]\n")
        f.write(f"source_paths = [{json.dumps(module)}]\n")
        f.write(f"pytest_add_cli_args_test_selection = {json.dumps(tests)}\n")
        f.write('pytest_add_cli_args = ["-p", "no:cacheprovider", "-x", "-q"]\n')
        f.write('also_copy = ["test", "src/ratatouille", "models", "params", "msg_defs"]\n')
    return work


def results(work: Path) -> dict[str, str]:
    out = subprocess.run([sys.executable, "-m", "mutmut", "results", "--all", "true"], cwd=work,
                         capture_output=True, text=True).stdout
    found = {}
    for line in out.splitlines():
        m = re.match(r"\s*(\S+): (.+)$", line)
        if m:
            found[m.group(1)] = m.group(2).strip()
    return found


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default="", help="comma-separated module names (default: all)")
    ap.add_argument("--children", type=int, default=2, help="mutants tested at once (one per core)")
    args = ap.parse_args(argv)
    names = [n for n in args.only.split(",") if n] or list(MODULES)
    unknown = sorted(set(names) - set(MODULES))
    if unknown:
        raise SystemExit(f"unknown module(s) {unknown}; known: {', '.join(MODULES)}")
    env = {**os.environ, "OMP_NUM_THREADS": "1", "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    summary = json.loads((OUT / "summary.json").read_text()) if (OUT / "summary.json").exists() else {}
    for name in names:
        module, tests = MODULES[name]
        work = prepare(name, module, tests)
        t0 = time.perf_counter()
        print(f"[mutation] {name}: mutating {module}, tests {' '.join(tests)}", flush=True)
        subprocess.run([sys.executable, "-m", "mutmut", "run", "--max-children", str(args.children)], cwd=work,
                       env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        found = results(work)
        counts: dict[str, int] = {}
        for status in found.values():
            counts[status] = counts.get(status, 0) + 1
        killed = sum(c for s, c in counts.items() if s in KILLED)
        survived = sorted(m for m, s in found.items() if s in SURVIVED)
        judged = killed + len(survived)
        summary[name] = {"module": module, "tests": tests, "mutants": len(found), "counts": counts,
                         "score": killed / judged if judged else None, "survived": survived,
                         "seconds": round(time.perf_counter() - t0, 1)}
        score = summary[name]["score"]
        print(f"[mutation] {name}: {killed}/{judged} killed ({'n/a' if score is None else f'{100 * score:.1f} %'}), "
              f"{len(found)} mutants, {summary[name]['seconds']} s", flush=True)
        (OUT / "summary.json").write_text(json.dumps(summary, indent=1))
    write_report(summary)
    return 0


def write_report(summary: dict) -> None:
    lines = ["# Mutation report (`bash scripts/mutation.sh`)", "",
             "| module | file | mutants | killed | survived | other | score |", "|---|---|---|---|---|---|---|"]
    for name, s in summary.items():
        killed = sum(c for k, c in s["counts"].items() if k in KILLED)
        other = s["mutants"] - killed - len(s["survived"])
        score = "n/a" if s["score"] is None else f"{100 * s['score']:.1f} %"
        lines.append(f"| {name} | `{s['module']}` | {s['mutants']} | {killed} | {len(s['survived'])} | {other} | {score} |")
    lines.append("")
    for name, s in summary.items():
        lines += [f"## Surviving mutants: {name}", "", f"(read one: `cd runs/mutation/{name} && mutmut show NAME`)", ""]
        lines += [f"- `{m}`" for m in s["survived"]] or ["(none)"]
        lines.append("")
    (OUT / "report.md").write_text("\n".join(lines))
    print(f"[mutation] report: {OUT / 'report.md'}")


if __name__ == "__main__":
    raise SystemExit(main())
