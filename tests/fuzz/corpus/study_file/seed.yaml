# A study of the WindWEC kind (examples/windwec/study.yaml), for the study file's fuzz target: every
# key of the schema once; the models need not exist (load_study does not read them).
name: seed
output: runs
set: {simulation.duration: 600, simulation.discard: 100, output.dt: 0.1}
models:
  pitching: {file: fowt-pitching.yaml, set: {pto: [{dof: wec_ry, damping: 1.145916e9}]}}
  hydro: hydro-pitching.yaml
groups:
  - name: static
    analysis: static
    models: [hydro]
    static: {wind: 11}
    vary:
      pto:
        pto1: {pto: [{dof: wec_ry, damping: 2.864789e6}]}
        pto5: {pto: [{dof: wec_ry, damping: 1.145916e9}]}
  - name: decay
    analysis: decay
    models: [hydro]
    set: {simulation.start: equilibrium}
    decay: {duration: 900, offset: 1}
  - {name: eig, analysis: eig, models: [hydro], eig: {wind: 11}}
  - name: lc
    models: [pitching]
    vary: &load_cases
      lc:
        lc1: {wind.heading_deg: 0, waves.heading_deg: 0}
        lc3: {wind.heading_deg: 30, waves.heading_deg: 0}
      seed: {s1: {waves.seed: 1}, s2: {waves.seed: 2}}
  - {name: neglect, models: [pitching], set: {hydro.coupling: neglect}, vary: *load_cases}
