#!/usr/bin/env bash
# Mutation tests of the foa binary at scale (docs/reliability.md#mutation-tests):
# RUNS (default 10^4) mutated scenarios and instances, SEED (default 1),
# through build/bin/foa, two at a time, each within 30 s. The test suite's
# foa_mutation runs 240 of the same cases; a failing case is replayed with
#   build/tests/foa_mutation --foa build/bin/foa --root . --seed SEED --only CASE
# and its input is kept in foa-mutation-failures/. Uses build/ (scripts/build.sh).
# Usage: bash scripts/mutate.sh [RUNS [SEED]]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-10000}
seed=${2:-1}
for program in build/bin/foa build/tests/foa_mutation; do
  [ -x "$program" ] || { echo "mutate: $program is missing; run scripts/build.sh" >&2; exit 2; }
done
time build/tests/foa_mutation --foa build/bin/foa --root . --runs "$runs" --seed "$seed" \
  --jobs "$(nproc)" --time-limit 30 --keep foa-mutation-failures
