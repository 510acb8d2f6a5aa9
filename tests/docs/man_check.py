#!/usr/bin/python3
"""The man page the build wrote (ocmb.1) is what `ocmb man` writes now, `man`
renders it without a single groff warning (-ww), and it has a section for every
command `ocmb --help` lists, naming every option that command's --help lists.
Usage: man_check.py OCMB MAN_PAGE"""
import os
import re
import subprocess

from checks import fail, main_with_arguments


def main(ocmb, page):
    written = open(page, encoding="utf-8").read()
    now = subprocess.run([ocmb, "man"], capture_output=True, text=True, check=True).stdout
    if written != now:
        fail("%s is not what 'ocmb man' writes now: rebuild (the build writes it)" % page)
    env = dict(os.environ, MANWIDTH="100", LC_ALL="C.UTF-8", MAN_KEEP_FORMATTING="")
    r = subprocess.run(["man", "--warnings=w", "-l", page], capture_output=True, text=True, env=env, timeout=60)
    if r.returncode != 0 or r.stderr.strip():
        fail("man -l %s: exit %d, warnings:\n%s" % (page, r.returncode, r.stderr))
    text = re.sub(r".\x08", "", r.stdout)  # overstrike, if any
    top = subprocess.run([ocmb, "--help"], capture_output=True, text=True, check=True).stdout
    commands = re.findall(r"^  ([a-z]+) ", top.split("Subcommands:")[1], re.M)
    sections = re.split(r"^(OCMB [A-Z]+)$", text, flags=re.M)
    by_name = {sections[i]: sections[i + 1] for i in range(1, len(sections) - 1, 2)}
    options = 0
    for c in commands:
        section = by_name.get("OCMB " + c.upper())
        if section is None:
            fail("the man page has no section OCMB %s" % c.upper())
        help_text = subprocess.run([ocmb, c, "--help"], capture_output=True, text=True, check=True).stdout
        for line in help_text.splitlines():
            m = re.match(r"^  (-[^ ]+)", line)
            if not m:
                continue
            for name in m.group(1).split(","):
                options += 1
                if not re.search(r"(^|[ ,])%s\b" % re.escape(name), section, re.M):
                    fail("the man page's section OCMB %s does not name %s" % (c.upper(), name))
    print("ok %s: renders with man without a warning (%d lines), a section for each of the %d commands, "
          "all %d options named" % (page, text.count("\n"), len(commands), options))
    return 0


if __name__ == "__main__":
    main_with_arguments(main, __doc__, 2)
