#!/usr/bin/env bash
# foa's main job: builds everything, then solves the bundled example scene
# (scenarios/solve_example.json) and prints the assignment as JSON.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/foa solve scenarios/solve_example.json "$@"
