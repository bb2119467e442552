# expect: calibration.pairs[0].vary.friciton
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  pairs:
  - liner: ceramic
    vary: {friciton: [0.2 -, 0.8 -]}
