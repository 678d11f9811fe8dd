#!/usr/bin/env bash
# Fresh machine to passing tests: install packages, configure, build from scratch, run the default suite
# (every test except those labelled `long`).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
build=${PDAMP_BUILD_DIR:-build}
scripts/configure.sh test "$build"
cmake --build "$build" -j "$(nproc)"
ctest --test-dir "$build" -LE long --output-on-failure --no-tests=error -j "$(nproc)"
