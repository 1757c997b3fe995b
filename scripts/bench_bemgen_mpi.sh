#!/usr/bin/env bash
# bemgen on 2 cores: one process with 2 OpenMP threads vs 2 MPI ranks with 1 thread each (wall time
# of the whole command), and whether both write the same files. Case: examples/hemisphere
# (944 panels, quarter mesh solved, 10 frequencies + both limits, without the lid as in the README
# numbers). Usage: scripts/bench_bemgen_mpi.sh [runs]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
runs=${1:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p out/hemisphere
build/bin/meshes build examples/hemisphere/substructure.yaml -o out/hemisphere/hemisphere.gdf >/dev/null
# CI machines run as root, which mpirun refuses unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
seconds() { local t0 t1; t0=$(date +%s.%N); "$@" >/dev/null 2>&1; t1=$(date +%s.%N); echo "$t1 - $t0" | bc -l; }
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
printf '%-26s %s\n' layout "wall seconds per run"
one=() two=()
for ((k = 0; k < runs; ++k)); do
  one+=("$(seconds env OMP_NUM_THREADS=2 build/bin/bemgen examples/hemisphere/bemgen.yaml --quiet --set irregular_frequencies=none \
    --set "output=$work/one")")
  two+=("$(seconds env OMP_NUM_THREADS=1 mpirun -n 2 build/bin/bemgen examples/hemisphere/bemgen.yaml --quiet --set irregular_frequencies=none \
    --set "output=$work/two")")
done
printf '%-26s %s\n' "1 rank x 2 threads" "$(printf '%.2f ' "${one[@]}")"
printf '%-26s %s\n' "2 ranks x 1 thread" "$(printf '%.2f ' "${two[@]}")"
for ext in 1 3 hst yaml; do
  if cmp -s "$work/one.$ext" "$work/two.$ext"; then echo ".$ext identical"; else echo ".$ext differs"; fi
done
