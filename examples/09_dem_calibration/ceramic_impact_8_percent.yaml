# ILLUSTRATIVE DATA - NOT MEASUREMENTS.
# Example 09, second case: the particle-wall restitution calibrated against a residual-mass
# (build-up / vertical impact) test. LCID's only residual-mass series is the 8 % sample's, on
# ceramic at 3 m/s (../library/ores/lcid.yaml), so this case calibrates that sample: the ore-ore
# CED and sphere density in the shear cell against the 2 kPa Jenike level and the bulk density, as
# case.yaml does at 12 %, then LCID on ceramic with the particle-wall friction, the DMT surface
# energy and the restitution varied, against the wall yield locus in the sliding layer at 1, 4
# and 12 kPa and against the retained mass at the test's five plate angles (docs/calibration.md
# §3, §7; README.md beside this file).
#
# Run:  chute calibrate examples/09_dem_calibration/ceramic_impact_8_percent.yaml -o out/09_impact

case: {name: LCID 8 % calibrated on ceramic with its residual-mass test, description: DEM
    ore-ore values of LCID at 8 % from its Jenike test and particle-wall values including the
    restitution from its wall yield locus and residual-mass test (illustrative data)}
ores:
- {include: ../library/ores/lcid.yaml}
liners: {include: ../library/liners.yaml}
# The design the residual-mass plot sets beside the test (docs/calibration.md §3, "Beside the
# design"): example 05's stream, 4000 t/h off a 1600 mm belt, striking the liner at the test's
# 3 m/s, as `chute liner-angle` on this file computes it.
liner_angle: {impact_velocity: 3.0 m/s, agglomerate_size: 6 mm}
conveyor: {belt_liner: belt_rubber, belt_speed: 4.5 m/s, pulley_diameter: 1250 mm, belt_thickness: 22 mm,
  belt_width: 1600 mm, inclination: 0 deg, wrap_end: 180 deg, throughput: 4000 t/h}
dem:
  contact: {normal: hertz, cohesion: sjkr+dmt, rolling: epsd2}
  species:
  - {name: LCID, youngs_modulus: 100 MPa, poisson_ratio: 0.3 -, density: 4000 kg/m^3}
  - {name: ceramic, wall: true, youngs_modulus: 1000 MPa, poisson_ratio: 0.25 -}
  interactions:
  - {between: [LCID, LCID], restitution: 0.3 -, friction: 0.6 -, rolling_friction: 0.3 -, cohesion_energy_density: 20 kJ/m^3}
  - {between: [LCID, ceramic], restitution: 0.3 -, friction: 0.45 -, rolling_friction: 0.3 -, surface_energy: 20 J/m^2}
calibration:
  ore: LCID
  moisture_content: 8 %
  particle_diameter: 10 mm
  design: {levels: 4}
  confirmations: 2
  tolerances: {slip_angle: 1 deg, retained_mass: 30 %}
  wall_rig: sliding_layer
  normal_stresses: [1 kPa, 4 kPa, 12 kPa]
  bulk:
    vary: {cohesion_energy_density: [0 kJ/m^3, 6000 kJ/m^3], density: [4000 kg/m^3, 8000 kg/m^3]}
    consolidation: 2 kPa
    replicates: 4
  # The restitution from the rebound end (0.06, just above the solver's floor of 0.05: a sphere
  # keeps almost nothing of its impact speed) to beyond the case's starting 0.3: at a 6 m/s impact
  # 0.1 instead of 0.3 moved the DEM's cleaning angle from 24 deg to 29 deg (docs/calibration.md
  # §8).
  pairs:
  - liner: ceramic
    vary: {friction: [0.2 -, 0.6 -], surface_energy: [10 J/m^2, 60 J/m^2], restitution: [0.06 -, 0.5 -]}
