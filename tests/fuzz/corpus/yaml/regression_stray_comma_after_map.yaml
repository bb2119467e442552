# expect: residual_2
            tests: [[45 deg, 20 g], [60 deg, -8 g]]
        belt:
    , -8 g]]
        belt:
          wall_friction_angle: 33 deg
          wall_adhesion: 200 Pa
liners:
  - name: ceramic
    installed_angle: 60 deg
  - name: belt
liner_angle:
  impact_velocity: 6 m/s
conveyor:
  belt_liner: belt
  belt_speed: 4.5 m/s
  pulley_diameter: 12ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ50 mm
  belt_thickness: 20 mm
      wall_friction_angle: 33 deg
          wall_adhesion: 200 Pa
liners:
  - name: ceramic
    installed_angle: 60 deg
  - name: belt
liner_angle:
  impact_velocity: 6 m/s
conveyor:
  belt_liner: belt
  belt_speed: 4.5 m/s
  pulley_diameter: 12ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ50 mm
  belt_thickness: 20 mm
  belt_width: 1600 mm
  throughput: 3000 t/h
