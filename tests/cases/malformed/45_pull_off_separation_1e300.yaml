# expect: ore.samples[0].inter_particle_adhesion.separation = 1e+297 m is out of range
case:
  name: malformed input
  description: small valid case with one defect
ore:
  name: UCID
  data_source: illustrative
  particle_density: 4.20 t/m^3
  samples:
    - moisture_content: 7.0 %
      bulk_density: 2.20 t/m^3
      shear_tests:
        - pre_shear: [5.00 kPa, 4.15 kPa]
          shear_points:
            - [1.00 kPa, 1.54 kPa]
            - [2.50 kPa, 2.65 kPa]
            - [4.00 kPa, 3.66 kPa]
      inter_particle_adhesion:
        stress: 0.420 kPa
        consolidation: 5.0 kPa
        separation: 1e300 mm
      wall_tests:
        ceramic:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.666 kPa]
                - [3.00 kPa, 1.60 kPa]
                - [5.00 kPa, 2.53 kPa]
liners:
  - name: ceramic
    description: alumina ceramic tiles
