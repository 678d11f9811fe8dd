#!/usr/bin/env bash
# Fresh machine to a first result: install packages, build, run the built-in default scenario
# (scenarios/baseline.yaml, the paper's validation case). Results land in results/baseline.h5.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${PDAMP_BUILD_DIR:-build}
scripts/configure.sh run "$build"
cmake --build "$build" -j "$(nproc)" --target pdamp
"$build"/pdamp run scenarios/baseline.yaml "$@"
