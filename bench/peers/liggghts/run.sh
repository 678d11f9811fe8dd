#!/usr/bin/env bash
# pdamp and LIGGGHTS side by side on the baseline scene (README.md beside this file): installs Debian's
# liggghts package if it is missing, then runs side_by_side.py, which writes runs.csv and summary.md.
# usage: bench/peers/liggghts/run.sh [BUILD_DIR] [side_by_side.py options, e.g. --seeds 5 --out DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
build="$root/build"
if [[ $# -gt 0 && "$1" != -* ]]; then
  build="$1"
  shift
fi
if [[ ! -x "$build/pdamp" ]]; then
  echo "run.sh: no pdamp program in $build; build first (cmake -S . -B build && cmake --build build)" >&2
  exit 2
fi
if ! command -v liggghts > /dev/null; then
  echo "run.sh: installing Debian's liggghts package (LIGGGHTS 3.8.0)"
  SUDO=""
  if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends liggghts
fi
exec /usr/bin/python3 "$here/side_by_side.py" --pdamp "$build/pdamp" "$@"
