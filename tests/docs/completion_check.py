#!/usr/bin/python3
"""Shell completion as a user's shell runs it, against the command line's own help.

The commands are those `ocmb --help` lists, the options of each those
`ocmb COMMAND --help` lists: an independent reading of the same parser. bash:
the script `ocmb completion bash` prints is sourced in a bash process (with
and without Debian's bash-completion loaded), COMP_WORDS, COMP_CWORD,
COMP_LINE and COMP_POINT are set as bash sets them for a line, and the
completion function is called: `ocmb sc` must complete to scan alone,
`ocmb scan --ki` to --kinds alone, `ocmb COMMAND -` must offer every option
of every command, `ocmb ` every command, and an option with a fixed set of
values those values. fish: the same lines through `complete -C`. zsh: the
script loads into compinit and names every option of every command.
Usage: completion_check.py OCMB SCRATCH_DIR"""
import os
import re
import shutil
import subprocess

from checks import fail, main_with_arguments


def run(command, **kwargs):
    r = subprocess.run(command, capture_output=True, text=True, timeout=60, **kwargs)
    if r.returncode != 0:
        fail("%s exited %d: %s" % (" ".join(command[:3]), r.returncode, r.stderr[-2000:]))
    return r.stdout


def help_tree(ocmb):
    """{command: [option names]} from --help; the program's own options under ''."""
    def options(text):
        names, section = [], None
        for line in text.splitlines():
            if re.match(r"^\S.*:$", line):
                section = line
            elif section and section != "Positionals:" and section != "Subcommands:":
                m = re.match(r"^  (-[^ ]+)", line)
                if m:
                    names += m.group(1).split(",")
        return names

    top = run([ocmb, "--help"])
    commands = re.findall(r"^  ([a-z]+) ", top.split("Subcommands:")[1], re.M)
    tree = {"": options(top.split("Subcommands:")[0])}
    for c in commands:
        tree[c] = options(run([ocmb, c, "--help"]))
        if len(tree[c]) < 2:
            fail("could not read the options of 'ocmb %s --help'" % c)
    return tree


BASH_DRIVER = r'''
%s
source %s
complete_line() {  # LINE: what bash would offer after typing LINE and TAB
    COMP_LINE=$1
    COMP_POINT=${#COMP_LINE}
    read -r -a COMP_WORDS <<<"$COMP_LINE"
    [[ $COMP_LINE == *" " ]] && COMP_WORDS+=("")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    COMPREPLY=()
    _ocmb ocmb "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD-1]}"
    printf '%%s\n' "${COMPREPLY[@]}"
    echo "--END--"
}
while IFS= read -r line; do complete_line "$line"; done
'''


def bash_completions(script, lines, with_bash_completion):
    loader = "source /usr/share/bash-completion/bash_completion" if with_bash_completion else ""
    out = subprocess.run(["bash", "--norc", "--noprofile", "-c", BASH_DRIVER % (loader, script)],
                         input="\n".join(lines) + "\n", capture_output=True, text=True, timeout=60)
    if out.returncode != 0:
        fail("bash failed: " + out.stderr[-2000:])
    replies = out.stdout.split("--END--\n")
    return {line: [w for w in reply.split("\n") if w] for line, reply in zip(lines, replies)}


def fish_completions(script, lines):
    program = "source %s\n" % script + "".join("complete -C %s\necho --END--\n" % fish_quote(l) for l in lines)
    out = run(["fish", "--no-config", "-c", program])
    replies = out.split("--END--\n")
    return {line: [w.split("\t")[0] for w in reply.split("\n") if w] for line, reply in zip(lines, replies)}


def fish_quote(s):
    return "'" + s.replace("\\", "\\\\").replace("'", "\\'") + "'"


def check(shell, completions, tree):
    def expect(line, wanted, exactly=False):
        got = completions[line]
        if exactly and sorted(got) != sorted(wanted):
            fail("%s: '%s<TAB>' offers %s, not %s" % (shell, line, got, wanted))
        missing = [w for w in wanted if w not in got]
        if missing:
            fail("%s: '%s<TAB>' does not offer %s (it offers %s)" % (shell, line, missing, got))

    expect("ocmb sc", ["scan"], exactly=True)
    expect("ocmb scan --ki", ["--kinds"], exactly=True)
    expect("ocmb ", [c for c in tree if c])
    expect("ocmb analyze mechanisms/uw_hexapod.yaml --format ", ["text", "json", "yaml"], exactly=True)
    expect("ocmb completion ", ["bash", "zsh", "fish"], exactly=True)
    options = 0
    for command, names in tree.items():
        if command:
            expect("ocmb %s -" % command, names)
            options += len(names)
    return options


def main(ocmb, scratch):
    for shell in ("bash", "fish", "zsh"):
        if shutil.which(shell) is None:
            fail("%s not found; scripts/setup --tests installs it" % shell)
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(scratch)
    tree = help_tree(ocmb)
    lines = ["ocmb sc", "ocmb scan --ki", "ocmb ", "ocmb analyze mechanisms/uw_hexapod.yaml --format ",
             "ocmb completion "] + ["ocmb %s -" % c for c in tree if c]

    bash = os.path.join(scratch, "ocmb.bash")
    open(bash, "w").write(run([ocmb, "completion", "bash"]))
    for loaded in (False, True):
        n = check("bash" + (" with bash-completion" if loaded else ""), bash_completions(bash, lines, loaded), tree)
    print("ok bash: 'ocmb sc' -> scan, 'ocmb scan --ki' -> --kinds, %d commands, all %d options of their --help "
          "offered (with and without bash-completion)" % (len(tree) - 1, n))

    fish = os.path.join(scratch, "ocmb.fish")
    open(fish, "w").write(run([ocmb, "completion", "fish"]))
    check("fish", fish_completions(fish, lines), tree)
    print("ok fish: the same lines through complete -C")

    zsh = os.path.join(scratch, "_ocmb")
    script = run([ocmb, "completion", "zsh"])
    open(zsh, "w").write(script)
    run(["zsh", "-n", zsh])
    loaded = run(["zsh", "-f", "-c", "autoload -U compinit; compinit -u -d %s/zcompdump; source %s; "
                  "print -- ${_comps[ocmb]}" % (scratch, zsh)]).strip()
    if loaded != "_ocmb":
        fail("zsh: after sourcing the script, compinit's _comps[ocmb] is %r, not _ocmb" % loaded)
    for command, names in tree.items():
        if not command:
            continue
        body = script.split("\n        %s)\n" % command, 1)[1].split("&& return 0 ;;")[0]
        missing = [n for n in names if not re.search(r"['*]%s[=+\[]" % re.escape(n), body)]
        if missing:
            fail("zsh: the completion of 'ocmb %s' lacks %s" % (command, missing))
    print("ok zsh: the script parses, registers _ocmb with compinit, names every option of every command")
    return 0


if __name__ == "__main__":
    main_with_arguments(main, __doc__, 2)
