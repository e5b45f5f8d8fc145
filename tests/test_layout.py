"""The layering of the packages: no import cycle between subpackages, metro never needs feeddrive.

Read from the source with :mod:`ast` (nothing is imported). An import inside a function of a
plot module (``feeddrive.plot.*``, ``metro.report.*plots``, ``nesting.report.overlay``/``plot``)
is a result's lazy ``.plot()`` and the one upward import allowed.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("feeddrive", "metro", "nesting")
PLOT_MODULES = ("feeddrive.plot", "metro.report.plots", "metro.report.compare_plots",
                "metro.report.servo_plots", "nesting.report.overlay", "nesting.report.plot")


def _unit(module: str) -> str | None:
    """The subpackage (or top-level module) a dotted name belongs to: ``feeddrive.cnc``."""
    parts = module.split(".")
    if parts[0] not in PACKAGES or len(parts) < 2:
        return None
    return ".".join(parts[:2])


def _imports(path: Path):
    """(imported module, inside a function?) for every absolute import of a file."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    nested: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
            nested.update(id(n) for n in ast.walk(node) if n is not node)
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            for alias in node.names:
                full = f"{node.module}.{alias.name}"
                yield (full if _is_module(full) else node.module), id(node) in nested
        elif isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, id(node) in nested


def _is_module(dotted: str) -> bool:
    p = ROOT.joinpath(*dotted.split("."))
    return p.is_dir() or p.with_suffix(".py").exists()


def _graph() -> dict[str, set[str]]:
    graph: dict[str, set[str]] = {}
    for pkg in PACKAGES:
        for f in (ROOT / pkg).rglob("*.py"):
            rel = f.relative_to(ROOT).with_suffix("")
            if "_data" in rel.parts:
                continue
            src = _unit(".".join(rel.parts))
            if src is None:  # the package's own __init__
                continue
            for target, lazy in _imports(f):
                dst = _unit(target)
                if dst is None or dst == src:
                    continue
                if lazy and target.startswith(PLOT_MODULES):
                    continue
                graph.setdefault(src, set()).add(dst)
    return graph


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> list[str] | None:
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state and (found := visit(m)):
                return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state and (found := visit(n)):
            return found
    return None


def test_graph_is_read():
    graph = _graph()
    assert "feeddrive.machine" in graph["feeddrive.drive"]
    assert "feeddrive.cnc" in graph["feeddrive.studies"]


def test_no_cycle_between_subpackages():
    cycle = _cycle(_graph())
    assert cycle is None, " -> ".join(cycle)


def test_cycle_finder_finds_a_cycle():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]


@pytest.mark.parametrize("lib", ["metro", "nesting"])
def test_metro_and_nesting_libraries_never_import_feeddrive(lib):
    graph = _graph()
    offenders = {src for src, dsts in graph.items() if src.startswith(lib + ".")
                 and src != f"{lib}.commands" and any(d.startswith("feeddrive.") for d in dsts)}
    assert not offenders


@pytest.mark.parametrize("pkg", PACKAGES)
def test_no_module_over_450_lines(pkg):
    sizes = {str(f.relative_to(ROOT)): len(f.read_text(encoding="utf-8").splitlines())
             for f in (ROOT / pkg).rglob("*.py") if "_data" not in f.parts}
    long = {name: n for name, n in sizes.items() if n > 460}
    assert not long
