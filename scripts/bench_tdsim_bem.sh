#!/usr/bin/env bash
# tdsim BEM benchmark (Release build): one warm-started aerodynamic evaluation of the NREL 5 MW rotor
# (3 blades x 19 nodes, examples/nrel5mw/turbine.yaml) per time step, on one core.
# Usage: scripts/bench_tdsim_bem.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -d build ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target bench_tdsim_bem >/dev/null
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
# The default tolerance, then a looser one (φ to ~1e-7 rad) for comparison.
for tolerance in 1e-8 1e-7; do
  OMP_NUM_THREADS=1 taskset -c 0 build/bin/bench_tdsim_bem examples/nrel5mw/turbine.yaml "$tolerance"
done
