# OC4-DeepCwind semisubmersible (Robertson et al. 2014, NREL/TP-5000-60601): the members of
# OpenFAST's HydroDyn model of it (joints, diameters and members of its r-test deck,
# NRELOffshrBsline5MW_OC4DeepCwindSemi_HydroDyn.dat), in metres, meshed as one union.
name: oc4semi
water: {depth: 200}
reference_point: [0, 0, 0]
symmetry: auto
components:
  - name: platform
    geometry:
      type: members
      panels_per_circumference: 12      # 1.6 m pontoons: 0.42 m around, up to 1.26 m along
      members:
        - {from: [0, 0, -20], to: [0, 0, 10], diameter: 6.5}   # main column
        - {from: [14.43376, 25, -14], to: [14.43376, 25, 12], diameter: 12}   # upper column 1
        - {from: [-28.86751, 0, -14], to: [-28.86751, 0, 12], diameter: 12}   # upper column 2
        - {from: [14.43376, -25, -14], to: [14.43376, -25, 12], diameter: 12}   # upper column 3
        - {from: [14.43376, 25, -19.94], to: [14.43376, 25, -14], diameter: 24}   # base column 1
        - {from: [-28.86751, 0, -19.94], to: [-28.86751, 0, -14], diameter: 24}   # base column 2
        - {from: [14.43376, -25, -19.94], to: [14.43376, -25, -14], diameter: 24}   # base column 3
        - {from: [14.43375, 25, -20], to: [14.43376, 25, -19.94], diameter: 24}   # base column cap 1
        - {from: [-28.8675, 0, -20], to: [-28.86751, 0, -19.94], diameter: 24}   # base column cap 2
        - {from: [14.43375, -25, -20], to: [14.43376, -25, -19.94], diameter: 24}   # base column cap 3
        - {from: [9.2376, 22, 10], to: [-23.6713, 3, 10], diameter: 1.6}   # delta pontoon, upper 1
        - {from: [-23.6713, -3, 10], to: [9.2376, -22, 10], diameter: 1.6}   # delta pontoon, upper 2
        - {from: [14.43375, -19, 10], to: [14.43375, 19, 10], diameter: 1.6}   # delta pontoon, upper 3
        - {from: [4.04145, 19, -17], to: [-18.4752, 6, -17], diameter: 1.6}   # delta pontoon, lower 1
        - {from: [-18.4752, -6, -17], to: [4.04145, -19, -17], diameter: 1.6}   # delta pontoon, lower 2
        - {from: [14.43375, -13, -17], to: [14.43375, 13, -17], diameter: 1.6}   # delta pontoon, lower 3
        - {from: [1.625, 2.815, 10], to: [11.43376, 19.80385, 10], diameter: 1.6}   # Y pontoon, upper 1
        - {from: [-3.25, 0, 10], to: [-22.87, 0, 10], diameter: 1.6}   # Y pontoon, upper 2
        - {from: [1.625, -2.815, 10], to: [11.43376, -19.80385, 10], diameter: 1.6}   # Y pontoon, upper 3
        - {from: [1.625, 2.815, -17], to: [8.43376, 14.6077, -17], diameter: 1.6}   # Y pontoon, lower 1
        - {from: [-3.25, 0, -17], to: [-16.87, 0, -17], diameter: 1.6}   # Y pontoon, lower 2
        - {from: [1.625, -2.815, -17], to: [8.43376, -14.6077, -17], diameter: 1.6}   # Y pontoon, lower 3
        - {from: [1.625, 2.815, -16.2], to: [11.43376, 19.80385, 9.13], diameter: 1.6}   # cross brace 1
        - {from: [-3.25, 0, -16.2], to: [-22.87, 0, 9.13], diameter: 1.6}   # cross brace 2
        - {from: [1.625, -2.815, -16.2], to: [11.43376, -19.80385, 9.13], diameter: 1.6}   # cross brace 3
    panel_size: 3.0                   # the columns' and heave plates' panels
    mass: 1.3473e7                    # Robertson et al. 2014, table 3-1 (kg)
    cog: [0, 0, -13.46]
    inertia: [6.827e9, 6.827e9, 1.226e10, 0, 0, 0]
