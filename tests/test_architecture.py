"""The library's layers, checked on the source (AST only: nothing is imported or solved).

ARCHITECTURE.md draws the layers: constants / waves at the bottom, the physics subpackages above them, the
papers (``seaload.papers``) on top, the notebooks above the library.  These tests fail when

* a module outside ``seaload.papers`` imports ``seaload.papers`` (the papers are the top layer);
* a module imports an underscore-prefixed module or name from another subpackage, or reads an underscore-prefixed
  attribute of a module of another subpackage it imported (``bem._solve``): private stays private;
* a ``paper_*`` function or a ``PAPER_*`` table is defined outside ``seaload.papers``;
* two subpackages import each other, directly or through others, at module level or inside a function.

A "subpackage" is the first component below ``seaload``: ``seaload.bem3d.solve`` is in ``bem3d``,
``seaload.waves`` is its own, ``seaload.papers.a.shallow`` is in ``papers``.  The package's ``__init__``
(its lazy flat API) is not a subpackage and is left out.
"""

import ast
from pathlib import Path

import pytest

LIB = Path(__file__).resolve().parents[1] / "lib"
ROOT = "seaload"
TOP = "papers"


def module_name(path, lib=LIB):
    """Dotted module name of a file below ``lib`` (``.../bem3d/__init__.py`` -> ``seaload.bem3d``)."""
    parts = list(path.relative_to(lib).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def subpackage(module):
    """First component below ``seaload`` (None for ``seaload`` itself and for modules outside it)."""
    parts = module.split(".")
    return parts[1] if parts[0] == ROOT and len(parts) > 1 else None


def _package(path, lib):
    module = module_name(path, lib)
    return module if path.name == "__init__.py" else module.rpartition(".")[0]


def _resolve(node, package):
    """Absolute module of an ``ImportFrom`` node in ``package`` (relative levels resolved)."""
    if not node.level:
        return node.module
    base = package.split(".")
    return ".".join(base[:len(base) - node.level + 1] + ([node.module] if node.module else []))


def imports(path, lib=LIB):
    """Every import of one file, module level and inside functions: (line, target module, names).

    Relative imports are resolved against the file's package; ``from seaload import x`` (or
    ``from .. import x``) yields the target ``seaload.x`` per name, since those names are modules.
    """
    package = _package(path, lib)
    out = []
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name, ()) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            target = _resolve(node, package)
            names = tuple(a.name for a in node.names)
            if target == ROOT:        # the names are modules, except dunders such as __version__
                out += [(node.lineno, f"{ROOT}.{n}", ()) for n in names if not n.startswith("__")]
                out += [(node.lineno, ROOT, (n,)) for n in names if n.startswith("__")]
            else:
                out.append((node.lineno, target, names))
    return out


def is_module(name, lib=LIB):
    """True if the dotted ``name`` is a module or package of the library below ``lib``."""
    path = lib.joinpath(*name.split("."))
    return path.with_suffix(".py").is_file() or (path / "__init__.py").is_file()


