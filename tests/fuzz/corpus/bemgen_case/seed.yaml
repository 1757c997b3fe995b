substructure: substructure.yaml
mesh: mesh.gdf
modes: rigid
frequencies: {omega: [1.0, 2.0]}
include_limits: true
headings_deg: [0, 45]
irregular_frequencies: lid
output: out/case
