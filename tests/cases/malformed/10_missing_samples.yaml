# expect: ore.samples
case:
  name: malformed input
  description: small valid case with one defect
ore:
  name: UCID
  data_source: illustrative
  particle_density: 4.20 t/m^3
liners:
  - name: ceramic
    description: alumina ceramic tiles
