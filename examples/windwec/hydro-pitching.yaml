# WindWEC, hydro only (issue #5): the OC3 spar with the pitching float, 6 + 1 DOFs, on the bemgen
# database of examples/windwec/bemgen-pitching.yaml. Tower/RNA and additional terms as
# examples/oc3/regular.yaml; PTO: linear damper on the hinge (paper eq. 16; value from issue #5).
# Mooring: quasi-static catenaries with the paper's line properties (its table 1; the drag and
# added-mass coefficients, used by `type: lumped`, are OC3's MoorDyn deck's). The paper's lines are
# lighter than OC3's 77.7066 kg/m, so they pull the platform down by 1.18e6 N, not OC3's 1.607e6 N:
# at the static equilibrium the substructure floats ~1.2 m higher (`tdsim static`); the paper
# reduced the platform's mass too, by an amount it does not give.
name: windwec-pitching
substructure: substructure-pitching.yaml
attachments:
  - {name: tower, mass: 249718, cog: [0, 0, 43.4], inertia: [1.5e9, 1.5e9, 1.0e7, 0, 0, 0]}
  - {name: rna, mass: 350000, cog: [-0.3, 0, 89.5], inertia: [4.4e7, 2.3e7, 2.6e7, 0, 0, 0]}
hydro:
  database: ../../out/windwec/pitching
  approach: generalized
  radiation: state-space
  coupling: full
  additional_damping: {surge: 1.0e5, sway: 1.0e5, heave: 1.3e5, yaw: 1.3e7}
  additional_stiffness: {yaw: 9.834e7}
  drag_members: [{top: [0, 0, -12], bottom: [0, 0, -120], diameter: 9.4, cd: 0.6}]
pto: [{dof: wec_ry, damping: 1.146e9, stiffness: 0.0}]
mooring:  # the paper's lines (table 1: 902.2 m, 0.09 m, 58 kg/m, EA 384,243 kN) on OC3's layout
  type: catenary
  line_types:
    chain: {diameter: 0.09, mass_per_length: 58.0, ea: 384.243e6, seabed_friction: 0.001,
            cdn: 1.6, cdt: 0.1, can: 1.0, cat: 0.0, internal_damping: -0.8}
  points:
    - {name: anchor, type: fixed, position: [853.87, 0, -320]}
    - {name: fairlead, type: vessel, position: [5.2, 0, -70]}
  lines: [{name: line, type: chain, from: anchor, to: fairlead, length: 902.2, segments: 20}]
  repeat: {count: 3, angle_deg: 120}
waves: {type: jonswap, hs: 3.6, tp: 10.2, gamma: 3.3, heading_deg: 0, seed: 1}
simulation: {duration: 3600, dt: 0.0125, integrator: rk4, ramp: 20, discard: 100}
output: {file: ../../out/windwec/hydro-pitching.out, dt: 0.05}
