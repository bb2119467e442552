# ILLUSTRATIVE DATA - NOT MEASUREMENTS.
# The liners of the examples: every ore of ores/ has wall tests on each of them. A case includes
# the whole list (liners: {include: ../library/liners.yaml}) or one liner as an item of its own
# list. installed_angle is the angle the liner is laid at for chute liner-angle's verdicts.
- {name: ceramic, description: 'alumina ceramic tiles (92 % Al2O3), as-laid', roughness_ra: 0.8 um,
  installed_angle: 70 deg, thickness: 25 mm}
- {name: uhmwpe, description: 'UHMW polyethylene sheet, new', roughness_ra: 0.5 um}
- {name: steel_400, description: 'abrasion-resistant plate (Bisalloy 400 / AR400), mill finish', roughness_ra: 2.5
    um}
- {name: belt_rubber, description: conveyor belt top cover (rubber)}
