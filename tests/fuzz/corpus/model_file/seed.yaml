name: fuzz
substructure: substructure.yaml
attachments: [{name: rna, mass: 350000, cog: [0, 0, 89.5], inertia: [4.4e7, 2.3e7, 2.6e7, 0, 0, 0]}]
hydro: {database: db, radiation: constant, constant_omega: 1.0, additional_damping: {surge: 1e5}}
mooring: {type: linear, stiffness: {surge: 41180, surge-pitch: -2.821e6}}
waves: {type: jonswap, hs: 3.6, tp: 10.2, gamma: 3.3, seed: 1}
simulation: {duration: 10, dt: 0.05, integrator: rk4}
initial: {heave: 0.5}
output: {file: out.out, dt: 0.1}
