# expect: ore.samples[0].wall_tests.ceramic.residual_mass_tests.tests[0][0] = 1e+300 deg is out of range
ore:
  name: test ore
  d50: 4 mm
  samples:
    - moisture_content: 8 %
      bulk_density: 2.1 t/m^3
      shear_tests:
        - pre_shear: [6 kPa, 4.6 kPa]
          shear_points: [[1.5 kPa, 1.9 kPa], [3 kPa, 2.9 kPa], [4.5 kPa, 3.8 kPa]]
      wall_tests:
        ceramic:
          wall_friction_angle: 24 deg
          wall_adhesion: 300 Pa
          residual_mass_tests:
            sample_area: 100 cm^2
            tests: [[1e300 deg, 20 g], [60 deg, 8 g]]
        belt:
          wall_friction_angle: 33 deg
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
  pulley_diameter: 1250 mm
  belt_thickness: 20 mm
  belt_width: 1600 mm
  throughput: 3000 t/h
