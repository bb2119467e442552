# expect: calibration.ore
calibration:
  ore: UCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  pairs:
  - liner: ceramic
    vary: {friction: [0.2 -, 0.8 -]}
