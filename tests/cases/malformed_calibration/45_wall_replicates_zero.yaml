# expect: calibration.wall_replicates
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  wall_rig: sliding_layer
  wall_replicates: 0
  pairs:
  - liner: ceramic
    vary: {friction: [0.2 -, 0.6 -], surface_energy: [10 J/m^2, 60 J/m^2]}
