#!/usr/bin/env bash
# Compares foa's particle filter with MRPT's CParticleFilter (Debian package
# libmrpt-bayes-dev, installed by this script only) on the same model: the
# workload of `foa bench pf`, a constant-velocity target seen by two bearing
# sensors, resampling (systematic) every step. Builds bench/mrpt (a project
# of its own), then runs `foa bench pf` and the MRPT program back to back
# for each size, so both share the machine's load; prints a table of
# particle-updates per second (by the wall clock, and per second of
# processor time, which a busy machine lowers less) and their ratios, and
# the load average.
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

# "wall cpu": the best particle-updates per second of $runs runs of a
# command, by the wall clock and per second of processor time.
best_rates() {
  local best_wall=0 best_cpu=0 line wall cpu
  for _ in $(seq "$runs"); do
    line=$(nice -n "$nice_level" "$@")
    wall=$(sed -E 's/.*"particle_updates_per_second":([0-9.eE+-]+).*/\1/' <<<"$line")
    cpu=$(sed -E 's/.*"particles":([0-9]+),"steps":([0-9]+).*"cpu_seconds":([0-9.eE+-]+).*/\1 \2 \3/' \
      <<<"${line// /}" | awk '{ print $1 * $2 / $3 }')
    best_wall=$(awk -v a="$best_wall" -v b="$wall" 'BEGIN { print (b > a) ? b : a }')
    best_cpu=$(awk -v a="$best_cpu" -v b="$cpu" 'BEGIN { print (b > a) ? b : a }')
  done
  echo "$best_wall $best_cpu"
}

echo "processor: $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(nproc) cores"
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "particle-updates/s, best of $runs runs, by the wall clock and per processor second"
printf "%-10s %-6s %-11s %-11s %-11s %-11s %-10s %s\n" particles steps "foa wall" "foa cpu" \
  "MRPT wall" "MRPT cpu" "ratio wall" "ratio cpu"
for particles in $particle_counts; do
  read -r foa_wall foa_cpu < <(best_rates "$foa" bench pf --particles "$particles" --steps "$steps" --threads 1)
  read -r mrpt_wall mrpt_cpu < <(best_rates "$mrpt" "$particles" "$steps" 1)
  awk -v n="$particles" -v s="$steps" -v fw="$foa_wall" -v fc="$foa_cpu" -v mw="$mrpt_wall" \
    -v mc="$mrpt_cpu" 'BEGIN { printf "%-10d %-6d %-11.3e %-11.3e %-11.3e %-11.3e %-10.1f %.1f\n",
      n, s, fw, fc, mw, mc, fw / mw, fc / mc }'
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
