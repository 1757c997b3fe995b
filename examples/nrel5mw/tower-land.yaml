# NREL 5 MW tower (tdsim/turbine/turbine_definition.hpp, `tower:`), converted by
# scripts/convert_aerodyn.py --tower from OpenFAST's r-test deck
# NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat (Jonkman et al. 2009, NREL/TP-500-38060). SI units.
tower:
  # elevation (m), diameter (m), drag coefficient: a linear taper (Jonkman et al. 2009, §6)
  stations:
    - [0.0, 6.0, 1.0]
    - [8.76, 5.787, 1.0]
    - [17.52, 5.574, 1.0]
    - [26.28, 5.361, 1.0]
    - [35.04, 5.148, 1.0]
    - [43.8, 4.935, 1.0]
    - [52.56, 4.722, 1.0]
    - [61.32, 4.509, 1.0]
    - [70.08, 4.296, 1.0]
    - [78.84, 4.083, 1.0]
    - [87.6, 3.87, 1.0]
  structure:   # NRELOffshrBsline5MW_Onshore_ElastoDyn_Tower.dat (ElastoDyn), adjustment factors applied
    base_height: 0.0   # m above the ground or the still water line: the flexible tower's root (TowerBsHt)
    # fraction of the flexible length, mass per length (kg/m), EI fore-aft, EI side-side (N m^2)
    sections:
      - [0.0, 5590.87, 614343000000.0, 614343000000.0]
      - [0.1, 5232.43, 534821000000.0, 534821000000.0]
      - [0.2, 4885.76, 463267000000.0, 463267000000.0]
      - [0.3, 4550.87, 399131000000.0, 399131000000.0]
      - [0.4, 4227.75, 341883000000.0, 341883000000.0]
      - [0.5, 3916.41, 291011000000.0, 291011000000.0]
      - [0.6, 3616.83, 246027000000.0, 246027000000.0]
      - [0.7, 3329.03, 206457000000.0, 206457000000.0]
      - [0.8, 3053.01, 171851000000.0, 171851000000.0]
      - [0.9, 2788.75, 141776000000.0, 141776000000.0]
      - [1.0, 2536.27, 115820000000.0, 115820000000.0]
    fore_aft:
      damping_ratios: [0.01, 0.01]   # of critical
      mode_shapes:   # ElastoDyn's polynomials: coefficients of x^2 ... x^6
        - [0.7004, 2.1963, -5.6202, 6.2275, -2.504]
        - [-70.5319, -63.7623, 289.7369, -176.5134, 22.0706]
    side_side:
      damping_ratios: [0.01, 0.01]   # of critical
      mode_shapes:   # ElastoDyn's polynomials: coefficients of x^2 ... x^6
        - [1.385, -1.7684, 3.0871, -2.2395, 0.5357]
        - [-121.2097, 184.4151, -224.9037, 298.536, -135.8377]
