#!/usr/bin/python3
"""The public headers (include/ocmb/) include only public headers, and their
include graph has no cycle; the core (src/core and include/ocmb outside io/)
includes nothing of io, yaml-cpp or nlohmann-json (docs/development.md: the
mathematics knows no file format). Prints the graph (each header and what it
includes). Usage: include_graph.py SOURCE_DIR"""
import pathlib
import re
import sys

source = pathlib.Path(sys.argv[1])
root = source / "include"
pattern = re.compile(r'#include\s+["<](ocmb/[^">]+)[">]|#include\s+"([^"]+)"')
graph, problems = {}, []
for header in sorted(root.rglob("*.hpp")):
    name = str(header.relative_to(root))
    graph[name] = []
    for line in header.read_text().splitlines():
        m = pattern.match(line.strip())
        if not m:
            continue
        if m.group(1):
            graph[name].append(m.group(1))
        else:
            problems.append(f"{name} includes \"{m.group(2)}\", not a public header")
for name, deps in graph.items():
    for d in deps:
        if d not in graph:
            problems.append(f"{name} includes {d}, which is not in include/")

# The core's files, public and internal: no file format below io.
forbidden = re.compile(r'#include\s+["<](ocmb/io/[^">]+|yaml-cpp/[^">]+|nlohmann/[^">]+)[">]')
core_files = [f for f in sorted((source / "src" / "core").rglob("*.[ch]pp"))]
core_files += [f for f in sorted(root.rglob("*.hpp")) if "io" not in f.relative_to(root / "ocmb").parts[:1]]
for f in core_files:
    for number, line in enumerate(f.read_text().splitlines(), 1):
        m = forbidden.match(line.strip())
        if m:
            problems.append(f"{f.relative_to(source)}:{number} (core) includes {m.group(1)}: file formats live in io")
if len(core_files) < 30:
    problems.append(f"only {len(core_files)} core files found: is {source} the repository?")

state = {}  # 1: on the path, 2: done


def visit(node, path):
    state[node] = 1
    for d in graph.get(node, []):
        if state.get(d) == 1:
            problems.append("cycle: " + " -> ".join(path[path.index(d):] + [d]))
        elif d not in state:
            visit(d, path + [d])
    state[node] = 2


for node in graph:
    if node not in state:
        visit(node, [node])
for name, deps in graph.items():
    print(f"{name}: {', '.join(deps) if deps else '-'}")
for p in problems:
    print("FAIL", p)
print(f"{len(graph)} headers, {sum(map(len, graph.values()))} includes, {len(core_files)} core files, "
      f"{len(problems)} problem(s)")
sys.exit(1 if problems else 0)
