# bemgen case: WindWEC pitching (OC3 spar + hinged float) in 320 m of water, the 6 rigid modes and
# the hinge mode from shapefn, for tdsim (examples/windwec/hydro-pitching.yaml). scripts/demo.sh runs it:
#   build/bin/meshes build examples/windwec/substructure-pitching.yaml -o out/windwec/pitching.gdf
#   build/bin/shapefn examples/windwec/substructure-pitching.yaml --mesh out/windwec/pitching.gdf -o out/windwec/pitching.modes
substructure: substructure-pitching.yaml
mesh: ../../out/windwec/pitching.gdf
modes: ../../out/windwec/pitching.modes
frequencies: {omega: {start: 0.1, stop: 3.0, step: 0.1}}
include_limits: true                # ω = 0 (WAMIT's finite-depth PER = −1) and ω = ∞
headings_deg: [0, 30]
irregular_frequencies: lid          # without it B spikes at the float's (2.41, 2.81 rad/s) and spar's (2.69) irregular frequencies
reference_length: 1.0
output: ../../out/windwec/pitching
