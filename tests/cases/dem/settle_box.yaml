# A loose pack of 250 cohesive spheres (R = 5 mm) settling in a 0.1 m x 0.2 m x 0.1 m box:
# Hertz + Mindlin + SJKR + EPSD2. The chute simulate / export liggghts CLI tests run it.
case:
  name: dem settle box
  description: CLI test; illustrative soft-ore parameters
dem:
  end_time: 0.4 s
  gravity: [0 m/s^2, -9.81 m/s^2, 0 m/s^2]
  seed: 7
  domain:
    min: [-0.01 m, -0.01 m, -0.01 m]
    max: [0.11 m, 0.21 m, 0.11 m]
  contact:
    normal: hertz
    cohesion: sjkr
    rolling: epsd2
  species:
    - name: ore
      youngs_modulus: 5 MPa
      poisson_ratio: 0.3 -
      density: 2500 kg/m^3
    - name: steel
      wall: true
      youngs_modulus: 200 MPa
      poisson_ratio: 0.3 -
  interactions:
    - between: [ore, ore]
      restitution: 0.3 -
      friction: 0.5 -
      rolling_friction: 0.3 -
      cohesion_energy_density: 50 kJ/m^3
    - between: [ore, steel]
      restitution: 0.3 -
      friction: 0.4 -
      rolling_friction: 0.3 -
      cohesion_energy_density: 20 kJ/m^3
  insert:
    - species: ore
      sizes:
        - radius: 5 mm
          mass_fraction: 100 %
      region:
        min: [0.005 m, 0.005 m, 0.005 m]
        max: [0.095 m, 0.195 m, 0.095 m]
      count: 250
  walls:
    box:
      min: [0 m, 0 m, 0 m]
      max: [0.1 m, 0.2 m, 0.1 m]
      species: steel
  output:
    vtk_interval: 0.1 s
    series_interval: 0.01 s
