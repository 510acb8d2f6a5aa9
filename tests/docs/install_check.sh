#!/usr/bin/env bash
# cmake --install puts the man page and the shell completion where man, bash
# (and the manual's pages into share/doc/ocmb, where messages point)
# (Debian's bash-completion), zsh and fish look for them under the prefix, and
# each shell finds the completion there by itself (fish: for an ocmb on the PATH).
# Usage: tests/docs/install_check.sh BUILD_DIR SCRATCH_DIR
set -euo pipefail
build=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
status=0
for f in bin/ocmb share/man/man1/ocmb.1 share/bash-completion/completions/ocmb share/zsh/site-functions/_ocmb \
         share/fish/vendor_completions.d/ocmb.fish share/doc/ocmb/README.md share/doc/ocmb/CHANGELOG.md \
         share/doc/ocmb/docs/index.md share/doc/ocmb/docs/capacity.md share/doc/ocmb/docs/images/uw_hexapod_strut4-top_drawing.svg; do
  [ -s "$prefix/$f" ] || { echo "FAIL: cmake --install did not install $f"; status=1; }
done
[ $status -eq 0 ] || exit 1
page=$(MANPATH=$prefix/share/man man -w ocmb)
[ "$page" = "$prefix/share/man/man1/ocmb.1" ] || { echo "FAIL: man -w ocmb finds '$page'"; exit 1; }
# bash-completion loads a command's completion on first use from XDG_DATA_DIRS/bash-completion/completions.
loaded=$(XDG_DATA_DIRS=$prefix/share bash --norc --noprofile -c \
  'source /usr/share/bash-completion/bash_completion; __load_completion ocmb; complete -p ocmb')
[[ $loaded == *"-F _ocmb"* ]] || { echo "FAIL: bash-completion did not load ocmb's completion: $loaded"; exit 1; }
fish=$(PATH=$prefix/bin:$PATH fish --no-config -c "set fish_complete_path $prefix/share/fish/vendor_completions.d \$fish_complete_path; complete -C 'ocmb sc'")
[[ $fish == scan* ]] || { echo "FAIL: fish did not complete 'ocmb sc' from the installed file: $fish"; exit 1; }
zsh=$(zsh -f -c "fpath=($prefix/share/zsh/site-functions \$fpath); autoload -U compinit; compinit -u -d $work/zcompdump; print -- \${_comps[ocmb]}")
[ "$zsh" = _ocmb ] || { echo "FAIL: zsh's compinit did not find _ocmb in site-functions: '$zsh'"; exit 1; }
echo "ok: man -w ocmb finds the installed page; bash-completion, fish and zsh load the installed completion; the manual is in share/doc/ocmb"
