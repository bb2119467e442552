# ILLUSTRATIVE DATA - NOT MEASUREMENTS.
# Example 09: the DEM ore of example 05 calibrated against the case's own laboratory tests.
# LCID at 12 % moisture (the sample example 05 designs for) on the ceramic liner and on the
# receiving belt's rubber cover: for each pair the particle-wall friction and cohesion energy
# density are varied over a box, the DEM wall shear test (a Jenike wall test) runs at 1 and 4 kPa
# at every point of a 4 x 4 design, quadratic surfaces are fitted and inverted for the secant wall
# friction angles the wall yield locus predicts there, a second design refines the box, and two
# confirmation runs check the answer (docs/calibration.md §2a, §7-8; README.md beside this file).
#
# Run:  chute calibrate examples/09_dem_calibration/case.yaml -o out/09
# (about 4 min on one core; an interrupted run continues where it stopped). The result,
# out/09/calibrated_dem.yaml, is the materials file examples/library/dem/lcid_calibrated.yaml
# that example 05's verification includes.

case: {name: LCID calibrated on ceramic and belt rubber, description: DEM particle-wall values of
    LCID at 12 % from its wall yield loci (illustrative data)}
ores:
- {include: ../library/ores/lcid.yaml}
liners: {include: ../library/liners.yaml}
# The values the calibration starts from and does not vary (example 05's hand-set block).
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
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 4}
  confirmations: 2
  tolerances: {slip_angle: 1 deg}
  pairs:
  - liner: ceramic
    vary: {friction: [0.05 -, 0.7 -], cohesion_energy_density: [0 kJ/m^3, 3000 kJ/m^3]}
  - liner: belt_rubber
    vary: {friction: [0.05 -, 0.9 -], cohesion_energy_density: [0 kJ/m^3, 3000 kJ/m^3]}
