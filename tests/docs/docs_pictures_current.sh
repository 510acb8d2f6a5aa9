#!/usr/bin/env bash
# Every picture (and HTML report) in docs/images/ is made by docs/make-pictures and is what it makes now.
# Usage: tests/docs/docs_pictures_current.sh OCMB SCRATCH_DIR   (from the repository root)
set -euo pipefail
ocmb=$1 scratch=$2
rm -rf "$scratch"
docs/make-pictures "$ocmb" "$scratch" >/dev/null
status=0
for f in docs/images/*.svg docs/images/*.html; do
  name=$(basename "$f")
  if [ ! -f "$scratch/$name" ]; then
    echo "$f: docs/make-pictures does not make it; add its command there"
    status=1
  elif ! cmp -s "$f" "$scratch/$name"; then
    echo "$f: not what docs/make-pictures makes now; run docs/make-pictures and commit docs/images/"
    status=1
  fi
done
[ $status -ne 0 ] || echo "every picture in docs/images/ is current"
exit $status