def private_attributes(path, lib=LIB):
    """(line, module, attribute) of every ``alias._name`` read where ``alias`` is an imported library module."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    aliases, package = {}, _package(path, lib)
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            target = _resolve(node, package)
            for a in node.names:
                if is_module(f"{target}.{a.name}", lib):
                    aliases[a.asname or a.name] = f"{target}.{a.name}"
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.asname and is_module(a.name, lib):
                    aliases[a.asname] = a.name
    return [(node.lineno, aliases[node.value.id], node.attr) for node in ast.walk(tree)
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases
            and _private(node.attr)]


def library_files(lib=LIB):
    return sorted((lib / ROOT).rglob("*.py"))


def _private(name):
    return name.startswith("_") and not name.startswith("__")


def violations(lib=LIB):
    """{rule: [message, ...]} over every module of the library below ``lib``."""
    found = {"imports the papers": [], "private import": [], "paper name outside papers": [], "cycle": []}
    edges = {}
    for path in library_files(lib):
        source = module_name(path, lib)
        here = subpackage(source)
        rel = path.relative_to(lib)
        for line, target, names in imports(path, lib):
            there = subpackage(target)
            if there is None:
                continue
            if there == TOP and here != TOP:
                found["imports the papers"].append(f"{rel}:{line} imports {target}")
            if here is not None and there != here:
                private = [p for p in target.split(".")[1:] if _private(p)] + [n for n in names if _private(n)]
                if private:
                    found["private import"].append(f"{rel}:{line} takes {', '.join(private)} from {target}")
                edges.setdefault(here, {}).setdefault(there, f"{rel}:{line}")
        for line, target, attr in private_attributes(path, lib):
            if here is not None and subpackage(target) != here:
                found["private import"].append(f"{rel}:{line} reads {attr} of {target}")
        if here != TOP:
            tree = ast.parse(path.read_text(encoding="utf-8"))
            for node in ast.walk(tree):
                if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and \
                        node.name.lower().startswith("paper_"):
                    found["paper name outside papers"].append(f"{rel}:{node.lineno} defines {node.name}")
                elif isinstance(node, (ast.Assign, ast.AnnAssign)):
                    for t in (node.targets if isinstance(node, ast.Assign) else [node.target]):
                        if isinstance(t, ast.Name) and t.id.startswith("PAPER_"):
                            found["paper name outside papers"].append(f"{rel}:{node.lineno} defines {t.id}")
    found["cycle"] = [f"{', '.join(comp)} import each other, e.g. {' -> '.join(c)} "
                      f"({', '.join(edges[x][y] for x, y in zip(c, c[1:]))})" for comp, c in cycles(edges)]
    return found, edges


def cycles(edges):
    """(members, one cycle through them: nodes, first == last) per strongly connected component of > 1 node."""
    index, low, stack, on, comps, counter = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                comps.append(sorted(comp))

    for v in sorted(edges):
        if v not in index:
            visit(v)
    out = []
    for comp in comps:
        members, start = set(comp), comp[0]
        path, seen = [start], {start}
        while True:                        # walk inside the component until a node repeats
            nxt = sorted(w for w in edges.get(path[-1], {}) if w in members)
            step = next((w for w in nxt if w == start), None) or next((w for w in nxt if w not in seen), nxt[0])
            path.append(step)
            if step in seen:
                out.append((comp, path[path.index(step):]))
                break
            seen.add(step)
    return out


FOUND, EDGES = violations()


@pytest.mark.parametrize("rule", sorted(FOUND))
def test_layers(rule):
    assert not FOUND[rule], f"{rule}:\n" + "\n".join(FOUND[rule])


def test_the_checks_see_what_they_check(tmp_path):
    """A made-up library with one violation of each rule: every rule reports it (the tests above can fail)."""
    pkg = tmp_path / ROOT
    for sub in ("low", "high", "papers"):
        (pkg / sub).mkdir(parents=True)
        (pkg / sub / "__init__.py").write_text("")
    (pkg / "__init__.py").write_text("")
    (pkg / "low" / "_private.py").write_text("x = 1\n")
    (pkg / "low" / "core.py").write_text("PAPER_X = {}\n\ndef f():\n    from ..high import g\n")
    (pkg / "high" / "core.py").write_text("from ..low import _private\nfrom ..low.core import _hidden\n"
                                          "from ..low import core\n\ndef paper_y():\n    from .. import papers\n"
                                          "    return core._hidden\n")
    (pkg / "papers" / "a.py").write_text("import numpy\n\nPAPER_OK = {}\n\ndef paper_ok():\n    pass\n")
    found, edges = violations(tmp_path)
    assert found["imports the papers"] == ["seaload/high/core.py:6 imports seaload.papers"]
    assert sorted(found["private import"]) == ["seaload/high/core.py:1 takes _private from seaload.low",
                                               "seaload/high/core.py:2 takes _hidden from seaload.low.core",
                                               "seaload/high/core.py:7 reads _hidden of seaload.low.core"]
    assert sorted(found["paper name outside papers"]) == ["seaload/high/core.py:5 defines paper_y",
                                                          "seaload/low/core.py:1 defines PAPER_X"]
    assert found["cycle"] == ["high, low import each other, e.g. high -> low -> high "
                              "(seaload/high/core.py:1, seaload/low/core.py:4)"]
