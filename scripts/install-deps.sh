#!/usr/bin/env bash
# Installs foa's build dependencies from Debian 12 packages. Idempotent: a
# package that is already installed is skipped, and apt is not touched at all
# when everything is present. With --fuzz, also clang and libFuzzer, for
# scripts/fuzz.sh.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libceres-dev libspdlog-dev libfmt-dev libhwy-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev
  coinor-libcbc-dev liblemon-dev
  libyaml-cpp-dev libcairo2-dev
  python3-dev pybind11-dev python3-numpy python3-pytest python3-matplotlib
)
if [ "${1-}" = "--fuzz" ]; then
  packages+=(clang-14 libfuzzer-14-dev)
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
