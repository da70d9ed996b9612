#!/usr/bin/env bash
# Times `foa campaign` on a campaign (default bench/campaign-40.yaml, 40
# cells of the default demo) three ways, interleaved on this machine: one
# process, one thread; one process, --threads 2; and mpirun -n 2, one
# thread a rank. Prints the
# processor, each wall time (the best of RUNS, default 3), the speed-ups
# over one process, and checks that the three summaries are the same. The
# machinery's overhead over running the cells by hand is foa_campaign_bench's
# (docs/PERFORMANCE.md, "Campaigns").
#
#   scripts/bench-campaign.sh [BUILD_DIR [CAMPAIGN.yaml]]   # default: build
set -euo pipefail

build=${1:-build}
runs=${RUNS:-3}
foa="$build/bin/foa"
[ -x "$foa" ] || { echo "bench-campaign: $foa not found; build first" >&2; exit 2; }
command -v mpirun > /dev/null || { echo "bench-campaign: mpirun not found (openmpi-bin)" >&2; exit 2; }
campaign=${2:-"$(cd "$(dirname "$0")/.." && pwd)/bench/campaign-40.yaml"}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

echo "processor: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'), $(nproc) cores"
# time_run NAME COMMAND...: one run's wall time, in seconds.
time_run() {
  local name=$1 start end
  shift
  rm -rf "$scratch/$name"
  start=$(date +%s.%N)
  "$@" --out "$scratch/$name" --json > "$scratch/$name.json"
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}
# min A B: the smaller.
min() { awk -v a="$1" -v b="$2" 'BEGIN { print (a == "" || b < a) ? b : a }'; }
# The three ways interleaved, run after run, so that a slow minute of this
# shared machine slows all three; the best run of each is kept.
one="" threads="" ranks=""
for ((run = 0; run < runs; ++run)); do
  one=$(min "$one" "$(time_run one "$foa" campaign "$campaign")")
  threads=$(min "$threads" "$(time_run threads "$foa" campaign "$campaign" --threads 2)")
  ranks=$(min "$ranks" "$(time_run ranks mpirun -n 2 --oversubscribe "$foa" campaign "$campaign")")
done
cmp -s "$scratch/one.json" "$scratch/threads.json" || { echo "bench-campaign: --threads 2 differs" >&2; exit 1; }
cmp -s "$scratch/one.json" "$scratch/ranks.json" || { echo "bench-campaign: mpirun -n 2 differs" >&2; exit 1; }
echo "campaign: $campaign"
printf "%-22s %8s %9s\n" "" "wall s" "speed-up"
printf "%-22s %8.2f %9s\n" "1 process" "$one" "1.00"
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
printf "%-22s %8.2f %9.2f\n" "--threads 2" "$threads" "$(ratio "$one" "$threads")"
printf "%-22s %8.2f %9.2f\n" "mpirun -n 2" "$ranks" "$(ratio "$one" "$ranks")"
echo "summaries identical; load average: $(cut -d' ' -f1-3 /proc/loadavg)"
