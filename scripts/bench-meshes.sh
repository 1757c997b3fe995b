#!/usr/bin/env bash
# Benchmark of `meshes build` on the shipped examples and of `shapefn` on WindWEC (Release build):
# best and median wall time of N runs each. Usage: scripts/bench-meshes.sh [runs]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-20}
bash scripts/setup.sh >/dev/null
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
# A CAD case for the assimp + CGAL path: the OC3 spar's own wetted mesh as STL, remeshed at 1 m.
build/bin/meshes build examples/oc3/substructure.yaml -o "$out/oc3.gdf" >/dev/null
build/bin/meshes convert "$out/oc3.gdf" "$out/oc3.stl"
cat >"$out/oc3-cad.yaml" <<YAML
name: oc3-from-stl
water: {depth: 320.0}
components:
  - name: platform
    geometry: {type: file, path: oc3.stl}
    panel_size: 1.0
YAML
for example in examples/windwec/substructure-pitching.yaml examples/oc3/substructure.yaml \
               examples/hemisphere/substructure.yaml "$out/oc3-cad.yaml" examples/oc4semi/substructure.yaml; do
  times=()
  for ((i = 0; i < runs; i++)); do
    start=$(date +%s.%N)
    build/bin/meshes build "$example" -o "$out/m.gdf" >/dev/null
    end=$(date +%s.%N)
    times+=("$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')")
  done
  panels=$(build/bin/meshes build "$example" -o "$out/m.gdf" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["panels"])')
  printf '%s\n' "${times[@]}" | sort -g | awk -v ex="${example#"$out/"}" -v p="$panels" '
    { t[NR] = $1 } END { printf "%-45s %6d panels  best %.3f s  median %.3f s\n", ex, p, t[1], t[int((NR + 1) / 2)] }'
done

build/bin/meshes build examples/windwec/substructure-pitching.yaml -o "$out/ww.gdf" >/dev/null
for check in "" "--check wec_ry=0.3"; do
  times=()
  for ((i = 0; i < runs; i++)); do
    start=$(date +%s.%N)
    build/bin/shapefn examples/windwec/substructure-pitching.yaml --mesh "$out/ww.gdf" -o "$out/ww.modes" $check >/dev/null
    end=$(date +%s.%N)
    times+=("$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')")
  done
  printf '%s\n' "${times[@]}" | sort -g | awk -v ex="shapefn windwec ${check}" '
    { t[NR] = $1 } END { printf "%-45s %6s         best %.3f s  median %.3f s\n", ex, "", t[1], t[int((NR + 1) / 2)] }'
done
