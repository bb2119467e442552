# ILLUSTRATIVE DATA - NOT MEASUREMENTS.
# Example 01: characterisation of one ore (UCID) at three moisture contents on three liners.
# The numbers were generated (fixed random seed, ~2 % noise, 3 significant figures) to resemble
# published trends for wet Pilbara iron ores: Warren Spring instantaneous yield loci from Jenike
# direct shear tests, linear wall yield loci, cohesion and wall adhesion peaking with moisture.
# They are NOT measured (thesis or laboratory) data; do not use them to design a real chute.
#
# Run:  chute material examples/01_ucid_characterisation/case.yaml -o out/01

case:
  name: UCID characterisation
  description: Flow and wall properties of UCID fines at three moisture contents (illustrative)

ore:
  name: UCID  # Upper channel iron deposit fines; least sticky of the three
  data_source: illustrative
  particle_density: 4.20 t/m^3
  d50: 4.0 mm
  samples:
    - moisture_content: 5.5 %
      bulk_density: 2.15 t/m^3
      shear_tests:
        - pre_shear: [2.00 kPa, 1.69 kPa]
          shear_points:
            - [0.397 kPa, 0.616 kPa]
            - [0.806 kPa, 0.930 kPa]
            - [1.19 kPa, 1.23 kPa]
            - [1.58 kPa, 1.50 kPa]
        - pre_shear: [4.97 kPa, 3.77 kPa]
          shear_points:
            - [0.996 kPa, 1.35 kPa]
            - [1.98 kPa, 2.08 kPa]
            - [2.95 kPa, 2.66 kPa]
            - [3.97 kPa, 3.30 kPa]
        - pre_shear: [10.0 kPa, 6.81 kPa]
          shear_points:
            - [2.04 kPa, 2.36 kPa]
            - [3.99 kPa, 3.68 kPa]
            - [5.91 kPa, 4.74 kPa]
            - [7.98 kPa, 5.95 kPa]
      inter_particle_adhesion:
        stress: 0.392 kPa
        consolidation: 5.0 kPa
        separation: 1.18 mm
        sample_height: 25 mm
      wall_tests:
        ceramic:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.620 kPa]
                - [2.00 kPa, 1.09 kPa]
                - [3.54 kPa, 1.78 kPa]
                - [5.00 kPa, 2.45 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 1.08 kPa]
                - [3.97 kPa, 2.07 kPa]
                - [7.00 kPa, 3.45 kPa]
                - [10.0 kPa, 4.70 kPa]
          tensile_adhesion:
            stress: 0.211 kPa
            consolidation: 5.0 kPa
            separation: 0.623 mm
            sample_height: 20 mm
        uhmwpe:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [0.998 kPa, 0.426 kPa]
                - [1.98 kPa, 0.743 kPa]
                - [3.50 kPa, 1.23 kPa]
                - [5.00 kPa, 1.72 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 0.774 kPa]
                - [3.99 kPa, 1.43 kPa]
                - [6.95 kPa, 2.37 kPa]
                - [10.0 kPa, 3.28 kPa]
          tensile_adhesion:
            stress: 0.147 kPa
            consolidation: 5.0 kPa
            separation: 0.556 mm
            sample_height: 20 mm
        steel_400:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.779 kPa]
                - [1.99 kPa, 1.33 kPa]
                - [3.51 kPa, 2.20 kPa]
                - [5.00 kPa, 3.14 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 1.32 kPa]
                - [4.01 kPa, 2.49 kPa]
                - [7.05 kPa, 4.38 kPa]
                - [10.0 kPa, 5.86 kPa]
          tensile_adhesion:
            stress: 0.260 kPa
            consolidation: 5.0 kPa
            separation: 0.631 mm
            sample_height: 20 mm
    - moisture_content: 7.0 %
      bulk_density: 2.23 t/m^3
      shear_tests:
        - pre_shear: [2.00 kPa, 1.85 kPa]
          shear_points:
            - [0.405 kPa, 0.770 kPa]
            - [0.797 kPa, 1.11 kPa]
            - [1.19 kPa, 1.33 kPa]
            - [1.59 kPa, 1.65 kPa]
        - pre_shear: [5.01 kPa, 4.16 kPa]
          shear_points:
            - [0.990 kPa, 1.52 kPa]
            - [2.03 kPa, 2.32 kPa]
            - [3.04 kPa, 3.01 kPa]
            - [4.02 kPa, 3.66 kPa]
        - pre_shear: [9.86 kPa, 7.23 kPa]
          shear_points:
            - [1.94 kPa, 2.68 kPa]
            - [3.85 kPa, 3.98 kPa]
            - [5.93 kPa, 5.22 kPa]
            - [8.05 kPa, 6.45 kPa]
      inter_particle_adhesion:
        stress: 0.540 kPa
        consolidation: 5.0 kPa
        separation: 1.23 mm
        sample_height: 25 mm
      wall_tests:
        ceramic:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.728 kPa]
                - [1.99 kPa, 1.18 kPa]
                - [3.47 kPa, 1.90 kPa]
                - [5.00 kPa, 2.69 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 1.23 kPa]
                - [4.04 kPa, 2.20 kPa]
                - [7.03 kPa, 3.67 kPa]
                - [10.0 kPa, 4.94 kPa]
          tensile_adhesion:
            stress: 0.295 kPa
            consolidation: 5.0 kPa
            separation: 0.592 mm
            sample_height: 20 mm
        uhmwpe:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [0.999 kPa, 0.489 kPa]
                - [1.99 kPa, 0.811 kPa]
                - [3.50 kPa, 1.32 kPa]
                - [5.00 kPa, 1.84 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 0.848 kPa]
                - [4.00 kPa, 1.58 kPa]
                - [7.07 kPa, 2.60 kPa]
                - [10.0 kPa, 3.39 kPa]
          tensile_adhesion:
            stress: 0.197 kPa
            consolidation: 5.0 kPa
            separation: 0.593 mm
            sample_height: 20 mm
        steel_400:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.855 kPa]
                - [1.99 kPa, 1.37 kPa]
                - [3.50 kPa, 2.24 kPa]
                - [5.00 kPa, 3.27 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.01 kPa, 1.49 kPa]
                - [4.00 kPa, 2.64 kPa]
                - [6.99 kPa, 4.34 kPa]
                - [10.0 kPa, 6.06 kPa]
          tensile_adhesion:
            stress: 0.359 kPa
            consolidation: 5.0 kPa
            separation: 0.630 mm
            sample_height: 20 mm
    - moisture_content: 8.5 %
      bulk_density: 2.26 t/m^3
      shear_tests:
        - pre_shear: [2.01 kPa, 1.88 kPa]
          shear_points:
            - [0.402 kPa, 0.740 kPa]
            - [0.810 kPa, 1.08 kPa]
            - [1.20 kPa, 1.34 kPa]
            - [1.60 kPa, 1.64 kPa]
        - pre_shear: [5.05 kPa, 4.22 kPa]
          shear_points:
            - [0.991 kPa, 1.51 kPa]
            - [2.01 kPa, 2.34 kPa]
            - [3.04 kPa, 2.92 kPa]
            - [4.01 kPa, 3.68 kPa]
        - pre_shear: [10.0 kPa, 7.32 kPa]
          shear_points:
            - [2.00 kPa, 2.76 kPa]
            - [4.02 kPa, 4.20 kPa]
            - [6.01 kPa, 5.30 kPa]
            - [8.01 kPa, 6.49 kPa]
      inter_particle_adhesion:
        stress: 0.544 kPa
        consolidation: 5.0 kPa
        separation: 1.19 mm
        sample_height: 25 mm
      wall_tests:
        ceramic:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [0.999 kPa, 0.713 kPa]
                - [2.00 kPa, 1.23 kPa]
                - [3.52 kPa, 1.96 kPa]
                - [5.00 kPa, 2.65 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 1.22 kPa]
                - [3.99 kPa, 2.17 kPa]
                - [6.95 kPa, 3.49 kPa]
                - [10.0 kPa, 5.20 kPa]
          tensile_adhesion:
            stress: 0.296 kPa
            consolidation: 5.0 kPa
            separation: 0.641 mm
            sample_height: 20 mm
        uhmwpe:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [0.996 kPa, 0.500 kPa]
                - [2.00 kPa, 0.799 kPa]
                - [3.51 kPa, 1.35 kPa]
                - [5.00 kPa, 1.82 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [1.98 kPa, 0.857 kPa]
                - [4.00 kPa, 1.53 kPa]
                - [6.95 kPa, 2.55 kPa]
                - [10.0 kPa, 3.63 kPa]
          tensile_adhesion:
            stress: 0.203 kPa
            consolidation: 5.0 kPa
            separation: 0.573 mm
            sample_height: 20 mm
        steel_400:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [0.999 kPa, 0.847 kPa]
                - [2.02 kPa, 1.42 kPa]
                - [3.51 kPa, 2.26 kPa]
                - [5.00 kPa, 3.23 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 1.45 kPa]
                - [4.02 kPa, 2.70 kPa]
                - [7.07 kPa, 4.56 kPa]
                - [10.0 kPa, 6.05 kPa]
          tensile_adhesion:
            stress: 0.343 kPa
            consolidation: 5.0 kPa
            separation: 0.619 mm
            sample_height: 20 mm

liners:
  - name: ceramic
    description: alumina ceramic tiles (92 % Al2O3), as-laid
    roughness_ra: 0.8 um
  - name: uhmwpe
    description: UHMW polyethylene sheet, new
    roughness_ra: 0.5 um
  - name: steel_400
    description: abrasion-resistant plate (Bisalloy 400 / AR400), mill finish
    roughness_ra: 2.5 um
