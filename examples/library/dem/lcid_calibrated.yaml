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
  - {name: 'LCID 12 % pre-shear at 2.01 kPa', measured: 43.0859 deg, achieved: 40.9524 deg, tolerance: 2 deg, status: not met}
  - {name: 'LCID 12 % IYL point at 0.403 kPa', measured: 64.5813 deg, achieved: 68.7557 deg, tolerance: 2 deg, status: not met}
  - {name: 'LCID 12 % IYL point at 0.803 kPa', measured: 54.6017 deg, achieved: 47.8079 deg, tolerance: 2 deg, status: not met}
  - {name: 'LCID 12 % IYL point at 1.22 kPa', measured: 49.3323 deg, achieved: 54.0575 deg, tolerance: 2 deg, status: not met}
  - {name: 'LCID 12 % IYL point at 1.63 kPa', measured: 45.6945 deg, achieved: 41.3535 deg, tolerance: 2 deg, status: not met}
  - {name: 'LCID 12 % bulk density', measured: 2190 kg/m^3, achieved: 2190.08 kg/m^3, tolerance: 109.5 kg/m^3, status: met}
  - {name: 'LCID 12 %: draw-down flow coefficient C (B = 200 mm)', measured: 0.703102 -, achieved: 0 -, tolerance: 0.0703102 -, status: out of reach}
  - {name: 'LCID 12 %: drained angle (B = 200 mm)', measured: 65 deg, achieved: 90 deg, tolerance: 3 deg, status: out of reach}
  - {name: 'wall friction on ceramic at 1 kPa in flow', measured: 38.9388 deg, achieved: 40.9344 deg, tolerance: 1 deg, status: not met}
  - {name: 'wall friction on ceramic at 4 kPa in flow', measured: 28.9653 deg, achieved: 30.0592 deg, tolerance: 1 deg, status: not met}
  - {name: 'wall friction on ceramic at 12 kPa in flow', measured: 26.4256 deg, achieved: 25.0487 deg, tolerance: 1 deg, status: not met}
  - {name: 'wall friction on belt_rubber at 1 kPa in flow', measured: 50.6747 deg, achieved: 45.4541 deg, tolerance: 1 deg, status: not met}
  - {name: 'wall friction on belt_rubber at 4 kPa in flow', measured: 39.9685 deg, achieved: 39.6397 deg, tolerance: 1 deg, status: met}
  - {name: 'wall friction on belt_rubber at 12 kPa in flow', measured: 36.9857 deg, achieved: 35.9821 deg, tolerance: 1 deg, status: not met}
contact: {normal: hertz, cohesion: sjkr+dmt, rolling: epsd2, limit_force: false, tangential_damping: true, tangential_reduce: false}
species:
# LCID's density is bulk-calibrated against the sample's bulk density, not its solid density
# (docs/calibration.md §8).
- {name: LCID, youngs_modulus: 100 MPa, poisson_ratio: 0.3 -, density: 7305.75 kg/m^3}
- {name: ceramic, wall: true, youngs_modulus: 1000 MPa, poisson_ratio: 0.25 -}
- {name: belt_rubber, wall: true, youngs_modulus: 100 MPa, poisson_ratio: 0.45 -}
interactions:
- {between: [LCID, LCID], restitution: 0.3 -, friction: 0.6 -, rolling_friction: 0.1 -, cohesion_energy_density: 3768.01 kJ/m^3}
- {between: [LCID, ceramic], restitution: 0.3 -, friction: 0.364367 -, rolling_friction: 0.3 -, surface_energy: 31.459 J/m^2}
- {between: [LCID, belt_rubber], restitution: 0.3 -, friction: 0.541699 -, rolling_friction: 0.3 -, surface_energy: 47.1577 J/m^2}
