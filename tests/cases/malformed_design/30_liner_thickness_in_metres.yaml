# expect: liners[0].thickness
# ILLUSTRATIVE DATA - NOT MEASUREMENTS.
# Example 05: head-chute design. The ores, liners and liner-angle settings of example 04, plus:
#  - conveyor: a 1600 mm troughed belt (35 deg idlers, 20 deg surcharge) at 4.5 m/s carrying
#    4000 t/h over a 1250 mm head pulley;
#  - receiving_belt: 5 m below the pulley centre, loading zone 0.5 m to 4.5 m ahead of it;
#  - design: LCID (its wettest sample, the stickiest case) on ceramic, chute 1.6 m wide.
#
# Run:  chute design examples/05_head_chute_design/case.yaml -o out/05
#       chute trajectory examples/05_head_chute_design/case.yaml -o out/05-trajectory

case: {name: Head chute for LCID onto a receiving belt 5 m below, description: Hood and spoon designed
    for the wettest LCID sample on ceramic liners (illustrative data)}
ores:
- name: UCID
  data_source: illustrative
  particle_density: 4.20 t/m^3
  d50: 4.0 mm
  samples:
  - moisture_content: 6.0 %
    bulk_density: 2.23 t/m^3
    shear_tests:
    - pre_shear: [2.01 kPa, 1.77 kPa]
      shear_points:
      - [0.411 kPa, 0.694 kPa]
      - [0.800 kPa, 0.974 kPa]
      - [1.22 kPa, 1.32 kPa]
      - [1.62 kPa, 1.57 kPa]
    - pre_shear: [5.01 kPa, 3.96 kPa]
      shear_points:
      - [1.01 kPa, 1.42 kPa]
      - [2.00 kPa, 2.17 kPa]
      - [2.97 kPa, 2.78 kPa]
      - [4.07 kPa, 3.52 kPa]
    - pre_shear: [10.0 kPa, 7.07 kPa]
      shear_points:
      - [1.99 kPa, 2.50 kPa]
      - [3.96 kPa, 3.81 kPa]
      - [5.95 kPa, 5.03 kPa]
      - [7.88 kPa, 6.10 kPa]
    inter_particle_adhesion: {stress: 0.431 kPa, consolidation: 5.0 kPa, separation: 1.19 mm, sample_height: 25
        mm}
    wall_tests:
      ceramic:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [0.998 kPa, 0.653 kPa]
          - [1.99 kPa, 1.12 kPa]
          - [3.51 kPa, 1.85 kPa]
          - [5.00 kPa, 2.46 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.00 kPa, 1.13 kPa]
          - [3.99 kPa, 2.08 kPa]
          - [6.98 kPa, 3.51 kPa]
          - [10.0 kPa, 4.82 kPa]
        tensile_adhesion: {stress: 0.243 kPa, consolidation: 5.0 kPa, separation: 0.653 mm, sample_height: 20
            mm}
      uhmwpe:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.455 kPa]
          - [2.01 kPa, 0.774 kPa]
          - [3.48 kPa, 1.24 kPa]
          - [5.00 kPa, 1.74 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [1.98 kPa, 0.811 kPa]
          - [4.00 kPa, 1.45 kPa]
          - [6.99 kPa, 2.40 kPa]
          - [10.0 kPa, 3.39 kPa]
        tensile_adhesion: {stress: 0.178 kPa, consolidation: 5.0 kPa, separation: 0.566 mm, sample_height: 20
            mm}
      steel_400:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.807 kPa]
          - [2.01 kPa, 1.42 kPa]
          - [3.50 kPa, 2.20 kPa]
          - [5.00 kPa, 3.20 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.00 kPa, 1.39 kPa]
          - [3.98 kPa, 2.58 kPa]
          - [6.97 kPa, 4.30 kPa]
          - [10.0 kPa, 5.75 kPa]
        tensile_adhesion: {stress: 0.279 kPa, consolidation: 5.0 kPa, separation: 0.547 mm, sample_height: 20
            mm}
      belt_rubber:
        wall_friction_angle: 33.0 deg
        wall_adhesion: 0.15 kPa
        tensile_adhesion: {stress: 0.135 kPa}
  - moisture_content: 8.0 %
    bulk_density: 2.24 t/m^3
    shear_tests:
    - pre_shear: [1.98 kPa, 1.90 kPa]
      shear_points:
      - [0.400 kPa, 0.776 kPa]
      - [0.784 kPa, 1.09 kPa]
      - [1.20 kPa, 1.37 kPa]
      - [1.58 kPa, 1.66 kPa]
    - pre_shear: [4.97 kPa, 4.23 kPa]
      shear_points:
      - [0.991 kPa, 1.62 kPa]
      - [1.99 kPa, 2.41 kPa]
      - [3.02 kPa, 3.05 kPa]
      - [4.03 kPa, 3.77 kPa]
    - pre_shear: [9.93 kPa, 7.65 kPa]
      shear_points:
      - [2.01 kPa, 2.78 kPa]
      - [3.96 kPa, 4.10 kPa]
      - [6.07 kPa, 5.57 kPa]
      - [7.97 kPa, 6.68 kPa]
    inter_particle_adhesion: {stress: 0.574 kPa, consolidation: 5.0 kPa, separation: 1.08 mm, sample_height: 25
        mm}
    wall_tests:
      ceramic:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.735 kPa]
          - [2.01 kPa, 1.18 kPa]
          - [3.50 kPa, 1.92 kPa]
          - [5.00 kPa, 2.61 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [1.99 kPa, 1.19 kPa]
          - [4.02 kPa, 2.23 kPa]
          - [6.98 kPa, 3.77 kPa]
          - [10.0 kPa, 5.14 kPa]
        tensile_adhesion: {stress: 0.316 kPa, consolidation: 5.0 kPa, separation: 0.594 mm, sample_height: 20
            mm}
      uhmwpe:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.501 kPa]
          - [2.00 kPa, 0.844 kPa]
          - [3.52 kPa, 1.41 kPa]
          - [5.00 kPa, 1.88 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.02 kPa, 0.860 kPa]
          - [3.98 kPa, 1.49 kPa]
          - [7.00 kPa, 2.53 kPa]
          - [10.0 kPa, 3.62 kPa]
        tensile_adhesion: {stress: 0.225 kPa, consolidation: 5.0 kPa, separation: 0.594 mm, sample_height: 20
            mm}
      steel_400:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [0.994 kPa, 0.879 kPa]
          - [2.00 kPa, 1.47 kPa]
          - [3.48 kPa, 2.37 kPa]
          - [5.00 kPa, 3.31 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [1.99 kPa, 1.53 kPa]
          - [4.01 kPa, 2.71 kPa]
          - [7.02 kPa, 4.59 kPa]
          - [10.0 kPa, 6.38 kPa]
        tensile_adhesion: {stress: 0.348 kPa, consolidation: 5.0 kPa, separation: 0.592 mm, sample_height: 20
            mm}
      belt_rubber:
        wall_friction_angle: 33.8 deg
        wall_adhesion: 0.27 kPa
        tensile_adhesion: {stress: 0.243 kPa}
- name: LCID
  data_source: illustrative
  particle_density: 4.00 t/m^3
  d50: 2.5 mm
  samples:
  - moisture_content: 8.0 %
    bulk_density: 2.13 t/m^3
    shear_tests:
    - pre_shear: [1.99 kPa, 1.84 kPa]
      shear_points:
      - [0.403 kPa, 0.840 kPa]
      - [0.793 kPa, 1.11 kPa]
      - [1.18 kPa, 1.42 kPa]
      - [1.58 kPa, 1.65 kPa]
    - pre_shear: [4.93 kPa, 3.99 kPa]
      shear_points:
      - [0.979 kPa, 1.67 kPa]
      - [1.96 kPa, 2.36 kPa]
      - [2.98 kPa, 3.00 kPa]
      - [3.96 kPa, 3.61 kPa]
    - pre_shear: [10.1 kPa, 7.22 kPa]
      shear_points:
      - [2.01 kPa, 2.87 kPa]
      - [4.03 kPa, 4.10 kPa]
      - [6.06 kPa, 5.41 kPa]
      - [8.10 kPa, 6.38 kPa]
    inter_particle_adhesion: {stress: 0.668 kPa, consolidation: 5.0 kPa, separation: 1.29 mm, sample_height: 25
        mm}
    wall_tests:
      ceramic:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [0.997 kPa, 0.804 kPa]
          - [2.00 kPa, 1.29 kPa]
          - [3.53 kPa, 1.96 kPa]
          - [5.00 kPa, 2.69 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.01 kPa, 1.30 kPa]
          - [3.99 kPa, 2.22 kPa]
          - [6.97 kPa, 3.73 kPa]
          - [10.0 kPa, 5.02 kPa]
        tensile_adhesion: {stress: 0.431 kPa, consolidation: 5.0 kPa, separation: 0.617 mm, sample_height: 20
            mm}
        residual_mass_tests:
          sample_area: 100 cm^2
          impact_velocity: 3.0 m/s
          tests:
          - [45 deg, 62 g]
          - [55 deg, 31 g]
          - [65 deg, 14 g]
          - [75 deg, 4.1 g]
          - [85 deg, 1.2 g]
      uhmwpe:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.01 kPa, 0.549 kPa]
          - [2.01 kPa, 0.864 kPa]
          - [3.47 kPa, 1.39 kPa]
          - [5.00 kPa, 1.77 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [1.99 kPa, 0.898 kPa]
          - [4.00 kPa, 1.56 kPa]
          - [7.01 kPa, 2.56 kPa]
          - [10.0 kPa, 3.50 kPa]
        tensile_adhesion: {stress: 0.292 kPa, consolidation: 5.0 kPa, separation: 0.593 mm, sample_height: 20
            mm}
      steel_400:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.982 kPa]
          - [2.00 kPa, 1.53 kPa]
          - [3.48 kPa, 2.44 kPa]
          - [5.00 kPa, 3.19 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [1.99 kPa, 1.56 kPa]
          - [4.01 kPa, 2.82 kPa]
          - [7.00 kPa, 4.55 kPa]
          - [10.0 kPa, 5.99 kPa]
        tensile_adhesion: {stress: 0.506 kPa, consolidation: 5.0 kPa, separation: 0.637 mm, sample_height: 20
            mm}
      belt_rubber:
        wall_friction_angle: 33.8 deg
        wall_adhesion: 0.27 kPa
        tensile_adhesion: {stress: 0.243 kPa}
  - moisture_content: 10.0 %
    bulk_density: 2.16 t/m^3
    shear_tests:
    - pre_shear: [2.01 kPa, 2.06 kPa]
      shear_points:
      - [0.405 kPa, 0.984 kPa]
      - [0.807 kPa, 1.29 kPa]
      - [1.21 kPa, 1.55 kPa]
      - [1.63 kPa, 1.84 kPa]
    - pre_shear: [5.01 kPa, 4.42 kPa]
      shear_points:
      - [1.00 kPa, 1.88 kPa]
      - [1.99 kPa, 2.65 kPa]
      - [3.01 kPa, 3.32 kPa]
      - [3.96 kPa, 3.97 kPa]
    - pre_shear: [10.1 kPa, 7.67 kPa]
      shear_points:
      - [2.00 kPa, 3.27 kPa]
      - [4.04 kPa, 4.55 kPa]
      - [6.03 kPa, 5.84 kPa]
      - [8.02 kPa, 6.80 kPa]
    inter_particle_adhesion: {stress: 0.846 kPa, consolidation: 5.0 kPa, separation: 1.21 mm, sample_height: 25
        mm}
    wall_tests:
      ceramic:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.938 kPa]
          - [2.01 kPa, 1.43 kPa]
          - [3.49 kPa, 2.05 kPa]
          - [5.00 kPa, 2.83 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.00 kPa, 1.42 kPa]
          - [4.00 kPa, 2.37 kPa]
          - [6.98 kPa, 3.75 kPa]
          - [10.0 kPa, 5.25 kPa]
        tensile_adhesion: {stress: 0.561 kPa, consolidation: 5.0 kPa, separation: 0.604 mm, sample_height: 20
            mm}
      uhmwpe:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [0.995 kPa, 0.617 kPa]
          - [1.99 kPa, 0.973 kPa]
          - [3.50 kPa, 1.51 kPa]
          - [5.00 kPa, 1.98 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.00 kPa, 1.00 kPa]
          - [4.01 kPa, 1.67 kPa]
          - [6.96 kPa, 2.75 kPa]
          - [10.0 kPa, 3.65 kPa]
        tensile_adhesion: {stress: 0.377 kPa, consolidation: 5.0 kPa, separation: 0.626 mm, sample_height: 20
            mm}
      steel_400:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 1.08 kPa]
          - [2.02 kPa, 1.71 kPa]
          - [3.49 kPa, 2.47 kPa]
          - [5.00 kPa, 3.55 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.00 kPa, 1.73 kPa]
          - [4.01 kPa, 2.88 kPa]
          - [6.99 kPa, 4.69 kPa]
          - [10.0 kPa, 6.74 kPa]
        tensile_adhesion: {stress: 0.632 kPa, consolidation: 5.0 kPa, separation: 0.663 mm, sample_height: 20
            mm}
      belt_rubber:
        wall_friction_angle: 34.6 deg
        wall_adhesion: 0.39 kPa
        tensile_adhesion: {stress: 0.351 kPa}
  - moisture_content: 12.0 %
    bulk_density: 2.19 t/m^3
    shear_tests:
    - pre_shear: [2.01 kPa, 1.88 kPa]
      shear_points:
      - [0.403 kPa, 0.848 kPa]
      - [0.803 kPa, 1.13 kPa]
      - [1.22 kPa, 1.42 kPa]
      - [1.63 kPa, 1.67 kPa]
    - pre_shear: [4.99 kPa, 4.04 kPa]
      shear_points:
      - [1.00 kPa, 1.71 kPa]
      - [2.00 kPa, 2.37 kPa]
      - [3.01 kPa, 3.05 kPa]
      - [3.96 kPa, 3.57 kPa]
    - pre_shear: [9.92 kPa, 7.03 kPa]
      shear_points:
      - [1.98 kPa, 2.86 kPa]
      - [3.91 kPa, 4.04 kPa]
      - [5.91 kPa, 5.28 kPa]
      - [8.02 kPa, 6.38 kPa]
    inter_particle_adhesion: {stress: 0.620 kPa, consolidation: 5.0 kPa, separation: 1.14 mm, sample_height: 25
        mm}
    wall_tests:
      ceramic:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [0.993 kPa, 0.781 kPa]
          - [1.99 kPa, 1.27 kPa]
          - [3.50 kPa, 1.93 kPa]
          - [5.00 kPa, 2.66 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.00 kPa, 1.29 kPa]
          - [4.00 kPa, 2.28 kPa]
          - [7.01 kPa, 3.68 kPa]
          - [10.0 kPa, 4.99 kPa]
        tensile_adhesion: {stress: 0.427 kPa, consolidation: 5.0 kPa, separation: 0.644 mm, sample_height: 20
            mm}
      uhmwpe:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [0.994 kPa, 0.552 kPa]
          - [2.00 kPa, 0.889 kPa]
          - [3.51 kPa, 1.38 kPa]
          - [5.00 kPa, 1.84 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [1.99 kPa, 0.913 kPa]
          - [3.97 kPa, 1.59 kPa]
          - [7.06 kPa, 2.48 kPa]
          - [10.0 kPa, 3.57 kPa]
        tensile_adhesion: {stress: 0.310 kPa, consolidation: 5.0 kPa, separation: 0.618 mm, sample_height: 20
            mm}
      steel_400:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.971 kPa]
          - [1.99 kPa, 1.55 kPa]
          - [3.48 kPa, 2.37 kPa]
          - [5.00 kPa, 3.41 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.01 kPa, 1.63 kPa]
          - [3.96 kPa, 2.69 kPa]
          - [6.98 kPa, 4.61 kPa]
          - [10.0 kPa, 6.21 kPa]
        tensile_adhesion: {stress: 0.507 kPa, consolidation: 5.0 kPa, separation: 0.617 mm, sample_height: 20
            mm}
      belt_rubber:
        wall_friction_angle: 35.4 deg
        wall_adhesion: 0.51 kPa
        tensile_adhesion: {stress: 0.459 kPa}
