#!/usr/bin/env bash
# Benchmark of `tdsim batch` (tdsim/README.md, *Performance*, the batch runner): four WindWEC load cases with the
# elastic turbine (examples/windwec/fowt-pitching.yaml, LC1–LC4, 4,100 s each as in the study) run serially, with
# --jobs 2 and on 2 MPI ranks (mpirun -n 2, one case at a time each); the wall time of each, the
# speedups, and the runner's overhead: its wall time against the sum of its cases' own (serial run).
# Needs the databases of scripts/demo.sh or scripts/windwec.sh (out/windwec/pitching.*).
# Usage: scripts/bench_batch.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f out/windwec/pitching.1 ] || { echo "no out/windwec/pitching.1: run scripts/demo.sh first" >&2; exit 1; }
[ -d build ] || cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target tdsim_cli >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/study.yaml" <<STUDY
name: bench
output: runs
set: {simulation.duration: 4100, simulation.discard: 500, output.dt: 0.1}
models: {pitching: $PWD/examples/windwec/fowt-pitching.yaml}
groups:
  - name: lc
    models: [pitching]
    vary:
      lc:
        lc1: {wind.heading_deg: 0, waves.heading_deg: 0}
        lc2: {wind.heading_deg: 0, waves.heading_deg: 30}
        lc3: {wind.heading_deg: 30, waves.heading_deg: 0}
        lc4: {wind.heading_deg: 30, waves.heading_deg: 30}
STUDY
seconds() {  # COMMAND… → its wall time, s
  local start=$EPOCHREALTIME
  "$@" >/dev/null 2>"$work/err" || { cat "$work/err" >&2; exit 1; }
  python3 -c "print($EPOCHREALTIME - $start)"
}
serial=$(seconds build/bin/tdsim batch "$work/study.yaml" --quiet --output "$work/serial")
cases=$(python3 -c "import csv; print(sum(float(r['wall_seconds']) for r in csv.DictReader(open('$work/serial/bench.csv'))))")
jobs=$(seconds build/bin/tdsim batch "$work/study.yaml" --quiet --jobs 2 --output "$work/jobs")
mpi=$(seconds env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -n 2 \
  build/bin/tdsim batch "$work/study.yaml" --quiet --output "$work/mpi")
python3 - "$serial" "$cases" "$jobs" "$mpi" "$(nproc)" <<'PY'
import sys
serial, cases, jobs, mpi, cores = map(float, sys.argv[1:])
print(f"4 elastic WindWEC cases of 4,100 s on {cores:.0f} cores")
print(f"  serial (--jobs 1)   {serial:7.1f} s   the cases' own wall time {cases:.1f} s: runner overhead "
      f"{100 * (serial - cases) / cases:.2f} %")
print(f"  --jobs 2            {jobs:7.1f} s   speedup {serial / jobs:.2f}")
print(f"  mpirun -n 2         {mpi:7.1f} s   speedup {serial / mpi:.2f}")
PY
