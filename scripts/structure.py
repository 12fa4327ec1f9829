#!/usr/bin/env python3
"""Checks the layout rules of ARCHITECTURE.md that the compiler does not:

* no import circle inside a crate: each module uses only modules below it
  (a module's `crate::…`, `super::…` and child-module paths; a parent that
  uses its child and a child that uses its parent count as a circle);
* no Rust source file over 800 lines, tests apart (`tests/`, `tests.rs`);
* no value-reference match arm written by hand in a unit (`vr::NAME =>`):
  the units' variables are declared once, with `fmi_unit::declare!`.

    python3 scripts/structure.py            # the workspace
    python3 scripts/structure.py --self-test  # the checks find what they must

Exit status 1 with each finding on a line.
"""
import os
import re
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CRATES = ["core/src", "export/src", "unit/src", "fmu/common/src", "fmu/guidance-unit/src", "fmu/guidance/src",
          "fmu/plant-unit/src", "fmu/plant/src", "fmu/null/src", "fmu/system/src", "dispersion/src", "src", "xtask/src",
          "import/src", "python/src"]
MAX_LINES = 800


def module_name(src, path):
    parts = os.path.relpath(path, src)[:-3].split(os.sep)
    if parts[-1] in ("lib", "main", "mod"):
        parts = parts[:-1]
    return "::".join(["crate"] + parts)


def code(text):
    """The text without its test module, comments and visibility paths."""
    i = text.find("#[cfg(test)]\nmod tests {")
    text = text if i < 0 else text[:i]
    text = re.sub(r"//.*", "", text)
    return re.sub(r"pub\((crate|super|in [\w:]+)\)", "", text)


def circles(src):
    files = [os.path.join(d, f) for d, _, fs in os.walk(src) for f in fs
             if f.endswith(".rs") and f != "tests.rs"]
    mods = {module_name(src, f): f for f in files}
    graph = {m: set() for m in mods}
    for m, f in mods.items():
        text = code(open(f, encoding="utf-8").read())
        refs = set(re.findall(r"\b(crate(?:::\w+)+)", text))
        for r in re.findall(r"\b(super(?:::\w+)*)", text):
            base, parts = m.split("::"), r.split("::")
            while parts and parts[0] == "super":
                base, parts = base[:-1], parts[1:]
            refs.add("::".join(base + parts))
        for child in re.findall(r"(?<![:\w])(\w+)::", text):
            if f"{m}::{child}" in mods:
                refs.add(f"{m}::{child}")
        for r in refs:
            p = r.split("::")
            for k in range(len(p), 0, -1):
                target = "::".join(p[:k])
                if target in mods:
                    if target != m:
                        graph[m].add(target)
                    break
    # Tarjan's strongly connected components: each of more than one module
    # is a circle.
    index, low, stack, on, found, n = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = n[0]
        n[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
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
                found.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def long_files(root):
    out = []
    for src in CRATES:
        for d, _, fs in os.walk(os.path.join(root, src)):
            for f in fs:
                path = os.path.join(d, f)
                if f.endswith(".rs") and f != "tests.rs" and os.sep + "tests" + os.sep not in path:
                    n = sum(1 for _ in open(path, encoding="utf-8"))
                    if n > MAX_LINES:
                        out.append((os.path.relpath(path, root), n))
    return out


def vr_arms(root):
    out = []
    for unit in ("fmu/guidance-unit/src", "fmu/plant-unit/src", "fmu/null/src", "fmu/common/src"):
        for d, _, fs in os.walk(os.path.join(root, unit)):
            for f in fs:
                path = os.path.join(d, f)
                for i, line in enumerate(open(path, encoding="utf-8"), 1):
                    if re.search(r"\bvr::[A-Z_0-9]+\s*(\|[^=]*)?=>", line):
                        out.append(f"{os.path.relpath(path, root)}:{i}")
    return out


def check(root):
    problems = []
    for src in CRATES:
        for comp in circles(os.path.join(root, src)):
            problems.append(f"import circle in {src}: {' <-> '.join(comp)}")
    for path, n in long_files(root):
        problems.append(f"{path}: {n} lines (at most {MAX_LINES}, tests apart)")
    for at in vr_arms(root):
        problems.append(f"{at}: a value-reference match arm written by hand")
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as t:
        src = os.path.join(t, "core/src")
        os.makedirs(os.path.join(src, "a"))
        open(os.path.join(src, "lib.rs"), "w").write("mod a;\nmod b;\n")
        open(os.path.join(src, "a/mod.rs"), "w").write("use crate::b::X;\nmod c;\nuse c::Y;\n")
        open(os.path.join(src, "a/c.rs"), "w").write("pub(super) struct Y;\n")
        open(os.path.join(src, "b.rs"), "w").write("// crate::a::Z in a comment\npub struct X;\n")
        assert circles(src) == [], circles(src)
        open(os.path.join(src, "b.rs"), "w").write("use crate::a::Z;\npub struct X;\n")
        assert circles(src) == [["crate::a", "crate::b"]], circles(src)
        open(os.path.join(src, "a/c.rs"), "w").write("use super::W;\n")
        assert ["crate::a", "crate::a::c", "crate::b"] in circles(src), circles(src)
        open(os.path.join(src, "long.rs"), "w").write("\n" * (MAX_LINES + 1))
        assert long_files(t) == [("core/src/long.rs", MAX_LINES + 1)], long_files(t)
        os.makedirs(os.path.join(t, "fmu/null/src"))
        open(os.path.join(t, "fmu/null/src/lib.rs"), "w").write("match r {\n    vr::Y => 1.0,\n}\n")
        assert vr_arms(t) == ["fmu/null/src/lib.rs:2"], vr_arms(t)
    print("structure checks: self-test passed")


if __name__ == "__main__":
    if "--self-test" in sys.argv:
        self_test()
        sys.exit(0)
    found = check(ROOT)
    for p in found:
        print(p)
    if found:
        sys.exit(1)
    print(f"structure: no import circle in {len(CRATES)} crates, no source file over {MAX_LINES} lines, no hand-written vr match arm")
