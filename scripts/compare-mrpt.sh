#!/usr/bin/env bash
# Compares foa's particle filter with MRPT's CParticleFilter (Debian package
# libmrpt-bayes-dev, installed by this script only) on the same model: the
# workload of `foa bench pf`, a constant-velocity target seen by two bearing
# sensors, resampling (systematic) every step. Builds bench/mrpt (a project
# of its own), then runs `foa bench pf` and the MRPT program back to back
# for each size, so both share the machine's load; prints a table of
# particle-updates per second and their ratio, and the load average.
#
#   scripts/compare-mrpt.sh [BUILD_DIR]      # default: build
#
# PARTICLES (default "1000 10000 100000"), STEPS (default 100), RUNS (runs
# of each program per size, the best reported; default 3) and NICE (default
# 0) change the workload.
set -euo pipefail

build=${1:-build}
particle_counts=${PARTICLES:-"1000 10000 100000"}
steps=${STEPS:-100}
runs=${RUNS:-3}
nice_level=${NICE:-0}
foa="$build/bin/foa"
[ -x "$foa" ] || { echo "compare-mrpt: $foa not found; build first" >&2; exit 2; }
source_dir=$(cd "$(dirname "$0")/.." && pwd)

if ! dpkg-query -W -f='${Status}' libmrpt-bayes-dev 2>/dev/null | grep -q "install ok installed"; then
  echo "compare-mrpt: installing libmrpt-bayes-dev"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends libmrpt-bayes-dev
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S "$source_dir/bench/mrpt" -B "$work/build" -DCMAKE_BUILD_TYPE=Release > "$work/log" ||
  { cat "$work/log" >&2; exit 1; }
cmake --build "$work/build" > "$work/log" || { cat "$work/log" >&2; exit 1; }
mrpt="$work/build/mrpt_particle_filter"

# The best particle_updates_per_second of $runs runs of a command.
best_rate() {
  local best=0 rate
  for _ in $(seq "$runs"); do
    rate=$(nice -n "$nice_level" "$@" | sed -E 's/.*"particle_updates_per_second":([0-9.eE+-]+).*/\1/')
    best=$(awk -v a="$best" -v b="$rate" 'BEGIN { print (b > a) ? b : a }')
  done
  echo "$best"
}

echo "processor: $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(nproc) cores"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf "%-10s %-6s %-22s %-22s %s\n" particles steps "foa updates/s" "MRPT updates/s" "foa / MRPT"
for particles in $particle_counts; do
  foa_rate=$(best_rate "$foa" bench pf --particles "$particles" --steps "$steps" --threads 1)
  mrpt_rate=$(best_rate "$mrpt" "$particles" "$steps" 1)
  awk -v n="$particles" -v s="$steps" -v f="$foa_rate" -v m="$mrpt_rate" \
    'BEGIN { printf "%-10d %-6d %-22.3e %-22.3e %.1f\n", n, s, f, m, f / m }'
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
