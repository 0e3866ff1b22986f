"""The package layout's one direction of imports: a module imports only from its own package or
from packages below it (module-level and function-level imports alike)."""
import ast
import functools
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "ridesim"
# Lowest first. "core" are the small shared modules at the top of the package.
LAYERS = ["core", "paper", "templates", "tyres", "kinematics", "seats", "bodies", "powertrain", "vehicle", "design", "roads", "model", "ride", "studies",
          "linear", "rigs", "correlate", "reports", "examples", "api", "cli"]
CORE = {"blas", "eigen", "errors", "files", "inputs", "notes", "outputs", "interrupts", "mjlog", "progress", "registry",
        "schema"}
# The one import up the layers, each with its reason: (module, imported module) -> why.
EXCEPTIONS: dict[tuple[str, str], str] = {}


def layer(parts: list[str]) -> str:
    """The layer of ridesim.<parts...>: its package, or core/api/cli for top-level modules."""
    head = parts[0] if parts else ""
    if head in CORE:
        return "core"
    if head == "__main__":
        return "cli"
    return head if head in LAYERS else ""


def runtime_nodes(tree: ast.AST):
    """Every node of ``tree`` except those under ``if TYPE_CHECKING:`` (type-only imports)."""
    todo = [tree]
    while todo:
        n = todo.pop()
        yield n
        for c in ast.iter_child_nodes(n):
            if isinstance(c, ast.If) and "TYPE_CHECKING" in ast.unparse(c.test):
                todo.extend(c.orelse)
            else:
                todo.append(c)


def imports(path: Path, src: Path):
    for n in runtime_nodes(ast.parse(path.read_text())):
        if isinstance(n, ast.ImportFrom) and n.level == 0 and n.module and n.module.split(".")[0] == "ridesim":
            mod = n.module.split(".")[1:]
            if mod:
                yield n.lineno, mod
            else:  # from ridesim import x, y: each name a module, or an API name (or __version__)
                for a in n.names:
                    if a.name != "__version__":
                        is_module = (src / a.name).exists() or (src / f"{a.name}.py").exists()
                        yield n.lineno, [a.name] if is_module else ["api"]
        elif isinstance(n, ast.Import):
            for a in n.names:
                if a.name.startswith("ridesim."):
                    yield n.lineno, a.name.split(".")[1:]


def violations(src: Path = SRC) -> list[str]:
    out = []
    for f in sorted(src.rglob("*.py")):
        rel = f.relative_to(src).with_suffix("").parts
        if rel == ("__init__",):
            continue
        own = layer(list(rel))
        assert own, f"{f}: in no layer of {LAYERS}"
        for line, target in imports(f, src):
            t = layer(target)
            assert t, f"{f}:{line}: ridesim.{'.'.join(target)} is in no layer"
            listed = (str(f.relative_to(src)), "ridesim." + ".".join(target)) in EXCEPTIONS
            if LAYERS.index(t) > LAYERS.index(own) and not listed:
                out.append(f"{f.relative_to(src)}:{line} ({own}) imports ridesim.{'.'.join(target)} ({t})")
    return out


def test_imports_point_down_the_layers():
    assert violations() == []


def test_the_check_sees_an_upward_import(tmp_path):
    """The checker itself can fail: a model module importing a report is flagged."""
    (tmp_path / "model").mkdir()
    (tmp_path / "model" / "x.py").write_text("def f():\n    from ridesim.reports import study_page\n")
    (tmp_path / "reports").mkdir()
    (tmp_path / "reports" / "study_page.py").write_text("")
    assert violations(tmp_path) == ["model/x.py:2 (model) imports ridesim.reports (reports)"]


