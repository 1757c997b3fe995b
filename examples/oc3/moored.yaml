# OC3-Hywind spar in regular waves with its real mooring lines, quasi-static elastic catenaries
# (issue #12): the model of regular.yaml (see there for the attachments, damping and drag) with
# `mooring: {type: catenary}` in place of the linearised 6×6. The lines are the MAP++ deck of the
# OC3 model in OpenFAST's r-test (NRELOffshrBsline5MW_OC3Hywind_MAP.dat; Jonkman (2010),
# NREL/TP-500-47535, table 5-1): three 902.2 m chains, 0.09 m, 77.7066 kg/m, EA 384.243e6 N, seabed
# friction 0.001, anchors at 853.87 m radius on the 320 m seabed, fairleads at 5.2 m radius 70 m
# down. The delta connection's yaw stiffness (9.834e7 N m/rad, which single lines do not have) stays
# an additional stiffness, as in OpenFAST's OC3 deck. Database: the bemgen run of scripts/demo.sh.
name: oc3-moored
substructure: substructure.yaml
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
    chain: {diameter: 0.09, mass_per_length: 77.7066, ea: 384.243e6, seabed_friction: 0.001,
            cdn: 1.6, cdt: 0.1, can: 1.0, cat: 0.0, internal_damping: -0.8}
  points:
    - {name: anchor, type: fixed, position: [853.87, 0, -320]}
    - {name: fairlead, type: vessel, position: [5.2, 0, -70]}
  lines: [{name: line, type: chain, from: anchor, to: fairlead, length: 902.2, segments: 20}]
  repeat: {count: 3, angle_deg: 120}
waves: {type: regular, height: 2.0, period: 10.0, heading_deg: 0}
simulation: {duration: 600, dt: 0.0125, integrator: rk4, ramp: 20, discard: 100}
output: {file: ../../out/oc3/oc3-moored.out, dt: 0.05}
