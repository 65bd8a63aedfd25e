"""The package's shape: layers that import downward only, no import cycles, one error base."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import pytest

import placement.errors

PACKAGE = Path(__file__).resolve().parents[1] / "placement"

LAYERS = (
    ("placement.errors", "placement.files", "placement.lock"),
    ("placement.geometry",),
    ("placement.robot",),
    ("placement.path",),
    ("placement.cell",),
    ("placement.fitness",),
    ("placement.search",),
    ("placement.scene",),
    ("placement.sim",),
    ("placement.api",),
    ("placement.runs",),
    ("placement.cli",),
)
"""Bottom to top (docs/architecture.md); a module may import its own layer and those below."""


def _modules() -> dict[str, Path]:
    out = {}
    for p in PACKAGE.rglob("*.py"):
        rel = p.relative_to(PACKAGE.parent).with_suffix("")
        name = ".".join(rel.parts)
        out[name.removesuffix(".__init__")] = p
    return out


def _imports(name: str, path: Path, modules: dict[str, Path]) -> set[str]:
    """Package modules imported anywhere in the file (function level included)."""
    base = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        targets: list[str] = []
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            mod = node.module or ""
            if node.level:
                b = base
                for _ in range(node.level - 1):
                    b = b.rpartition(".")[0]
                mod = f"{b}.{mod}" if mod else b
            targets = [mod] + [f"{mod}.{a.name}" for a in node.names]
        for t in targets:
            while t and t not in modules:
                t = t.rpartition(".")[0]
            if t.startswith("placement") and t not in (name, "placement"):
                found.add(t)
    return found


def _layer(name: str) -> int:
    for i, roots in enumerate(LAYERS):
        if any(name == r or name.startswith(r + ".") for r in roots):
            return i
    raise AssertionError(f"{name}: in no layer; add it to LAYERS and docs/architecture.md")


MODULES = _modules()
GRAPH = {m: _imports(m, p, MODULES) for m, p in MODULES.items()}


def _upward(graph: dict[str, set[str]]) -> tuple[list[str], int]:
    """The imports of a layer above the importer, and how many imports were checked."""
    bad, checked = [], 0
    for mod, deps in graph.items():
        if mod == "placement":  # the lazy top-level API re-exports from the top layers
            continue
        for dep in deps:
            checked += 1
            if _layer(dep) > _layer(mod):
                bad.append(f"{mod} imports {dep}, a layer above it")
    return bad, checked


def test_every_module_is_in_a_layer_and_imports_downward_only():
    bad, checked = _upward(GRAPH)
    assert not bad
    assert checked > 150, checked


def test_no_import_cycles():
    state: dict[str, int] = {}
    cycles = []

    def visit(m: str, stack: list[str]) -> None:
        state[m] = 1
        for d in GRAPH[m]:
            if d == "placement" or m.startswith(d + "."):  # a package's own __init__
                continue
            if state.get(d) == 1:
                cycles.append([*stack[stack.index(d) :], d] if d in stack else [m, d])
            elif d not in state:
                visit(d, [*stack, d])
        state[m] = 2

    for m in sorted(GRAPH):
        if m not in state:
            visit(m, [m])
    assert not cycles, cycles


def test_the_layer_test_can_fail():
    """An upward import (the fitness importing the scene layer, as it once did) is caught."""
    graph = {**GRAPH, "placement.fitness.evaluation": {"placement.scene.scene"}}
    bad, _ = _upward(graph)
    assert bad == ["placement.fitness.evaluation imports placement.scene.scene, a layer above it"]


def test_every_exception_class_derives_from_placement_error():
    found = 0
    for path in MODULES.values():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ClassDef) and node.name.endswith("Error"):
                assert path.name == "errors.py", f"{path}: {node.name} outside placement.errors"
                found += 1
    classes = [
        c
        for _, c in inspect.getmembers(placement.errors, inspect.isclass)
        if c.__module__ == "placement.errors"
    ]
    assert found == len(classes) >= 10
    assert all(issubclass(c, placement.errors.PlacementError) for c in classes)


@pytest.mark.parametrize("name", placement.__all__)
def test_the_library_api_exports(name):
    assert getattr(placement, name) is not None


def test_the_readme_library_example_runs(tmp_path, monkeypatch):
    """The Library section's example, run as written (from the repository root)."""
    root = PACKAGE.parent
    text = (root / "README.md").read_text()
    block = text.split("## Library", 1)[1].split("```python\n", 1)[1].split("```", 1)[0]
    assert 5 <= len(block.strip().splitlines()) <= 12
    video = tmp_path / "example.mp4"
    monkeypatch.chdir(root)
    printed: list[str] = []
    namespace = {"print": lambda *a: printed.append(" ".join(map(str, a)))}
    exec(compile(block.replace("renders/example.mp4", str(video)), "README.md", "exec"), namespace)
    assert printed[0].startswith("stored placement: ") and float(printed[0].split()[-1]) > 0
    assert printed[1].startswith("found: ") and float(printed[1].split()[1]) > 0
    assert printed[2] == "validate: PASS"
    assert video.stat().st_size > 1000
