# Bringing your own WAMIT files (tdsim/README.md, *Bringing your own WAMIT files*): a two-body WAMIT-format database without our sidecar
# (wamit/windwec2.*, 12 modes: 6 per body about its own origin) run through approach: multibody, the
# float's slider joint relating the bodies and a linear PTO between them. Tower/RNA, mooring and the
# additional terms as examples/windwec/hydro-heaving.yaml.
name: wamit-twobody
substructure: substructure.yaml
attachments:
  - {name: tower, mass: 249718, cog: [0, 0, 43.4], inertia: [1.5e9, 1.5e9, 1.0e7, 0, 0, 0]}
  - {name: rna, mass: 350000, cog: [-0.3, 0, 89.5], inertia: [4.4e7, 2.3e7, 2.6e7, 0, 0, 0]}
hydro:
  database: wamit/windwec2
  approach: multibody
  bodies: [platform, wec]             # the substructure component of WAMIT body 1, 2
  radiation: state-space
  additional_damping: {surge: 1.0e5, sway: 1.0e5, heave: 1.3e5, yaw: 1.3e7}
  additional_stiffness: {yaw: 9.834e7}
pto: [{dof: wec_z, damping: 2.0e5}]
mooring:
  type: linear
  stiffness: {surge: 41180, sway: 41180, heave: 11940, roll: 3.111e8, pitch: 3.111e8,
              yaw: 1.156e7, surge-pitch: -2.821e6, sway-roll: 2.821e6}
  force: {heave: -1.607e6}
waves: {type: jonswap, hs: 3.6, tp: 10.2, gamma: 3.3, heading_deg: 0, seed: 1}
simulation: {duration: 600, dt: 0.0125, integrator: rk4, ramp: 20, discard: 100}
output: {file: ../../out/wamit-twobody/model.out, dt: 0.05}
