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
NOT_YET_SPLIT = {"dsm_symbolic.reading.latex.scan._Scan.seq", "dsm_symbolic.reading.latex.second_reader.normalise"}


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
