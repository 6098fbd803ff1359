#!/usr/bin/env python3
"""Fails on an include that runs up the layers (run by CTest as LayerIncludes).

The allowed dependencies are read from the link graph itself, the rigforge_add_layer(...) calls in
src/CMakeLists.txt, so the table cannot drift from what CMake links. A layer L may include
"rigforge/M/..." when M is L, a layer L links (PUBLIC_DEPS or PRIVATE_DEPS), or a layer reached from one of
those through PUBLIC_DEPS only (what CMake's usage requirements give L). Checked:
  * include/rigforge/L/*.hpp and src/L/*: every "rigforge/M/..." include is allowed for L and names a file
    that exists;
  * public headers include only public headers ("rigforge/..."), never a private one of src/;
  * a private header (src/L/*.hpp, included by file name) is included only from src/L/ and tests/L/.
Usage: check-layers.py [REPOSITORY]   (--print-table prints the allowed table instead)
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)
LAYER_CALL = re.compile(r"rigforge_add_layer\(\s*(\w+)([^)]*)\)", re.DOTALL)


def read_graph(root):
    """{layer: (public deps, private deps)} over rigforge layers only, from src/CMakeLists.txt."""
    text = re.sub(r"#[^\n]*", "", (root / "src" / "CMakeLists.txt").read_text())
    graph = {}
    for name, arguments in LAYER_CALL.findall(text):
        deps = {"PUBLIC_DEPS": [], "PRIVATE_DEPS": []}
        section = None
        for word in arguments.split():
            if word in deps:
                section = word
            elif section and word.startswith("rigforge::"):
                deps[section].append(word[len("rigforge::"):])
        graph[name] = (deps["PUBLIC_DEPS"], deps["PRIVATE_DEPS"])
    return graph


def allowed_table(graph):
    def public_closure(layer, seen):
        for dep in graph[layer][0]:
            if dep not in seen:
                seen.add(dep)
                public_closure(dep, seen)
        return seen

    table = {}
    for layer, (public, private) in graph.items():
        allowed = {layer}
        for dep in public + private:
            allowed.add(dep)
            public_closure(dep, allowed)
        table[layer] = allowed
    return table


def check_acyclic(graph):
    errors = []
    state = {}

    def visit(layer, path):
        if state.get(layer) == "done":
            return
        if state.get(layer) == "open":
            errors.append("src/CMakeLists.txt: the layers link in a cycle: " + " -> ".join(path + [layer]))
            return
        state[layer] = "open"
        for dep in graph[layer][0] + graph[layer][1]:
            if dep in graph:
                visit(dep, path + [layer])
        state[layer] = "done"

    for layer in graph:
        visit(layer, [])
    return errors


def sources_of(directory):
    return sorted(p for p in directory.glob("*") if p.suffix in (".hpp", ".cpp", ".h"))


def main():
    arguments = [a for a in sys.argv[1:] if not a.startswith("--")]
    root = pathlib.Path(arguments[0] if arguments else pathlib.Path(__file__).resolve().parent.parent)
    graph = read_graph(root)
    table = allowed_table(graph)
    if "--print-table" in sys.argv:
        for layer in graph:
            print(f"{layer}: {', '.join(sorted(table[layer] - {layer})) or '-'}")
        return 0

    errors = check_acyclic(graph)
    for unknown in sorted({d for p, q in graph.values() for d in p + q} - graph.keys()):
        errors.append(f"src/CMakeLists.txt: rigforge::{unknown} is linked but is not a layer")
    private = {}  # private header file name -> its layer
    for layer in graph:
        for header in (root / "src" / layer).glob("*.hpp"):
            private.setdefault(header.name, set()).add(layer)
        for directory in (root / "include" / "rigforge" / layer, root / "src" / layer):
            for path in sources_of(directory):
                relative = path.relative_to(root)
                for target in INCLUDE.findall(path.read_text(errors="replace")):
                    if target.startswith("rigforge/"):
                        used = target.split("/")[1]
                        if used not in graph:
                            errors.append(f"{relative}: includes {target} of no layer")
                        elif used not in table[layer]:
                            errors.append(f"{relative}: includes {target}, but {layer} does not link {used} "
                                          f"(allowed: {', '.join(sorted(table[layer]))})")
                        elif not (root / "include" / target).is_file():
                            errors.append(f"{relative}: includes {target}, which does not exist")
                    elif relative.parts[0] == "include":
                        errors.append(f"{relative}: a public header includes the private header {target}")
    for directory in (root / d for d in ("include", "src", "apps", "tests", "bench", "fuzz")):
        for path in sorted(directory.rglob("*")):
            if path.suffix not in (".hpp", ".cpp", ".h"):
                continue
            relative = path.relative_to(root)
            for target in INCLUDE.findall(path.read_text(errors="replace")):
                if "/" in target or target not in private or (path.parent / target).is_file():
                    continue
                owners = private[target]
                if not (relative.parts[0] == "tests" and len(relative.parts) > 2 and relative.parts[1] in owners):
                    errors.append(f"{relative}: includes {target}, private to src/{'|'.join(sorted(owners))}/")
    for error in errors:
        print(error)
    print(f"{len(errors)} layer violation(s) in {len(graph)} layers")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
