#!/usr/bin/python3
"""The rooms of the tree include one way, bottom to top:

  common < (ground: include/ocmb/*.hpp, src/core/*) < numerics < model <
  kinematics < capacity < analysis < faults < workspace < control <
  io/load < io/report < io/pictures < design < import < cli < python

A file of include/ocmb/ROOM/ or src/core/ROOM/ (src/io/ROOM/, src/ROOM/,
python/) includes only files of its own room or of rooms below it. Besides:
the public headers (include/ocmb/) include only public headers, without
cycles; the core (src/core, include/ocmb outside io/) includes no file format
(io, yaml-cpp, nlohmann-json); internal headers are included by their path
from src/ ("core/numerics/small_qr.hpp"). Prints each wrong-way include with
its line. Usage: include_graph.py SOURCE_DIR"""
import pathlib
import re
import sys

ORDER = ["common", "ground", "numerics", "model", "kinematics", "capacity", "analysis", "faults", "workspace",
         "control", "io/load", "io/report", "io/pictures", "design", "import", "cli", "python"]
LEVEL = {room: i for i, room in enumerate(ORDER)}
source = pathlib.Path(sys.argv[1])
include = re.compile(r'\s*#\s*include\s+(["<])([^">]+)[">]')


def room_of(path):
    """The room of a file, by its path from the repository root; None outside the rooms."""
    parts = path.parts
    if parts[:2] == ("include", "ocmb"):
        rest = parts[2:]
    elif parts[:2] == ("src", "core"):
        rest = parts[2:]
    elif parts[:1] == ("src",) and len(parts) > 2:
        rest = parts[1:]
    elif parts[:1] == ("python",):
        return "python"
    else:
        return None
    if len(rest) == 1:
        return "ground"
    if rest[0] == "io":
        return "io/" + rest[1] if len(rest) > 2 else "io"
    return rest[0]


def target_of(name):
    """The file an include names: public headers by ocmb/…, internal ones by their path from src/."""
    if name.startswith("ocmb/"):
        return pathlib.Path("include") / name
    if name.split("/")[0] in ("common", "core", "io", "design", "import", "cli"):
        return pathlib.Path("src") / name
    return None


files = [f for d in ("include", "src", "python") for f in sorted((source / d).rglob("*.[ch]pp"))]
problems, arrows, graph = [], 0, {}
for f in files:
    rel = f.relative_to(source)
    room = room_of(rel)
    if room is None or room not in LEVEL:
        problems.append(f"{rel}: in no room of the stack ({', '.join(ORDER)})")
        continue
    public = rel.parts[0] == "include"
    if public:
        graph[str(rel.relative_to("include"))] = []
    for number, line in enumerate(f.read_text().splitlines(), 1):
        m = include.match(line)
        if not m:
            continue
        bracket, name = m.groups()
        target = target_of(name)
        if target is None:
            if bracket == '"' and rel.parts[0] in ("include", "src"):
                problems.append(f'{rel}:{number}: includes "{name}": internal headers go by their path from src/')
            continue
        if name == "ocmb/version.hpp":  # generated into the build tree: ground
            continue
        if not (source / target).exists():
            problems.append(f"{rel}:{number}: includes {name}, which is not a file of the tree")
            continue
        if public:
            if target.parts[0] != "include":
                problems.append(f"{rel}:{number}: public header includes {name}, not a public header")
            else:
                graph[str(rel.relative_to("include"))].append(name)
        to = room_of(target)
        arrows += 1
        if LEVEL.get(to, -1) > LEVEL[room]:
            problems.append(f"{rel}:{number}: {room} includes {name} of {to}, a room above it (order: "
                            f"{' < '.join(ORDER)})")
        core = LEVEL["ground"] <= LEVEL[room] <= LEVEL["control"]
        if core and (name.startswith("ocmb/io/") or name.startswith("io/")):
            problems.append(f"{rel}:{number}: the core includes {name}: file formats live in io")
    if LEVEL["ground"] <= LEVEL[room] <= LEVEL["control"]:
        for number, line in enumerate(f.read_text().splitlines(), 1):
            m = include.match(line)
            if m and re.match(r"(yaml-cpp|nlohmann)/", m.group(2)):
                problems.append(f"{rel}:{number}: the core includes {m.group(2)}: file formats live in io")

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
if len(files) < 100:
    problems.append(f"only {len(files)} files found: is {source} the repository?")
for p in problems:
    print("FAIL", p)
print(f"{len(files)} files, {arrows} includes between rooms' files, {len(graph)} public headers, "
      f"{len(problems)} problem(s)")
sys.exit(1 if problems else 0)
