# How wamit/windwec2.* were made (a stand-in for another program's two-body WAMIT output): bemgen's
# per-component-rigid database of substructure.yaml, 6 modes per body about its own reference point,
# then the sidecar left out and a NUMHDR header line put in front (scripts/make-wamit-twobody.sh).
substructure: substructure.yaml
mesh: ../../out/wamit-twobody/mesh.gdf
modes: per-component-rigid
frequencies: {omega: {start: 0.1, stop: 3.0, step: 0.1}}
include_limits: true
headings_deg: [0]
irregular_frequencies: lid
output: ../../out/wamit-twobody/windwec2
