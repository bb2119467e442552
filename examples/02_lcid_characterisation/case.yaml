# ILLUSTRATIVE DATA - NOT MEASUREMENTS.
# Example 02: characterisation of LCID (clayey, stickier) at four moisture contents.
# The numbers were generated (fixed random seed, ~2 % noise, 3 significant figures) to resemble
# published trends for wet Pilbara iron ores: Warren Spring instantaneous yield loci from Jenike
# direct shear tests, linear wall yield loci, cohesion and wall adhesion peaking with moisture.
# They are NOT measured (thesis or laboratory) data; do not use them to design a real chute.
#
# Run:  chute material examples/02_lcid_characterisation/case.yaml -o out/02

case:
  name: LCID characterisation
  description: Flow and wall properties of LCID fines at four moisture contents (illustrative)

ore:
  name: LCID  # Lower channel iron deposit fines; clay-bearing
  data_source: illustrative
  particle_density: 4.00 t/m^3
  d50: 2.5 mm
  samples:
    - moisture_content: 7.5 %
      bulk_density: 2.12 t/m^3
      shear_tests:
        - pre_shear: [1.99 kPa, 1.76 kPa]
          shear_points:
            - [0.392 kPa, 0.781 kPa]
            - [0.795 kPa, 1.06 kPa]
            - [1.19 kPa, 1.34 kPa]
            - [1.56 kPa, 1.56 kPa]
        - pre_shear: [5.05 kPa, 3.87 kPa]
          shear_points:
            - [1.02 kPa, 1.64 kPa]
            - [1.99 kPa, 2.28 kPa]
            - [3.04 kPa, 2.93 kPa]
            - [4.12 kPa, 3.50 kPa]
        - pre_shear: [10.0 kPa, 6.71 kPa]
          shear_points:
            - [2.02 kPa, 2.79 kPa]
            - [4.00 kPa, 3.97 kPa]
            - [6.08 kPa, 5.14 kPa]
            - [8.09 kPa, 6.05 kPa]
      inter_particle_adhesion:
        stress: 0.604 kPa
        consolidation: 5.0 kPa
        separation: 1.29 mm
        sample_height: 25 mm
      wall_tests:
        ceramic:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.748 kPa]
                - [2.00 kPa, 1.22 kPa]
                - [3.47 kPa, 1.88 kPa]
                - [5.00 kPa, 2.51 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 1.26 kPa]
                - [4.03 kPa, 2.13 kPa]
                - [7.01 kPa, 3.63 kPa]
                - [10.0 kPa, 4.99 kPa]
          tensile_adhesion:
            stress: 0.375 kPa
            consolidation: 5.0 kPa
            separation: 0.632 mm
            sample_height: 20 mm
        uhmwpe:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [0.994 kPa, 0.517 kPa]
                - [2.00 kPa, 0.865 kPa]
                - [3.48 kPa, 1.30 kPa]
                - [5.00 kPa, 1.81 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 0.884 kPa]
                - [3.98 kPa, 1.49 kPa]
                - [7.01 kPa, 2.42 kPa]
                - [10.0 kPa, 3.37 kPa]
          tensile_adhesion:
            stress: 0.284 kPa
            consolidation: 5.0 kPa
            separation: 0.586 mm
            sample_height: 20 mm
        steel_400:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.01 kPa, 0.903 kPa]
                - [1.99 kPa, 1.51 kPa]
                - [3.49 kPa, 2.35 kPa]
                - [5.00 kPa, 3.14 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [1.99 kPa, 1.53 kPa]
                - [3.98 kPa, 2.75 kPa]
                - [6.99 kPa, 4.33 kPa]
                - [10.0 kPa, 6.06 kPa]
          tensile_adhesion:
            stress: 0.446 kPa
            consolidation: 5.0 kPa
            separation: 0.586 mm
            sample_height: 20 mm
    - moisture_content: 9.0 %
      bulk_density: 2.12 t/m^3
      shear_tests:
        - pre_shear: [2.00 kPa, 1.95 kPa]
          shear_points:
            - [0.406 kPa, 0.938 kPa]
            - [0.802 kPa, 1.25 kPa]
            - [1.20 kPa, 1.49 kPa]
            - [1.59 kPa, 1.76 kPa]
        - pre_shear: [4.99 kPa, 4.28 kPa]
          shear_points:
            - [1.00 kPa, 1.84 kPa]
            - [1.97 kPa, 2.51 kPa]
            - [2.98 kPa, 3.27 kPa]
            - [4.02 kPa, 3.87 kPa]
        - pre_shear: [10.0 kPa, 7.49 kPa]
          shear_points:
            - [1.99 kPa, 3.19 kPa]
            - [4.01 kPa, 4.71 kPa]
            - [5.84 kPa, 5.38 kPa]
            - [7.96 kPa, 6.75 kPa]
      inter_particle_adhesion:
        stress: 0.791 kPa
        consolidation: 5.0 kPa
        separation: 1.12 mm
        sample_height: 25 mm
      wall_tests:
        ceramic:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [0.998 kPa, 0.883 kPa]
                - [2.01 kPa, 1.35 kPa]
                - [3.50 kPa, 2.05 kPa]
                - [5.00 kPa, 2.68 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.01 kPa, 1.39 kPa]
                - [4.01 kPa, 2.29 kPa]
                - [7.01 kPa, 3.85 kPa]
                - [10.0 kPa, 5.25 kPa]
          tensile_adhesion:
            stress: 0.506 kPa
            consolidation: 5.0 kPa
            separation: 0.587 mm
            sample_height: 20 mm
        uhmwpe:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.632 kPa]
                - [2.00 kPa, 0.968 kPa]
                - [3.50 kPa, 1.43 kPa]
                - [5.00 kPa, 1.95 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [1.99 kPa, 0.999 kPa]
                - [3.97 kPa, 1.63 kPa]
                - [6.92 kPa, 2.71 kPa]
                - [10.0 kPa, 3.61 kPa]
          tensile_adhesion:
            stress: 0.357 kPa
            consolidation: 5.0 kPa
            separation: 0.607 mm
            sample_height: 20 mm
        steel_400:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 1.09 kPa]
                - [1.99 kPa, 1.67 kPa]
                - [3.49 kPa, 2.52 kPa]
                - [5.00 kPa, 3.34 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 1.72 kPa]
                - [3.98 kPa, 2.84 kPa]
                - [7.04 kPa, 4.70 kPa]
                - [10.0 kPa, 6.38 kPa]
          tensile_adhesion:
            stress: 0.628 kPa
            consolidation: 5.0 kPa
            separation: 0.592 mm
            sample_height: 20 mm
    - moisture_content: 10.5 %
      bulk_density: 2.23 t/m^3
      shear_tests:
        - pre_shear: [2.01 kPa, 2.03 kPa]
          shear_points:
            - [0.403 kPa, 0.984 kPa]
            - [0.808 kPa, 1.26 kPa]
            - [1.21 kPa, 1.61 kPa]
            - [1.60 kPa, 1.83 kPa]
        - pre_shear: [4.98 kPa, 4.31 kPa]
          shear_points:
            - [0.977 kPa, 1.92 kPa]
            - [2.00 kPa, 2.61 kPa]
            - [3.02 kPa, 3.32 kPa]
            - [3.98 kPa, 3.85 kPa]
        - pre_shear: [10.0 kPa, 7.52 kPa]
          shear_points:
            - [2.00 kPa, 3.36 kPa]
            - [4.01 kPa, 4.60 kPa]
            - [5.98 kPa, 5.81 kPa]
            - [8.04 kPa, 6.75 kPa]
      inter_particle_adhesion:
        stress: 0.840 kPa
        consolidation: 5.0 kPa
        separation: 1.09 mm
        sample_height: 25 mm
      wall_tests:
        ceramic:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.01 kPa, 0.887 kPa]
                - [2.01 kPa, 1.40 kPa]
                - [3.47 kPa, 2.07 kPa]
                - [5.00 kPa, 2.80 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.01 kPa, 1.37 kPa]
                - [4.00 kPa, 2.46 kPa]
                - [6.99 kPa, 3.93 kPa]
                - [10.0 kPa, 5.28 kPa]
          tensile_adhesion:
            stress: 0.541 kPa
            consolidation: 5.0 kPa
            separation: 0.582 mm
            sample_height: 20 mm
        uhmwpe:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.654 kPa]
                - [1.98 kPa, 0.941 kPa]
                - [3.54 kPa, 1.48 kPa]
                - [5.00 kPa, 1.97 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.01 kPa, 0.977 kPa]
                - [4.00 kPa, 1.63 kPa]
                - [7.00 kPa, 2.72 kPa]
                - [10.0 kPa, 3.66 kPa]
          tensile_adhesion:
            stress: 0.384 kPa
            consolidation: 5.0 kPa
            separation: 0.601 mm
            sample_height: 20 mm
        steel_400:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 1.12 kPa]
                - [2.01 kPa, 1.65 kPa]
                - [3.51 kPa, 2.49 kPa]
                - [5.00 kPa, 3.55 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.00 kPa, 1.76 kPa]
                - [3.99 kPa, 3.03 kPa]
                - [7.05 kPa, 4.73 kPa]
                - [10.0 kPa, 6.47 kPa]
          tensile_adhesion:
            stress: 0.619 kPa
            consolidation: 5.0 kPa
            separation: 0.613 mm
            sample_height: 20 mm
    - moisture_content: 12.0 %
      bulk_density: 2.25 t/m^3
      shear_tests:
        - pre_shear: [2.00 kPa, 1.83 kPa]
          shear_points:
            - [0.398 kPa, 0.853 kPa]
            - [0.802 kPa, 1.12 kPa]
            - [1.21 kPa, 1.43 kPa]
            - [1.58 kPa, 1.62 kPa]
        - pre_shear: [5.00 kPa, 4.04 kPa]
          shear_points:
            - [1.00 kPa, 1.68 kPa]
            - [1.99 kPa, 2.34 kPa]
            - [3.01 kPa, 3.06 kPa]
            - [3.97 kPa, 3.56 kPa]
        - pre_shear: [9.99 kPa, 7.15 kPa]
          shear_points:
            - [2.02 kPa, 2.88 kPa]
            - [3.96 kPa, 4.14 kPa]
            - [6.00 kPa, 5.18 kPa]
            - [8.04 kPa, 6.30 kPa]
      inter_particle_adhesion:
        stress: 0.684 kPa
        consolidation: 5.0 kPa
        separation: 1.14 mm
        sample_height: 25 mm
      wall_tests:
        ceramic:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.798 kPa]
                - [1.99 kPa, 1.28 kPa]
                - [3.52 kPa, 2.02 kPa]
                - [5.00 kPa, 2.69 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [1.99 kPa, 1.30 kPa]
                - [3.99 kPa, 2.23 kPa]
                - [6.95 kPa, 3.60 kPa]
                - [10.0 kPa, 5.08 kPa]
          tensile_adhesion:
            stress: 0.414 kPa
            consolidation: 5.0 kPa
            separation: 0.601 mm
            sample_height: 20 mm
        uhmwpe:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.571 kPa]
                - [1.99 kPa, 0.898 kPa]
                - [3.52 kPa, 1.43 kPa]
                - [5.00 kPa, 1.82 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.02 kPa, 0.909 kPa]
                - [4.03 kPa, 1.58 kPa]
                - [7.03 kPa, 2.71 kPa]
                - [10.0 kPa, 3.37 kPa]
          tensile_adhesion:
            stress: 0.304 kPa
            consolidation: 5.0 kPa
            separation: 0.582 mm
            sample_height: 20 mm
        steel_400:
          tests:
            - consolidation: 5.0 kPa
              shear_points:
                - [1.00 kPa, 0.970 kPa]
                - [2.00 kPa, 1.58 kPa]
                - [3.49 kPa, 2.49 kPa]
                - [5.00 kPa, 3.27 kPa]
            - consolidation: 10.0 kPa
              shear_points:
                - [2.02 kPa, 1.56 kPa]
                - [3.99 kPa, 2.78 kPa]
                - [7.06 kPa, 4.53 kPa]
                - [10.0 kPa, 6.18 kPa]
          tensile_adhesion:
            stress: 0.487 kPa
            consolidation: 5.0 kPa
            separation: 0.583 mm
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
