"""Mutation testing of the modules whose mistakes move the robot or poison data (mutmut).

For each module below, a copy of the committed tree is made under ``runs/mutation/<name>/``
(mutmut writes its ``mutants/`` beside the code it mutates, so the working tree is never
touched), mutmut mutates that one module and runs the tests listed for it against every
mutant, and the outcome is summarised in ``runs/mutation/report.md``: the score per module
(killed / (killed + survived); mutants mutmut could not judge are listed apart) and every
surviving mutant by name, to read with ``mutmut show NAME`` in that module's directory.

Equivalent mutants (a change that cannot alter any behaviour, e.g. ``dtype=None`` where NumPy
infers the same float64) are listed in ``scripts/mutation_equivalents.yaml``, each with the
mutated line and a one-line justification. A listed mutant counts as equivalent only while it
survives *and* its mutated line is still the one written there (mutmut numbers mutants per
function, so an edit renumbers them): any other entry is reported as stale. The report gives
both scores: raw, killed / (killed + survived), and with the justified equivalents excluded,
killed / (killed + survived - equivalent); and each module's score at its first recorded run.

    bash scripts/mutation.sh [--only mux,reward] [--children 2]
    python scripts/mutation.py --report     # rewrite the report (e.g. after editing the equivalents)
    python scripts/mutation.py --only mux --out /tmp/m    # a scratch run: runs/mutation is left alone
    python scripts/mutation.py --only train --out /tmp/m --tests test/test_train_loop.py   # fewer tests
    python scripts/mutation.py --only train --resume --retry 'x_train__*'   # finish a stopped run

``--resume`` continues a stopped run in its directory, on the commit that run copied (mutmut keeps
every verdict it reached; ``--retry`` clears the verdicts of the mutants it names first, e.g. those
judged while something outside the run broke it).

Slow (minutes per module): not part of the default test run. docs/testing.md has the figures.
"""

from __future__ import annotations

import argparse
import fnmatch
import ast
import difflib
import functools
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "runs" / "mutation"
EQUIVALENTS = ROOT / "scripts" / "mutation_equivalents.yaml"

# name: (module to mutate, the tests that guard it)
MODULES = {
    "mux": ("src/ratatouille/runtime/mux.py", ["test/test_mux.py"]),
    "chunk_execution": ("src/ratatouille/core/chunk_execution.py", ["test/test_chunk_execution.py"]),
    # The trainer's end-to-end runs (test_train.py, minutes) are train's; state keeps its flip test.
    "state": ("src/ratatouille/core/state.py", ["test/test_state.py", "test/test_train_loop.py",
                                                "test/test_train.py::test_flip_batch_mirrors_state_and_target_together"]),
    "state_assembly": ("src/ratatouille/core/state_assembly.py", ["test/test_state_assembly.py"]),
    "extract": ("src/ratatouille/bags/extract.py", ["test/test_extract_rules.py", "test/test_extract_bag_io.py",
                                                    "test/test_bags.py"]),
    "checkpoint": ("src/ratatouille/policy/checkpoint.py", ["test/test_policy.py", "test/test_contract.py"]),
    "perturbation": ("src/ratatouille/learn/perturbation.py", ["test/test_train.py"]),
    "train": ("src/ratatouille/learn/train.py", ["test/test_train_loop.py", "test/test_train.py"]),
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
    (work / COMMIT_FILE).write_text(_head_commit() + "\n")
    with (work / "pyproject.toml").open("a") as f:
        f.write("\n[tool.mutmut]\n")
        f.write(f"source_paths = [{json.dumps(module)}]\n")
        f.write(f"pytest_add_cli_args_test_selection = {json.dumps(tests)}\n")
        # A passed test's tmp_path is deleted inside the run itself (works under mutmut's fork too).
        f.write('pytest_add_cli_args = ["-p", "no:cacheprovider", "-x", "-q", "-o", '
                '"tmp_path_retention_policy=failed"]\n')
        # A mutant that loops forever is stopped after 2x its tests' CPU time (mutmut's default, 30x,
        # spends hours on the trainer's minutes-long tests); it counts as "other", neither killed nor survived.
        f.write("timeout_multiplier = 1.0\n")
        f.write('also_copy = ["test", "src/ratatouille", "models", "params", "msg_defs"]\n')
    return work


COMMIT_FILE = ".mutation_commit"     # the commit a module's copy was made from


def _head_commit() -> str:
    return subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True,
                          text=True).stdout.strip()


