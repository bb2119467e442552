# expect: calibration.particle_diameter
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 0 mm
  design: {levels: 3}
  pairs:
  - liner: ceramic
    vary: {friction: [0.2 -, 0.8 -]}
