# OC3-Hywind with the elastic NREL 5 MW (issue #14): the model of turbine.yaml with the turbine's
# DOFs of tdsim/structure/turbine_structure.hpp — the tower's first and second fore-aft and side-side
# modes (its own beam modes with the rotor and nacelle on top, under gravity; the turbine file's OC3
# tower, whose distributed mass replaces turbine.yaml's rigid "tower" attachment), the nacelle's yaw
# on the ServoDyn spring, the generator and the drivetrain's torsion, and every blade's first and
# second flapwise and first edgewise modes (22 DOFs). Catenary mooring, strip drag, state-space
# radiation; IEC Kaimal wind, class B, 11 m/s at the hub, on a grid wide enough for the bent blades'
# tips; JONSWAP Hs 3.6 m, Tp 10.2 s. Database: the bemgen run of scripts/demo.sh. `tdsim static
# --wind 11` and `eig --wind 11` balance and linearise it about the rotor's operating point in a
# steady 11 m/s (without --wind, static takes the turbulent field's snapshot at t = 0).
name: oc3-fowt
substructure: substructure.yaml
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
wind: {type: kaimal, speed: 11.0, class: B, grid: [31, 31], width: 160, height: 160, time_step: 0.05, seed: 1}
waves: {type: jonswap, hs: 3.6, tp: 10.2, gamma: 3.3, heading_deg: 0, seed: 1}
simulation: {duration: 600, dt: 0.0125, integrator: rk4, ramp: 20, discard: 100}
output: {file: ../../out/oc3/oc3-fowt.out, dt: 0.05}
