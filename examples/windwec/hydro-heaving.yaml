# WindWEC, hydro only (issue #5): the OC3 spar with the heaving float (vertical slider), 6 + 1 DOFs, on the bemgen
# database of examples/windwec/bemgen-heaving.yaml. Tower/RNA, mooring and additional terms as
# examples/oc3/regular.yaml; PTO: linear damper on the slider (paper eq. 16; value from issue #5).
name: windwec-heaving
substructure: substructure-heaving.yaml
attachments:
  - {name: tower, mass: 249718, cog: [0, 0, 43.4], inertia: [1.5e9, 1.5e9, 1.0e7, 0, 0, 0]}
  - {name: rna, mass: 350000, cog: [-0.3, 0, 89.5], inertia: [4.4e7, 2.3e7, 2.6e7, 0, 0, 0]}
hydro:
  database: ../../out/windwec/heaving
  approach: generalized
  radiation: state-space
  coupling: full
  additional_damping: {surge: 1.0e5, sway: 1.0e5, heave: 1.3e5, yaw: 1.3e7}
  additional_stiffness: {yaw: 9.834e7}
  drag_members: [{top: [0, 0, -12], bottom: [0, 0, -120], diameter: 9.4, cd: 0.6}]
pto: [{dof: wec_z, damping: 2.0e5, stiffness: 0.0}]
mooring:
  type: linear
  stiffness: {surge: 41180, sway: 41180, heave: 11940, roll: 3.111e8, pitch: 3.111e8,
              yaw: 1.156e7, surge-pitch: -2.821e6, sway-roll: 2.821e6}
  force: {heave: -1.607e6}
waves: {type: jonswap, hs: 3.6, tp: 10.2, gamma: 3.3, heading_deg: 0, seed: 1}
simulation: {duration: 3600, dt: 0.0125, integrator: rk4, ramp: 20, discard: 100}
output: {file: ../../out/windwec/heaving.out, dt: 0.05}
