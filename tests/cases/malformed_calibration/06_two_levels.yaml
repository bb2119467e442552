# expect: calibration.design.levels
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 2}
  pairs:
  - liner: ceramic
    vary: {friction: [0.2 -, 0.8 -]}
