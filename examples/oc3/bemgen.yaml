# bemgen case: the OC3-Hywind spar in 320 m of water (finite depth), rigid modes, a handful of
# frequencies of the real WAMIT run in ../../../shared/data/oc3 (Spar.1, Spar.3) for comparison.
# Mesh first:  build/bin/meshes build examples/oc3/substructure.yaml -o out/oc3/oc3.gdf
substructure: substructure.yaml
mesh: ../../out/oc3/oc3.gdf
modes: rigid
frequencies: {omega: [0.2, 0.5, 0.8, 1.2, 2.0]}
include_limits: true                # ω = ∞ only: ω = 0 has no limit in finite depth
headings_deg: [0]
irregular_frequencies: none
reference_length: 1.0
output: ../../out/oc3/oc3
