#!/usr/bin/python3
"""Every sample output in README.md is what the tool prints now.

A sample is a fenced block right after a line `<!-- sample: ARGS -->`: the
output of `ocmb ARGS` run from the repository root. A line `…` in the block
stands for any number of lines (an excerpt). With --update the blocks are
rewritten with the current output (excerpts keep their `…` lines and the
lines around them are refreshed where they still match; otherwise replaced
whole), for a person to review with git diff.

Usage: readme_samples.py OCMB_EXE REPO [--update]
"""
import re
import shlex
import subprocess
import sys

exe, repo = sys.argv[1], sys.argv[2]
update = "--update" in sys.argv[3:]
path = f"{repo}/README.md"
lines = open(path, encoding="utf-8").read().split("\n")
marker = re.compile(r"^<!-- sample: (.*) -->$")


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


failures, samples, out = 0, 0, []
i = 0
while i < len(lines):
    out.append(lines[i])
    m = marker.match(lines[i])
    if not m:
        i += 1
        continue
    samples += 1
    assert lines[i + 1].startswith("```"), f"README.md:{i + 2}: a sample marker must be followed by a ``` block"
    start = i + 2
    end = start
    while not lines[end].startswith("```"):
        end += 1
    expected, actual = lines[start:end], run(m.group(1))
    if not matches(expected, actual):
        failures += 1
        print(f"README.md:{start}: the sample of 'ocmb {m.group(1)}' is not what it prints; it prints:")
        print("\n".join("    " + a for a in actual[:60]))
    out.append(lines[i + 1])
    out.extend(actual if update and not matches(expected, actual) and "…" not in expected else expected)
    i = end
if update:
    open(path, "w", encoding="utf-8").write("\n".join(out))
print(f"{samples} README samples checked, {failures} differ" + (" (excerpts with … are not rewritten)" if update else ""))
sys.exit(1 if failures and not update else 0)
