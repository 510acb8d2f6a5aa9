#!/usr/bin/env bash
# A library-only build (docs/library.md): configured with -DOCMB_BUILD_CLI=OFF while
# CLI11, NLopt, Catch2 and Google Benchmark are made unfindable, it still configures,
# and its targets are the two libraries (no executable, no tests).
set -euo pipefail
source_dir=$1; work=$2
rm -rf "$work"
cmake -S "$source_dir" -B "$work" -G Ninja -DOCMB_BUILD_CLI=OFF -DOCMB_PYTHON=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON -DCMAKE_DISABLE_FIND_PACKAGE_NLopt=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_Catch2=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON >"$work.log" 2>&1 ||
  { cat "$work.log"; exit 1; }
targets=$(cmake --build "$work" --target help | sed -n 's/^\(ocmb[a-z_]*\):.*/\1/p' | sort -u | tr '\n' ' ')
echo "targets: $targets"
[ "$targets" = "ocmb_core ocmb_io " ] || { echo "expected only ocmb_core and ocmb_io"; exit 1; }
test -f "$work/include/ocmb/version.hpp"
echo "library-only build configured"
