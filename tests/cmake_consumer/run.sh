#!/usr/bin/env bash
# Installs the foa build tree BUILD into a scratch prefix, then configures,
# builds and runs against it:
#  * tests/cmake_consumer, every component, with the documentation's code
#    exactly as printed: the README's tracker program ("Link foa into your
#    tracker") and every C++ block of docs/plugins.md;
#  * tests/cmake_consumer/core_only, the core component alone, with Ceres
#    and yaml-cpp disabled and pkg-config finding nothing (so no CBC and no
#    cairo): the core must need none of them.
set -euo pipefail
build=$(cd "$1" && pwd)
source_dir=$(cd "$(dirname "$0")" && pwd)
repository=$(cd "$source_dir/../.." && pwd)
scratch="$build/cmake_consumer"
rm -rf "$scratch"
mkdir -p "$scratch/plugins_doc"

# extract_cpp MARKDOWN PREFIX [HEADING]: writes each ```cpp block of
# MARKDOWN, as a reader sees it (without the indentation of a fence inside a
# list item), to PREFIX_1.cc, PREFIX_2.cc, ...; with HEADING, only the
# blocks after that line. Prints how many it wrote.
extract_cpp() {
  awk -v prefix="$2" -v heading="${3-}" '
    heading != "" && !started { started = ($0 == heading); next }
    !code && /^ *```cpp$/ { code = 1; indent = index($0, "`") - 1
                            file = prefix "_" ++count ".cc"; next }
    code && /^ *```$/ { code = 0; close(file); next }
    code { print substr($0, indent + 1) > file }
    END { print count + 0 }' "$1"
}

test "$(extract_cpp "$repository/README.md" "$scratch/tracker" \
        "## Link foa into your tracker")" -ge 1
test "$(extract_cpp "$repository/docs/plugins.md" "$scratch/plugins_doc/example")" -ge 1
cmake --install "$build" --prefix "$scratch/prefix" > /dev/null
# A plugin's private headers (beside its sources, not under its include/)
# stay out of the installed tree.
for header in "$repository"/plugins/*/*.h; do
  folder=$(basename "$(dirname "$header")")
  test ! -e "$scratch/prefix/include/foa/plugins/$folder/$(basename "$header")"
done
cmake -S "$source_dir" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DFOA_TRACKER_SOURCE="$scratch/tracker_1.cc" \
  -DFOA_DOC_EXAMPLES_DIR="$scratch/plugins_doc" \
  -DFOA_DOC_SCENE="$repository/scenarios/solve_example.json" > /dev/null
cmake --build "$scratch/build" > /dev/null
"$scratch/build/consumer"
"$scratch/build/tracker" > /dev/null
ctest --test-dir "$scratch/build" --output-on-failure
cmake -S "$source_dir/core_only" -B "$scratch/core_only" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
  -DCMAKE_DISABLE_FIND_PACKAGE_Ceres=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON \
  -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON > /dev/null
cmake --build "$scratch/core_only" > /dev/null
"$scratch/core_only/core_consumer" > /dev/null
