# The NREL 5 MW on land (issue #14): a fixed base — no substructure, no sea; the platform's surge …
# yaw held at 0 (ElastoDyn's platform DOFs off) — with the land tower of tower-land.yaml (converted
# from OpenFAST's NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat, Jonkman et al. 2009,
# NREL/TP-500-38060) at the ground, z = 0. Parked and locked as FAST's table 9-1: the generator
# locked (no GenDOF), the rotor at rest, blades at 0° pitch, blade 1 up; 15 DOFs: the tower's first
# and second fore-aft and side-side modes, the nacelle's yaw, the drivetrain's torsion, every blade's
# first and second flapwise and first edgewise modes. Released in still air from a 0.3 m fore-aft
# tower-top offset; `tdsim eig` gives the system's modes (table 9-1's), `tdsim static` its sag under
# gravity. SI units in the model, angles in deg where a key says so.
name: nrel5mw-land
base: fixed
turbine:
  file: turbine.yaml
  tower: tower-land.yaml
  dofs: [TwFADOF1, TwSSDOF1, TwFADOF2, TwSSDOF2, YawDOF, DrTrDOF, FlapDOF1_1, FlapDOF2_1, EdgeDOF_1, FlapDOF1_2, FlapDOF2_2,
         EdgeDOF_2, FlapDOF1_3, FlapDOF2_3, EdgeDOF_3]
  initial_rotor_speed_rpm: 0
  initial_pitch_deg: 0
  tower_mode_shapes: elastodyn   # the file's polynomials, FAST's own (with the blades' beam modes: every mode of table 9-1 within 3 %)
initial: {TwFADOF1: 0.3}
simulation: {duration: 60, dt: 0.0125, integrator: rk4}
output: {file: ../../out/nrel5mw/land.out, dt: 0.05}