def clear_verdicts(work: Path, module: str, patterns: list[str]) -> int:
    """Forget mutmut's verdicts on the mutants whose names match ``patterns`` (fnmatch, on the
    name after the module path), so a resumed run tests them again; returns how many."""
    meta = work / "mutants" / (module + ".meta")
    data = json.loads(meta.read_text())
    cleared = 0
    for key, code in data["exit_code_by_key"].items():
        if code is not None and any(fnmatch.fnmatch(key.rsplit(".", 1)[-1], p) for p in patterns):
            data["exit_code_by_key"][key] = None
            cleared += 1
    meta.write_text(json.dumps(data, indent=4))
    return cleared


def results(work: Path) -> dict[str, str]:
    out = subprocess.run([sys.executable, "-m", "mutmut", "results", "--all", "true"], cwd=work,
                         capture_output=True, text=True).stdout
    found = {}
    for line in out.splitlines():
        m = re.match(r"\s*(\S+): (.+)$", line)
        if m:
            found[m.group(1)] = m.group(2).strip()
    return found


def set_out(path: Path) -> None:
    global OUT
    OUT = path.resolve()
    OUT.mkdir(parents=True, exist_ok=True)


def _function_sources(path: Path) -> dict:
    """Function name -> its source, for every function of a mutated file (parsed once per version)."""
    return _parsed(path, path.stat().st_mtime_ns) if path.exists() else {}


@functools.lru_cache(maxsize=4)
def _parsed(path: Path, mtime_ns: int) -> dict:
    src = path.read_text()
    lines = src.split("\n")           # ast's line numbers count newlines only
    return {n.name: "\n".join(lines[n.lineno - 1:n.end_lineno]) for n in ast.walk(ast.parse(src))
            if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))}


def mutated_line(work: Path, module: str, mutant: str) -> str | None:
    """The line(s) ``mutant`` changes, as mutmut wrote them (stripped, joined by " / "); None if not found.

    Read from the mutated copy of ``module`` under ``work/mutants``: the mutant's function
    against the original (``..._mutmut_orig``), both renamed alike before the diff.
    """
    defs = _function_sources(work / "mutants" / module)
    func = mutant.rsplit(".", 1)[-1]
    orig = re.sub(r"__mutmut_\d+$", "__mutmut_orig", func)
    if func not in defs or orig not in defs:
        return None
    a = defs[orig].replace(orig, "F").splitlines()
    b = defs[func].replace(func, "F").splitlines()
    plus = [ln[1:].strip() for ln in difflib.unified_diff(a, b, lineterm="", n=0)
            if ln.startswith("+") and not ln.startswith("+++")]
    return " / ".join(plus) if plus else None


def load_equivalents() -> dict:
    """module name -> {mutant: {"mutant": mutated line, "why": justification}} from the YAML file."""
    if not EQUIVALENTS.exists():
        return {}
    data = yaml.safe_load(EQUIVALENTS.read_text()) or {}
    for name, entries in data.items():
        if name not in MODULES:
            raise SystemExit(f"{EQUIVALENTS.name}: unknown module {name!r}; known: {', '.join(MODULES)}")
        for m, e in (entries or {}).items():
            if not isinstance(e, dict) or not e.get("why") or not e.get("mutant"):
                raise SystemExit(f"{EQUIVALENTS.name}: {m} needs 'mutant' (the mutated line) and 'why'")
    return {k: v or {} for k, v in data.items()}


