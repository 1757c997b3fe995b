#!/usr/bin/env bash
# tdsim wind benchmark (Release build): the time to generate a 10-minute 31 × 31 IEC class B Kaimal
# field (11 m/s at a 90 m hub, dt = 0.05 s) and the cost of one full-field velocity lookup, on one
# core. Usage: scripts/bench_tdsim_wind.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target bench_tdsim_wind >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
OMP_NUM_THREADS=1 taskset -c 0 build/bin/bench_tdsim_wind
