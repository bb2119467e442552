#pragma once
// A designed and meshed head chute (tests/support/typical_head_chute.h) and a DEM set-up with one
// ore species and no walls, for probe tests that place particles themselves.

#include "tests/support/typical_head_chute.h"

#include "dem/setup.h"
#include "design/head_chute/head_chute.h"
#include "geometry/head_chute_mesh.h"

namespace chute::testing {

struct ProbeFixture {
  design::HeadChuteInput in = typical_head_chute();
  design::HeadChuteDesign d = design::design_head_chute(in);
  geometry::HeadChuteMeshOptions mo = [] {
    geometry::HeadChuteMeshOptions o;
    o.target_edge_length = 0.2;
    return o;
  }();
  geometry::MeshAssembly chute = geometry::mesh_head_chute(d, in, mo);
};

/// One ore species of 2500 kg/m^3, no walls, no gravity, a 40 m x 40 m x 10 m domain about the
/// origin.
inline dem::SimulationSetup free_particles_setup(double time_step = 1e-5) {
  dem::SimulationSetup s;
  dem::Material ore;
  ore.name = "ore";
  ore.youngs_modulus = 5e6;
  ore.poisson_ratio = 0.3;
  ore.density = 2500.0;
  s.properties.species = {ore};
  s.properties.interactions.assign(1, dem::Interaction{});
  s.gravity = {0.0, 0.0, 0.0};
  s.domain = {{-20.0, -20.0, -5.0}, {20.0, 20.0, 5.0}};
  s.time_step = time_step;
  s.end_time = 10.0;
  return s;
}

} // namespace chute::testing
