#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang, AddressSanitizer and
# UndefinedBehaviorSanitizer in build-fuzz/ and runs each for SECONDS
# (default 60), as many at once as there are cores, from its seeds and the
# regression corpus (fuzz/regression/NAME/), with its dictionary. The
# corpus grows in build-fuzz/corpus/NAME/; an input that crashes, leaks,
# hangs (10 s) or trips a sanitizer is kept in build-fuzz/findings/NAME/:
# fix it, then add it to fuzz/regression/NAME/. Prints one line per harness,
# executions and seconds, and exits 1 if any harness found something.
# Usage: bash scripts/fuzz.sh [SECONDS [HARNESS...]]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift $(($# > 0 ? 1 : 0))
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(instance_json assignment_json demo_scenario experiment_scenario campaign_file)

bash scripts/install-deps.sh --fuzz
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# Every library gets libFuzzer's coverage instrumentation; only the
# harnesses link its main (fuzz/CMakeLists.txt).
CC=clang-14 CXX=clang++-14 \
CXXFLAGS="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
LDFLAGS="-fsanitize=address,undefined" \
  cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DFOA_BUILD_FUZZERS=ON \
  -DFOA_BUILD_TESTS=OFF -DFOA_BUILD_BENCHMARKS=OFF -DFOA_BUILD_APPS=OFF "${launcher[@]}" > /dev/null
cmake --build build-fuzz -j"$(nproc)" --target "${harnesses[@]/%/_fuzzer}"

# fuzz NAME: one harness, its log in build-fuzz/logs/NAME.log.
fuzz() {
  local name=$1 corpus=build-fuzz/corpus/$1 findings=build-fuzz/findings/$1
  mkdir -p "$corpus" "$findings" build-fuzz/logs
  xargs -r -d '\n' cp -t "$corpus" < "build-fuzz/bin/fuzz/$name.seeds"
  if [ -d "fuzz/regression/$name" ]; then cp -r "fuzz/regression/$name/." "$corpus"; fi
  "build-fuzz/bin/fuzz/${name}_fuzzer" "$corpus" -dict="fuzz/$name.dict" \
    -max_total_time="$seconds" -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$findings/" > "build-fuzz/logs/$name.log" 2>&1
}

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizers.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
running=0
for name in "${harnesses[@]}"; do
  if [ "$running" -ge "$(nproc)" ]; then wait -n || true; running=$((running - 1)); fi
  fuzz "$name" &
  running=$((running + 1))
done
wait || true

failed=0
for name in "${harnesses[@]}"; do
  log=build-fuzz/logs/$name.log
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  took=$(sed -n 's/^Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log")
  found=$(find "build-fuzz/findings/$name" -type f | wc -l)
  echo "$name: ${runs:-?} executions in ${took:-?} s, $found findings"
  if [ "$found" -gt 0 ] || ! grep -q '^Done ' "$log"; then
    failed=1
    echo "  see $log and build-fuzz/findings/$name/"
  fi
done
exit "$failed"
