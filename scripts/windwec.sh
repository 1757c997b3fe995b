#!/usr/bin/env bash
# The WindWEC study of the paper from one command (issue #15; examples/README.md, *The WindWEC study*): mesh →
# generalized modes → coefficients (each step cached: rerun only when its inputs or its executable
# changed) → `tdsim batch examples/windwec/study.yaml` (static equilibria, free decays, LC1–LC4 for
# the pitching and heaving WindWEC and the isolated FOWT, the same without coupling, the PTO sweep;
# unchanged cases are not run again) → figures and results/windwec/report.md.
#
# Usage: scripts/windwec.sh [--quick] [--jobs N] [--mpi K] [--output DIR] [--bin DIR] [--root DIR]
#   --quick    the short version (scripts/demo.sh's): coarse meshes (panel sizes × 2), 12 frequencies,
#              300 s cases (the first 100 s discarded); into results/windwec-quick
#   --jobs N   cases at once (default: the machine's cores); --mpi K: on K MPI ranks (mpirun -n K)
#   --output   the results' directory (default results/windwec or results/windwec-quick)
#   --bin DIR  these executables, not build/bin (then nothing is installed or built)
#   --root DIR work in DIR on a copy of examples/ (the pipeline's test), not in the checkout
# The databases go to out/windwec/ and out/oc3/, where the example models read them; --quick's to
# out/windwec-quick/ (the batch points the models there). Exit code: the number of failed cases.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts=$PWD/scripts
quick=0 jobs=$(nproc) ranks=0 results="" bin="" root=""
while (($#)); do
  case $1 in
    --quick) quick=1 ;;
    --jobs) jobs=$2; shift ;;
    --mpi) ranks=$2; shift ;;
    --output) results=$2; shift ;;
    --bin) bin=$(realpath "$2"); shift ;;
    --root) root=$2; shift ;;
    *) echo "windwec.sh: unknown option '$1' (expected --quick, --jobs N, --mpi K, --output, --bin, --root DIR)" >&2
       exit 1 ;;
  esac
  shift
done
if [ -z "$bin" ]; then
  SETUP_TARGETS="meshes_cli shapefn_cli bemgen_cli tdsim_cli" bash scripts/setup.sh >/dev/null
  bin=$PWD/build/bin
fi
if [ -n "$root" ]; then
  mkdir -p "$root"
  cp -r examples "$root/"
  cd "$root"
fi
[ -n "$results" ] || results=$([ $quick = 1 ] && echo results/windwec-quick || echo results/windwec)
python=/usr/bin/python3  # Debian's, with numpy and matplotlib (setup.sh installs them)
if [ $quick = 1 ]; then databases=out/windwec-quick oc3_databases=out/windwec-quick; else
  databases=out/windwec oc3_databases=out/oc3; fi
mkdir -p "$databases/.stamps" "$oc3_databases" "$results/vtk" "$results/logs"
started=$SECONDS
step() { echo "windwec: [$((SECONDS - started)) s] $*"; }

# cached NAME "INPUT FILES" "OUTPUT FILES" COMMAND...: runs COMMAND unless its last run had the same
# command line, inputs and executable and its outputs are still as it left them (another command —
# the demo's first steps — may have written the same files since).
cached() {
  local name=$1 inputs=$2 outputs=$3
  shift 3
  local stamp=$databases/.stamps/$name sum
  sum=$({ echo "$*"; sha256sum $inputs "$bin/$1"; } | sha256sum | cut -d' ' -f1)
  if [ -f "$stamp" ] && [ "$(head -1 "$stamp")" = "$sum" ] &&
     [ "$(tail -n +2 "$stamp")" = "$(sha256sum $outputs 2>/dev/null)" ]; then
    step "$name: unchanged, not run again"
    return
  fi
  step "$name"
  rm -f "$stamp"
  local tool=$1
  shift
  "$bin/$tool" "$@" >"$results/logs/$name.log"
  { echo "$sum"; sha256sum $outputs; } >"$stamp"
}

