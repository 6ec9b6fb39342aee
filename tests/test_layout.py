"""The layout keeps the data flow readable: no import cycles among the package's modules (from
their own import statements, those inside functions included: a lazy import is still a
dependency), and no module over 600 lines."""

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PKG = "dsm_symbolic"
MAX_LINES = 600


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
