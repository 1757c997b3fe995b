# bemgen case: the floating hemisphere (Hulme 1982), rigid modes, deep water.
# Mesh first:  build/bin/meshes build examples/hemisphere/substructure.yaml -o out/hemisphere/hemisphere.gdf
substructure: substructure.yaml
mesh: ../../out/hemisphere/hemisphere.gdf
modes: rigid
frequencies: {omega: {start: 0.5, stop: 5.0, step: 0.5}}
include_limits: true
headings_deg: [0]
irregular_frequencies: lid          # heave damping 21 % low without it at ω = 5 (Ka = 2.55, near the first irregular frequency)
reference_length: 1.0
output: ../../out/hemisphere/hemisphere
