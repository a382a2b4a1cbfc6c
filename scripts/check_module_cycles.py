#!/usr/bin/env python3
"""Checks that no top-level module of a Rust crate imports a module that imports it.

Usage: scripts/check_module_cycles.py [--graph] SRC_DIR [SRC_DIR ...]

For every `.rs` file under each SRC_DIR (a crate's `src/`), the paths `crate::a::...`,
`super::...` and `self::...` (in `use` declarations, grouped ones like `use crate::{a, b::c}`
included, and inline in expressions and types) are resolved to the crate's top-level module
they lead into: `src/a.rs`, `src/a/mod.rs` and `src/a/*.rs` are all module `a`. A path to an
item re-exported at the crate root (`crate::Name` with `pub use a::Name` in `lib.rs` or
`main.rs`) counts as a use of `a`. Comments and string literals are left out. The crate root
itself is not a module of the graph (it declares and re-exports them all).

Prints each crate's modules with what they use (with --graph) and every cycle between
top-level modules; exits 1 if any crate has one, 0 otherwise, 2 on a bad argument.
"""

from __future__ import annotations

import pathlib
import re
import sys

IDENT = r"[A-Za-z_][A-Za-z0-9_]*"
ROOT_FILES = ("lib.rs", "main.rs")


def strip_comments_and_strings(text: str) -> str:
    """The source with comments, string and char literals blanked (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            depth, j = 1, i + 2
            while j < n and depth:
                if text.startswith("/*", j):
                    depth, j = depth + 1, j + 2
                elif text.startswith("*/", j):
                    depth, j = depth - 1, j + 2
                else:
                    j += 1
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c == "r" and re.match(r'r#*"', text[i:]) and not re.match(r"[A-Za-z0-9_]", text[i - 1 : i] or " "):
            m = re.match(r'r(#*)"', text[i:])
            end = '"' + m.group(1)
            j = text.find(end, i + len(m.group(0)))
            j = n if j < 0 else j + len(end)
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
        elif c == '"':
            j = i + 1
            while j < n and text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j + 1
        elif c == "'":
            # a char literal ('a', '\n', '\u{..}'), not a lifetime ('a)
            m = re.match(r"'(\\[^']*|[^'\\])'", text[i:])
            if m:
                out.append("' '")
                i += len(m.group(0))
            else:
                out.append(c)
                i += 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def module_path(src: pathlib.Path, file: pathlib.Path) -> list[str]:
    """The module path of a file: `src/a.rs` -> [a], `src/a/mod.rs` -> [a], `src/a/b.rs` ->
    [a, b], `src/lib.rs` -> []."""
    parts = list(file.relative_to(src).with_suffix("").parts)
    if parts == ["lib"] or parts == ["main"]:
        return []
    if parts[-1] == "mod":
        parts.pop()
    return parts


def use_tree_heads(tree: str) -> list[str]:
    """The first path segment of every branch of a use tree body (`{a, b::c, d::{e}}` ->
    [a, b, d]; `a::b` -> [a])."""
    tree = tree.strip()
    if not tree.startswith("{"):
        m = re.match(IDENT + "|\\*", tree)
        return [m.group(0)] if m else []
    body, depth, item, items = tree[1:], 0, [], []
    for ch in body:
        if ch == "{":
            depth += 1
        elif ch == "}":
            if depth == 0:
                break
            depth -= 1
        if ch == "," and depth == 0:
            items.append("".join(item))
            item = []
        else:
            item.append(ch)
    items.append("".join(item))
    heads = []
    for it in items:
        heads.extend(use_tree_heads(it))
    return heads


def inline_modules(code: str) -> list[tuple[int, int, str]]:
    """Inline `mod name { ... }` blocks: (start, end, name) by character offset."""
    out = []
    for m in re.finditer(r"\bmod\s+(" + IDENT + r")\s*\{", code):
        depth, j = 1, m.end()
        while j < len(code) and depth:
            if code[j] == "{":
                depth += 1
            elif code[j] == "}":
                depth -= 1
            j += 1
        out.append((m.start(), j, m.group(1)))
    return out


PATH_RE = re.compile(r"(?<![A-Za-z0-9_:])((?:crate|super|self)(?:\s*::\s*(?:super|self))*)\s*::\s*")


def references(code: str, here: list[str]) -> list[list[str]]:
    """Every `crate::`/`super::`/`self::` path of a file whose module path is `here`, as the
    absolute path of segments it names (from the crate root), one per branch of a use tree."""
    mods = inline_modules(code)
    out = []
    for m in PATH_RE.finditer(code):
        base = list(here)
        for start, end, name in mods:
            if start < m.start() < end:
                base.append(name)
        prefix = re.split(r"\s*::\s*", m.group(1))
        if prefix[0] == "crate":
            path = []
        else:
            path = list(base)
        for seg in prefix:
            if seg == "super":
                if not path:
                    break
                path.pop()
        rest = code[m.end() :]
        for head in use_tree_heads(rest):
            out.append(path + [head])
    return out


def root_reexports(code: str) -> dict[str, str]:
    """Names re-exported at the crate root (`pub use a::b::{C, D}` -> C: a, D: a; `pub use
    a::E as F` -> F: a)."""
    out = {}
    for m in re.finditer(r"\bpub\s+use\s+(?:crate::)?(" + IDENT + r")\s*::\s*([^;]*);", code):
        module, tree = m.group(1), m.group(2)
        for name in re.findall(IDENT + r"(?:\s+as\s+" + IDENT + r")?", tree):
            alias = re.split(r"\s+as\s+", name)[-1]
            if alias not in ("self", "super", "crate"):
                out[alias] = module
    return out


def crate_graph(src: pathlib.Path) -> dict[str, set[str]]:
    """Top-level module -> the top-level modules it uses."""
    files = sorted(p for p in src.rglob("*.rs") if p.is_file())
    roots = [src / f for f in ROOT_FILES if (src / f).is_file()]
    top = set()
    for f in files:
        mp = module_path(src, f)
        if mp:
            top.add(mp[0])
    for r in roots:
        code = strip_comments_and_strings(r.read_text(encoding="utf-8"))
        top.update(re.findall(r"\bmod\s+(" + IDENT + r")\s*;", code))
    reexport: dict[str, str] = {}
    for r in roots:
        reexport.update(root_reexports(strip_comments_and_strings(r.read_text(encoding="utf-8"))))
    graph: dict[str, set[str]] = {t: set() for t in top}
    for f in files:
        here = module_path(src, f)
        if not here:
            continue
        code = strip_comments_and_strings(f.read_text(encoding="utf-8"))
        for path in references(code, here):
            if not path:
                continue
            target = path[0]
            if target not in top:
                target = reexport.get(target)
            if target and target != here[0]:
                graph[here[0]].add(target)
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan), each sorted,
    each with one cycle through it as an example."""
    index, low, stack, on, out = {}, {}, [], set(), []
    counter = [0]

    def visit(v: str) -> None:
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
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
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def example_cycle(graph: dict[str, set[str]], comp: list[str]) -> list[str]:
    """A shortest cycle through the first module of a component (breadth first)."""
    start, members = comp[0], set(comp)
    prev = {start: None}
    queue = [start]
    while queue:
        v = queue.pop(0)
        for w in sorted(graph[v] & members):
            if w == start:
                path = [v]
                while prev[path[-1]] is not None:
                    path.append(prev[path[-1]])
                return list(reversed(path)) + [start]
            if w not in prev:
                prev[w] = v
                queue.append(w)
    return comp


def main(argv: list[str]) -> int:
    show = "--graph" in argv
    dirs = [a for a in argv if a != "--graph"]
    if not dirs:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    found = False
    for d in dirs:
        src = pathlib.Path(d)
        if not src.is_dir():
            print(f"{d}: not a directory", file=sys.stderr)
            return 2
        graph = crate_graph(src)
        if show:
            for m in sorted(graph):
                print(f"{d}: {m} -> {', '.join(sorted(graph[m])) or '(nothing)'}")
        comps = cycles(graph)
        if comps:
            found = True
            for c in comps:
                print(f"{d}: cycle between {', '.join(c)}: {' -> '.join(example_cycle(graph, c))}")
        else:
            print(f"{d}: no cycle between its {len(graph)} top-level modules")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
