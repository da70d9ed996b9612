#!/usr/bin/env bash
# Installs the foa build tree BUILD into a scratch prefix, then configures,
# builds and runs against it:
#  * tests/cmake_consumer, every component, with the README's tracker
#    program ("Link foa into your tracker") exactly as printed;
#  * tests/cmake_consumer/core_only, the core component alone, with Ceres
#    and yaml-cpp disabled and pkg-config finding nothing (so no CBC and no
#    cairo): the core must need none of them.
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
cmake -S "$source_dir/core_only" -B "$scratch/core_only" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON > /dev/null
cmake --build "$scratch/core_only" > /dev/null
"$scratch/core_only/core_consumer" > /dev/null
