#!/usr/bin/env bash
# tdsim mooring benchmark (Release build): one warm-started quasi-static evaluation of the 3 OC3
# catenaries, and one RK4 step of the lumped-mass lines (3 x 20 segments) with a flop estimate.
# Usage: scripts/bench_tdsim_mooring.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target bench_tdsim_mooring >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
# One core, as the time-domain targets are stated (Eigen inherits OpenMP from bemgen).
OMP_NUM_THREADS=1 build/bin/bench_tdsim_mooring .
