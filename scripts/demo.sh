#!/usr/bin/env bash
# The main job on the bundled example: set up, then mesh the WindWEC substructure (pitching WEC on
# the OC3-Hywind spar), print its hydrostatic summary, and compute its generalized mode (shape
# functions, T, mass matrix, gravity stiffness, clearance over ±0.3 rad), then a WAMIT-format
# database with bemgen. Outputs go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
build/bin/meshes build examples/windwec/substructure-pitching.yaml \
  -o out/windwec-pitching.gdf --vtk out/windwec-pitching.vtk
build/bin/shapefn examples/windwec/substructure-pitching.yaml --mesh out/windwec-pitching.gdf \
  -o out/windwec-pitching.modes --vtk out/windwec-pitching-modes.vtk --displace wec_ry=0.2 --check wec_ry=0.3
# bemgen solves deep water only so far (issue #4): the hemisphere benchmark stands in for WindWEC.
mkdir -p out/hemisphere
build/bin/meshes build examples/hemisphere/substructure.yaml -o out/hemisphere/hemisphere.gdf >/dev/null
build/bin/bemgen examples/hemisphere/bemgen.yaml --set "frequencies={omega: [1.0, 2.0, 3.0]}"
echo "demo: open out/windwec-pitching-modes.vtk in ParaView (colour by 'component', glyphs of 'wec_ry');"
echo "      the hemisphere's WAMIT database is out/hemisphere/hemisphere.1 .3 .hst (+ .yaml)"
