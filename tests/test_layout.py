"""The package's layout keeps its promises: data flows one way, the analysis reads an arm's data only
through the Arm it is given, modules stay small, and the public API is what the docs say."""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest

import yumi_pin

SRC = Path(yumi_pin.__file__).parent
MODULES = sorted(p for p in SRC.rglob("*.py") if "__pycache__" not in p.parts)

#: The layers, lowest first: a module may import from its own layer and the ones before it.
LAYERS = [
    {"tolerances", "resolution", "vocabulary", "errors", "validation", "immutable", "files"},
    {"arms", "geometry"},
    {"kinematics", "pose_files"},
    {"redundancy"},
    {"singularities"},
    {"inverse"},
    {"batch"},
    {"atlas"},
    {"seed"},
    {"viz", "loaders"},
    {"cli"},
]
#: The analysis: it must not know which arm it analyses.
ANALYSIS = ("geometry", "kinematics", "redundancy", "singularities", "inverse", "batch", "atlas")


def _part(path: Path) -> str:
    rel = path.relative_to(SRC)
    return rel.parts[0].removesuffix(".py")


def _layer(part: str) -> int | None:
    return next((i for i, names in enumerate(LAYERS) if part in names), None)


def _imports(tree: ast.AST) -> list[str]:
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("yumi_pin"):
            out.append(node.module)
        elif isinstance(node, ast.Import):
            out += [a.name for a in node.names if a.name.startswith("yumi_pin")]
    return out


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_data_flows_one_way(path):
    own = _layer(_part(path))
    if own is None:  # the package's __init__ and __main__ sit on top of everything
        return
    for module in _imports(ast.parse(path.read_text(encoding="utf-8"))):
        parts = module.split(".")
        if len(parts) < 2:
            assert _part(path) == "cli", f"{path.name} imports the top-level package"
            continue
        target = _layer(parts[1])
        assert target is not None and target <= own, f"{path.relative_to(SRC)} imports {module}"


def _docstrings(tree: ast.AST) -> set[int]:
    ids = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Module | ast.ClassDef | ast.FunctionDef | ast.AsyncFunctionDef):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
                ids.add(id(body[0].value))
    return ids


ANALYSIS_MODULES = [p for p in MODULES if _part(p) in ANALYSIS]
YUMI_NAMES = {"YUMI", "DIMENSIONS", "table1", "SEED_TO_ABB_AXIS", "LIMITS_DEG", "variant"}


@pytest.mark.parametrize("path", ANALYSIS_MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_the_analysis_reads_arm_data_only_through_an_arm(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docs = _docstrings(tree)
    where = str(path.relative_to(SRC))
    for module in _imports(tree):
        assert not module.startswith("yumi_pin.arms.yumi"), f"{where} imports {module}"
    case_names = set(yumi_pin.YUMI.cases.names)
    for node in ast.walk(tree):
        if isinstance(node, ast.Name | ast.alias):
            name = node.id if isinstance(node, ast.Name) else (node.asname or node.name)
            assert name not in YUMI_NAMES, f"{where}: uses {name}"
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docs:
            assert node.value not in case_names, f"{where}: names the case {node.value!r}"
        # a joint picked by a literal index (q[1] for q2): the arm's data must say which joint
        if (
            isinstance(node, ast.Subscript)
            and isinstance(node.value, ast.Name)
            and node.value.id in ("q", "x")
        ):
            literal = isinstance(node.slice, ast.Constant) and isinstance(node.slice.value, int)
            assert not literal, f"{where}: {ast.unparse(node)}"  # q[None] (a new axis) is no joint


def test_yumi_data_lives_in_one_place():
    data = SRC / "arms" / "yumi"
    assert sorted(p.name for p in data.iterdir() if p.suffix in (".py", ".csv")) == [
        "__init__.py",
        "cases.csv",
    ]


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(SRC)))
def test_modules_stay_small(path):
    lines = len(path.read_text(encoding="utf-8").splitlines())
    assert lines <= 400, f"{path.relative_to(SRC)} has {lines} lines: split it by job"


def test_the_public_api():
    assert len(yumi_pin.__all__) <= 45  # a small top level; the rest lives in the subpackages
    for name in yumi_pin.__all__:
        assert hasattr(yumi_pin, name), name
    for name, home in yumi_pin.MOVED.items():  # the names that moved still work, and say where they went
        assert name not in yumi_pin.__all__
        with pytest.warns(DeprecationWarning, match=f"yumi_pin.{name} is {home}.{name} now"):
            moved = getattr(yumi_pin, name)
        assert moved is getattr(importlib.import_module(home), name)
    for core in ("Arm", "YUMI", "State", "fk", "jacobian", "classify", "arm_angle", "Classification"):
        assert core in yumi_pin.__all__
    # YuMi's 0.1 constants stay readable, from the arm
    assert yumi_pin.NQ == 7 and yumi_pin.LOWER_LIMITS is yumi_pin.YUMI.lower
    assert yumi_pin.CASES["B1b"] == ((5, 7), (1, 3)) and yumi_pin.DIMENSIONS.f == yumi_pin.YUMI.length
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        yumi_pin.nope  # noqa: B018


def _import_graph() -> dict[str, set[str]]:
    """Every module of the package and the package modules it imports, anywhere in its code
    (function-level imports included): ``from yumi_pin.a import b`` is an edge to ``yumi_pin.a.b``
    where that is a module, else to ``yumi_pin.a``."""
    names = {}
    for path in MODULES:
        rel = path.relative_to(SRC).with_suffix("")
        parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
        names[path] = ".".join(("yumi_pin", *parts))
    known = set(names.values())
    graph: dict[str, set[str]] = {}
    for path, name in names.items():
        edges = graph.setdefault(name, set())
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and node.module and node.module.startswith("yumi_pin"):
                for alias in node.names:
                    sub = f"{node.module}.{alias.name}"
                    edges.add(sub if sub in known else node.module)
            elif isinstance(node, ast.Import):
                edges |= {a.name for a in node.names if a.name.startswith("yumi_pin")}
        edges.discard(name)
        edges &= known
    return graph


def test_no_import_circles():
    graph = _import_graph()
    graph.pop("yumi_pin", None)  # the top level imports the API from everything below it
    cycles = []
    state: dict[str, int] = {}

    def visit(node: str, stack: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                cycles.append([*stack[stack.index(nxt) :], nxt])
            elif nxt not in state:
                visit(nxt, [*stack, nxt])
        state[node] = 2

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    assert not cycles, "import circles: " + "; ".join(" -> ".join(c) for c in cycles)
