# expect: calibration.draw_down.vary.friction
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  bulk:
    vary: {friction: [0.2 -, 0.9 -]}
  draw_down:
    vary: {friction: [0.2 -, 0.9 -]}
    slot_width: 60 mm
    drained_angle: 38 deg
