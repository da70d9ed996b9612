#!/usr/bin/env bash
# The demo soak (docs/reliability.md#soak): runs `foa demo` on SCENARIO
# (default: the built-in scenarios/demo.yaml) for STEPS / 100, STEPS / 10
# and STEPS (default 10^5) steps and reports, for each run, its seconds and peak
# resident memory, and for the longest the resident memory sampled every
# 10 s along the way. Memory may grow only by what the run keeps per step —
# its step records and the truth, about 0.5 KB a step for the demo's 10
# targets and 3 strategies — so the script fails if the peak grows by more
# than 1 KB a step between the last two runs, or if steps.csv or
# summary.json holds a NaN. Uses build/ (scripts/build.sh).
# Usage: bash scripts/soak.sh [STEPS [SCENARIO]]
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-100000}
scenario=${2:-}
foa=build/bin/foa
[ -x "$foa" ] || { echo "soak: $foa is missing; run scripts/build.sh" >&2; exit 2; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
args=()
[ -z "$scenario" ] || args=(--scenario "$scenario")

# run N: one demo of N steps; prints "N seconds peak_kb" and, with
# sampling, the samples to stderr.
run() {
  local n=$1 out=$scratch/out$1
  /usr/bin/time -f "%e %M" -o "$scratch/time$n" "$foa" demo "${args[@]}" --steps "$n" \
    --out "$out" > /dev/null &
  local waiter=$!
  if [ "$n" = "$steps" ]; then
    local pid start=$SECONDS
    sleep 1
    pid=$(pgrep -P "$waiter" -x foa || true)
    while [ -n "$pid" ] && kill -0 "$pid" 2> /dev/null; do
      rss=$(sed -n 's/^VmRSS:[[:space:]]*\([0-9]*\) kB/\1/p' "/proc/$pid/status" 2> /dev/null || true)
      [ -z "$rss" ] || echo "  at $((SECONDS - start)) s: resident ${rss} KB" >&2
      sleep 10
    done
  fi
  wait "$waiter"
  if grep -qi 'nan' "$out/steps.csv" "$out/summary.json"; then
    echo "soak: a NaN in the output of $n steps" >&2
    exit 1
  fi
  read -r seconds peak < "$scratch/time$n"
  echo "$n $seconds $peak"
}

echo "steps  seconds  peak resident (KB)"
previous=""
for n in $((steps / 100)) $((steps / 10)) "$steps"; do
  read -r n seconds peak < <(run "$n")
  echo "$n  $seconds  $peak"
  if [ -n "$previous" ]; then
    read -r previous_steps previous_peak <<< "$previous"
    growth=$(((peak - previous_peak) * 1024 / (n - previous_steps)))
    echo "  growth since $previous_steps steps: $growth bytes a step"
  fi
  previous="$n $peak"
done
[ "${growth:-0}" -le 1024 ] || { echo "soak: memory grows by $growth bytes a step" >&2; exit 1; }
echo "soak: no NaN; memory grows by at most ${growth:-0} bytes a step"
