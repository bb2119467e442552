# expect: calibration.moisture_content
calibration:
  ore: LCID
  moisture_content: 11 %
  particle_diameter: 10 mm
  design: {levels: 3}
  pairs:
  - liner: ceramic
    vary: {friction: [0.2 -, 0.8 -]}
