# ILLUSTRATIVE DATA - NOT MEASUREMENTS.
# Example 04: critical liner angles. The ores and liners of example 03 (illustrative data) plus:
#  - liner_angle: a vertical stream at 6 m/s onto liners installed at 60 deg; agglomerates of 6 mm
#    set the granular floor t_min;
#  - conveyor: the head pulley and the belt cover (liner belt_rubber) for carry-back and
#    adhesion-delayed discharge;
#  - residual-mass tests for LCID on ceramic, to calibrate the effective wall adhesion.
#
# Run:  chute liner-angle examples/04_critical_liner_angle/case.yaml -o out/04
#       chute liner-angle examples/04_critical_liner_angle/case.yaml --json

case: {name: Critical liner angles for three ores, description: 'Which liner angle keeps UCID, LCID and
    Denatured ore from building up, and at what moisture content each liner stops self-cleaning (illustrative
    data)'}
ores:  # the lab data shared by the examples (examples/library, docs/case-file.md)
- {include: ../library/ores/ucid.yaml}
- {include: ../library/ores/lcid.yaml}
- {include: ../library/ores/denatured.yaml}
liners: {include: ../library/liners.yaml}
liner_angle: {impact_velocity: 6.0 m/s, installed_angle: 60 deg, agglomerate_size: 6 mm}
conveyor: {belt_liner: belt_rubber, belt_speed: 4.5 m/s, pulley_diameter: 1250 mm, belt_thickness: 22
    mm, belt_width: 1600 mm, inclination: 0 deg, wrap_end: 180 deg, throughput: 6000 t/h,
  cleaning: {system: primary}}
