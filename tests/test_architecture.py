"""The package's shape: layers that import downward only, no import cycles, one error base."""

from __future__ import annotations

import ast
import inspect
import re
from pathlib import Path

import pytest

import placement.errors

PACKAGE = Path(__file__).resolve().parents[1] / "placement"

LAYERS = (
    ("placement.errors", "placement.checks", "placement.files", "placement.lock"),
    ("placement.geometry",),
    ("placement.robot",),
    ("placement.path",),
    ("placement.cell",),
    ("placement.fitness",),
    ("placement.search",),
    ("placement.scene",),
    ("placement.sim",),
    ("placement.workflow",),
    ("placement.api",),
    ("placement.runs",),
    ("placement.export",),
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
            # `from placement.sim import render` imports the module placement.sim.render;
            # `from placement import optimize` imports the package root (the api): the name
            # is then no module, and the import counts as one of `placement` itself.
            targets = [
                f"{mod}.{a.name}" if f"{mod}.{a.name}" in modules else mod for a in node.names
            ]
        for t in targets:
            while t and t not in modules:
                t = t.rpartition(".")[0]
            if t.startswith("placement") and t != name:
                found.add(t)
    return found


def _layer(name: str) -> int:
    if name == "placement":  # the root re-exports the api: importing it is importing the api
        return next(i for i, roots in enumerate(LAYERS) if "placement.api" in roots)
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


FAKE_GEOMETRY = """
import placement
import placement.errors
from placement import errors
from placement.geometry import rotations
from placement import optimize


def f():
    from placement.api import render
    import placement.api
"""


@pytest.mark.parametrize(
    ("line", "caught"),
    [
        ("import placement", True),
        ("from placement import optimize", True),
        ("from placement.api import render", True),
        ("import placement.api", True),
        ("import placement.errors", False),
        ("from placement import errors", False),
        ("from placement.geometry import rotations", False),
    ],
)
def test_an_import_of_the_package_root_from_below_the_api_is_caught(tmp_path, line, caught):
    """A fake geometry module that imports the root (``from placement import optimize``,
    which loads the api) is an upward import; a leaf or its own layer by the root's name
    (``from placement import errors``) is not. Fails if `_imports` drops bare ``placement``
    again (the blind spot of the first version) or mistakes a submodule for the root."""
    fake = tmp_path / "fake.py"
    fake.write_text(line + "\n")
    name = "placement.geometry.fake"
    deps = _imports(name, fake, {**MODULES, name: fake})
    bad, checked = _upward({name: deps})
    assert checked == 1, deps
    assert bool(bad) is caught, (line, deps, bad)


def test_the_fake_module_with_every_import_kind_is_caught_once_per_upward_import(tmp_path):
    """All the kinds in one file: ``import placement``, ``from placement import optimize``
    (both the root) and the api imported inside a function are upward; the rest are not."""
    fake = tmp_path / "fake.py"
    fake.write_text(FAKE_GEOMETRY)
    name = "placement.geometry.fake"
    deps = _imports(name, fake, {**MODULES, name: fake})
    assert deps == {
        "placement",
        "placement.api",
        "placement.errors",
        "placement.geometry.rotations",
    }
    bad, _ = _upward({name: deps})
    assert sorted(bad) == [
        "placement.geometry.fake imports placement, a layer above it",
        "placement.geometry.fake imports placement.api, a layer above it",
    ]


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
    """Each name of the root is the api's (or the errors') own object, a class or a
    function, documented; fails if the root's lazy loader points a name elsewhere."""
    import placement.api

    home = placement.errors if name.endswith("Error") else placement.api
    obj = getattr(placement, name)
    assert obj is getattr(home, name)
    assert inspect.isclass(obj) or inspect.isfunction(obj), (name, obj)
    assert (obj.__doc__ or "").strip(), f"{name}: no docstring"


def test_the_root_exports_the_api_and_the_error_base():
    """One list of the public API: the root's names are ``api.__all__`` (the error kinds a
    user catches among them), so that the two lists cannot drift apart again."""
    import placement.api

    errors = {n for n in placement.__all__ if n.endswith("Error")}
    assert list(placement.__all__) == list(placement.api.__all__)
    assert "PlacementError" in errors and errors <= set(placement.errors.__all__)
    with pytest.raises(AttributeError, match="no attribute 'bogus'"):
        placement.bogus  # noqa: B018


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


def _listed_modules(text: str) -> list[str]:
    """The modules of docs/architecture.md's "Modules by layer" list, in order."""
    section = text.split("## Modules by layer", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"^- `(placement(?:\.[\w]+)*)`: \S", section, flags=re.MULTILINE)


def test_architecture_md_lists_every_module_once_by_layer():
    """docs/architecture.md lists each module of the tree once, one line each, under its
    layer in bottom-to-top order; fails when a module is added, removed or renamed without
    the list (so the list cannot rot)."""
    listed = _listed_modules((PACKAGE.parent / "docs" / "architecture.md").read_text())
    assert len(listed) == len(set(listed)), [m for m in listed if listed.count(m) > 1]
    assert set(listed) == set(MODULES), {
        "missing": sorted(set(MODULES) - set(listed)),
        "gone": sorted(set(listed) - set(MODULES)),
    }
    layers = [_layer(m) if m != "placement" else 0 for m in listed]
    assert layers == sorted(layers), "listed out of layer order"


def test_the_module_list_test_can_fail():
    """A module missing from the list, or listed twice, is found."""
    text = "## Modules by layer\n- `placement.errors`: errors.\n- `placement.errors`: again.\n"
    assert _listed_modules(text) == ["placement.errors", "placement.errors"]
    assert "placement.geometry.pose" not in _listed_modules(text)
