"""The layout keeps the data flow readable: no import cycles among the package's modules (from
their own import statements, those inside functions included: a lazy import is still a
dependency), no module over 600 lines and no function or method over 80 (counted from its
``def`` line to its last line, as ast's ``lineno``/``end_lineno`` give them)."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PKG = "dsm_symbolic"
MAX_LINES = 600
MAX_FUNCTION_LINES = 80
#: functions still over the limit whose split is under way separately; an entry leaves this set
#: when its function is split (the test below fails on a name that no longer exists)
NOT_YET_SPLIT: set = set()  # functions allowed over the limit for now: none


def _modules():
    out = {}
    for p in sorted((ROOT / PKG).rglob("*.py")):
        parts = list(p.relative_to(ROOT).with_suffix("").parts)
        is_pkg = parts[-1] == "__init__"
        if is_pkg:
            parts = parts[:-1]
        out[".".join(parts)] = (p, is_pkg)
    return out


def _graph(mods):
    def known(name):
        while name and name not in mods:
            name = name.rpartition(".")[0]
        return name or None

    graph = {m: set() for m in mods}
    for m, (p, is_pkg) in mods.items():
        base = m.split(".") if is_pkg else m.split(".")[:-1]
        for n in ast.walk(ast.parse(p.read_text())):
            targets = []
            if isinstance(n, ast.Import):
                targets = [a.name for a in n.names]
            elif isinstance(n, ast.ImportFrom):
                stem = ".".join(base[:len(base) - n.level + 1] + [n.module] if n.module else
                                base[:len(base) - n.level + 1]) if n.level else (n.module or "")
                targets = [f"{stem}.{a.name}" if f"{stem}.{a.name}" in mods else stem for a in n.names]
            for t in targets:
                t = known(t) if t.startswith(PKG) else None
                if t and t != m:
                    graph[m].add(t)
    return graph


def _cycles(graph):
    """Strongly connected groups of more than one module (Tarjan, iterative)."""
    index, low, on, stack, out, counter = {}, {}, set(), [], [], [0]
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter[0]
        counter[0] += 1
        stack.append(root)
        on.add(root)
        while work:
            v, it = work[-1]
            w = next(it, None)
            if w is not None:
                if w not in index:
                    index[w] = low[w] = counter[0]
                    counter[0] += 1
                    stack.append(w)
                    on.add(w)
                    work.append((w, iter(sorted(graph[w]))))
                elif w in on:
                    low[v] = min(low[v], index[w])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[v])
            if low[v] == index[v]:
                group = []
                while True:
                    x = stack.pop()
                    on.discard(x)
                    group.append(x)
                    if x == v:
                        break
                if len(group) > 1:
                    out.append(sorted(group))
    return out


def test_the_checker_finds_a_cycle():
    assert _cycles({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == [["a", "b", "c"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_the_package_has_no_import_cycle():
    graph = _graph(_modules())
    assert sum(len(v) for v in graph.values()) > 100  # the imports were read
    assert _cycles(graph) == []


def test_no_module_is_over_the_size_limit():
    long = sorted((len(p.read_text().splitlines()), m) for m, (p, _) in _modules().items()
                  if len(p.read_text().splitlines()) > MAX_LINES)
    assert long == []


def _function_lengths(module, text):
    """``(qualified name, lines)`` of every function and method in ``text`` (nested ones too)."""
    out = []

    def walk(node, prefix):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
                name = f"{prefix}.{child.name}"
                if not isinstance(child, ast.ClassDef):
                    out.append((name, child.end_lineno - child.lineno + 1))
                walk(child, name)
            else:
                walk(child, prefix)

    walk(ast.parse(text), module)
    return out


def test_the_function_length_counts_from_def_to_last_line():
    body = "".join(f"    x{i} = {i}\n" for i in range(79))
    text = f"class K:\n    def short(self):\n        return 1\n\n\ndef f():\n{body}\n\ndef g():\n{body}    return 0\n"
    assert _function_lengths("m", text) == [("m.K.short", 2), ("m.f", 80), ("m.g", 81)]


def test_no_function_is_over_the_size_limit():
    lengths = [(name, n) for m, (p, _) in _modules().items() for name, n in _function_lengths(m, p.read_text())]
    assert len(lengths) > 1000  # the functions were read
    names = {name for name, _ in lengths}
    assert NOT_YET_SPLIT <= names, f"no such function (split? remove it here): {sorted(NOT_YET_SPLIT - names)}"
    long = sorted((n, name) for name, n in lengths if n > MAX_FUNCTION_LINES and name not in NOT_YET_SPLIT)
    assert long == []


# -- where modules live, and where names live ---------------------------------------------------

#: the only modules at the root of the package: the command line, the version, the exceptions
ROOT_MODULES = {"__init__.py", "cli.py", "errors.py"}
#: what else imports the package's names (a name imported through a re-export is one there too)
CALLERS = ("tests", "proofs", "bench", "examples")


def _absolute(mod, is_pkg, node):
    """The module an ``ImportFrom`` names, absolute."""
    if not node.level:
        return node.module or ""
    base = mod.split(".") if is_pkg else mod.split(".")[:-1]
    head = base[:len(base) - node.level + 1]
    return ".".join(head + ([node.module] if node.module else []))


def _defined(tree):
    """Names a module binds at its top level other than by an import."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            out.add(node.name)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            out.add(node.id)
    return out


