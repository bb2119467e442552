# expect: calibration.pairs[0].vary.cohesion_energy_density
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  pairs:
  - liner: ceramic
    vary: {cohesion_energy_density: [0, 50]}
