#!/usr/bin/env bash
# tdsim radiation-memory benchmark (Release build): read + K(t) + state-space fit of the OC3 spar
# (real WAMIT output in ../shared/data), and the cost of one RK4 step of the memory force by
# convolution and by the state space for n = 7. Usage: scripts/bench_tdsim_radiation.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target bench_tdsim_radiation >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
# One core, as the time-domain targets are stated (Eigen inherits OpenMP from bemgen).
OMP_NUM_THREADS=1 build/bin/bench_tdsim_radiation ../shared/data
