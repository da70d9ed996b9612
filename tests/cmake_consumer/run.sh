#!/usr/bin/env bash
# Installs the foa build tree BUILD into a scratch prefix, then configures,
# builds and runs tests/cmake_consumer against it, with the README's
# tracker program ("Link foa into your tracker") exactly as printed.
set -euo pipefail
build=$1
source_dir=$(cd "$(dirname "$0")" && pwd)
scratch="$build/cmake_consumer"
rm -rf "$scratch"
mkdir -p "$scratch"
awk '/^## Link foa into your tracker/ { section = 1 }
     section && /^```cpp$/ { code = 1; next }
     code && /^```$/ { exit }
     code' "$source_dir/../../README.md" > "$scratch/tracker.cc"
test -s "$scratch/tracker.cc"
cmake --install "$build" --prefix "$scratch/prefix" > /dev/null
cmake -S "$source_dir" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DFOA_TRACKER_SOURCE="$scratch/tracker.cc" > /dev/null
cmake --build "$scratch/build" > /dev/null
"$scratch/build/consumer"
"$scratch/build/tracker" > /dev/null
