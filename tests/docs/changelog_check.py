#!/usr/bin/python3
"""CHANGELOG.md keeps the Keep a Changelog form and its newest release is the
version `ocmb --version` prints: a title, an `## [Unreleased]` section first,
then `## [X.Y.Z] - YYYY-MM-DD` sections, versions and dates descending, each
with `### Added|Changed|Deprecated|Removed|Fixed|Security` headings holding
`- ` items, nothing else at those levels.
Usage: changelog_check.py OCMB SOURCE_DIR"""
import datetime
import re
import subprocess

from checks import fail, main_with_arguments

KINDS = {"Added", "Changed", "Deprecated", "Removed", "Fixed", "Security"}


def main(ocmb, source):
    lines = open(source + "/CHANGELOG.md", encoding="utf-8").read().splitlines()
    if not lines or lines[0] != "# Changelog":
        fail("CHANGELOG.md:1: the title must be '# Changelog'")
    releases, section, kind, items = [], None, None, 0
    for number, line in enumerate(lines[1:], 2):
        if line.startswith("## "):
            m = re.fullmatch(r"## \[(Unreleased|(\d+)\.(\d+)\.(\d+))\]( - (\d{4}-\d{2}-\d{2}))?", line)
            if not m or (m.group(1) == "Unreleased") != (m.group(5) is None):
                fail("CHANGELOG.md:%d: a release heading is '## [X.Y.Z] - YYYY-MM-DD' or '## [Unreleased]': %r"
                     % (number, line))
            if m.group(6):
                datetime.date.fromisoformat(m.group(6))
            section, kind = m.group(1), None
            releases.append((section, m.group(6), number))
        elif line.startswith("### "):
            if section is None or line[4:] not in KINDS:
                fail("CHANGELOG.md:%d: %r is not one of ### %s under a release" % (number, line, ", ".join(sorted(KINDS))))
            kind = line[4:]
        elif line.startswith("- "):
            if kind is None:
                fail("CHANGELOG.md:%d: an item outside an Added/Changed/… heading" % number)
            items += 1
        elif line.startswith("#"):
            fail("CHANGELOG.md:%d: a heading the form does not have: %r" % (number, line))
    if not releases or releases[0][0] != "Unreleased":
        fail("CHANGELOG.md: the first section must be '## [Unreleased]'")
    versions = [(tuple(int(x) for x in v.split(".")), d, n) for v, d, n in releases[1:]]
    if not versions:
        fail("CHANGELOG.md: no release")
    for (a, da, na), (b, db, nb) in zip(versions, versions[1:]):
        if not (a > b and da >= db):
            fail("CHANGELOG.md:%d: releases must go newest first (%s %s before %s %s)"
                 % (nb, ".".join(map(str, a)), da, ".".join(map(str, b)), db))
    newest = ".".join(map(str, versions[0][0]))
    printed = subprocess.run([ocmb, "--version"], capture_output=True, text=True, check=True).stdout.strip()
    if printed != "ocmb " + newest:
        fail("'ocmb --version' prints %r, but CHANGELOG.md's newest release is %s: bump project(ocmb VERSION …) "
             "in CMakeLists.txt, or the changelog" % (printed, newest))
    print("ok CHANGELOG.md: Unreleased, then %d releases newest first (%d items); ocmb --version prints %s"
          % (len(versions), items, newest))
    return 0


if __name__ == "__main__":
    main_with_arguments(main, __doc__, 2)
