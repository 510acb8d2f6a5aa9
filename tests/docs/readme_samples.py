#!/usr/bin/python3
"""Every sample output in README.md and in the manual's pages (docs/*.md) is
what the tool prints now, and every file excerpt is the file.

A sample is a fenced block right after a line `<!-- sample: ARGS -->`: the
output of `ocmb ARGS` run from the repository root. A line `…` in the block
stands for any number of lines (an excerpt). A fenced block right after
`<!-- file: PATH -->` is the file PATH of the tree (its first lines may be
left out, its own comment header; `…` works as in samples). With --update
the sample blocks are rewritten with the current output (excerpts keep
their `…` lines and are not rewritten), for a person to review with git diff.

Usage: readme_samples.py OCMB_EXE REPO [--update]
"""
import pathlib
import re
import shlex
import subprocess
import sys

exe, repo = sys.argv[1], pathlib.Path(sys.argv[2])
update = "--update" in sys.argv[3:]
marker = re.compile(r"^<!-- (sample|file): (.*) -->$")


def run(args):
    r = subprocess.run([exe] + shlex.split(args), cwd=repo, capture_output=True, text=True)
    return r.stdout.rstrip("\n").split("\n")


def matches(expected, actual):
    """Expected lines, with `…` matching any run of lines, against actual ones."""
    if not expected:
        return not actual
    if expected[0] == "…":
        return any(matches(expected[1:], actual[i:]) for i in range(len(actual) + 1))
    return bool(actual) and expected[0] == actual[0] and matches(expected[1:], actual[1:])


def check(page):
    """(samples, failures) of one page; rewrites it with --update."""
    name = page.relative_to(repo)
    lines = page.read_text(encoding="utf-8").split("\n")
    failures, samples, out, i = 0, 0, [], 0
    while i < len(lines):
        out.append(lines[i])
        m = marker.match(lines[i])
        if not m:
            i += 1
            continue
        samples += 1
        assert lines[i + 1].startswith("```"), f"{name}:{i + 2}: a {m.group(1)} marker must be followed by a ``` block"
        start = end = i + 2
        while not lines[end].startswith("```"):
            end += 1
        expected = lines[start:end]
        if m.group(1) == "sample":
            actual = run(m.group(2))
        else:
            actual = (repo / m.group(2)).read_text(encoding="utf-8").rstrip("\n").split("\n")
            expected = ["…"] + expected  # the file's header comment may be left out
        if not matches(expected, actual):
            failures += 1
            what = f"the sample of 'ocmb {m.group(2)}' is not what it prints; it prints" if m.group(1) == "sample" \
                else f"the excerpt of {m.group(2)} is not the file; the file reads"
            print(f"{name}:{start}: {what}:")
            print("\n".join("    " + a for a in actual[:60]))
        out.append(lines[i + 1])
        rewrite = update and m.group(1) == "sample" and not matches(expected, actual) and "…" not in expected
        out.extend(actual if rewrite else lines[start:end])
        i = end
    if update:
        page.write_text("\n".join(out), encoding="utf-8")
    return samples, failures


pages = [repo / "README.md"] + sorted((repo / "docs").glob("*.md"))
totals = [check(p) for p in pages]
samples, failures = sum(t[0] for t in totals), sum(t[1] for t in totals)
in_readme = totals[0][0]
print(f"{samples} samples checked in {len(pages)} pages ({in_readme} in README.md), {failures} differ"
      + (" (excerpts with … are not rewritten)" if update else ""))
sys.exit(1 if (failures and not update) or in_readme == 0 or samples < 20 else 0)
