#!/usr/bin/env bash
# Installs ocmb from BUILD into a temporary prefix, then builds and runs the outside project.
set -euo pipefail
build=$1; source_dir=$2; work=$3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$source_dir/tests/install" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer" "$source_dir/mechanisms/uw_hexapod.yaml"