def judge_equivalents(name: str, entry: dict, listed: dict) -> tuple[dict, dict]:
    """(accepted, stale): listed mutants that survived with the same mutated line, and the rest with why not."""
    accepted, stale = {}, {}
    lines = entry.get("mutated_lines", {})
    statuses = entry.get("statuses", {})
    for m, e in listed.items():
        status = statuses.get(m)
        if status is None:
            stale[m] = "no such mutant in the last run"
        elif status not in SURVIVED:
            stale[m] = f"now {status}"
        elif lines.get(m) != e["mutant"].strip():
            stale[m] = f"mutated line is now `{lines.get(m)}`"
        else:
            accepted[m] = e["why"]
    return accepted, stale


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", default="", help="comma-separated module names (default: all)")
    ap.add_argument("--children", type=int, default=2, help="mutants tested at once (one per core)")
    ap.add_argument("--report", action="store_true", help="only rewrite the report from summary.json")
    ap.add_argument("--out", type=Path, default=OUT,
                    help=f"where the copies, summary.json and report.md go (default {OUT.relative_to(ROOT)}; "
                         "another folder for a scratch run that leaves the recorded scores alone)")
    ap.add_argument("--tests", default="",
                    help="comma-separated test files in place of the table's (scratch runs only, with --out)")
    ap.add_argument("--resume", action="store_true",
                    help="continue a stopped run in its existing directory, on the commit it copied")
    ap.add_argument("--retry", default="",
                    help="with --resume: comma-separated mutant name patterns whose verdicts are cleared first")
    args = ap.parse_args(argv)
    if args.retry and not args.resume:
        raise SystemExit("--retry only makes sense with --resume")
    if args.tests and args.out.resolve() == OUT.resolve():
        raise SystemExit("--tests gives scores that are not the table's: use it with --out")
    set_out(args.out)
    summary = json.loads((OUT / "summary.json").read_text()) if (OUT / "summary.json").exists() else {}
    if args.report:
        write_report(summary)
        return 0
    names = [n for n in args.only.split(",") if n] or list(MODULES)
    unknown = sorted(set(names) - set(MODULES))
    if unknown:
        raise SystemExit(f"unknown module(s) {unknown}; known: {', '.join(MODULES)}")
    load_equivalents()   # a malformed file fails before the slow part
    env = {**os.environ, "OMP_NUM_THREADS": "1", "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    for name in names:
        module, tests = MODULES[name]
        tests = [t for t in args.tests.split(",") if t] or tests
        work = OUT / name
        if args.resume and (work / "mutants").exists():
            patterns = [p for p in args.retry.split(",") if p]
            if patterns:
                print(f"[mutation] {name}: {clear_verdicts(work, module, patterns)} verdicts cleared", flush=True)
        else:
            work = prepare(name, module, tests)
        commit_file = work / COMMIT_FILE
        commit = commit_file.read_text().strip() if commit_file.exists() else "?"
        t0 = time.perf_counter()
        print(f"[mutation] {name}: mutating {module}, tests {' '.join(tests)}", flush=True)
        # mutmut ends each forked pytest run with os._exit, so pytest never prunes its numbered
        # tmp_path trees and every mutant's stays (hundreds of MB for the trainer's tests). They go
        # under this module's copy and are removed when it is done, or interrupted.
        temp_root = work / ".pytest-tmp"
        temp_root.mkdir(exist_ok=True)
        try:
            subprocess.run([sys.executable, "-m", "mutmut", "run", "--max-children", str(args.children)],
                           cwd=work, env={**env, "PYTEST_DEBUG_TEMPROOT": str(temp_root)},
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        finally:
            shutil.rmtree(temp_root, ignore_errors=True)
        found = results(work)
        counts: dict[str, int] = {}
        for status in found.values():
            counts[status] = counts.get(status, 0) + 1
        killed = sum(c for s, c in counts.items() if s in KILLED)
        survived = sorted(m for m, s in found.items() if s in SURVIVED)
        judged = killed + len(survived)
        old = summary.get(name, {})
        history = old.get("history") or ([{"score": old["score"], "commit": old.get("commit")}] if old else [])
        score = killed / judged if judged else None
        summary[name] = {"module": module, "tests": tests, "mutants": len(found), "counts": counts,
                         "score": score, "survived": survived,
                         "no_tests": sorted(m for m, s in found.items() if s == "no tests"),
                         "statuses": found,
                         "mutated_lines": {m: mutated_line(work, module, m) for m in survived},
                         "commit": commit, "seconds": round(time.perf_counter() - t0, 1),
                         "history": history + [{"score": score, "commit": commit}]}
        print(f"[mutation] {name}: {killed}/{judged} killed ({'n/a' if score is None else f'{100 * score:.1f} %'}), "
              f"{len(found)} mutants, {summary[name]['seconds']} s", flush=True)
        (OUT / "summary.json").write_text(json.dumps(summary, indent=1))
    write_report(summary)
    return 0


def _pct(x: float | None) -> str:
    return "n/a" if x is None else f"{100 * x:.1f} %"


def _backfill(name: str, s: dict) -> None:
    """Statuses and mutated lines for an entry written before they were recorded (from its directory)."""
    work = OUT / name
    if "statuses" in s or not (work / "mutants").exists():
        return
    s["statuses"] = results(work)
    s["mutated_lines"] = {m: mutated_line(work, s["module"], m) for m in s["survived"]}
    s["no_tests"] = sorted(m for m, st in s["statuses"].items() if st == "no tests")


def write_report(summary: dict) -> None:
    equivalents = load_equivalents()
    lines = ["# Mutation report (`bash scripts/mutation.sh`)", "",
             "Raw score: killed / (killed + survived). Adjusted: killed / (killed + survived - equivalent), the",
             "equivalents being the survivors listed, with a justification, in `scripts/mutation_equivalents.yaml`.",
             "'other' counts mutants mutmut could not judge (no test reaches them, timeouts); they are in neither.",
             "'first' is the raw score of the module's first recorded run.", "",
             "| module | file | mutants | killed | survived | equivalent | other | first | raw score | adjusted score |"
             " commit |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    judged_eq = {}
    for name, s in summary.items():
        _backfill(name, s)
        accepted, stale = judge_equivalents(name, s, equivalents.get(name, {}))
        judged_eq[name] = accepted, stale
        killed = sum(c for k, c in s["counts"].items() if k in KILLED)
        other = s["mutants"] - killed - len(s["survived"])
        denom = killed + len(s["survived"]) - len(accepted)
        adjusted = killed / denom if denom else None
        s["adjusted_score"] = adjusted
        first = (s.get("history") or [{"score": s["score"]}])[0]["score"]
        lines.append(f"| {name} | `{s['module']}` | {s['mutants']} | {killed} | {len(s['survived'])} "
                     f"| {len(accepted)} | {other} | {_pct(first)} | {_pct(s['score'])} | **{_pct(adjusted)}** "
                     f"| {s.get('commit') or '?'} |")
    lines.append("")
    for name, s in summary.items():
        accepted, stale = judged_eq[name]
        rest = [m for m in s["survived"] if m not in accepted]
        lines += [f"## {name}", "",
                  f"(read one: `cd runs/mutation/{name} && ../../../.venv/bin/python -m mutmut show NAME`)",
                  "", f"### Surviving mutants ({len(rest)})", ""]
        lines += [f"- `{m}`" + (f": `{s['mutated_lines'][m]}`" if s.get("mutated_lines", {}).get(m) else "")
                  for m in rest] or ["(none)"]
        lines += ["", f"### Equivalent mutants ({len(accepted)})", ""]
        lines += [f"- `{m}`: `{s['mutated_lines'][m]}` -- {why}" for m, why in accepted.items()] or ["(none)"]
        if stale:
            lines += ["", f"### Stale entries in {EQUIVALENTS.name} ({len(stale)}; not excluded)", ""]
            lines += [f"- `{m}`: {why}" for m, why in stale.items()]
        if s.get("no_tests"):
            lines += ["", f"### Not reached by any test ({len(s['no_tests'])})", ""]
            lines += [f"- `{m}`" for m in s["no_tests"]]
        lines.append("")
    (OUT / "report.md").write_text("\n".join(lines))
    (OUT / "summary.json").write_text(json.dumps(summary, indent=1))
    print(f"[mutation] report: {OUT / 'report.md'}")
    for name, s in summary.items():
        print(f"[mutation] {name}: raw {_pct(s['score'])}, adjusted {_pct(s['adjusted_score'])}"
              + (f", {len(judged_eq[name][1])} stale equivalent entries" if judged_eq[name][1] else ""))


if __name__ == "__main__":
    raise SystemExit(main())