def _used(tree):
    """Names a module reads (``__all__`` strings are not a use: listing a name is re-exporting it)."""
    return {n.id for n in ast.walk(tree) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load)}


def _package_imports(mods, mod, is_pkg, tree):
    """``(node, module, name, bound_as)`` of every name imported from the package (no submodules)."""
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            src = _absolute(mod, is_pkg, node)
            if not src.startswith(PKG):
                continue
            for a in node.names:
                if a.name != "*" and f"{src}.{a.name}" not in mods:
                    yield node, src, a.name, a.asname or a.name


def _module_aliases(mods, mod, is_pkg, tree):
    """``{local name: module}`` for modules of the package bound to a name."""
    out = {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.asname and a.name in mods:
                    out[a.asname] = a.name
        elif isinstance(node, ast.ImportFrom):
            src = _absolute(mod, is_pkg, node)
            for a in node.names:
                if f"{src}.{a.name}" in mods:
                    out[a.asname or a.name] = f"{src}.{a.name}"
    return out


def _re_exports():
    """Every way a name is passed on by a module that does not define it: imported and left unused
    (kept for others to import), served by a module ``__getattr__``, imported by a caller from a
    module that only imports it, or read as an attribute of a module that imports it unused."""
    mods = _modules()
    trees = {m: ast.parse(p.read_text()) for m, (p, _) in mods.items()}
    only_imported = {m: set() for m in mods}
    unused = {m: set() for m in mods}  # imported, not used: kept for others only
    found = []
    for m, (p, is_pkg) in mods.items():
        tree, used, defined = trees[m], _used(trees[m]), _defined(trees[m])
        if any(isinstance(n, ast.FunctionDef) and n.name == "__getattr__" for n in tree.body):
            found.append(f"{m}: a module __getattr__ serves names of other modules")
        for node, src, name, bound in _package_imports(mods, m, is_pkg, tree):
            if bound not in defined:
                only_imported[m].add(bound)
            if bound not in used:
                unused[m].add(bound)
                found.append(f"{m}:{node.lineno}: imports {name} from {src} and does not use it")
    callers = dict((m, (p, pkg, trees[m])) for m, (p, pkg) in mods.items())
    for d in CALLERS:
        for p in sorted((ROOT / d).rglob("*.py")):
            if "__pycache__" not in p.parts:
                callers[".".join(p.relative_to(ROOT).with_suffix("").parts)] = (p, False, ast.parse(p.read_text()))
    for m, (p, is_pkg, tree) in callers.items():
        for node, src, name, _ in _package_imports(mods, m, is_pkg, tree):
            if name in only_imported.get(src, ()):
                found.append(f"{m}:{node.lineno}: imports {name} through {src}, which only imports it")
        aliases = _module_aliases(mods, m, is_pkg, tree)
        for n in ast.walk(tree):
            if isinstance(n, ast.Attribute) and isinstance(n.value, ast.Name) and n.value.id in aliases:
                src = aliases[n.value.id]
                # a dependency read (or patched) where the module looks it up is no re-export
                if n.attr in unused[src] and f"{src}.{n.attr}" not in mods:
                    found.append(f"{m}:{n.lineno}: reads {n.attr} from {src}, which only imports it")
    return found


def test_the_root_holds_only_the_command_line():
    assert sorted(p.name for p in (ROOT / PKG).glob("*.py")) == sorted(ROOT_MODULES)


def test_every_package_says_what_it_owns():
    quiet = []
    for m, (p, is_pkg) in _modules().items():
        doc = ast.get_docstring(ast.parse(p.read_text())) if is_pkg else None
        if is_pkg and len((doc or "").split()) < 25:  # a paragraph, not a title
            quiet.append(m)
    assert quiet == []


def test_the_re_export_check_finds_one(tmp_path, monkeypatch):
    pkg = tmp_path / PKG
    (pkg / "a").mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "a" / "__init__.py").write_text('"""A."""\n')
    (pkg / "a" / "home.py").write_text("def f():\n    return 1\n")
    (pkg / "a" / "facade.py").write_text("from .home import f\n")
    (pkg / "user.py").write_text("from .a.facade import f\n\nprint(f())\n")
    monkeypatch.setattr(__import__(__name__), "ROOT", tmp_path)
    found = _re_exports()
    assert any("a.facade:1: imports f from dsm_symbolic.a.home and does not use it" in x for x in found)
    assert any("user:1: imports f through dsm_symbolic.a.facade" in x for x in found)


def test_no_module_re_exports_a_name():
    assert _re_exports() == []
