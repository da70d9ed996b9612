#!/usr/bin/env bash
# Installs foa's build dependencies from Debian 12 packages. Idempotent: a
# package that is already installed is skipped, and apt is not touched at all
# when everything is present. Options, in any order:
#   --fuzz        also clang and libFuzzer, for scripts/fuzz.sh;
#   --no-browser  without Node and Chromium, which only the replay page's
#                 tests need (tests/replay/): they then fail, naming this
#                 script.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libceres-dev libspdlog-dev libfmt-dev libhwy-dev
  libgtest-dev libgmock-dev libbenchmark-dev libtbb-dev
  nlohmann-json3-dev libcli11-dev
  coinor-libcbc-dev liblemon-dev
  libyaml-cpp-dev libcairo2-dev libpng-dev libboost-dev
  libopenmpi-dev openmpi-bin
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
)
browser=yes
for option in "$@"; do
  case "$option" in
    --fuzz) packages+=(clang-14 libfuzzer-14-dev) ;;
    --no-browser) browser=no ;;
    *) echo "install-deps: unknown option $option (known: --fuzz, --no-browser)" >&2; exit 2 ;;
  esac
done
# The replay page's tests: Node's test runner, and a headless Chromium that
# they drive through its DevTools pipe (no npm package, no browser download).
if [ "$browser" = yes ]; then
  packages+=(nodejs chromium)
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
