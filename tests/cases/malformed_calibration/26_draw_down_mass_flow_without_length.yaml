# expect: calibration.draw_down.slot_length
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 3}
  draw_down:
    vary: {rolling_friction: [0.1 -, 0.5 -]}
    slot_width: 60 mm
    mass_flow: 20 kg/s
