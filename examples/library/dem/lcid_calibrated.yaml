# DEM materials written by chute calibrate from examples/09_dem_calibration/case.yaml (case 'LCID calibrated on ceramic and belt rubber'). The dem section takes
# them with  dem: {materials: {include: <this file>}, ...}  (docs/calibration.md §8).
calibration:
  provenance: calibrated
  case: 'examples/09_dem_calibration/case.yaml'
  ore: LCID
  moisture_content: 12 %
  particle_diameter: 10 mm
  coarse_graining: cohesive_stress
  all_targets_met: false
  targets:
  - {name: 'slip angle on ceramic, light bed (0.42 kPa)', measured: 51.8712 deg, achieved: 51.2667 deg, tolerance: 1 deg, status: met}
  - {name: 'slip angle on ceramic, heavy bed (1.7 kPa)', measured: 33.8229 deg, achieved: 25.0167 deg, tolerance: 1 deg, status: not met}
  - {name: 'slip angle on belt_rubber, light bed (0.42 kPa)', measured: 62.5008 deg, achieved: 57.7903 deg, tolerance: 1 deg, status: not met}
  - {name: 'slip angle on belt_rubber, heavy bed (1.7 kPa)', measured: 45.3773 deg, achieved: 35.0806 deg, tolerance: 1 deg, status: not met}
contact: {normal: hertz, cohesion: sjkr, rolling: epsd2, limit_force: false, tangential_damping: true, tangential_reduce: false}
species:
- {name: LCID, youngs_modulus: 100 MPa, poisson_ratio: 0.3 -, density: 3500 kg/m^3}
- {name: ceramic, wall: true, youngs_modulus: 1000 MPa, poisson_ratio: 0.25 -}
- {name: belt_rubber, wall: true, youngs_modulus: 100 MPa, poisson_ratio: 0.45 -}
interactions:
- {between: [LCID, LCID], restitution: 0.3 -, friction: 0.6 -, rolling_friction: 0.3 -, cohesion_energy_density: 20 kJ/m^3}
- {between: [LCID, ceramic], restitution: 0.3 -, friction: 0.526497 -, rolling_friction: 0.685756 -, cohesion_energy_density: 486.23 kJ/m^3}
- {between: [LCID, belt_rubber], restitution: 0.3 -, friction: 0.776535 -, rolling_friction: 0.8 -, cohesion_energy_density: 600 kJ/m^3}
