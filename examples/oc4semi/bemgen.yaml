# bemgen case: the OC4-DeepCwind semi (substructure.yaml, from its HydroDyn members) in 200 m of
# water (Robertson et al. 2014), rigid modes, both limits for OpenFAST's HydroDyn, heading 0.
# Mesh first:  build/bin/meshes build examples/oc4semi/substructure.yaml -o out/oc4semi/oc4semi.gdf
substructure: substructure.yaml
mesh: ../../out/oc4semi/oc4semi.gdf
modes: rigid
frequencies: {omega: {start: 0.05, stop: 2.0, step: 0.05}}
include_limits: true                # ω = 0 (WAMIT's finite-depth PER = −1) and ω = ∞
headings_deg: [0]
irregular_frequencies: lid          # the heave plates' first irregular frequency is near 1.4 rad/s
reference_length: 1.0
output: ../../out/oc4semi/oc4semi
