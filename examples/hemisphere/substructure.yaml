# Floating hemisphere of radius 1 m, centre on the mean water level: the BEM benchmark of
# Hulme (1982), J. Fluid Mech. 121. Deep water. Mass properties of the freely floating
# hemisphere (mass = ρ V = 1025 · 2π/3 kg, cog at the centre of buoyancy -3/8 m).
name: hemisphere
water: {depth: inf, density: 1025.0, gravity: 9.80665}
reference_point: [0, 0, 0]
symmetry: auto
components:
  - name: hemisphere
    geometry: {type: sphere, radius: 1.0, center: [0, 0, 0]}
    panel_size: 0.1
