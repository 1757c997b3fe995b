# bemgen case: the OC3-Hywind spar in 320 m of water (finite depth), rigid modes, the database of
# examples/oc3/regular.yaml and jonswap.yaml (scripts/demo.sh runs it). Compare with the real WAMIT
# run in ../../../shared/data/oc3 (Spar.1, Spar.3): bemgen/README.md, "OC3 spar against the real WAMIT run".
# Mesh first:  build/bin/meshes build examples/oc3/substructure.yaml -o out/oc3/oc3.gdf
substructure: substructure.yaml
mesh: ../../out/oc3/oc3.gdf
modes: rigid
frequencies: {omega: {start: 0.1, stop: 3.0, step: 0.1}}
include_limits: true                # ω = 0 (WAMIT's finite-depth PER = −1) and ω = ∞
headings_deg: [0, 30]                # 30: the WindWEC study's load cases 2 and 4 (examples/windwec/study.yaml)
irregular_frequencies: lid          # without it B spikes at the spar's first irregular frequency, 2.69 rad/s
reference_length: 1.0
output: ../../out/oc3/oc3
