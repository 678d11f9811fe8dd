#!/usr/bin/env bash
# Wall time of a whole excitation map: the paper's 9 x 12 log grid (40-1000 Hz x Gamma 1-40) for a scenario,
# one realisation, on all cores, bed preparation included (it is part of what a user waits for).
#
#   bash bench/bench_map.sh [SCENARIO.yaml] [extra pdamp run options...]
#   (default: scenarios/baseline.yaml; results in build/bench-map.h5)
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
scenario="${1:-$here/scenarios/baseline.yaml}"
shift || true
grid='excitation={direction: [1, 0, 0], grid: {frequency_hz: {from: 40, to: 1000, count: 9, spacing: log}, gamma: {from: 1, to: 40, count: 12, spacing: log}}}'
start=$(date +%s.%N)
"$here/build/pdamp" run "$scenario" --set "$grid" --fresh --out "$here/build/bench-map.h5" "$@" > "$here/build/bench-map.log" 2>&1
end=$(date +%s.%N)
echo "map of 108 points of $(basename "$scenario") on $(nproc) cores: $(echo "$end - $start" | bc) s wall (log: build/bench-map.log)"