# The substructures meshes reads: as they are, or (--quick) with panel sizes twice as large.
substructure() {  # VARIANT FILE → the file meshes builds
  if [ $quick = 0 ]; then echo "$2"; return; fi
  local coarse=$databases/coarse-$1.yaml
  "$python" -c 'import re, sys
print(re.sub(r"(panel_size:\s*)([0-9.eE+-]+)", lambda m: m.group(1) + repr(2 * float(m.group(2))),
             open(sys.argv[1]).read()), end="")' "$2" >"$coarse.tmp"
  cmp -s "$coarse.tmp" "$coarse" 2>/dev/null && rm "$coarse.tmp" || mv "$coarse.tmp" "$coarse"
  echo "$coarse"
}
# bemgen writes where the cases say, or (--quick) into $databases.
bemgen_options() {  # PREFIX → options=(…)
  options=()
  [ $quick = 1 ] || return 0
  options=(--set "output=$PWD/$1" --set "mesh=$PWD/$1.gdf" --set "frequencies={omega: {start: 0.2, stop: 2.4, step: 0.2}}")
  [ "$(basename "$1")" = oc3 ] || options+=(--set "modes=$PWD/$1.modes")
}

for variant in pitching heaving; do
  source=examples/windwec/substructure-$variant.yaml
  mesh_input=$(substructure $variant $source)
  prefix=$databases/$variant
  cached "meshes-$variant" "$mesh_input" "$prefix.gdf $prefix.tags" \
    meshes build "$mesh_input" -o "$prefix.gdf" --vtk "$results/vtk/$variant-mesh.vtk"
  mode=$([ $variant = pitching ] && echo wec_ry || echo wec_z)
  cached "shapefn-$variant" "$source $prefix.gdf" "$prefix.modes" \
    shapefn "$source" --mesh "$prefix.gdf" -o "$prefix.modes" --vtk "$results/vtk/$variant-modes.vtk" \
    --displace "$mode=0.2"
  bemgen_options "$prefix"
  cached "bemgen-$variant" "examples/windwec/bemgen-$variant.yaml $source $prefix.gdf $prefix.modes" \
    "$prefix.1 $prefix.3 $prefix.hst" bemgen "examples/windwec/bemgen-$variant.yaml" --quiet "${options[@]}"
done
oc3_input=$(substructure oc3 examples/oc3/substructure.yaml)
oc3=$oc3_databases/oc3
cached meshes-oc3 "$oc3_input" "$oc3.gdf $oc3.tags" \
  meshes build "$oc3_input" -o "$oc3.gdf" --vtk "$results/vtk/oc3-mesh.vtk"
bemgen_options "$oc3"
cached bemgen-oc3 "examples/oc3/bemgen.yaml examples/oc3/substructure.yaml $oc3.gdf" \
  "$oc3.1 $oc3.3 $oc3.hst" bemgen examples/oc3/bemgen.yaml --quiet "${options[@]}"

step "tdsim batch examples/windwec/study.yaml ($([ "$ranks" -gt 0 ] && echo "$ranks MPI ranks × ")$jobs at a time)"
batch=(batch examples/windwec/study.yaml --output "$results/runs" --jobs "$jobs")
if [ $quick = 1 ]; then
  batch+=(--set simulation.duration=300 --set simulation.discard=100)
  for model in pitching heaving isolated; do
    database=$PWD/$databases/$model
    [ $model = isolated ] && database=$PWD/$oc3
    batch+=(--set "$model:hydro.database=$database" --set "$model-hydro:hydro.database=$database")
  done
fi
launcher=()
# mpirun refuses root unless told (CI machines run as root).
[ "$ranks" -gt 0 ] && launcher=(env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe
                                 -n "$ranks")
status=0
"${launcher[@]}" "$bin/tdsim" "${batch[@]}" || status=$?

step "figures and report"
"$python" "$scripts/windwec_report.py" "$results" $([ $quick = 1 ] && echo --quick)
step "done: $results/report.md"
exit $status
