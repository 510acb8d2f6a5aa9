#!/usr/bin/python3
"""Every README section a file of the tree cites (README "Name") exists: a
heading of README.md, backticks aside, is the name or starts with it followed
by ':', ' (' or ' —'. Usage: readme_sections.py SOURCE_DIR"""
import pathlib
import re
import sys

source = pathlib.Path(sys.argv[1])
headings = [re.sub(r"^#+\s*", "", line).replace("`", "").strip()
            for line in (source / "README.md").read_text().splitlines() if re.match(r"#{1,4} ", line)]
cited = re.compile(r'README(?:\'s)?\s*\(?\\?"([^"\\]+)\\?"')
folders = ["src", "include", "python", "tests", "scripts", "examples", "cmake", "docs", ".ci"]
files = [source / "CMakeLists.txt"] + [f for d in folders for f in sorted((source / d).rglob("*"))
                                       if f.is_file() and f.name != "readme_sections.py"]


def exists(name):
    return any(h == name or any(h.startswith(name + tail) for tail in (":", " (", " —")) for h in headings)


citations, problems = 0, []
for f in files:
    try:
        text = f.read_text()
    except UnicodeDecodeError:
        continue  # pictures and other binary files
    for number, line in enumerate(text.splitlines(), 1):
        for m in cited.finditer(line):
            citations += 1
            if not exists(m.group(1)):
                problems.append(f'{f.relative_to(source)}:{number}: README "{m.group(1)}" is no section of README.md')
for p in problems:
    print("FAIL", p)
print(f"{citations} citations of {len(headings)} README headings, {len(problems)} problem(s)")
sys.exit(1 if problems or citations < 20 else 0)
