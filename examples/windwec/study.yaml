# The WindWEC study of the paper (sections 5.1–5.4; DESIGN §7) for `tdsim batch` (issue #15):
# scripts/windwec.sh builds the databases these models read, runs this study, plots it and writes
# results/windwec/report.md. Each group is the cross product of its models and its `vary` axes;
# case names are <group>-<model>-<label>…; `set` keys are tdsim's --set keys (later ones win:
# study, model, group, vary label); paths in them are relative to the model file.
#
# Choices where the paper is silent (examples/README.md, *The WindWEC study*):
# - Static equilibria and free decays on the hydro models (the tower and RNA rigid, as attachments;
#   no wind): the paper's "absence of any environmental load". Its table 3 reports one period per
#   DOF; our decays use PTO 1 (the least damped) so that the WEC's own period shows.
# - The load cases on the elastic models (fowt-*.yaml: 22 DOFs of the turbine, OC3-Hywind controller).
#   The turbulent field is 600 s long and periodic (the files' wind.duration), as OpenFAST's TurbSim
#   grids are usually run; the same seeds (wind 1, waves 1) in every case, so the variants see the
#   same wind and sea.
# - PTO values: DESIGN §7 / the paper's table 2; the pitching WEC's N m s/deg times 180/π.
name: windwec
output: ../../results/windwec/runs
set: {simulation.duration: 4100, simulation.discard: 500, output.dt: 0.1}
models:
  pitching: {file: fowt-pitching.yaml, set: {pto: [{dof: wec_ry, damping: 1.145916e9}]}}  # PTO 5
  heaving: {file: fowt-heaving.yaml, set: {pto: [{dof: wec_z, damping: 3.70e7}]}}         # PTO 5
  isolated: fowt-isolated.yaml
  pitching-hydro: hydro-pitching.yaml
  heaving-hydro: hydro-heaving.yaml
  isolated-hydro: hydro-isolated.yaml
groups:
  # Section 5.1, figure 6: static offsets, both variants, PTO 1–5.
  - name: static
    analysis: static
    models: [pitching-hydro]
    vary:
      pto:
        pto1: {pto: [{dof: wec_ry, damping: 2.864789e6}]}
        pto2: {pto: [{dof: wec_ry, damping: 3.437747e7}]}
        pto3: {pto: [{dof: wec_ry, damping: 4.010705e8}]}
        pto4: {pto: [{dof: wec_ry, damping: 7.448451e8}]}
        pto5: {pto: [{dof: wec_ry, damping: 1.145916e9}]}
  - name: static
    analysis: static
    models: [heaving-hydro]
    vary:
      pto:
        pto1: {pto: [{dof: wec_z, damping: 9.25e4}]}
        pto2: {pto: [{dof: wec_z, damping: 1.11e6}]}
        pto3: {pto: [{dof: wec_z, damping: 1.29e7}]}
        pto4: {pto: [{dof: wec_z, damping: 2.40e7}]}
        pto5: {pto: [{dof: wec_z, damping: 3.70e7}]}
  # Section 5.2, table 3: natural periods from free decays of every DOF (1 m or 1 deg off the static
  # equilibrium), PTO 1.
  - name: decay
    analysis: decay
    models: [pitching-hydro]
    set: {pto: [{dof: wec_ry, damping: 2.864789e6}], simulation.start: equilibrium}
    decay: {duration: 900}
  - name: decay
    analysis: decay
    models: [heaving-hydro]
    set: {pto: [{dof: wec_z, damping: 9.25e4}], simulation.start: equilibrium}
    decay: {duration: 900}
  - name: decay
    analysis: decay
    models: [isolated-hydro]
    set: {simulation.start: equilibrium}
    decay: {duration: 900}
  # The same periods from the undamped modes of (M + A(ω), C) (`tdsim eig`): the WEC's own period,
  # which a decay of the WEC's DOF hides when its float's radiation damps it within a cycle.
  - name: eig
    analysis: eig
    models: [pitching-hydro, heaving-hydro, isolated-hydro]
  # Figure 7: the decay histories (the same decays as time series), in still water, from the
  # equilibrium.
  - name: history
    models: [pitching-hydro]
    set: {waves: {type: still}, simulation.duration: 600, simulation.discard: 0, simulation.start: equilibrium,
          pto: [{dof: wec_ry, damping: 2.864789e6}]}
    vary:
      dof:
        surge: {initial: {surge: 1.0}}
        heave: {initial: {heave: 1.0}}
        pitch: {initial: {pitch: 0.0174533}}
        yaw: {initial: {yaw: 0.0174533}}
        wec: {initial: {wec_ry: 0.0174533}}
  - name: history
    models: [heaving-hydro]
    set: {waves: {type: still}, simulation.duration: 600, simulation.discard: 0, simulation.start: equilibrium,
          pto: [{dof: wec_z, damping: 9.25e4}]}
    vary:
      dof:
        surge: {initial: {surge: 1.0}}
        heave: {initial: {heave: 1.0}}
        pitch: {initial: {pitch: 0.0174533}}
        yaw: {initial: {yaw: 0.0174533}}
        wec: {initial: {wec_z: 1.0}}
  # Sections 5.3–5.4, figures 8–10: the four load cases, PTO 5, both variants and
  # the isolated FOWT; (wind, wave) headings in deg.
  - name: lc
    models: [pitching, heaving, isolated]
    vary: &load_cases
      lc:
        lc1: {wind.heading_deg: 0, waves.heading_deg: 0}
        lc2: {wind.heading_deg: 0, waves.heading_deg: 30}
        lc3: {wind.heading_deg: 30, waves.heading_deg: 0}
        lc4: {wind.heading_deg: 30, waves.heading_deg: 30}
  # Figure 11: the same without the hydrodynamic and hydrostatic coupling of rigid and generalized DOFs.
  - name: neglect
    models: [pitching, heaving]
    set: {hydro.coupling: neglect}
    vary: *load_cases
  # The PTO sweep of the mean WEC power, LC1.
  - name: sweep
    models: [pitching]
    vary:
      pto:
        pto1: {pto: [{dof: wec_ry, damping: 2.864789e6}]}
        pto2: {pto: [{dof: wec_ry, damping: 3.437747e7}]}
        pto3: {pto: [{dof: wec_ry, damping: 4.010705e8}]}
        pto4: {pto: [{dof: wec_ry, damping: 7.448451e8}]}
  - name: sweep
    models: [heaving]
    vary:
      pto:
        pto1: {pto: [{dof: wec_z, damping: 9.25e4}]}
        pto2: {pto: [{dof: wec_z, damping: 1.11e6}]}
        pto3: {pto: [{dof: wec_z, damping: 1.29e7}]}
        pto4: {pto: [{dof: wec_z, damping: 2.40e7}]}
