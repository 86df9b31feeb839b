"""The package's rooms: imports go only downwards, core stays free of torch, ROS and pyrvo."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src" / "ratatouille"

#: A room may import only rooms of a lower rank (and itself). The package itself (``REPO_ROOT``)
#: is below everything and imports nothing of ours. The order is the data flow:
#: the core, the model and the robot-side logic; learning; the simulator (which runs models
#: and writes datasets); perception and bags (which use the simulator for synthetic data and
#: the dataset format); the stack that launches it all; the command line on top.
RANKS = {"root": -1, "core": 0, "policy": 1, "runtime": 1, "learn": 2, "sim": 3, "perception": 4, "bags": 4,
         "stack": 5, "cli": 6}


def _module(path: Path) -> str:
    parts = path.relative_to(SRC.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path) -> set[str]:
    """Every ratatouille module ``path`` imports (absolute names; deferred imports included)."""
    tree = ast.parse(path.read_text())
    me = _module(path)
    package = me if path.name == "__init__.py" else me.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                name = ".".join(base + ([node.module] if node.module else []))
            else:
                name = node.module or ""
            if name.startswith("ratatouille.") or name == "ratatouille":
                out.add(name)
                # `from ratatouille.core import state` imports the submodule too
                out.update(f"{name}.{a.name}" for a in node.names if (SRC.parent / f"{name}.{a.name}".replace(".", "/")).with_suffix(".py").exists())
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name.startswith("ratatouille."))
    return out


def _room(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "root"


MODULES = {_module(p): p for p in SRC.rglob("*.py")}


def test_every_module_lives_in_a_room():
    loose = sorted(m for m in MODULES if _room(m) not in RANKS or (_room(m) == "root" and m != "ratatouille"))
    assert not loose, f"modules outside the rooms {sorted(RANKS)}: {loose}"


def test_imports_only_go_downwards():
    wrong = []
    for mod, path in MODULES.items():
        mine = RANKS[_room(mod)]
        for target in _imports(path):
            room = _room(target)
            if room != _room(mod) and RANKS.get(room, 99) >= mine:
                wrong.append(f"{mod} imports {target} ({_room(mod)} rank {mine} -> {room} rank {RANKS.get(room)})")
    assert not wrong, "\n".join(wrong)


def test_no_import_cycle():
    graph = {m: {t for t in _imports(p) if t in MODULES} for m, p in MODULES.items()}
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(m: str) -> list[str] | None:
        state[m] = 1
        stack.append(m)
        for t in sorted(graph[m]):
            if state.get(t) == 1:
                return stack[stack.index(t):] + [t]
            if t not in state:
                cycle = visit(t)
                if cycle:
                    return cycle
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state:
            cycle = visit(m)
            assert cycle is None, "import cycle: " + " -> ".join(cycle)


@pytest.mark.parametrize("package, banned", [
    ("ratatouille.core", {"torch", "rclpy", "pyrvo", "rvo2"}),
    ("ratatouille.runtime", {"torch", "rclpy", "pyrvo", "rvo2"}),
])
def test_light_rooms_load_without_heavy_libraries(package, banned):
    """Importing every module of the room in a fresh interpreter loads none of ``banned``."""
    mods = sorted(m for m in MODULES if m == package or m.startswith(package + "."))
    code = ("import importlib, sys\n"
            f"for m in {mods!r}: importlib.import_module(m)\n"
            f"print(sorted({sorted(banned)!r} and (set({sorted(banned)!r}) & set(sys.modules))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]", f"{package} loads {out.stdout.strip()}"