def module_graph(src: Path = SRC) -> dict[str, set[str]]:
    """ridesim module -> the ridesim modules it imports (module- and function-level alike).
    ``from ridesim.pkg import name`` counts as importing ``pkg.name`` where that is a module,
    else ``pkg`` (its ``__init__``)."""
    mods = {".".join(f.relative_to(src).with_suffix("").parts): f for f in src.rglob("*.py")}
    mods = {(k[: -len(".__init__")] if k.endswith(".__init__") else k): f for k, f in mods.items()}
    graph: dict[str, set[str]] = {m: set() for m in mods}
    for m, f in mods.items():
        for n in runtime_nodes(ast.parse(f.read_text())):
            targets = []
            if isinstance(n, ast.ImportFrom) and n.level == 0 and n.module and n.module.split(".")[0] == "ridesim":
                base = ".".join(n.module.split(".")[1:])
                for a in n.names:
                    sub = f"{base}.{a.name}" if base else a.name
                    targets.append(sub if sub in mods else base)
            elif isinstance(n, ast.Import):
                targets += [a.name[len("ridesim."):] for a in n.names if a.name.startswith("ridesim.")]
            graph[m] |= {t for t in targets if t in mods and t != m}
    return graph


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected groups of more than one module (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                out.append(sorted(group))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(out)


def test_no_import_circle():
    """No two modules import each other, directly or round a loop, inside a package or across."""
    assert circles(module_graph()) == []


def test_the_check_sees_a_circle_inside_a_package(tmp_path):
    (tmp_path / "model").mkdir()
    (tmp_path / "model" / "a.py").write_text("from ridesim.model import b\n")
    (tmp_path / "model" / "b.py").write_text("def f():\n    from ridesim.model.c import x\n")
    (tmp_path / "model" / "c.py").write_text("import ridesim.model.a\n")
    (tmp_path / "model" / "d.py").write_text("from ridesim.model import a\n")
    assert circles(module_graph(tmp_path)) == [["model.a", "model.b", "model.c"]]


def test_no_module_is_named_like_its_package():
    """ride/ride.py, design/design_matrix.py: a module's name does not repeat its package's."""
    bad = [str(f.relative_to(SRC)) for f in SRC.rglob("*.py")
           if f.parent != SRC and f.stem != "__init__"
           and (f.stem == f.parent.name or f.stem.startswith(f.parent.name + "_")
                or f.stem.endswith("_" + f.parent.name.rstrip("s")) or f.stem == f.parent.name.rstrip("s"))]
    assert bad == []


#: Subsystem names: each is a string in the packages that own it (and the paper's data), no other.
SUBSYSTEM_NAMES = ("rigid_ring", "envelope", "mcpherson", "five_link", "double_wishbone", "lumps")


@functools.lru_cache(maxsize=None)
def string_constants(src: Path = SRC) -> dict[str, set[str]]:
    """String constant -> the packages (or top-level modules) of ``src`` that hold it."""
    out: dict[str, set[str]] = {}
    for f in src.rglob("*.py"):
        rel = f.relative_to(src).parts
        where = rel[0] if len(rel) > 1 else f.stem
        for n in ast.walk(ast.parse(f.read_text())):
            if isinstance(n, ast.Constant) and isinstance(n.value, str):
                out.setdefault(n.value, set()).add(where)
    return out


def packages_naming(name: str, src: Path = SRC) -> set[str]:
    """The packages (or top-level modules) of src/ridesim holding ``name`` as a string constant."""
    return string_constants(src).get(name, set())


def test_a_subsystem_is_named_in_at_most_two_packages():
    """The builder, the CLI and the runs read the registries; they do not branch on a name."""
    found = {name: sorted(packages_naming(name)) for name in SUBSYSTEM_NAMES}
    assert {k: v for k, v in found.items() if len(v) > 2} == {}


def test_type_only_imports_are_not_counted(tmp_path):
    (tmp_path / "model").mkdir()
    (tmp_path / "model" / "x.py").write_text(
        "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from ridesim.reports import y\n")
    (tmp_path / "reports").mkdir()
    (tmp_path / "reports" / "y.py").write_text("")
    assert violations(tmp_path) == []
