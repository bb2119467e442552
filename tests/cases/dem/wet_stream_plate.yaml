# A stream of wet spheres (R = 4 mm, SJKR + Easo liquid bridges) falling onto a 45 deg STL plate
# (inclined_plate.stl, 4 triangles) and sliding off it. The chute simulate CLI test runs it.
case:
  name: dem wet stream on an inclined plate
  description: CLI test; illustrative wet-ore parameters
dem:
  end_time: 0.4 s
  seed: 3
  skin: 3 mm
  domain:
    min: [-0.05 m, -0.05 m, -0.06 m]
    max: [0.3 m, 0.35 m, 0.06 m]
  contact:
    normal: hertz
    cohesion: sjkr+easo
    rolling: epsd2
  species:
    - name: wet_ore
      youngs_modulus: 5 MPa
      poisson_ratio: 0.25 -
      density: 3000 kg/m^3
      contact_angle: 30 deg
      liquid_content: 5 %
    - name: steel
      wall: true
      youngs_modulus: 200 MPa
      poisson_ratio: 0.3 -
      contact_angle: 60 deg
  interactions:
    - between: [wet_ore, wet_ore]
      restitution: 0.3 -
      friction: 0.6 -
      rolling_friction: 0.2 -
      cohesion_energy_density: 30 kJ/m^3
    - between: [wet_ore, steel]
      restitution: 0.3 -
      friction: 0.45 -
      rolling_friction: 0.2 -
      cohesion_energy_density: 20 kJ/m^3
  liquid_bridge:
    surface_tension: 72 mN/m
    viscosity: 1 mPa s
  streams:
    - species: wet_ore
      sizes:
        - diameter: 8 mm
          mass_fraction: 100 %
      centre: [0.05 m, 0.3 m, 0 m]
      half_u: [0.02 m, 0 m, 0 m]
      half_v: [0 m, 0 m, 0.02 m]
      mass_flow_rate: 0.5 kg/s
      velocity: [0 m/s, -1 m/s, 0 m/s]
      end_time: 0.4 s # the run's end: all of the 0.2 kg is in by then, whatever the batches
  walls:
    meshes:
      - file: inclined_plate.stl
        part: plate
        species: steel
  output:
    vtk_interval: 0.1 s
    series_interval: 0.01 s
