# expect: dem.insert[0].sizes[0].diameter = 1e-06 m is out of range (expected 2e-06 m to 2 m)
# Defect: a sphere diameter below the smallest the DEM takes; the message names the diameter as given.
case:
  name: malformed dem base
dem:
  end_time: 0.01 s
  domain:
    min: [-0.01 m, -0.01 m, -0.01 m]
    max: [0.11 m, 0.11 m, 0.11 m]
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
        - diameter: 0.001 mm
          mass_fraction: 100 %
      region:
        min: [0.01 m, 0.01 m, 0.01 m]
        max: [0.09 m, 0.09 m, 0.09 m]
      count: 20
  walls:
    box:
      min: [0 m, 0 m, 0 m]
      max: [0.1 m, 0.1 m, 0.1 m]
      species: steel
