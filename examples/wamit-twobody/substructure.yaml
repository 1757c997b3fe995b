# The two bodies of examples/wamit-twobody (tdsim/README.md, *Bringing your own WAMIT files*): WindWEC heaving
# (examples/windwec/substructure-heaving.yaml: the OC3-Hywind spar and a conical float on a vertical
# slider 20 m away) with coarse panels, so that its two-body database stays small.
name: wamit-twobody
water: {depth: 320.0, density: 1025.0, gravity: 9.80665}
reference_point: [0, 0, 0]
symmetry: auto
components:
  - name: platform
    geometry:
      type: revolution
      profile: [[3.25, 10.0], [3.25, -4.0], [4.7, -12.0], [4.7, -120.0], [0.0, -120.0]]
    panel_size: 4.0
    mass: 7466330
    cog: [0, 0, -89.9155]
    inertia: [4.22923e9, 4.22923e9, 1.6423e8, 0, 0, 0]
  - name: wec
    geometry: {type: frustum, r_top: 5.04, r_bottom: 4.904, z_top: 1.0, z_bottom: -2.375}
    position: [20, 0, 0]
    panel_size: 1.2
    mass: 180000
    cog: [20, 0, -1.5]
    inertia: [4.87e7, 4.87e7, 3.0e6, 0, 0, 0]
    joint: {type: slider, point: [20, 0, 0], axis: [0, 0, 1]}
