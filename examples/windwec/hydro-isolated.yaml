# The isolated FOWT for the WindWEC study's free decays (issue #15): the OC3-Hywind spar with the
# rigid tower and RNA as attachments and OC3's mooring — ../oc3/moored.yaml's model, whose natural
# periods the study compares with Jonkman (2010)'s (surge ≈ 125 s, heave ≈ 31 s, pitch ≈ 29 s,
# yaw ≈ 8 s). Database as fowt-isolated.yaml's.
name: windwec-hydro-isolated
substructure: ../oc3/substructure.yaml
attachments:
  - {name: tower, mass: 249718, cog: [0, 0, 43.4], inertia: [1.5e9, 1.5e9, 1.0e7, 0, 0, 0]}
  - {name: rna, mass: 350000, cog: [-0.3, 0, 89.5], inertia: [4.4e7, 2.3e7, 2.6e7, 0, 0, 0]}
hydro:
  database: ../../out/oc3/oc3
  approach: generalized
  radiation: state-space
  coupling: full
  additional_damping: {surge: 1.0e5, sway: 1.0e5, heave: 1.3e5, yaw: 1.3e7}
  additional_stiffness: {yaw: 9.834e7}
  drag_members: [{top: [0, 0, -12], bottom: [0, 0, -120], diameter: 9.4, cd: 0.6}]
mooring:
  type: catenary
  line_types:
    chain: {diameter: 0.09, mass_per_length: 77.7066, ea: 384.243e6, seabed_friction: 0.001}
  points:
    - {name: anchor, type: fixed, position: [853.87, 0, -320]}
    - {name: fairlead, type: vessel, position: [5.2, 0, -70]}
  lines: [{name: line, type: chain, from: anchor, to: fairlead, length: 902.2}]
  repeat: {count: 3, angle_deg: 120}
waves: {type: jonswap, hs: 3.6, tp: 10.2, gamma: 3.3, heading_deg: 0, seed: 1}
simulation: {duration: 3600, dt: 0.0125, integrator: rk4, ramp: 20, discard: 100}
output: {file: ../../out/windwec/hydro-isolated.out, dt: 0.05}
