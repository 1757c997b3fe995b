#!/usr/bin/env bash
# Regenerates examples/wamit-twobody/wamit/windwec2.{1,3,hst}: bemgen's two-body (per-component-rigid)
# database of the coarse WindWEC heaving substructure, written as another program would deliver it —
# no sidecar, a WAMIT NUMHDR header line on each file. Needs the Release build (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
example=examples/wamit-twobody
mkdir -p out/wamit-twobody "$example/wamit"
build/bin/meshes build "$example/substructure.yaml" -o out/wamit-twobody/mesh.gdf
build/bin/bemgen "$example/bemgen.yaml" --quiet
for ext in 1 3 hst; do
  { echo " WAMIT Numeric Output -- Filename  windwec2.$ext  (bemgen per-component-rigid, sidecar left out)"
    cat "out/wamit-twobody/windwec2.$ext"; } > "$example/wamit/windwec2.$ext"
done
echo "wrote $example/wamit/windwec2.{1,3,hst}"
