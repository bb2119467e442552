# expect: calibration.bulk.more_consolidations[1]
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  bulk:
    vary: {friction: [0.2 -, 0.9 -]}
    more_consolidations: [5 kPa, 7.5 kPa]
