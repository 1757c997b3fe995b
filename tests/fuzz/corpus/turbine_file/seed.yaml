rotor:
  blades: 3
  hub_radius: 1.5   # m
  tip_radius: 63.0   # m
  precone_deg: -2.5
  shaft_tilt_deg: -5.0
  overhang: -5.0191   # m
  hub_height: 90.0   # m, TowerHt + Twr2Shft + OverHang sin(ShftTilt) (ElastoDyn)
  air_density: 1.225   # kg/m^3
  kinematic_viscosity: 1.464e-05   # m^2/s
  # span from the blade root (m), chord (m), twist (deg, towards feather), airfoil
  nodes:
    - {span: 0.0, chord: 3.542, twist_deg: 13.308, airfoil: Cylinder1}
    - {span: 30.0, chord: 3.0, twist_deg: 6.5, airfoil: Cylinder1}
    - {span: 61.4999, chord: 1.419, twist_deg: 0.106, airfoil: Cylinder1}
  airfoils:
    - name: Cylinder1
      tables:
        - reynolds: 750000.0
          # alpha (deg), cl, cd, cm
          polar:
            - [-180.0, 0.0, 0.5, 0.0]
            - [0.0, 0.0, 0.5, 0.0]
            - [180.0, 0.0, 0.5, 0.0]
aerodynamics: {tower_potential: true, tolerance: 1e-6}
tower:
  # elevation above the still water line (m), diameter (m), drag coefficient
  stations:
    - [10.0, 6.5, 1.0]
    - [17.76, 6.24, 1.0]
    - [25.52, 5.97, 1.0]
    - [33.28, 5.71, 1.0]
    - [41.04, 5.45, 1.0]
    - [48.8, 5.18, 1.0]
    - [56.56, 4.92, 1.0]
    - [64.32, 4.66, 1.0]
    - [72.08, 4.4, 1.0]
    - [79.84, 4.13, 1.0]
    - [87.6, 3.87, 1.0]
# Masses from ElastoDyn; the nacelle axes have x downwind, z up the yaw axis, origin at the tower top.
nacelle:
  shaft_height: 1.96256   # m, tower top to the shaft (Twr2Shft)
  mass: 240000.0   # kg
  cog: [1.9, 0.0, 1.75]   # m, from the tower top
  inertia: [0, 0, 1741490.0]   # kg m^2 about the cog (NacYIner less m d^2)
  yaw_stiffness: 9028320000.0   # N m/rad (ServoDyn's YawSpr)
  yaw_damping: 19160000.0   # N m s/rad (ServoDyn's YawDamp)
hub:
  mass: 56780.0   # kg
  inertia: 115926.0   # kg m^2 about the shaft
  cm: 0.0   # m, apex to the hub's cog, downwind
blades:   # each, about the root; the distributed mass of the ElastoDyn blade file times AdjBlMs
  mass: 17608.8   # kg
  first_moment: 361109.0   # kg m
  second_moment: 11688802.0   # kg m^2
drivetrain:
  gearbox_ratio: 97.0
  generator_inertia: 534.116   # kg m^2 about the high-speed shaft
  generator_efficiency: 0.944
  torsional_stiffness: 867637000.0   # N m/rad, low-speed shaft (DTTorSpr)
  torsional_damping: 6215000.0   # N m s/rad (DTTorDmp)
controller: {preset: onshore}   # Jonkman 2009's baseline (tdsim/control/baseline_controller.hpp)

