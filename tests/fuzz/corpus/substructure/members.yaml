name: members
water: {depth: 200}
components:
  - name: platform
    geometry:
      type: members
      panels_per_circumference: 8
      members:
        - {from: [0, 0, -10], to: [0, 0, 5], diameter: 4}
        - {from: [0, 0, -8], to: [6, 0, -8], diameter_from: 1, diameter_to: 0.8}
    panel_size: 2
