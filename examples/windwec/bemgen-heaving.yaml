# bemgen case: WindWEC heaving (OC3 spar + float on a vertical slider) in 320 m of water, the 6 rigid modes and
# the slider mode from shapefn, for tdsim (examples/windwec/hydro-heaving.yaml). build it with:
#   build/bin/meshes build examples/windwec/substructure-heaving.yaml -o out/windwec/heaving.gdf
#   build/bin/shapefn examples/windwec/substructure-heaving.yaml --mesh out/windwec/heaving.gdf -o out/windwec/heaving.modes
substructure: substructure-heaving.yaml
mesh: ../../out/windwec/heaving.gdf
modes: ../../out/windwec/heaving.modes
frequencies: {omega: {start: 0.1, stop: 3.0, step: 0.1}}
include_limits: true                # ω = 0 (WAMIT's finite-depth PER = −1) and ω = ∞
headings_deg: [0, 30]
irregular_frequencies: lid          # without it B spikes at the float's (2.41, 2.81 rad/s) and spar's (2.69) irregular frequencies
reference_length: 1.0
output: ../../out/windwec/heaving
