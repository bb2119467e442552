# expect: calibration.draw_down.weights
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  draw_down:
    vary: {rolling_friction: [0.1 -, 0.5 -]}
    slot_width: 60 mm
    drained_angle: 38 deg
    weights: {drained_angle: 0}
