#!/usr/bin/env bash
# The main job on the bundled examples: set up, then the whole chain on WindWEC (pitching WEC on the
# OC3-Hywind spar, 320 m of water) — mesh (meshes), generalized mode (shapefn: shape functions, T,
# mass matrix, gravity stiffness, clearance over ±0.3 rad), WAMIT-format database (bemgen, finite
# depth), and a 1-hour JONSWAP simulation with the PTO on the hinge (tdsim) — then the OC3 spar alone:
# its database and a regular-wave run with its frequency-domain response; then the paper's whole
# WindWEC study in its short version (scripts/windwec.sh --quick: coarse meshes, 300 s cases, both
# variants and the isolated FOWT with the elastic turbine, figures and a report). Outputs go to out/
# and results/windwec-quick/.
set -euo pipefail
cd "$(dirname "$0")/.."
SETUP_TARGETS="meshes_cli shapefn_cli bemgen_cli tdsim_cli" bash scripts/setup.sh  # the executables, not the tests
mkdir -p out/windwec out/oc3
build/bin/meshes build examples/windwec/substructure-pitching.yaml \
  -o out/windwec/pitching.gdf --vtk out/windwec/pitching.vtk
build/bin/shapefn examples/windwec/substructure-pitching.yaml --mesh out/windwec/pitching.gdf \
  -o out/windwec/pitching.modes --vtk out/windwec/pitching-modes.vtk --displace wec_ry=0.2 --check wec_ry=0.3
# 12 frequencies keep the demo to about a minute here; the example file has the full 0.1 … 3.0 rad/s.
build/bin/bemgen examples/windwec/bemgen-pitching.yaml --set "frequencies={omega: {start: 0.2, stop: 2.4, step: 0.2}}"
build/bin/tdsim run examples/windwec/hydro-pitching.yaml
build/bin/meshes build examples/oc3/substructure.yaml -o out/oc3/oc3.gdf >/dev/null
build/bin/bemgen examples/oc3/bemgen.yaml --quiet
build/bin/tdsim run examples/oc3/regular.yaml
build/bin/tdsim rao examples/oc3/regular.yaml --periods 6 10 15 20 --quiet
bash scripts/windwec.sh --quick
echo "demo: time series in out/windwec/hydro-pitching.out and out/oc3/oc3-regular.out (OpenFAST layout),"
echo "      statistics beside them (.summary.yaml); the WAMIT databases out/windwec/pitching.1 .3 .hst"
echo "      (+ .yaml) and out/oc3/oc3.*; open out/windwec/pitching-modes.vtk in ParaView;"
echo "      the short WindWEC study: results/windwec-quick/report.md (figures beside it; the full one:"
echo "      scripts/windwec.sh)."