- name: Denatured
  data_source: illustrative
  particle_density: 3.90 t/m^3
  bulk_density: 2.06 t/m^3
  d50: 1.8 mm
  samples:
  - moisture_content: 9.0 %
    shear_tests:
    - pre_shear: [2.00 kPa, 1.91 kPa]
      shear_points:
      - [0.403 kPa, 1.02 kPa]
      - [0.803 kPa, 1.25 kPa]
      - [1.21 kPa, 1.58 kPa]
      - [1.59 kPa, 1.72 kPa]
    - pre_shear: [4.97 kPa, 4.08 kPa]
      shear_points:
      - [0.989 kPa, 1.98 kPa]
      - [1.99 kPa, 2.59 kPa]
      - [3.00 kPa, 3.22 kPa]
      - [3.95 kPa, 3.67 kPa]
    - pre_shear: [10.0 kPa, 7.22 kPa]
      shear_points:
      - [1.99 kPa, 3.33 kPa]
      - [4.00 kPa, 4.51 kPa]
      - [6.02 kPa, 5.65 kPa]
      - [7.97 kPa, 6.49 kPa]
    inter_particle_adhesion: {stress: 0.833 kPa, consolidation: 5.0 kPa, separation: 1.14 mm, sample_height: 25
        mm}
    wall_tests:
      ceramic:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.953 kPa]
          - [2.00 kPa, 1.39 kPa]
          - [3.50 kPa, 2.16 kPa]
          - [5.00 kPa, 2.82 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [1.99 kPa, 1.52 kPa]
          - [4.01 kPa, 2.54 kPa]
          - [6.96 kPa, 3.73 kPa]
          - [10.0 kPa, 5.34 kPa]
        tensile_adhesion: {stress: 0.700 kPa, consolidation: 5.0 kPa, separation: 0.604 mm, sample_height: 20
            mm}
      uhmwpe:
        wall_friction_angle: 18.4 deg
        wall_adhesion: 0.353 kPa
        tensile_adhesion: {stress: 0.466 kPa, consolidation: 5.0 kPa, separation: 0.595 mm, sample_height: 20
            mm}
      steel_400:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 1.15 kPa]
          - [2.02 kPa, 1.80 kPa]
          - [3.47 kPa, 2.60 kPa]
          - [5.00 kPa, 3.44 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.01 kPa, 1.83 kPa]
          - [4.04 kPa, 3.02 kPa]
          - [7.04 kPa, 4.75 kPa]
          - [10.0 kPa, 6.39 kPa]
        tensile_adhesion: {stress: 0.817 kPa, consolidation: 5.0 kPa, separation: 0.557 mm, sample_height: 20
            mm}
      belt_rubber:
        wall_friction_angle: 34.2 deg
        wall_adhesion: 0.33 kPa
        tensile_adhesion: {stress: 0.297 kPa}
  - moisture_content: 11.0 %
    shear_tests:
    - pre_shear: [1.99 kPa, 2.17 kPa]
      shear_points:
      - [0.393 kPa, 1.17 kPa]
      - [0.805 kPa, 1.44 kPa]
      - [1.19 kPa, 1.77 kPa]
      - [1.58 kPa, 1.99 kPa]
    - pre_shear: [4.99 kPa, 4.55 kPa]
      shear_points:
      - [0.991 kPa, 2.30 kPa]
      - [2.00 kPa, 3.00 kPa]
      - [3.03 kPa, 3.54 kPa]
      - [3.86 kPa, 4.08 kPa]
    - pre_shear: [9.99 kPa, 8.14 kPa]
      shear_points:
      - [2.00 kPa, 3.88 kPa]
      - [3.97 kPa, 5.09 kPa]
      - [6.04 kPa, 6.39 kPa]
      - [8.00 kPa, 7.29 kPa]
    inter_particle_adhesion: {stress: 1.08 kPa, consolidation: 5.0 kPa, separation: 1.31 mm, sample_height: 25
        mm}
    wall_tests:
      ceramic:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [0.989 kPa, 1.15 kPa]
          - [2.01 kPa, 1.58 kPa]
          - [3.51 kPa, 2.30 kPa]
          - [5.00 kPa, 3.03 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.00 kPa, 1.67 kPa]
          - [4.04 kPa, 2.55 kPa]
          - [7.01 kPa, 4.18 kPa]
          - [10.0 kPa, 5.74 kPa]
        tensile_adhesion: {stress: 0.828 kPa, consolidation: 5.0 kPa, separation: 0.621 mm, sample_height: 20
            mm}
      uhmwpe:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.01 kPa, 0.768 kPa]
          - [2.01 kPa, 1.16 kPa]
          - [3.49 kPa, 1.61 kPa]
          - [5.00 kPa, 2.10 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [1.99 kPa, 1.16 kPa]
          - [4.03 kPa, 1.91 kPa]
          - [6.97 kPa, 2.87 kPa]
          - [10.0 kPa, 3.77 kPa]
        tensile_adhesion: {stress: 0.597 kPa, consolidation: 5.0 kPa, separation: 0.623 mm, sample_height: 20
            mm}
      steel_400:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [0.999 kPa, 1.36 kPa]
          - [2.00 kPa, 1.92 kPa]
          - [3.49 kPa, 2.85 kPa]
          - [5.00 kPa, 3.72 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.00 kPa, 2.09 kPa]
          - [4.00 kPa, 3.27 kPa]
          - [6.98 kPa, 5.17 kPa]
          - [10.0 kPa, 6.94 kPa]
        tensile_adhesion: {stress: 0.973 kPa, consolidation: 5.0 kPa, separation: 0.578 mm, sample_height: 20
            mm}
      belt_rubber:
        wall_friction_angle: 35.0 deg
        wall_adhesion: 0.45 kPa
        tensile_adhesion: {stress: 0.405 kPa}
  - moisture_content: 13.0 %
    yield_locus:
      model: warren_spring
      cohesion: 1.16 kPa
      tensile_strength: 0.944 kPa
      shear_index: 1.43
      pre_shear: [5.00 kPa, 4.14 kPa]
    inter_particle_adhesion: {stress: 0.830 kPa, consolidation: 5.0 kPa, separation: 1.25 mm, sample_height: 25
        mm}
    wall_tests:
      ceramic:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.950 kPa]
          - [1.99 kPa, 1.48 kPa]
          - [3.50 kPa, 2.29 kPa]
          - [5.00 kPa, 2.91 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.01 kPa, 1.54 kPa]
          - [4.02 kPa, 2.42 kPa]
          - [7.06 kPa, 3.88 kPa]
          - [10.0 kPa, 5.34 kPa]
        tensile_adhesion: {stress: 0.678 kPa, consolidation: 5.0 kPa, separation: 0.625 mm, sample_height: 20
            mm}
      uhmwpe:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 0.675 kPa]
          - [2.00 kPa, 1.04 kPa]
          - [3.54 kPa, 1.56 kPa]
          - [5.00 kPa, 1.93 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [1.99 kPa, 1.09 kPa]
          - [3.97 kPa, 1.69 kPa]
          - [7.00 kPa, 2.66 kPa]
          - [10.0 kPa, 3.85 kPa]
        tensile_adhesion: {stress: 0.468 kPa, consolidation: 5.0 kPa, separation: 0.559 mm, sample_height: 20
            mm}
      steel_400:
        tests:
        - consolidation: 5.0 kPa
          shear_points:
          - [1.00 kPa, 1.19 kPa]
          - [2.00 kPa, 1.76 kPa]
          - [3.51 kPa, 2.58 kPa]
          - [5.00 kPa, 3.51 kPa]
        - consolidation: 10.0 kPa
          shear_points:
          - [2.04 kPa, 1.87 kPa]
          - [4.00 kPa, 2.97 kPa]
          - [7.08 kPa, 4.79 kPa]
          - [10.0 kPa, 6.58 kPa]
        tensile_adhesion: {stress: 0.770 kPa, consolidation: 5.0 kPa, separation: 0.615 mm, sample_height: 20
            mm}
      belt_rubber:
        wall_friction_angle: 35.8 deg
        wall_adhesion: 0.57 kPa
        tensile_adhesion: {stress: 0.513 kPa}
liners:
- {name: ceramic, description: 'alumina ceramic tiles (92 % Al2O3), as-laid', roughness_ra: 0.8 um, installed_angle: 70 deg, thickness: 25 m}
- {name: uhmwpe, description: 'UHMW polyethylene sheet, new', roughness_ra: 0.5 um}
- {name: steel_400, description: 'abrasion-resistant plate (Bisalloy 400 / AR400), mill finish', roughness_ra: 2.5
    um}
- {name: belt_rubber, description: conveyor belt top cover (rubber)}
liner_angle: {impact_velocity: 6.0 m/s, installed_angle: 60 deg, agglomerate_size: 6 mm}
conveyor:
  belt_liner: belt_rubber
  belt_speed: 4.5 m/s
  pulley_diameter: 1250 mm
  belt_thickness: 22 mm
  belt_width: 1600 mm
  inclination: 0 deg
  wrap_end: 180 deg
  throughput: 4000 t/h
  trough: {centre_roll: 600 mm, trough_angle: 35 deg, surcharge_angle: 20 deg}
  cleaning: {system: primary}  # one primary cleaner at the head pulley (removes 60 %, the default)
receiving_belt:
  speed: 4.5 m/s
  elevation: -5.0 m
  loading_zone: [0.5 m, 4.5 m]
  lip_clearance: 100 mm
# LCID at 12 % coats a hood whose stream presses on it too lightly (docs/models.md §4.8b): with
# the default along-belt band [0.9, 1.1] the only hoods that keep the 5 m drop's exit speed down
# are long, wide ones (R_1 about 6 m) whose entry keeps a 10 mm layer, above t_min = 6 mm. A tighter
# hood (R_1 about 2.6 m) presses the stream on hard enough to stay self-cleaning while running and
# delivers at about 1.15 times the belt speed, so this case accepts up to 1.2.
design: {ore: LCID, liner: ceramic, chute_width: 1.6 m, limits: {belt_speed_ratio: [0.9, 1.2]}}
# DEM verification (chute verify): illustrative, uncalibrated DEM properties. The particles are
# coarse-grained (80 mm for an ore of 2.5 mm d50) so that 4000 t/h is a few thousand spheres.
dem:
  contact: {normal: hertz, cohesion: sjkr, rolling: epsd2}
  species:
  - {name: LCID, youngs_modulus: 100 MPa, poisson_ratio: 0.3 -, density: 3500 kg/m^3}
  - {name: ceramic, wall: true, youngs_modulus: 1000 MPa, poisson_ratio: 0.25 -}
  - {name: belt_rubber, wall: true, youngs_modulus: 100 MPa, poisson_ratio: 0.45 -}
  interactions:
  - {between: [LCID, LCID], restitution: 0.3 -, friction: 0.6 -, rolling_friction: 0.3 -, cohesion_energy_density: 20 kJ/m^3}
  - {between: [LCID, ceramic], restitution: 0.3 -, friction: 0.45 -, rolling_friction: 0.3 -, cohesion_energy_density: 20 kJ/m^3}
  - {between: [LCID, belt_rubber], restitution: 0.3 -, friction: 0.8 -, rolling_friction: 0.3 -, cohesion_energy_density: 20 kJ/m^3}
  output: {vtk_interval: 50 ms}
verify:
  species: LCID
  sizes: [{diameter: 80 mm, mass_fraction: 100 %}]
  end_time: 4 s
  quick_end_time: 1.5 s
