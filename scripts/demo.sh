#!/usr/bin/env bash
# foa's main job: builds everything, then runs the plane-scattered camera
# demo (paper 3.5.1) on its embedded scenario: greedy against 2-local, a
# table on the terminal, data and pictures in foa-demo-out/. Extra
# arguments go to `foa demo` (e.g. --scenario scenarios/demo-dense.yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build/bin/foa demo "$@"
