#!/usr/bin/env bash
# The README's two commands in either order in one checkout: a folder configured as run-default.sh leaves it
# (tests off) must come out of test.sh's configure step with the tests on, and the other way round, so that
# neither command silently builds the wrong set (test.sh would then run no test).
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=$(mktemp -d)
trap 'rm -rf "$build"' EXIT
option() { sed -n "s/^$1:BOOL=//p" "$build/CMakeCache.txt"; }
has_tests() { [[ $(cmake --build "$build" --target help) == *test_core* ]]; }

"$src/scripts/configure.sh" run "$build" >/dev/null
[[ $(option PDAMP_BUILD_TESTS) == OFF ]] || { echo "run: PDAMP_BUILD_TESTS is $(option PDAMP_BUILD_TESTS)"; exit 1; }
"$src/scripts/configure.sh" test "$build" >/dev/null
[[ $(option PDAMP_BUILD_TESTS) == ON ]] || { echo "test after run: tests are off"; exit 1; }
has_tests || { echo "test after run: no test target to build"; exit 1; }
"$src/scripts/configure.sh" run "$build" >/dev/null
has_tests && { echo "run after test: the test targets are still built"; exit 1; }
grep -q 'configure.sh test' "$src/scripts/test.sh" || { echo "test.sh does not configure for the tests"; exit 1; }
grep -q -- '--no-tests=error' "$src/scripts/test.sh" || { echo "test.sh lets ctest pass on no test"; exit 1; }
echo "configure order: both orders give each job its options"
