#!/usr/bin/env bash
# Installs the Debian packages the build needs (only those missing), then configures and builds
# into build/ (Release). Idempotent: a second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake g++ make ccache pkg-config
  libeigen3-dev libcgal-dev libassimp-dev libembree-dev libyaml-cpp-dev libfftw3-dev
  libcli11-dev libfmt-dev libspdlog-dev libopenblas-dev liblapacke-dev
  libopenmpi-dev openmpi-bin libgtest-dev libbenchmark-dev
  python3-matplotlib python3-numpy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -q "${missing[@]}"
fi

# SETUP_TARGETS (e.g. the demo's executables) builds only those, "none" nothing (the packages
# only); the default builds everything.
read -r -a targets <<<"${SETUP_TARGETS:-all}"
[ "${targets[0]}" = none ] && { echo "setup: packages in place"; exit 0; }
build_type=${BUILD_TYPE:-Release}
cmake -S . -B build -DCMAKE_BUILD_TYPE="$build_type" ${CMAKE_ARGS:-} >/dev/null
cmake --build build -j "$(nproc)" --target "${targets[@]}"
echo "setup: built into build/ ($build_type); executables in build/bin/"
