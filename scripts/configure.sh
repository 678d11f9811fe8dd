#!/usr/bin/env bash
# configure.sh run|test [BUILD_DIR]: configures the build folder for the default run or for the tests, setting
# every option that job needs, whatever the folder held before. (A cached PDAMP_BUILD_TESTS=OFF left by the
# run would otherwise build no test, and ctest would find none.)
set -euo pipefail
cd "$(dirname "$0")/.."
job=${1:?usage: configure.sh run|test [BUILD_DIR]}
build=${2:-${PDAMP_BUILD_DIR:-build}}
case "$job" in
run) options=(-DPDAMP_BUILD_TESTS=OFF -DPDAMP_BUILD_BENCH=OFF) ;;
test) options=(-DPDAMP_BUILD_TESTS=ON -DPDAMP_BUILD_BENCH=ON) ;;
*)
  echo "configure.sh: the job is 'run' or 'test', not '$job'" >&2
  exit 2
  ;;
esac
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "${options[@]}"
