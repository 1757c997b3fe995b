# Truncated vertical cylinder, radius 1 m, draft 1 m, deep water: the irregular-frequency test case
# of bemgen's interior lid (first heave irregular frequency at K = j₀,₁ coth j₀,₁ = 2.444 /m,
# ω = 4.90 rad/s; tests/bemgen/test_lid.cpp).
name: cylinder
water: {depth: inf, density: 1025.0, gravity: 9.80665}
reference_point: [0, 0, 0]
symmetry: auto
components:
  - name: column
    geometry: {type: cylinder, radius: 1.0, z_top: 0.5, z_bottom: -1.0}
    panel_size: 0.2
