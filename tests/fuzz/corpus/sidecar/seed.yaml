# bemgen hydrodynamic database sidecar (SI units)
version: bemgen 0.1.0
ulen: 1
density: 1025
gravity: 9.80665
depth: inf
reference_point: [0, 0, 0]
modes:
  - {name: surge, type: translation, component: all, point: [0, 0, 0], axis: [1, 0, 0]}
  - {name: sway, type: translation, component: all, point: [0, 0, 0], axis: [0, 1, 0]}
  - {name: heave, type: translation, component: all, point: [0, 0, 0], axis: [0, 0, 1]}
  - {name: roll, type: rotation, component: all, point: [0, 0, 0], axis: [1, 0, 0]}
  - {name: pitch, type: rotation, component: all, point: [0, 0, 0], axis: [0, 1, 0]}
  - {name: yaw, type: rotation, component: all, point: [0, 0, 0], axis: [0, 0, 1]}
components:
  - {name: column, volume: 3.14159265309, cob: [3.38985179289e-17, 4.47265502153e-17, -0.5]}
static_buoyancy: [0, 0, 31578.7120812, 1.41240685163e-12, -1.07047153765e-12, 0]
hydrostatics:
  - [0, 0, 0, 0, 0, 0]
  - [0, 0, 0, 0, 0, 0]
  - [0, 0, 31578.7120812, -9.15448885317e-13, -1.31214340229e-12, 0]
  - [0, 0, -9.15448885317e-13, -7894.61253107, 2.63055327016e-13, -1.07047153765e-12]
  - [0, 0, -1.31214340229e-12, 2.63055327016e-13, -7894.61253107, -1.41240685163e-12]
  - [0, 0, 0, 0, 0, 0]
hydrostatics_newman:
  - [0, 0, 0, 0, 0, 0]
  - [0, 0, 0, 0, 0, 0]
  - [3.57460993314e-13, -4.08028646027e-12, 31578.7120812, 8.95832123488e-13, -3.24657408257e-12, 3.24636589992e-14]
  - [-1.91808337876e-13, -31578.7120812, -2.20143660517e-13, -7950.79161989, -5.3714508256e-13, -1.88379186067e-21]
  - [31578.7120812, -2.00526898688e-13, -2.21778390669e-12, 1.19880211172e-13, -7950.79161989, 2.50901588339e-21]
  - [0, 0, 0, 0, 0, 0]
hydrostatics_vs_newman: {max_abs_difference: 31578.7120812, at: [5, 1], relative_to_max_entry: 1}
haskind_vs_direct:
  - {omega: 1, max_relative_difference: 5.72934946458e-05}
mesh: {file: /tmp/ck/cyl/c.gdf, panels: 400, stored_panels: 100, symmetry: xz+yz}
solver: {formulation: "source, constant panels, centroid collocation (the mean normal velocity over the panel near a source)", green_function: infinite depth, irregular_frequencies: lid, symmetry_solved: xz+yz}
