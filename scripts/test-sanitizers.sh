#!/usr/bin/env bash
# Builds foa with AddressSanitizer and UndefinedBehaviorSanitizer in
# build-sanitize/ and runs the whole test suite there, the consumer test
# included. Any undefined behaviour ends the process that met it
# (-fno-sanitize-recover=undefined), so a finding fails its test.
# scripts/sanitizers.supp lists the only leaks left alone: third-party ones,
# each with the reason. Usage: bash scripts/test-sanitizers.sh [CTEST ARGS...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# CMake takes CXXFLAGS and LDFLAGS as the flags of a folder it configures
# for the first time: build-sanitize/ here, and the consumer projects that
# tests/cmake_consumer/run.sh builds against the installed sanitized tree.
export CXXFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
export LDFLAGS="-fsanitize=address,undefined"
launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# -O1 and line tables only (-g1): a report names file and line, and the
# build takes less than half the time of -O2 -g. The benchmark programs
# are left out; the suite's benchmark test (bench_runs_test) is not.
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DFOA_BUILD_BENCHMARKS=OFF \
  "${launcher[@]}" > /dev/null
cmake --build build-sanitize -j"$(nproc)"
# Every process the tests start (foa itself, the consumer's programs) reads
# these, so the whole suite runs under the same rules.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/sanitizers.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" -E '^python_' "$@"
# The Python tests load foa's module into Debian's uninstrumented python3:
# the sanitizers' runtimes must be loaded before anything else (LD_PRELOAD),
# and leak checking is off there, since CPython leaves most of its own
# objects to the end of the process. Memory errors and undefined behaviour
# in the module still end its test. test_memory is left out: it measures
# the process's RSS, which under AddressSanitizer is mostly the quarantine
# of freed blocks held back to catch a use after free (256 MB).
LD_PRELOAD="$(g++ -print-file-name=libasan.so) $(g++ -print-file-name=libubsan.so)" \
  ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1" \
  ctest --test-dir build-sanitize --output-on-failure -j"$(nproc)" -R '^python_' \
  -E '^python_test_memory$' "$@"
