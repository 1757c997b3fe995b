# The isolated FOWT of the WindWEC study (issue #15; the paper's figure 10 compares against it): the
# OC3-Hywind spar without the WEC, with the elastic NREL 5 MW, the OC3-Hywind controller and OC3's
# own mooring (Jonkman 2010: 77.7066 kg/m chains) — the FOWT as OpenFAST's OC3 deck has it, the
# WindWEC variants' wind and sea. The model of ../oc3/fowt.yaml; its database by
# `bemgen ../oc3/bemgen.yaml` with both headings of the load cases (scripts/windwec.sh).
name: windwec-fowt-isolated
substructure: ../oc3/substructure.yaml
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
turbine:
  file: ../nrel5mw/turbine.yaml
  controller: oc3
  dofs: [TwFADOF1, TwSSDOF1, TwFADOF2, TwSSDOF2, YawDOF, GenDOF, DrTrDOF, FlapDOF1_1, FlapDOF2_1, EdgeDOF_1, FlapDOF1_2, FlapDOF2_2, EdgeDOF_2,
         FlapDOF1_3, FlapDOF2_3, EdgeDOF_3]
wind: {type: kaimal, speed: 11.0, class: B, grid: [31, 31], width: 160, height: 160, time_step: 0.05, seed: 1,
       duration: 600}
waves: {type: jonswap, hs: 3.6, tp: 10.2, gamma: 3.3, heading_deg: 0, seed: 1}
simulation: {duration: 3600, dt: 0.0125, integrator: rk4, ramp: 20, discard: 100}
output: {file: ../../out/windwec/fowt-isolated.out, dt: 0.05}
