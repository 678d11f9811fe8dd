#!/usr/bin/env bash
# One libFuzzer campaign per target: fuzz/campaign.sh [SECONDS_PER_TARGET] [TARGET...]
# Needs the build of fuzz/ (docs/reliability.md); seeds with fuzz/seed.sh first. Prints per target the
# executions, the final coverage (libFuzzer's "cov:" = edges, "ft:" = features) and the findings, whose
# inputs land in BUILD/fuzz-findings/TARGET/. A hang is an input taking over 10 s; memory is capped at 2 GB.
set -uo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
build="${PDAMP_FUZZ_BUILD:-$src/build-fuzz}"
seconds="${1:-120}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario set mesh state cor results)
[ -d "$build/fuzz-corpus" ] || bash "$src/fuzz/seed.sh" "$build" >/dev/null
for t in "${targets[@]}"; do
  corpus="$build/fuzz-corpus/$t"
  findings="$build/fuzz-findings/$t"
  mkdir -p "$corpus" "$findings"
  dict=()
  [ "$t" = scenario ] || [ "$t" = set ] && dict=(-dict="$src/fuzz/scenario.dict")
  log="$build/fuzz-$t.log"
  # No leak detection for the mesh target: assimp 5.2.5 leaks on failed imports (not pdamp's code;
  # docs/reliability.md), which would end every campaign at its first input.
  leaks=()
  asan="${ASAN_OPTIONS:-}"
  [ "$t" = mesh ] && leaks=(-detect_leaks=0) && asan="detect_leaks=0${asan:+:$asan}"
  ASAN_OPTIONS="$asan" nice "$build/fuzz/fuzz_$t" "$corpus" "${dict[@]}" "${leaks[@]}" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1
  rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}')
  cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1)
  echo "$t: exit $rc, ${execs:-?} executions in ${seconds} s, $cov, findings: $(ls "$findings" | wc -l)"
done
