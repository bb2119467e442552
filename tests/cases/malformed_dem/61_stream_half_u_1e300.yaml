# expect: dem.streams[0].half_u = (1e+300, 0, 0) m is out of range
# Defect: a stream rectangle 1e300 m wide (issue 17 corpus: a message with NaN speeds).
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
        - radius: 5 mm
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
  streams:
    - species: ore
      sizes:
        - radius: 5 mm
          mass_fraction: 100 %
      centre: [0.05 m, 0.09 m, 0.05 m]
      half_u: [1e300 m, 0 m, 0 m]
      half_v: [0 m, 0 m, 0.03 m]
      mass_flow_rate: 1 kg/s
      velocity: [0 m/s, -1 m/s, 0 m/s]
