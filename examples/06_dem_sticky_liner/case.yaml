# ILLUSTRATIVE PARAMETERS - NOT A CALIBRATED MATERIAL.
# Example 06: a sticky liner in DEM. A stream of wet, cohesive iron-ore-like spheres (R = 4-6 mm,
# 4000 kg/m^3) falls 0.15-0.2 m onto a 60 deg liner plate (liner_plate.stl, 0.3 m x 0.16 m).
# Hertz-Mindlin with SJKR cohesion and EPSD2 rolling friction: a weak particle-particle cohesion
# (Omega_CED = 50 kJ/m^3) and a strong particle-liner adhesion (Omega_AED = 250 kJ/m^3). The
# stream runs for 0.5 s, then the plate drains until 1.2 s; what is left in the domain at the end
# is the material retained on the liner.
case:
  name: DEM sticky liner
  description: cohesive iron-ore-like stream on a 60 deg liner plate (SJKR adhesion, illustrative)
dem:
  end_time: 1.2 s
  seed: 6
  skin: 3 mm
  gravity: [0 m/s^2, -9.81 m/s^2, 0 m/s^2]
  domain:
    min: [-0.08 m, -0.02 m, -0.09 m]
    max: [0.4 m, 0.42 m, 0.09 m]
  contact:
    normal: hertz
    cohesion: sjkr
    rolling: epsd2
  species:
    - name: ore
      youngs_modulus: 5 MPa
      poisson_ratio: 0.3 -
      density: 4000 kg/m^3
    - name: liner
      wall: true
      youngs_modulus: 200 MPa
      poisson_ratio: 0.3 -
  interactions:
    - between: [ore, ore]
      restitution: 0.3 -
      friction: 0.6 -
      rolling_friction: 0.3 -
      cohesion_energy_density: 50 kJ/m^3 # Omega_CED
    - between: [ore, liner]
      restitution: 0.3 -
      friction: 0.5 -
      rolling_friction: 0.3 -
      cohesion_energy_density: 250 kJ/m^3 # Omega_AED
  streams:
    - species: ore
      sizes:
        - radius: 4 mm
          mass_fraction: 30 %
        - radius: 5 mm
          mass_fraction: 40 %
        - radius: 6 mm
          mass_fraction: 30 %
      centre: [0.05 m, 0.36 m, 0 m]
      half_u: [0.025 m, 0 m, 0 m]
      half_v: [0 m, 0 m, 0.05 m]
      mass_flow_rate: 2 kg/s
      velocity: [0 m/s, -1 m/s, 0 m/s]
      end_time: 0.5 s
  walls:
    meshes:
      - file: liner_plate.stl
        part: liner_plate
        species: liner
  output:
    vtk_interval: 0.02 s
    series_interval: 0.01 s
