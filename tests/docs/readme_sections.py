#!/usr/bin/python3
"""Every page of the manual a file of the tree cites exists, with the heading it
names: `docs/PAGE.md`, or `docs/PAGE.md "Heading"` (also `docs/PAGE.md,
"Heading"`), where a heading of the page (outside code blocks, backticks aside)
is the name or starts with it followed by ':', ' (' or ' —'. A citation of a
README section, README "Name", must name a heading of README.md the same way.
Usage: readme_sections.py SOURCE_DIR"""
import pathlib
import re
import sys

source = pathlib.Path(sys.argv[1])


def headings(path):
    found, fenced = [], False
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            fenced = not fenced
        elif not fenced and re.match(r"#{1,4} ", line):
            found.append(re.sub(r"^#+\s*", "", line).replace("`", "").strip())
    return found


def has(heads, name):
    return any(h == name or any(h.startswith(name + tail) for tail in (":", " (", " —")) for h in heads)


readme = headings(source / "README.md")
pages = {p.name: headings(p) for p in sorted((source / "docs").glob("*.md"))}
readme_cited = re.compile(r'README(?:\'s)?\s*\(?\\?"([^"\\]+)\\?"')
page_cited = re.compile(r'\bdocs/([a-z0-9-]+\.md)\b(?:,?\s*\\?"([^"\\]+)\\?")?')
folders = ["src", "include", "python", "tests", "scripts", "examples", "cmake", "docs", ".ci", "mechanisms"]
files = [source / "CMakeLists.txt"] + [f for d in folders for f in sorted((source / d).rglob("*"))
                                       if f.is_file() and f.name != "readme_sections.py"]

citations, problems = 0, []
for f in files:
    try:
        text = f.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        continue  # pictures and other binary files
    for number, line in enumerate(text.splitlines(), 1):
        where = f"{f.relative_to(source)}:{number}"
        for m in readme_cited.finditer(line):
            citations += 1
            if not has(readme, m.group(1)):
                problems.append(f'{where}: README "{m.group(1)}" is no section of README.md')
        for m in page_cited.finditer(line):
            page, heading = m.group(1), m.group(2)
            if f.parent.name == "docs" and f.suffix == ".md" and not heading:
                continue  # a page naming another page's file is a link, checked by the site's build
            citations += 1
            if page not in pages:
                problems.append(f"{where}: docs/{page} is no page of the manual")
            elif heading and not has(pages[page], heading):
                problems.append(f'{where}: docs/{page} has no heading "{heading}"')
for p in problems:
    print("FAIL", p)
print(f"{citations} citations of README.md ({len(readme)} headings) and of {len(pages)} pages of docs/, "
      f"{len(problems)} problem(s)")
sys.exit(1 if problems or citations < 20 else 0)
