#!/usr/bin/env bash
# Installs the Debian packages soildem needs (when missing), then configures and builds Release into build/.
#   scripts/setup.sh            (environment: BUILD_DIR=build, JOBS=nproc, BUILD_TYPE=Release, EXTRA_PACKAGES="")
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
build_type="${BUILD_TYPE:-Release}"

packages=(build-essential cmake libeigen3-dev libgsl-dev libboost-test-dev libhdf5-dev gnuplot-nox
          libcli11-dev nlohmann-json3-dev libbenchmark-dev parallel ${EXTRA_PACKAGES:-})

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=()
  if [[ $(id -u) -ne 0 ]]; then sudo=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${packages[@]}"
else
  echo "setup: all packages present"
fi

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type"
cmake --build "$build_dir" -j"$jobs"
echo "setup: built $build_type into $build_dir"
