# expect: calibration.pairs[0].vary.friction
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  pairs:
  - liner: ceramic
    vary: {friction: [0.8 -, 0.2 -]}
