# OC3-Hywind spar in regular waves, hydro only (no turbine loads yet): the issue #5 model file.
# Tower and RNA as rigid attachments: masses from ElastoDyn (TowerMass 249,718 kg; hub + nacelle +
# blades 350,000 kg), inertias illustrative. Mooring linearised about the undisplaced position and
# additional damping/stiffness (yaw) from Jonkman (2010), NREL/TP-500-47535, §4 and HydroDyn AddBLin/AddCLin.
# Drag: the spar below the taper (HydroDyn member, Cd 0.6). Database: the bemgen run of scripts/demo.sh.
name: oc3-regular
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
  type: linear
  stiffness: {surge: 41180, sway: 41180, heave: 11940, roll: 3.111e8, pitch: 3.111e8,
              yaw: 1.156e7, surge-pitch: -2.821e6, sway-roll: 2.821e6}
  force: {heave: -1.607e6}
waves: {type: regular, height: 2.0, period: 10.0, heading_deg: 0}
simulation: {duration: 600, dt: 0.0125, integrator: rk4, ramp: 20, discard: 100}
initial: {heave: 0.0}
output: {file: ../../out/oc3/oc3-regular.out, dt: 0.05}
