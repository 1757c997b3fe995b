#!/usr/bin/env bash
# The main job on the bundled example: set up, then mesh the WindWEC substructure (pitching WEC on
# the OC3-Hywind spar) and print its hydrostatic summary. Outputs go to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
mkdir -p out
build/bin/meshes build examples/windwec/substructure-pitching.yaml \
  -o out/windwec-pitching.gdf --vtk out/windwec-pitching.vtk
echo "demo: open out/windwec-pitching.vtk in ParaView to see the panels (colour by 'component')"
