# ILLUSTRATIVE DATA - NOT MEASUREMENTS.
# Example 09: the DEM ore of example 05 calibrated against the case's own laboratory tests.
# LCID at 12 % moisture (the sample example 05 designs for): first the ore-ore cohesion and the
# sphere density in the shear cell against a Jenike level and the sample's bulk density (with the
# flow function at every level), then the ore-ore rolling friction in the slot-discharge rig
# against a draw-down test, then on the ceramic liner and on the receiving belt's rubber cover:
# for each pair the particle-wall friction and DMT surface energy are varied over a box, the
# DEM sliding layer (the ore sliding over the liner, as a chute's stream does) runs at 1, 4 and
# 12 kPa at every point of a 4 x 4 design, quadratic surfaces are fitted and inverted for the
# secant wall friction angles the wall yield locus predicts there, a second design refines the
# box, and two confirmation runs check the answer (docs/calibration.md §2c, §7-8; README.md
# beside this file).
#
# Run:  chute calibrate examples/09_dem_calibration/case.yaml -o out/09
# (15 min 38 s measured, 2 threads on a 2-core machine, 2026-12-25; an interrupted run
# continues where it stopped). Its out/09/calibrated_dem.yaml is
# examples/library/dem/lcid_calibrated.yaml, the materials file example 05's verification
# includes (README.md beside this file: 3 of 14 targets met).

case: {name: LCID calibrated on ceramic and belt rubber, description: DEM ore-ore values of LCID
    at 12 % from its Jenike and draw-down tests and particle-wall values from its wall yield loci
    (illustrative data)}
ores:
- {include: ../library/ores/lcid.yaml}
liners: {include: ../library/liners.yaml}
# The values the calibration starts from and does not vary (example 05's hand-set block).
# The sphere density starts at the ore's solid density, LCID's particle_density of 4.00 t/m^3 in
# ../library/ores/lcid.yaml (the case's own value, illustrative like the rest of its data; channel
# iron ore is mostly goethite, 4.28 t/m^3 measured, Handbook of Mineralogy, with hematite 5.26,
# kaolinite clay about 2.6 and pores in its grains). The bulk stage then varies it against the
# sample's 2.19 t/m^3 (below, and docs/calibration.md §8).
dem:
  # SJKR between the ore's spheres, DMT (a constant pull per contact, docs/dem/contact-laws.md
  # §3.8) on the liners: SJKR's wall pull grows with the contact area and bends the DEM's wall
  # yield locus, DMT's keeps it straight as the laboratory's (docs/calibration.md §2a).
  contact: {normal: hertz, cohesion: sjkr+dmt, rolling: epsd2}
  species:
  - {name: LCID, youngs_modulus: 100 MPa, poisson_ratio: 0.3 -, density: 4000 kg/m^3}
  - {name: ceramic, wall: true, youngs_modulus: 1000 MPa, poisson_ratio: 0.25 -}
  - {name: belt_rubber, wall: true, youngs_modulus: 100 MPa, poisson_ratio: 0.45 -}
  interactions:
  - {between: [LCID, LCID], restitution: 0.3 -, friction: 0.6 -, rolling_friction: 0.3 -, cohesion_energy_density: 20 kJ/m^3}
  - {between: [LCID, ceramic], restitution: 0.3 -, friction: 0.45 -, rolling_friction: 0.3 -, surface_energy: 20 J/m^2}
  - {between: [LCID, belt_rubber], restitution: 0.3 -, friction: 0.8 -, rolling_friction: 0.3 -, surface_energy: 20 J/m^2}
calibration:
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  design: {levels: 4}
  confirmations: 2
  tolerances: {slip_angle: 1 deg}
  # The wall pairs in flow (docs/calibration.md §2c): the design applies the wall yield locus to a
  # stream sliding at metres per second, and the slow wall shear test reads a DMT pair
  # differently (it saturates near 30 deg, the bed failing off the wall). 1 to 12 kPa: the hood's
  # stream presses at 0.5-5 kPa, the spoon's impact zone at 5-20 kPa (docs/verification.md).
  wall_rig: sliding_layer
  normal_stresses: [1 kPa, 4 kPa, 12 kPa]
  # The ore-ore stage first (docs/calibration.md §7): the shear cell against LCID 12 %'s lowest
  # Jenike level (pre-shear 2.01 kPa, four IYL points 0.40-1.63 kPa) and its bulk density
  # (2.19 t/m^3). The CED and the sphere density vary. The CED: at the case's mu_pp 0.6 and
  # mu_r 0.3 the exploratory 3 x 3 run of §7 found the pre-shear angle 23.5 deg at no cohesion
  # and 39.8 deg at 3000 kJ/m^3 against the test's 43.1 deg, so the box reaches twice that. The
  # sphere density by bulk calibration (docs/calibration.md §8): the cohesive monosized pack
  # holds a solid fraction of 0.30-0.36, not the sample's 2190/4000 = 0.55, so spheres of the
  # ore's 4.00 t/m^3 carry 55-65 % of its weight per volume, and rho_b g sets the stresses in a
  # chute and over a slot; 2190 / 0.30 = 7.3 t/m^3 bounds the box. Then the flow function: the
  # cell at the calibrated values at all three levels (2, 5, 10 kPa) beside the test's
  # sigma_c(sigma_1). Four packings per point: the 500-sphere cell scatters by 3-11 deg between
  # packings at these CEDs, and two left the surfaces' prediction error at 6-14 deg
  # (docs/calibration.md §8).
  bulk:
    vary: {cohesion_energy_density: [0 kJ/m^3, 6000 kJ/m^3], density: [4000 kg/m^3, 8000 kg/m^3]}
    consolidation: 2 kPa
    replicates: 4
  # Then the draw-down stage (§4a, §7) against an illustrative lab draw-down test of the same
  # sample. Slot B = 200 mm: Jenike's plane-flow arching width H sigma_c / (rho_b g) with
  # sigma_c = 2.2 kPa (the 2 kPa level's, chute material) and H = 1.3 is 0.13 m, so a 200 mm slot
  # drains; it is 20 DEM diameters (at least 6 are needed). W = 250 kg/s through L = 0.6 m:
  # Beverloo's slot form with C = 0.70 (rho_b 2190 kg/m^3, d50 2.5 mm, k = 1.5 at both the width
  # and the length: rho_b sqrt(g) (L - k d50) (B - k d50)^1.5 = 355.6 kg/s), 68 % of the 1.03
  # usually quoted for free-flowing solids, as a wet sticky ore discharges below the dry rate.
  # Drained angle 65 deg: steeper than the 2 kPa level's IYL angle (phi_t 33.9 deg) because its
  # cohesion (C = 0.59 kPa) would hold a vertical cut 4 C tan(45 deg + phi_t / 2) / (rho_b g) =
  # 0.20 m high, a good part of a lab box's fill. Rolling friction is varied (it sets the
  # discharge and the flanks of a frictional pack, §4a; the CED is the bulk stage's).
  draw_down:
    vary: {rolling_friction: [0.1 -, 0.6 -]}
    slot_width: 200 mm
    mass_flow: 250 kg/s
    slot_length: 0.6 m
    drained_angle: 65 deg
    replicates: 2
  pairs:
  - liner: ceramic
    vary: {friction: [0.2 -, 0.6 -], surface_energy: [10 J/m^2, 60 J/m^2]}
  - liner: belt_rubber
    vary: {friction: [0.35 -, 0.9 -], surface_energy: [10 J/m^2, 70 J/m^2]}
